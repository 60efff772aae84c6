#pragma once
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"

namespace tessella {

struct InstallationSequenceOptions {
  int max_zone_panels = 100;  ///< a zone is closed after this many panels and the next one begins (leftovers join it)
};

/// Installation order of the panels (docs/design.md §8.2).
struct InstallationSequence {
  std::vector<int> zone;        ///< #F, installation zone from 1 (runs of consecutive panels of the order)
  std::vector<int> sequence;    ///< #F, 1-based installation order over all faces
  std::vector<int> order;       ///< #F, the faces in installation order (order[sequence − 1] = face)
  std::vector<char> is_closing; ///< #F, 1: all three neighbours were placed before it (fitted into a gap)
  std::vector<int> start_faces; ///< the first face of each connected component, in order
};

/// The order a site would install in: each connected component starts at its supported boundary
/// edge — the lowest edge (least mean z of its ends; ties by face index) of the boundary loop with
/// the lowest mean z — or, when closed, at its lowest face (least centroid z, ties by index). It is
/// laid in zones, compact patches of at most max_zone_panels panels, each grown from its seed over
/// edge adjacency, the candidate with most placed neighbours first (ties: the first found, so
/// breadth-first, neighbours in corner order); the next zone's seed is the unplaced
/// neighbour of the placed panels nearest the start face (breadth-first distance; ties by index).
/// So every panel but a component's first has an already placed neighbour (contiguous growth) and
/// the work moves away from the start edge instead of closing in from the whole boundary. Panels
/// whose three neighbours were all placed first are marked closing. Zones below half max_zone_panels
/// (leftovers at an edge) then join an edge-adjacent zone of their component, the merged zone laid
/// as one run, so no zone holds fewer than half max_zone_panels panels except the one zone of a
/// component smaller than that; a merged zone stays under 1.5 × max_zone_panels where a neighbour
/// allows, under 2 × always; zones stay edge-connected and every panel keeps a placed neighbour. Deterministic. Precondition:
/// topology built from mesh; throws InvalidInput when max_zone_panels < 1.
InstallationSequence installation_sequence(const Mesh& mesh, const Topology& topology,
                                           const InstallationSequenceOptions& options = {});

}  // namespace tessella
