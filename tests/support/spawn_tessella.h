#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tessella::testing {

/// Starts the built tessella with `arguments`, stdout and stderr to /dev/null, in `cwd` (empty:
/// this process's working directory), without waiting: for tests that signal or kill it. Returns
/// its pid, or -1 (and a test failure) when it cannot be started. `own_process_group`: it leads a
/// process group of its own, so that kill(-pid, …) reaches the processes it starts too.
pid_t spawn_tessella(const std::vector<std::string>& arguments, const std::filesystem::path& cwd = {},
                     bool own_process_group = false);

}  // namespace tessella::testing
