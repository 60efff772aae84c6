#pragma once
#include <stdexcept>
#include <string>

namespace tessella {

/// Bad input or bad usage: a file that cannot be parsed, a mesh that fails validation, an option
/// out of range. The CLI maps it to exit code 2. The message is one line naming the problem; the
/// layer that knows the file name prefixes it.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A file or folder could not be read or written (missing, unreadable, not writable). Exit code 2.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tessella
