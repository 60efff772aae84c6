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

/// Whether the triangle `corners` (rows, model units), cut as cut_triangle cuts it, fits some stock
/// size of `job` (JobInfo::stock_sizes) less `edge_margin_mm` on every side, standing on one of its
/// edges across a strip in either sheet direction: the least a cutting plan needs. For checking an
/// input before the long work (a face that does not fit now will not fit as a panel, which differs
/// from it by about the joint tolerance). False also when the joint leaves nothing to cut.
bool cut_triangle_fits_sheet(const Eigen::Matrix3d& corners, const JobInfo& job, double edge_margin_mm);

struct CuttingPlanOptions {
  double edge_margin_mm = 20.0;  ///< trim kept clear along every stock-sheet edge (float jumbo edges are cut off)
};

/// One part on a sheet: sheet point = R(rotation_deg) · drawing-frame point + translation_mm.
struct PlacedPart {
  int panel = 0;  ///< index into Package::panels
  std::string panel_id;
  int type = 0;  ///< index into Package::types
  std::string type_id;
  bool is_back = false;  ///< installed turned over; cut like every other part (front face up)
  std::array<Eigen::Vector2d, 3> corners_mm;  ///< cut-outline corners c0, c1, c2 in sheet mm
  double rotation_deg = 0.0;                  ///< counter-clockwise, in [0, 360)
  Eigen::Vector2d translation_mm = Eigen::Vector2d::Zero();
};

/// The incircle of a placed part's cut outline, sheet mm: where the writers put its ID and how
/// large (the ID must fit the part's width at its incentre).
struct PartIncircle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};
PartIncircle part_incircle(const PlacedPart& part);

/// One straight score-and-break cut, sheet mm, in the order the cuts are made. The glass rule
/// (docs/design.md §8.5): each cut runs from the sheet edge or an earlier cut to the sheet edge
/// or an earlier cut, and crosses no part.
struct Cut {
  Eigen::Vector2d from_mm = Eigen::Vector2d::Zero(), to_mm = Eigen::Vector2d::Zero();
};

/// One stock sheet of the order with the parts nested on it (parts of any type).
struct SheetLayout {
  int number = 1;      ///< 1-based over the whole plan, in cutting order
  std::string id;      ///< "S01"
  int stock = 0;       ///< index into the stock sizes the plan was made with
  double width_mm = 0.0, height_mm = 0.0;
  std::vector<PlacedPart> parts;
  std::vector<Cut> cuts;           ///< every cut, trims first, in the order made
  double used_area_mm2 = 0.0;      ///< sum of the parts' cut-outline areas
  double yield_pct = 0.0;          ///< used_area_mm2 / sheet area · 100
  std::string layout;              ///< how the sheet is filled, for people ("7 strips across 3210 mm …")
};

/// What the plan says about one type: its cut triangle and the sheets its parts are on.
struct TypeCutting {
  int type = 0;  ///< index into Package::types
  std::string type_id;
  CutTriangle cut;
  std::vector<int> sheets;  ///< indices into CuttingPlan::sheets holding parts of the type, ascending
};

struct CuttingPlan {
  std::vector<StockSize> stock;       ///< the sizes the plan was made with
  double kerf_mm = 0.0, edge_margin_mm = 0.0;
  std::vector<TypeCutting> types;     ///< in Package::types order
  std::vector<SheetLayout> sheets;    ///< the glass order, in cutting order
  std::vector<int> sheets_per_stock;  ///< order quantity of each stock size
  double glass_area_mm2 = 0.0;        ///< all parts' cut-outline area
  double stock_area_mm2 = 0.0;        ///< all sheets' area
  double yield_pct = 0.0;             ///< glass_area_mm2 / stock_area_mm2 · 100
  int area_bound_sheets = 0;          ///< ⌈glass area / trimmed area of the first stock size⌉: no plan uses fewer
};

/// Nests the parts of every type together on the stock sheets of job.stock_sizes (docs/design.md
/// §8.5): guillotine strips in which triangles alternate up and down, each part's cut outline at
/// least job.kerf_mm from every other part's and inside its sheet less the edge margin, every cut
/// obeying the glass rule of Cut (check_cut_rule holds on every sheet). Sheets are filled on the
/// first stock size; the last sheet's parts move to the smallest smaller size that holds them on
/// less stock area. Parts are rotated only, never mirrored. Deterministic. Throws InvalidInput
/// naming the type and sizes when a cut triangle fits no stock size at all, and for no stock size,
/// a size that is not positive, a negative kerf or a margin that leaves no room.
CuttingPlan cutting_plan(const Package& package, const CuttingPlanOptions& options = {});

}  // namespace tessella
