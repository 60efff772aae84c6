#include "formats/internal/report_glass_order.h"

#include <string>

#include "formats/internal/number_text.h"
#include "formats/internal/report_text.h"

namespace tessella::internal {
namespace {

std::string cell(const std::string& key, double value, int decimals) {
  return "<td class=\"num\" data-key=\"" + key + "\" data-value=\"" + exact(value) + "\">" + fixed(value, decimals) +
         "</td>";
}

std::string count_cell(const std::string& key, int value) {
  return "<td class=\"num\" data-key=\"" + key + "\" data-value=\"" + std::to_string(value) + "\">" +
         std::to_string(value) + "</td>";
}

}  // namespace

void write_glass_order_section(std::ostream& s, const CuttingPlan& plan) {
  s << "<section id=\"glass-order\">\n<h2>Glass order</h2>\n<p class=\"caption\">Parts of every type nested "
       "together on the stock sheets (cutting/Snn.dxf, cutting/plan.csv), each at least the kerf ("
    << fixed(plan.kerf_mm, 1) << " mm) from the next and " << fixed(plan.edge_margin_mm, 0)
    << " mm inside the sheet edge; every cut runs from a sheet edge or an earlier cut to another. Yield = cut glass "
       "area / stock area ordered.</p>\n<table>\n<tr><th>Stock size</th><th>Sheets to order</th></tr>\n";
  int sheets = 0;
  for (size_t k = 0; k < plan.stock.size(); ++k) {
    const int count = k < plan.sheets_per_stock.size() ? plan.sheets_per_stock[k] : 0;
    sheets += count;
    s << "<tr><td>" << fixed(plan.stock[k].width_mm, 0) << " x " << fixed(plan.stock[k].height_mm, 0) << " mm</td>"
      << count_cell("stock_sheets_" + std::to_string(k + 1), count) << "</tr>\n";
  }
  s << "<tr><th>All stock sheets</th>" << count_cell("stock_sheets", sheets) << "</tr>\n"
    << "<tr><th>Glass area (cut outlines) [m²]</th>" << cell("glass_area_m2", plan.glass_area_mm2 * 1e-6, 2) << "</tr>\n"
    << "<tr><th>Stock area [m²]</th>" << cell("stock_area_m2", plan.stock_area_mm2 * 1e-6, 2) << "</tr>\n"
    << "<tr><th>Glass yield [%]</th>" << cell("glass_yield_pct", plan.yield_pct, 1) << "</tr>\n"
    << "<tr><th>Area bound (sheets no plan can go below)</th>"
    << count_cell("area_bound_sheets", plan.area_bound_sheets) << "</tr>\n</table>\n</section>\n";
}

}  // namespace tessella::internal
