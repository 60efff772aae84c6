#pragma once
#include <ostream>

#include "fabricate/cutting_plan.h"

namespace tessella::internal {

/// The report's "Glass order" section: the stock sheets to order per size, the glass (cut
/// outlines) and stock areas, the yield and the least sheet count the glass area allows (the area
/// bound), as cutting/plan.csv and the schedule's Summary give them. Every figure carries data-key
/// and data-value (areas in m², yield in %).
void write_glass_order_section(std::ostream& s, const CuttingPlan& plan);

}  // namespace tessella::internal
