#pragma once
#include <vector>

namespace tessella {

/// Member types (docs/design.md §8.4) by single linkage on the sorted lengths: two lengths that differ by
/// at most `tolerance` always share a type, and lengths in different types differ by more than
/// `tolerance` (a type boundary is a gap wider than the tolerance). Honest limit: a type spans at
/// most (its size − 1) × tolerance, more than `tolerance` only when lengths form a chain of steps
/// each within it. Returns the type of each length, types numbered 0, 1, … by ascending length.
/// Deterministic; ties by index. Preconditions: tolerance ≥ 0, lengths finite.
std::vector<int> group_member_lengths(const std::vector<double>& lengths, double tolerance);

}  // namespace tessella
