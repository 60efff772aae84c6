#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/topology.h"
#include "core/units.h"
#include "optimize/remesh_surface.h"

namespace tessella {

/// A remesh as its user states it (`tessella remesh`, `tessella run --remesh`, the Python
/// binding): lengths as text with a unit, so that every front end turns the same words into the
/// same RemeshOptions.
struct RemeshSettings {
  std::string edge = "mean";                  ///< "1.5m", "1200mm", "2%" (of the diagonal) or "mean": the input's mean edge
  std::optional<double> direction_deg;        ///< the lattice direction; none: searched
  int directions = 6;                         ///< directions searched when none is given
  int offsets = 3;                            ///< offsets tried per direction
  double crease_angle = 30.0;                 ///< degrees
};

/// The options of remesh_surface for `mesh` in model units `units`: the edge parsed (flag
/// "--edge" in messages) or the mean edge, ε for the candidates' estimate, the face cap.
/// Throws InvalidInput for an unparsable edge or a direction that is not finite.
RemeshOptions remesh_options(const RemeshSettings& settings, const Mesh& mesh, const Topology& topology,
                             LengthUnit units, double estimate_tolerance, long max_faces);

/// "remeshed at 1.5 m from INPUT": what a remeshed run's outputs say on their first lines.
std::string remeshed_layout_note(double edge_length, LengthUnit units, const std::string& input);

}  // namespace tessella
