#pragma once
#include <functional>
#include <string>

namespace tessella::testing {

/// The message of the InvalidInput `call` throws, or "" when it throws none: what the refusal tests
/// compare with the one line a user would read. Any other exception passes through.
std::string invalid_input_message(const std::function<void()>& call);

}  // namespace tessella::testing
