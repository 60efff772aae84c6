#pragma once
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fabricate/package.h"

namespace tessella {

/// The views of a key plan. A panel goes on the plan unless it is steeper than 60° (its outward
/// normal's z below cos 60°), where the plan squeezes and then folds over it; such a panel goes on
/// the view it faces most: an elevation (seen from the south, east, north or west, i.e. from −y,
/// +x, +y, −x) or the view from below.
enum class KeyView { plan, south, east, north, west, below };
inline constexpr std::array<KeyView, 6> key_views{KeyView::plan,  KeyView::south, KeyView::east,
                                                   KeyView::north, KeyView::west,  KeyView::below};
const char* key_view_name(KeyView view);  ///< "Plan", "South elevation", …, "View from below"

struct KeyPlanOptions {
  double area_width_mm = 800.0;   ///< paper room for one view window (drawing area of the sheet)
  double area_height_mm = 500.0;
  double label_room_mm = 7.0;     ///< inradius on paper a panel needs for its label at ~2 mm text
};

/// One sheet of a key plan: the window of a view it shows, at the view's scale.
struct KeyPlanSheet {
  KeyView view = KeyView::plan;
  int tile_column = 0, tile_row = 0;  ///< 0-based; row 0 at the top of the view
  std::array<double, 4> window_mm{};  ///< {min_u, min_v, max_u, max_v}, view coordinates, model mm
  std::vector<int> panels;            ///< labelled here: centroid in the window (each panel once)
  std::vector<int> drawn;             ///< every panel of the view that overlaps the window
};

/// One view: its panels projected to 2D in model mm (u to the right, v up as seen by the viewer).
struct KeyPlanView {
  KeyView view = KeyView::plan;
  std::vector<int> panels;  ///< indices into Package::panels, in sequence order
  std::array<double, 4> extent_mm{};  ///< {min_u, min_v, max_u, max_v} of its panels
  int scale = 1;          ///< 1:scale on the tile sheets, a standard scale
  int overview_scale = 1; ///< 1:overview_scale: the whole view on one sheet
  int tile_columns = 1, tile_rows = 1;
};

struct KeyPlan {
  std::vector<KeyPlanView> views;   ///< non-empty views in key_views order
  std::vector<KeyPlanSheet> sheets; ///< by view, then row, then column; windows without panels left out
  std::vector<KeyView> view_of_panel;                        ///< #panels
  std::vector<std::array<Eigen::Vector2d, 3>> projected_mm;  ///< #panels: corners in their view, model mm
  std::vector<Eigen::Vector2d> label_mm;                     ///< #panels: projected incenter
};

/// Splits the panels into views and each view into sheet windows (docs/design.md §8.5): the tile scale is
/// the smallest standard scale (1:10 … 1:5000) at which the panel at the 10th percentile of
/// projected inradius keeps label_room_mm on paper, so labels stay legible; the windows tile the
/// view's extent in a grid of area_width_mm × area_height_mm paper windows, centred on it. The
/// overview scale is the largest standard scale that fits the whole view in one area. Lengths
/// converted by package.job.units. Deterministic. Throws InvalidInput for a non-positive area.
KeyPlan key_plan(const Package& package, const KeyPlanOptions& options = {});

}  // namespace tessella
