#include "fabricate/order_types.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace tessella {

std::vector<int> order_types(const Panelization& panelization) {
  const int type_count = static_cast<int>(panelization.types.size());
  std::vector<int> count(type_count, 0);
  for (int t : panelization.type_of_face) ++count[t];
  std::vector<int> order(type_count);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const CanonicalTriangle& ta = panelization.types[a];
    const CanonicalTriangle& tb = panelization.types[b];
    // Negated count and area put the larger first; the rest only breaks exact ties.
    return std::make_tuple(-count[a], -canonical_area(ta), ta.x1, ta.x2, ta.y2, a) <
           std::make_tuple(-count[b], -canonical_area(tb), tb.x1, tb.x2, tb.y2, b);
  });
  return order;
}

}  // namespace tessella
