#include "fabricate/group_member_lengths.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace tessella {
namespace {

// The grouping's contract, checked pair by pair: lengths within the tolerance share a type (no
// closer lengths are split), lengths in different types differ by more than it, types are
// numbered by ascending length, and a type's span is at most (size − 1) × tolerance.
void expect_grouping_contract(const std::vector<double>& lengths, double tolerance) {
  const std::vector<int> group = group_member_lengths(lengths, tolerance);
  ASSERT_EQ(group.size(), lengths.size());
  for (size_t i = 0; i < lengths.size(); ++i)
    for (size_t j = 0; j < lengths.size(); ++j) {
      if (std::abs(lengths[i] - lengths[j]) <= tolerance) { EXPECT_EQ(group[i], group[j]) << i << " " << j; }
      if (group[i] != group[j]) { EXPECT_GT(std::abs(lengths[i] - lengths[j]), tolerance); }
      if (group[i] < group[j]) { EXPECT_LT(lengths[i], lengths[j]); }
    }
  const int groups = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
  for (int g = 0; g < groups; ++g) {
    double lo = 1e300, hi = -1e300;
    int size = 0;
    for (size_t i = 0; i < lengths.size(); ++i)
      if (group[i] == g) {
        lo = std::min(lo, lengths[i]);
        hi = std::max(hi, lengths[i]);
        ++size;
      }
    ASSERT_GT(size, 0) << "type numbers have no gaps";
    EXPECT_LE(hi - lo, (size - 1) * tolerance * (1 + 1e-12));
  }
}

TEST(GroupMemberLengths, lengths_within_the_tolerance_are_never_split) {
  // Lengths in metres around typical member sizes, 1 mm tolerance; clustered so that chains,
  // near-ties and exact ties all occur.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    std::uniform_int_distribution<int> centre(0, 5);
    std::normal_distribution<double> jitter(0.0, 0.0008);
    std::vector<double> lengths;
    for (int i = 0; i < 80; ++i) lengths.push_back(1.2 + 0.01 * centre(rng) + jitter(rng));
    lengths.push_back(lengths[3]);  // an exact tie
    expect_grouping_contract(lengths, 0.001);
  }
}

TEST(GroupMemberLengths, a_gap_wider_than_the_tolerance_starts_a_new_type) {
  const std::vector<double> lengths = {2.0, 1.0, 1.0009, 1.0018, 1.0040, 2.0005};
  const std::vector<int> group = group_member_lengths(lengths, 0.001);
  // 1.0, 1.0009 and 1.0018 chain into one type spanning 1.8 mm (> tolerance, ≤ 2 × tolerance).
  EXPECT_EQ(group, (std::vector<int>{2, 0, 0, 0, 1, 2}));
  expect_grouping_contract(lengths, 0.001);
  EXPECT_TRUE(group_member_lengths({}, 0.001).empty());
}

}  // namespace
}  // namespace tessella
