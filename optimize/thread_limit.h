#pragma once

namespace tessella {

/// Limits TBB's worker threads for the lifetime of the handle (0: all cores), for every parallel
/// loop of the library; more than the core count is capped at it (more workers only cost memory,
/// TBB keeps a stack per worker). The CLI's --threads and the Python binding's threads= use it.
/// Throws InvalidInput for a negative count.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  void* control_ = nullptr;
};

}  // namespace tessella
