#include "tests/support/paths.h"

#include <sys/wait.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tessella::testing {

std::filesystem::path source_dir() { return TESSELLA_SOURCE_DIR; }
std::filesystem::path build_dir() { return TESSELLA_BUILD_DIR; }

std::filesystem::path fresh_temp_dir(const std::string& test_name) {
  const std::filesystem::path dir = build_dir() / "test-tmp" / test_name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

namespace {
std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

CommandResult run_command(const std::string& command) {
  static int counter = 0;
  const std::filesystem::path dir = build_dir() / "test-tmp" / "commands";
  std::filesystem::create_directories(dir);
  const std::string stem = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::filesystem::path out = dir / (stem + ".out"), err = dir / (stem + ".err");
  const std::string full = command + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(full.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out);
  result.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

CommandResult run_tessella(const std::string& arguments) {
  return run_command("'" + (build_dir() / "tessella").string() + "' " + arguments);
}

}  // namespace tessella::testing
