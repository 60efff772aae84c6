#pragma once

namespace tessella {

/// Makes SIGINT, SIGTERM and SIGHUP remove this process's unfinished output (the hidden staging
/// folders and files of io/staging_registry.h) before the process ends by that signal (so the
/// shell reports 128 + the signal: 130 for SIGINT, 143 for SIGTERM). The signals are blocked in
/// the calling thread and every thread it starts later, and taken by a thread of their own with
/// sigwait, where removing files is safe (no async-signal-safety limits apply there). Call it first
/// in main, before any other thread exists.
void start_signal_cleanup();

}  // namespace tessella
