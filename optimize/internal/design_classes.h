#pragma once
#include "core/mesh.h"
#include "core/topology.h"
#include "optimize/cluster_triangles.h"

namespace tessella::internal {

/// How many distinct triangle shapes the mesh holds, counted as distinct sorted edge-length triples
/// on a grid of `cell` (lengths in the mesh's units). Near-exact repeats (a symmetric design, bays
/// drawn once and copied) share a cell unless they straddle a cell boundary, so the count is at
/// least the number of repeated shapes and at most a few times it; shapes that all differ give #F.
int distinct_shape_count(const Mesh& mesh, double cell);

/// Adaptive k-means on the unmoved faces (a class at a time, seeded at the worst-fitting face, as
/// cluster_triangles grows), stopping at the first count whose placed panels meet `epsilon` on
/// every joint. Returns that count with `classes` holding those classes, or 0 when `max_classes`
/// classes do not meet it. `classes` must be fresh (no surface set).
int cluster_unmoved_to_tolerance(CongruenceClasses& classes, const Mesh& mesh, const Topology& topology, double epsilon,
                                 int max_classes);

}  // namespace tessella::internal
