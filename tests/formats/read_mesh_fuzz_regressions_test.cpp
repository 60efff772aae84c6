// Inputs that crashed, hung or were misread by a reader (found by the fuzzers of fuzz/, or by
// hand against OpenMesh's own readers: the "openmesh-*" files) stay in
// tests/data/fuzz-regressions/. Each must now come back quickly as a mesh with valid indices or as
// InvalidInput / IoError.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.h"
#include "formats/read_mesh.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;

// A hang shows as seconds; every regression file is small and reads in milliseconds.
constexpr double kMaxSecondsPerRead = 5.0;

TEST(ReadMeshFuzzRegressions, every_saved_input_is_answered_quickly_with_a_mesh_or_our_error) {
  const fs::path folder = testing::source_dir() / "tests" / "data" / "fuzz-regressions";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() != ".runfolder")  // run_folder_fuzz_regressions_test
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    const bool known_bad = file.filename().string().rfind("openmesh-", 0) == 0;
    for (const bool triangulate : {false, true}) {
      SCOPED_TRACE(file.filename().string() + (triangulate ? " (triangulate)" : ""));
      const auto start = std::chrono::steady_clock::now();
      ::testing::internal::CaptureStderr();
      try {
        const Mesh mesh = read_mesh(file.string(), {.triangulate = triangulate});
        EXPECT_FALSE(known_bad) << "accepted a known bad input";
        ASSERT_GT(mesh.F.rows(), 0);
        EXPECT_GE(mesh.F.minCoeff(), 0);
        EXPECT_LT(mesh.F.maxCoeff(), mesh.V.rows());
      } catch (const InvalidInput& e) {
        EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
      } catch (const IoError& e) {
        EXPECT_FALSE(known_bad) << e.what();
      }
      EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_LT(seconds, kMaxSecondsPerRead);
    }
  }
}

}  // namespace
}  // namespace tessella
