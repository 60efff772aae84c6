// libFuzzer harness for read_run_folder (issue 8): the run folder's four files travel in one
// input, in the order surface.obj, types.csv, panels.csv, rationalization.json, separated by a
// line "@@@@" (kSeparator). Fewer parts leave the later files missing, which is one of the cases
// the reader must name. read_run_folder reads by folder name, so the parts are written into a
// folder of this process first. InvalidInput and IoError are the documented answers to bad input;
// any other exception, a crash, a sanitizer report, a leak, a hang or a Panelization whose parts
// disagree in size or index out of range is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/errors.h"
#include "package/run_folder.h"

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSeparator = "\n@@@@\n";
constexpr const char* kFiles[] = {"surface.obj", "types.csv", "panels.csv", "rationalization.json"};

fs::path folder_path() {
  const char* tmp = std::getenv("TMPDIR");
  return fs::path(tmp ? tmp : "/tmp") / ("tessella-fuzz-run-" + std::to_string(::getpid())) / "run";
}

void write_part(const fs::path& path, std::string_view bytes) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) std::abort();
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) std::abort();
  std::fclose(file);
}

void check(const tessella::RunFolder& run) {
  const tessella::Panelization& p = run.panelization;
  const long faces = p.surface.F.rows();
  if (faces == 0 || p.types.empty()) std::abort();
  if (static_cast<long>(p.type_of_face.size()) != faces || static_cast<long>(p.is_back.size()) != faces ||
      p.panel_corners.rows() != faces || p.panel_corners.cols() != 9)
    std::abort();
  for (const int t : p.type_of_face)
    if (t < 0 || t >= static_cast<int>(p.types.size())) std::abort();
  if (p.surface.F.minCoeff() < 0 || p.surface.F.maxCoeff() >= p.surface.V.rows()) std::abort();
  if (!p.panel_corners.allFinite()) std::abort();
  if (run.info.input_faces != faces) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path folder = folder_path();
  fs::create_directories(folder);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  for (const char* name : kFiles) {
    const fs::path path = folder / name;
    if (start == std::string_view::npos) {
      std::error_code ignored;
      fs::remove(path, ignored);
      continue;
    }
    const std::size_t end = input.find(kSeparator, start);
    write_part(path, input.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    start = end == std::string_view::npos ? end : end + kSeparator.size();
  }
  try {
    check(tessella::read_run_folder(folder.string()));
  } catch (const tessella::InvalidInput&) {
  } catch (const tessella::IoError&) {
  }
  return 0;
}
