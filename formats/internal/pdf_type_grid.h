#pragma once
#include <array>
#include <vector>

#include "fabricate/cutting_plan.h"

namespace tessella::internal {

/// How the type sheets of the drawing set are laid out: the grid of cells on every sheet, the
/// types of each sheet (in T01 … order) and each sheet's one scale.
struct TypeGrid {
  int columns = 1, rows = 1;
  double cell_w_mm = 0, cell_h_mm = 0;   ///< paper
  std::vector<std::vector<int>> sheets;  ///< type indices per sheet
  std::vector<int> scales;               ///< 1:n per sheet, common to its types
};

/// Paper room a cell keeps around its drawing, in units of the cell's text size.
struct TypeCellRoom {
  double text_mm = 3.5;                 ///< font size of every cell text (cap height ≈ 0.73 of it)
  double header_text = 2.4;             ///< header band above the drawing
  double table_text = 6.6;              ///< the table below it: CUT, NOMINAL, ANGLES, KEY PLANS
  double dimension_text = 5.8;          ///< the two dimension chains and their labels, each side
  double min_cell_w_text = 43.0, min_cell_h_text = 31.0;  ///< the table and header fit
  double min_longest_edge_text = 17.0;  ///< a type is drawn at least this long (60 mm at 3.5 mm text)
};

/// The largest standard scale 1:n (n from 1 up) at which width × height model mm fit width_room ×
/// height_room paper mm; 1:5000 when nothing fits.
int fitting_scale(double width_mm, double height_mm, double width_room_mm, double height_room_mm);

/// The drawing room of a cell (width, height, paper mm) inside `cell_w × cell_h`.
std::array<double, 2> type_cell_drawing_room(double cell_w_mm, double cell_h_mm, const TypeCellRoom& room);

/// Lays the types (their cut triangles, mm) on sheets of `area_w × area_h` paper mm. `packed`:
/// the grid with the most cells whose cells hold the header and table and at whose sheet scales
/// — the largest standard scale at which every type of the sheet fits its cell — every type is
/// drawn at least min_longest_edge long; among grids of as many cells the squarer cells win.
/// Not packed, or when no grid qualifies: one type per sheet filling the drawing room.
/// Deterministic; types keep their order.
TypeGrid type_grid(const std::vector<CutTriangle>& types, double area_w_mm, double area_h_mm, bool packed,
                   const TypeCellRoom& room);

}  // namespace tessella::internal
