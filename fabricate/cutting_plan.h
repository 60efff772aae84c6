#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "fabricate/package.h"

namespace tessella {

/// A type's triangle in its drawing frame (c0 at the origin, c0→c1 along +x, counter-clockwise
/// seen from the front face), in millimetres: the nominal outline and the cut outline, which is
/// the nominal one with every edge moved inward by half the joint width. Corners in order c0..c2.
struct CutTriangle {
  std::array<Eigen::Vector2d, 3> nominal_mm;
  std::array<Eigen::Vector2d, 3> cut_mm;
  double inset_mm = 0.0;  ///< half the joint width
  double nominal_area_mm2 = 0.0;
  double cut_area_mm2 = 0.0;
  double cut_inradius_mm = 0.0;
  Eigen::Vector2d incenter_mm = Eigen::Vector2d::Zero();  ///< shared by both outlines
};

/// The cut triangle of `type`: model units → mm by metres_per_unit(job.units) · 1000, inset by
/// job.joint_width_mm / 2. The inset triangle is exact: it is the nominal one scaled about its
/// incenter by (r − w/2) / r, whose edges are the nominal edges' offset lines. Throws
/// InvalidInput naming the type when the joint is as wide as the triangle's incircle or wider, or
/// when the shape is degenerate or not finite.
CutTriangle cut_triangle(const PanelType& type, const JobInfo& job);

/// Whether the triangle `corners` (rows, model units), cut as cut_triangle cuts it, fits the sheet
/// of `job` less `edge_margin_mm` on every side with one of its edges along a sheet side: the
/// least a cutting plan needs. For checking an input before the long work (a face that does not
/// fit now will not fit as a panel, which differs from it by about the joint tolerance). False
/// also when the joint leaves nothing to cut.
bool cut_triangle_fits_sheet(const Eigen::Matrix3d& corners, const JobInfo& job, double edge_margin_mm);

struct CuttingPlanOptions {
  double edge_margin_mm = 0.0;  ///< clear border along the sheet edges (trim); 0: parts may touch
  int guillotine_depth = 3;     ///< how often left-over bands are filled again (0: plain strips)
};

/// One part on a sheet: sheet point = R(rotation_deg) · drawing-frame point + translation_mm.
struct PlacedPart {
  int panel = 0;  ///< index into Package::panels
  std::string panel_id;
  bool is_back = false;  ///< installed turned over; cut like every other part (front face up)
  std::array<Eigen::Vector2d, 3> corners_mm;  ///< cut-outline corners c0, c1, c2 in sheet mm
  double rotation_deg = 0.0;                  ///< counter-clockwise, in [0, 360)
  Eigen::Vector2d translation_mm = Eigen::Vector2d::Zero();
};

struct SheetLayout {
  int number = 1;                 ///< 1-based within its type
  std::vector<PlacedPart> parts;  ///< front panels first, then back panels, each in sequence order
  double used_area_mm2 = 0.0;     ///< sum of the parts' cut-outline areas
  double yield_pct = 0.0;         ///< used_area_mm2 / sheet area · 100
};

/// The stock-sheet layout of one type. Yield counts the cut-outline area of the parts.
struct TypeCuttingPlan {
  int type = 0;  ///< index into Package::types
  std::string type_id;
  CutTriangle cut;
  double sheet_width_mm = 0.0, sheet_height_mm = 0.0, kerf_mm = 0.0;
  double edge_margin_mm = 0.0;  ///< trim kept clear along the sheet edges (CuttingPlanOptions)
  int parts_per_sheet = 0;  ///< capacity of one full sheet
  int sheet_count = 0;
  double yield_pct = 0.0;             ///< all parts' cut area / (sheet_count · sheet area) · 100
  double full_sheet_yield_pct = 0.0;  ///< parts_per_sheet parts on one sheet
  std::string layout;  ///< how the sheet is filled, for people ("l0 strips along y: 3 × 9; …")
  std::vector<SheetLayout> sheets;
};

struct CuttingPlan {
  std::vector<TypeCuttingPlan> types;  ///< in Package::types order
};

/// Lays every type's panels on stock sheets (docs/design.md §8.5): congruent cut triangles in strips,
/// alternating up and down so neighbours pair into parallelograms, each part's cut outline at
/// least job.kerf_mm from every other part's and inside the sheet (job.sheet_width_mm ×
/// job.sheet_height_mm, less the edge margin). Every edge of the triangle is tried as the strip
/// base in both sheet directions, and left-over bands are filled again (guillotine cuts); the
/// layout with most parts per sheet wins. Parts are rotated only, never mirrored. Throws
/// InvalidInput naming the type and sizes when a cut triangle does not fit the sheet at all.
CuttingPlan cutting_plan(const Package& package, const CuttingPlanOptions& options = {});

}  // namespace tessella
