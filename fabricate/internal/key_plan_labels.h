#pragma once
#include <array>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "fabricate/key_plan.h"

namespace tessella::internal {

/// The triangle `t` clipped to the axis-aligned window {min_u, min_v, max_u, max_v}
/// (Sutherland–Hodgman); empty when they do not overlap.
std::vector<Eigen::Vector2d> clip_to_window(const std::array<Eigen::Vector2d, 3>& t,
                                            const std::array<double, 4>& window);

/// Fills sheet.panels and sheet.label_mm from sheet.drawn — every panel whose triangle reaches
/// into the tile, labelled at its own label point moved, where needed, into the window shrunk by
/// the label's room (key_label_half_*_mm at 1:scale) — and sheet.starts: for each zone whose first panel
/// (`zone_start`: zone → panel) is labelled here, the START text at the nearest candidate around
/// the label that overlaps no label box and stays inside the window (the least overlapping
/// candidate when none is free).
void label_sheet(KeyPlanSheet& sheet, const KeyPlan& plan, int scale, const std::map<int, int>& zone_start,
                 const std::vector<int>& zone_of_panel);

}  // namespace tessella::internal
