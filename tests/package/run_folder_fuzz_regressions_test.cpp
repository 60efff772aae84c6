// Run folders that crashed or were misread by read_run_folder (fuzz/read_run_folder_fuzzer.cpp, or
// found by review) stay in tests/data/fuzz-regressions/ as NAME.runfolder: the four files in the
// harness's layout (surface.obj, types.csv, panels.csv, rationalization.json, separated by a line
// "@@@@"). Each must come back quickly as a consistent run folder or as InvalidInput / IoError
// naming one of its files; files named "runfolder-*" are known bad and must be refused.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "package/run_folder.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

// The harness's split: a part per file in this order; a missing part leaves that file absent.
void unpack(const std::string& input, const fs::path& folder) {
  constexpr std::string_view kSeparator = "\n@@@@\n";
  std::size_t start = 0;
  for (const char* name : {"surface.obj", "types.csv", "panels.csv", "rationalization.json"}) {
    if (start == std::string::npos) break;
    const std::size_t end = input.find(kSeparator, start);
    testing::write_bytes(folder / name, input.substr(start, end == std::string::npos ? end : end - start));
    start = end == std::string::npos ? end : end + kSeparator.size();
  }
}

TEST(RunFolderFuzzRegressions, every_saved_run_folder_is_answered_quickly_with_a_run_or_our_error) {
  const fs::path source = testing::source_dir() / "tests" / "data" / "fuzz-regressions";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(source))
    if (entry.is_regular_file() && entry.path().extension() == ".runfolder") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const bool known_bad = file.filename().string().rfind("runfolder-", 0) == 0;
    const fs::path folder = testing::fresh_temp_dir("RunFolderFuzzRegressions") / "run";
    fs::create_directories(folder);
    unpack(testing::read_bytes(file), folder);
    const auto start = std::chrono::steady_clock::now();
    try {
      const RunFolder run = read_run_folder(folder.string());
      EXPECT_FALSE(known_bad) << "accepted a known bad run folder";
      const long faces = run.panelization.surface.F.rows();
      EXPECT_EQ(static_cast<long>(run.panelization.type_of_face.size()), faces);
      EXPECT_EQ(run.panelization.panel_corners.rows(), faces);
      EXPECT_EQ(run.info.input_faces, faces);
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind(folder.string() + "/", 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (const IoError& e) {
      EXPECT_FALSE(known_bad) << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  }
}

}  // namespace
}  // namespace tessella
