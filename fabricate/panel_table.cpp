#include "fabricate/panel_table.h"

#include "core/topology.h"

namespace tessella {

PanelTable panel_table(const Panelization& panels) {
  PanelTable table;
  table.numbering = number_panels(panels, build_topology(panels.surface));
  const int face_count = static_cast<int>(panels.surface.F.rows());
  table.placements.reserve(face_count);
  for (int f = 0; f < face_count; ++f)
    table.placements.push_back(
        place_panel(panel_corner_rows(panels, f), panels.types[panels.type_of_face[f]], panels.is_back[f] != 0));
  return table;
}

}  // namespace tessella
