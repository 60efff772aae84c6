#include "optimize/thread_limit.h"

#include <algorithm>
#include <string>
#include <thread>

#include <tbb/global_control.h>

#include "core/errors.h"

namespace tessella {

ThreadLimit::ThreadLimit(int threads) {
  if (threads < 0) throw InvalidInput("threads " + std::to_string(threads) + " must be 0 (all cores) or more");
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (threads > 0)
    control_ = new tbb::global_control(tbb::global_control::max_allowed_parallelism,
                                       static_cast<size_t>(std::min(threads, cores)));
}

ThreadLimit::~ThreadLimit() { delete static_cast<tbb::global_control*>(control_); }

}  // namespace tessella
