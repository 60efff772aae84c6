#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/common.h"
#include "core/errors.h"
#include "examples/examples.h"
#include "formats/write_mesh.h"

namespace tessella {

void add_example_command(CLI::App& app) {
  struct Options {
    std::string name;
    std::string output;
    bool list = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("example", "write a built-in example shape (metres)");
  command->add_option("NAME", options->name, "shape name (see --list)");
  command->add_option("-o,--output", options->output, "output mesh file (.obj or .ply)");
  command->add_flag("--list", options->list, "list the built-in shapes");
  command->callback([options] {
    if (options->list) {
      for (const ExampleShape& shape : example_shapes())
        std::cout << shape.name << "  " << shape.description << '\n';
      return;
    }
    if (options->name.empty()) throw InvalidInput("example: give a shape NAME or --list");
    if (options->output.empty()) throw InvalidInput("example: give an output file with -o");
    check_output_file(options->output);
    const Mesh mesh = make_example(options->name);
    write_mesh(options->output, mesh);
    std::cerr << "wrote " << options->output << " (" << mesh.V.rows() << " vertices, " << mesh.F.rows()
              << " faces)\n";
  });
}

int& command_exit_code() {
  static int code = 0;
  return code;
}

}  // namespace tessella
