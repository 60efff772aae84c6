#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tessella::testing {

/// Starts the built tessella with `arguments`, stdout and stderr to /dev/null, in `cwd` (empty:
/// this process's working directory), without waiting: for tests that signal or kill it. Returns
/// its pid, or -1 (and a test failure) when it cannot be started.
pid_t spawn_tessella(const std::vector<std::string>& arguments, const std::filesystem::path& cwd = {});

}  // namespace tessella::testing
