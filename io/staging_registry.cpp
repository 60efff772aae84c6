#include "io/staging_registry.h"

#include <map>
#include <thread>

namespace tessella {
namespace {

namespace fs = std::filesystem;

struct Registry {
  std::mutex mutex;
  std::map<long, fs::path> paths;
  long next_id = 1;
};

// Never destroyed: the signal thread may still use it while static destructors run at exit.
Registry& registry() {
  static Registry* instance = new Registry;
  return *instance;
}

}  // namespace

StagingRegistration::StagingRegistration(const fs::path& path) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  id_ = r.next_id++;
  r.paths.emplace(id_, path);
}

void StagingRegistration::release() {
  if (id_ == 0) return;
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.paths.erase(id_);
  id_ = 0;
}

std::unique_lock<std::mutex> staging_commit_lock() { return std::unique_lock<std::mutex>(registry().mutex); }

void remove_staging_for_exit() {
  Registry& r = registry();
  r.mutex.lock();  // never unlocked: the process ends next
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [id, path] : r.paths) {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
    if (pass == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace tessella
