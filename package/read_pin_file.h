#pragma once
#include <string>
#include <vector>

namespace tessella {

/// Reads a pin file for `tessella fair --pin FILE`: 0-based vertex indices separated by white space
/// or commas, '#' starting a comment to the end of the line; indices are returned in file order,
/// repeats kept. Throws IoError when the file is missing, not a file or unreadable, and
/// InvalidInput "PATH: line N: problem" for UTF-16 or binary content, a token that is not a
/// non-negative integer (quoted short) or an index ≥ `vertex_count`.
std::vector<int> read_pin_file(const std::string& path, int vertex_count);

}  // namespace tessella
