#pragma once
#include <sys/types.h>

#include <functional>

namespace tessella {

/// Makes SIGINT, SIGTERM and SIGHUP remove this process's unfinished output (the hidden staging
/// folders and files of io/staging_registry.h) before the process ends by that signal (so the
/// shell reports 128 + the signal: 130 for SIGINT, 143 for SIGTERM). The signals are blocked in
/// the calling thread and every thread it starts later, and taken by a thread of their own with
/// sigwait, where removing files is safe (no async-signal-safety limits apply there). Call it first
/// in main, before any other thread exists.
void start_signal_cleanup();

/// Child processes this process runs (`tessella sweep`'s variants): a stop signal taken by the
/// thread above is passed on to each, and the process ends only once each has been reaped (by the
/// thread that started it), so that each removes its own unfinished output first.
/// `start` (which starts a child and returns its pid) is called and the child tracked in one step,
/// unless a stop signal has been taken: then nothing is started and -1 returned.
pid_t start_tracked_child(const std::function<pid_t()>& start);
void untrack_child_process(pid_t child);

/// While one lives, a stop signal waits before it ends the process (at most a minute): a thread
/// that waits for a child holds one until what the child finished is recorded.
class StopDeferral {
 public:
  StopDeferral();
  ~StopDeferral();
  StopDeferral(const StopDeferral&) = delete;
  StopDeferral& operator=(const StopDeferral&) = delete;
};

/// Whether a stop signal has been taken: this process is ending by it.
bool stop_signal_taken();

/// For a thread that found the process stopping (a child it waited for ended by the passed-on
/// signal): waits for the signal thread to end the process, so that no thread exits it first
/// with an exit code of its own. Never returns.
[[noreturn]] void wait_for_the_stop();

}  // namespace tessella
