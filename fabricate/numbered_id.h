#pragma once
#include <string>

namespace tessella {

/// The IDs of docs/design.md §8.1: `prefix` followed by `number` zero-padded to
/// max(min_digits, digits of `largest`), so "T01" … "T99" then "T100" when there are 100 types,
/// "J00001", and "0127" for the panel part of "T03-0127". Every ID of one kind has the same width,
/// so IDs sort as text in number order. Preconditions: 0 ≤ number ≤ largest.
std::string numbered_id(const std::string& prefix, int number, int min_digits, int largest);

}  // namespace tessella
