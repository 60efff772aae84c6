#pragma once

namespace CLI {
class App;
}

namespace tessella {

/// Each subcommand lives in its own file and registers itself on the root app; the work behind it
/// is a `run_*` function callable from tests (see each command's header).
void add_example_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_cluster_command(CLI::App& app);
void add_rationalize_command(CLI::App& app);
void add_fair_command(CLI::App& app);
void add_remesh_command(CLI::App& app);
void add_fabricate_command(CLI::App& app);
void add_audit_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_sweep_variant_command(CLI::App& app);

/// The exit code the last subcommand callback chose (0 success, 1 tolerance not met / audit failed).
int& command_exit_code();

}  // namespace tessella
