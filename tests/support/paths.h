#pragma once
#include <filesystem>
#include <string>

namespace tessella::testing {

/// The source tree (for examples/ and tests/data/).
std::filesystem::path source_dir();
/// The build tree; the CLI is build_dir()/"tessella".
std::filesystem::path build_dir();
/// A fresh, empty folder for one test, removed at the start of the next run of the same test.
std::filesystem::path fresh_temp_dir(const std::string& test_name);

/// Runs a shell command; returns its exit code and captures stdout and stderr.
struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
CommandResult run_command(const std::string& command);
/// Runs build_dir()/tessella with the given arguments (already shell-quoted where needed).
CommandResult run_tessella(const std::string& arguments);

/// A file's whole contents (binary); empty when it cannot be opened.
std::string read_file(const std::filesystem::path& path);
/// A path in single quotes for run_command (test paths hold no quote).
inline std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }
/// Standard base64 of `data` (glTF data URIs in test files).
std::string base64(const std::string& data);

/// Debian's python (the one that can import ezdxf and openpyxl).
inline const char* debian_python() { return "/usr/bin/python3"; }

}  // namespace tessella::testing
