#include "fabricate/group_member_lengths.h"

#include <algorithm>
#include <numeric>

namespace tessella {

std::vector<int> group_member_lengths(const std::vector<double>& lengths, double tolerance) {
  std::vector<int> order(lengths.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return lengths[a] < lengths[b]; });
  std::vector<int> group(lengths.size(), 0);
  int current = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && lengths[order[i]] - lengths[order[i - 1]] > tolerance) ++current;
    group[order[i]] = current;
  }
  return group;
}

}  // namespace tessella
