// The `tessella` command: parses arguments, runs one subcommand, and maps exceptions to the exit
// codes of docs/design.md §5 (0 ok, 1 tolerance not met or audit failed, 2 bad usage or input, 3 internal).
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/signal_cleanup.h"
#include "core/errors.h"

int main(int argc, char** argv) {
  tessella::start_signal_cleanup();  // first: every later thread inherits the blocked signals
  CLI::App app{"tessella — few congruent triangular panels for freeform roofs and facades"};
  app.set_version_flag("--version", std::string("tessella ") + TESSELLA_VERSION);
  app.require_subcommand(1);
  tessella::add_run_command(app);
  tessella::add_cluster_command(app);
  tessella::add_rationalize_command(app);
  tessella::add_fair_command(app);
  tessella::add_remesh_command(app);
  tessella::add_example_command(app);
  tessella::add_fabricate_command(app);
  tessella::add_audit_command(app);
  tessella::add_sweep_command(app);
  tessella::add_sweep_variant_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tessella: " << e.what() << " (see tessella --help)\n";
    return 2;
  } catch (const tessella::InvalidInput& e) {
    std::cerr << "tessella: error: " << e.what() << '\n';
    return 2;
  } catch (const tessella::IoError& e) {
    std::cerr << "tessella: error: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "tessella: internal error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "tessella: internal error: " << e.what() << '\n';
    return 3;
  }
  return tessella::command_exit_code();
}
