#pragma once
#include <string>

namespace tessella {

/// SHA-256 of a file's bytes as 64 lower-case hex digits (OpenSSL). Throws IoError.
std::string file_sha256(const std::string& path);

}  // namespace tessella
