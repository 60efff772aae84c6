// StagedFolder::commit swaps the new folder in with one atomic exchange (renameat2
// RENAME_EXCHANGE): a reader polling the package path never finds it missing or half-made.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "io/atomic_output.h"
#include "tests/support/folder_listing.h"
#include "tests/support/mesh_files_io.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using testing::fresh_temp_dir;
using testing::names_in;
using testing::read_bytes;
using testing::write_bytes;

TEST(StagedFolderExchange, the_package_path_never_disappears_while_it_is_replaced) {
  const fs::path dir = fresh_temp_dir("StagedFolderExchange.never_missing");
  const fs::path package = dir / "package";
  fs::create_directory(package);
  write_bytes(package / "version.txt", "0");

  std::atomic<bool> done{false};
  std::atomic<long> looks{0}, missing{0};
  std::thread observer([&] {
    while (!done.load()) {
      std::error_code error;
      if (!fs::is_directory(package, error)) ++missing;
      ++looks;
    }
  });
  constexpr int kCommits = 300;
  for (int i = 1; i <= kCommits; ++i) {
    StagedFolder staged(package);
    write_bytes(staged.staging() / "version.txt", std::to_string(i));
    staged.commit();
  }
  done = true;
  observer.join();

  EXPECT_EQ(missing.load(), 0) << "of " << looks.load() << " looks";
  EXPECT_GT(looks.load(), kCommits);  // the observer really ran alongside
  EXPECT_EQ(read_bytes(package / "version.txt"), std::to_string(kCommits));
  // Only the package is left: no staging folder and no old folder beside it.
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"package"});
}

TEST(StagedFolderExchange, replaces_a_folder_reached_through_a_trailing_slash) {
  const fs::path dir = fresh_temp_dir("StagedFolderExchange.trailing_slash");
  fs::create_directory(dir / "out");
  write_bytes(dir / "out" / "old.txt", "old");
  {
    StagedFolder staged(dir.string() + "/out/");
    write_bytes(staged.staging() / "new.txt", "new");
    staged.commit();
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "old.txt"));
  EXPECT_EQ(read_bytes(dir / "out" / "new.txt"), "new");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out"});
}

}  // namespace
}  // namespace tessella
