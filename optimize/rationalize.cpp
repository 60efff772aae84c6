#include "optimize/rationalize.h"

#include "optimize/internal/class_count_search.h"

namespace tessella {

RationalizeResult rationalize(const Mesh& input, const Topology& topology, const RationalizeOptions& options) {
  check_rationalize_options(options, static_cast<int>(input.F.rows()));
  return internal::class_count_search(input, topology, options);
}

RationalizeResult rationalize(const Mesh& input, const Topology& topology, const RationalizeOptions& options,
                              const HeldDesign& design) {
  check_rationalize_options(options, static_cast<int>(input.F.rows()));
  return internal::class_count_search(input, topology, options, {}, &design);
}

}  // namespace tessella
