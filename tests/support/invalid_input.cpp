#include "tests/support/invalid_input.h"

#include "core/errors.h"

namespace tessella::testing {

std::string invalid_input_message(const std::function<void()>& call) {
  try {
    call();
  } catch (const InvalidInput& error) {
    return error.what();
  }
  return "";
}

}  // namespace tessella::testing
