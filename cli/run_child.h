#pragma once
#include <string>
#include <vector>

namespace tessella {

/// How a child process ended and what it printed on stdout (its stderr is this process's).
struct ChildOutput {
  int exit_code = -1;  ///< when it exited; -1 otherwise
  int signal = 0;      ///< the signal that ended it (SIGTERM: not started, this process is stopping); 0 when it exited
  std::string out;
};

/// Runs this very executable (/proc/self/exe) with `arguments`, its stdout captured and its
/// signals unblocked, tracked so that a stop signal to this process reaches it (signal_cleanup.h).
/// Throws IoError when it cannot be started.
ChildOutput run_this_executable(const std::vector<std::string>& arguments);

}  // namespace tessella
