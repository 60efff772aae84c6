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

/// Paper room of a panel's label about its label point (the drawing set's ID line over the
/// sequence and face-mark line, 3 mm text), and of a zone's START Zn text: half width, half
/// height, mm. Labels are placed so that these boxes stay inside their window.
inline constexpr double key_label_half_w_mm = 9.0, key_label_half_h_mm = 3.6;
inline constexpr double key_start_half_w_mm = 10.0, key_start_half_h_mm = 2.0;

/// A zone's start on a sheet: the START Zn text at `text_mm`, placed where it covers no label
/// of the sheet, with a leader to the start panel's label at `panel_mm` (view coordinates, mm).
struct KeyPlanStart {
  int zone = 0;
  int panel = 0;
  Eigen::Vector2d text_mm = Eigen::Vector2d::Zero(), panel_mm = Eigen::Vector2d::Zero();
};

/// One sheet of a key plan: the window of a view it shows, at the view's scale.
struct KeyPlanSheet {
  KeyView view = KeyView::plan;
  int tile_column = 0, tile_row = 0;  ///< 0-based; row 0 at the top of the view
  std::array<double, 4> window_mm{};  ///< {min_u, min_v, max_u, max_v}, view coordinates, model mm: the sheet
  /// The part of the window inside its match lines: the tiles of a view tile its extent; each
  /// window reaches past its match lines by a large panel (90th percentile) and a label, so a
  /// panel across a match line is drawn whole on both sheets.
  std::array<double, 4> tile_mm{};
  /// Labelled here: every panel whose triangle reaches into the tile, so a panel across a match
  /// line is labelled on both sheets, each label inside its window.
  std::vector<int> panels;
  std::vector<Eigen::Vector2d> label_mm;  ///< per entry of panels: its label point on this sheet
  std::vector<KeyPlanStart> starts;       ///< the zones whose first panel is labelled here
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
/// view's extent in a grid of tiles centred on it; each sheet's window is the area_width_mm ×
/// area_height_mm paper area around its tile, reaching past the match lines by a panel of the
/// 90th percentile of size and a label (at most a fifth of the area's short side). A panel is labelled on every
/// sheet whose tile its triangle reaches into, at its own label point (moved inside the window
/// by the label's room when it would leave it); a zone's START text goes on the sheets
/// that label its first panel, at the nearest place around it that covers no label. The
/// overview scale is the largest standard scale that fits the whole view in one area. Lengths
/// converted by package.job.units. Deterministic. Throws InvalidInput for a non-positive area.
KeyPlan key_plan(const Package& package, const KeyPlanOptions& options = {});

}  // namespace tessella
