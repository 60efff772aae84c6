#include "formats/internal/pdf_type_grid.h"

#include <algorithm>
#include <cmath>

namespace tessella::internal {

namespace {

// Grids tried: up to 8 × 6 cells, far more than an A0 sheet holds at 2.5 mm text.
constexpr int max_columns = 8, max_rows = 6;

struct Extent {
  double w = 0, h = 0, longest = 0;
};

Extent extent_of(const CutTriangle& cut) {
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300, longest = 0;
  for (int k = 0; k < 3; ++k) {
    const auto& p = cut.nominal_mm[k];
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    longest = std::max(longest, (cut.nominal_mm[(k + 1) % 3] - p).norm());
  }
  return {max_x - min_x, max_y - min_y, longest};
}

// The grid's sheets in type order with their scales; empty when a type would be drawn too small.
bool lay_out(const std::vector<Extent>& extents, const std::array<double, 2>& room, double min_longest_mm,
             int per_sheet, TypeGrid& grid) {
  grid.sheets.clear(), grid.scales.clear();
  for (size_t first = 0; first < extents.size(); first += per_sheet) {
    const size_t last = std::min(extents.size(), first + per_sheet);
    int scale = 1;
    for (size_t t = first; t < last; ++t)
      scale = std::max(scale, fitting_scale(extents[t].w, extents[t].h, room[0], room[1]));
    std::vector<int> types;
    for (size_t t = first; t < last; ++t) {
      if (extents[t].longest / scale < min_longest_mm) return false;
      types.push_back(static_cast<int>(t));
    }
    grid.sheets.push_back(std::move(types));
    grid.scales.push_back(scale);
  }
  return true;
}

}  // namespace

int fitting_scale(double width_mm, double height_mm, double width_room_mm, double height_room_mm) {
  for (const int s : {1, 2, 5, 10, 20, 25, 50, 100, 200, 500, 1000, 2000, 5000})
    if (width_mm / s <= width_room_mm && height_mm / s <= height_room_mm) return s;
  return 5000;
}

std::array<double, 2> type_cell_drawing_room(double cell_w_mm, double cell_h_mm, const TypeCellRoom& room) {
  const double t = room.text_mm;
  return {cell_w_mm - 2 * room.dimension_text * t,
          cell_h_mm - (room.header_text + room.table_text + 2 * room.dimension_text) * t};
}

TypeGrid type_grid(const std::vector<CutTriangle>& types, double area_w_mm, double area_h_mm, bool packed,
                   const TypeCellRoom& room) {
  std::vector<Extent> extents;
  for (const CutTriangle& cut : types) extents.push_back(extent_of(cut));
  struct Candidate {
    int columns, rows;
    double squareness;  // 1 for square cells
  };
  std::vector<Candidate> candidates;
  if (packed)
    for (int c = 1; c <= max_columns; ++c)
      for (int r = 1; r <= max_rows; ++r) {
        const double w = area_w_mm / c, h = area_h_mm / r;
        if (c * r < 2 || w < room.min_cell_w_text * room.text_mm || h < room.min_cell_h_text * room.text_mm) continue;
        candidates.push_back({c, r, std::min(w, h) / std::max(w, h)});
      }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.columns * a.rows != b.columns * b.rows) return a.columns * a.rows > b.columns * b.rows;
    if (a.squareness != b.squareness) return a.squareness > b.squareness;
    return a.columns > b.columns;
  });
  TypeGrid grid;
  for (const Candidate& c : candidates) {
    grid.columns = c.columns, grid.rows = c.rows;
    grid.cell_w_mm = area_w_mm / c.columns, grid.cell_h_mm = area_h_mm / c.rows;
    const auto drawing_room = type_cell_drawing_room(grid.cell_w_mm, grid.cell_h_mm, room);
    if (drawing_room[0] > 0 && drawing_room[1] > 0 &&
        lay_out(extents, drawing_room, room.min_longest_edge_text * room.text_mm, c.columns * c.rows, grid))
      return grid;
  }
  // One type per sheet: the page chooses its scale (scale 0).
  grid = {1, 1, area_w_mm, area_h_mm, {}, {}};
  for (size_t t = 0; t < types.size(); ++t) grid.sheets.push_back({static_cast<int>(t)}), grid.scales.push_back(0);
  return grid;
}

}  // namespace tessella::internal
