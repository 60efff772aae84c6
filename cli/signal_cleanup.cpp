#include "cli/signal_cleanup.h"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>


#include <chrono>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>

#include "io/staging_registry.h"

namespace tessella {
namespace {

sigset_t cleanup_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

std::mutex& children_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::set<pid_t>& tracked_children() {
  static std::set<pid_t> children;
  return children;
}

bool& stopping() {
  static bool stop = false;
  return stop;
}

int& deferrals() {  // live StopDeferral objects
  static int count = 0;
  return count;
}

// A stopped child that does not end in this long (stuck in the kernel) no longer holds the stop.
constexpr auto kLongestStop = std::chrono::seconds(60);

// Each child gets the signal; the threads that started them reap them and record what finished
// (their StopDeferral holds the stop until then), so no child outlives the process that started
// it and no finished variant goes unrecorded.
void stop_children(int signal_number) {
  std::set<pid_t> children;
  {
    const std::lock_guard<std::mutex> lock(children_mutex());
    stopping() = true;  // no child starts from now on
    children = tracked_children();
  }
  for (const pid_t child : children) ::kill(child, signal_number);
  const auto deadline = std::chrono::steady_clock::now() + kLongestStop;
  while (std::chrono::steady_clock::now() < deadline) {
    {
      const std::lock_guard<std::mutex> lock(children_mutex());
      if (tracked_children().empty() && deferrals() == 0) return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

StopDeferral::StopDeferral() {
  const std::lock_guard<std::mutex> lock(children_mutex());
  ++deferrals();
}

StopDeferral::~StopDeferral() {
  const std::lock_guard<std::mutex> lock(children_mutex());
  --deferrals();
}

namespace {

[[noreturn]] void wait_and_clean_up(sigset_t set) {
  int signal_number = 0;
  while (sigwait(&set, &signal_number) != 0) {
  }
  stop_children(signal_number);
  remove_staging_for_exit();
  const char* name = signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "SIGHUP";
  const std::string line = std::string("tessella: ") + name + ": stopped; unfinished output removed\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line.data(), line.size());
  // End by the signal itself, so that a parent sees how the process ended (WIFSIGNALED).
  ::signal(signal_number, SIG_DFL);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal_number);
  pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
  ::raise(signal_number);
  ::_exit(128 + signal_number);  // not reached: the default action ends the process
}

}  // namespace

pid_t start_tracked_child(const std::function<pid_t()>& start) {
  const std::lock_guard<std::mutex> lock(children_mutex());
  if (stopping()) return -1;
  const pid_t child = start();
  tracked_children().insert(child);
  return child;
}

void untrack_child_process(pid_t child) {
  const std::lock_guard<std::mutex> lock(children_mutex());
  tracked_children().erase(child);
}

bool stop_signal_taken() {
  const std::lock_guard<std::mutex> lock(children_mutex());
  return stopping();
}

void wait_for_the_stop() {
  while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
}

void start_signal_cleanup() {
  const sigset_t set = cleanup_signals();
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;  // the signals keep their default
  std::thread(wait_and_clean_up, set).detach();
}

}  // namespace tessella
