#include "tests/support/export_readers.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/paths.h"

namespace tessella::testing {
namespace {

nlohmann::json run_json(const std::string& command) {
  const CommandResult result = run_command(command);
  if (result.exit_code != 0) {
    ADD_FAILURE() << command << " exited " << result.exit_code << ": " << result.err.substr(0, 2000);
    return nullptr;
  }
  try {
    return nlohmann::json::parse(result.out);
  } catch (const std::exception& error) {
    ADD_FAILURE() << command << " printed no JSON: " << error.what() << "\n" << result.out.substr(0, 500);
    return nullptr;
  }
}

}  // namespace

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

nlohmann::json validate_gltf(const std::filesystem::path& glb, const std::string& accessors) {
  const std::filesystem::path script = source_dir() / "tests/support/gltf_validate.js";
  return run_json("node " + shell_quote(script.string()) + " " + shell_quote(glb.string()) + " " + accessors);
}

nlohmann::json validate_ifc(const std::filesystem::path& ifc) {
  const std::filesystem::path script = source_dir() / "tests/support/ifc_validate.js";
  return run_json("node " + shell_quote(script.string()) + " " + shell_quote(ifc.string()));
}

nlohmann::json read_ifc_with_ifcpp(const std::filesystem::path& ifc) {
  return run_json(shell_quote((build_dir() / "tests" / "ifcpp_read").string()) + " " + shell_quote(ifc.string()));
}

nlohmann::json read_xlsx(const std::filesystem::path& xlsx) {
  const std::filesystem::path script = source_dir() / "tests/support/xlsx_check.py";
  return run_json(std::string(debian_python()) + " " + shell_quote(script.string()) + " " +
                  shell_quote(xlsx.string()));
}

nlohmann::json read_pdf_text_sizes(const std::filesystem::path& pdf) {
  const std::filesystem::path script = source_dir() / "tests/support/pdf_text_sizes.py";
  return run_json(std::string(debian_python()) + " " + shell_quote(script.string()) + " " + shell_quote(pdf.string()));
}

nlohmann::json read_report(const std::filesystem::path& html, const std::filesystem::path& png) {
  const std::filesystem::path script = source_dir() / "tests/support/export_report_check.py";
  std::string command = std::string(debian_python()) + " " + shell_quote(script.string()) + " " +
                        shell_quote(html.string());
  if (!png.empty()) command += " " + shell_quote(png.string());
  return run_json(command);
}

nlohmann::json read_sweep_dom(const std::filesystem::path& dom) {
  const std::filesystem::path script = source_dir() / "tests/support/sweep_dom_check.py";
  return run_json(std::string(debian_python()) + " " + shell_quote(script.string()) + " " + shell_quote(dom.string()));
}

bool chromium_installed() { return run_command("command -v chromium").exit_code == 0; }

std::string headless_chromium(const std::filesystem::path& profile, const std::string& arguments) {
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
         shell_quote(profile.string()) + " " + arguments;
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace tessella::testing
