#include "cli/audit_lines.h"

#include <cstdio>

namespace tessella {

std::vector<std::string> audit_check_lines(const AuditSummary& a, LengthUnit units) {
  const double mm = metres_per_unit(units) * 1000.0;
  std::vector<std::string> lines;
  char line[320];
  std::snprintf(line, sizeof line,
                "joint tolerance    %s  ε %.4g mm (%.4g %% of the diagonal): max joint deviation %.4g mm, %d joints over",
                a.violations == 0 ? "PASS" : "FAIL", a.tolerance_absolute * mm, a.tolerance_relative * 100.0,
                a.dev_max * mm, a.violations);
  lines.emplace_back(line);
  if (a.surface_tolerance > 0)
    std::snprintf(line, sizeof line, "surface tolerance  %s  %.4g mm: surface deviation max %.4g mm%s",
                  a.surface_pass ? "PASS" : "FAIL", a.surface_tolerance * mm, a.surface_dev_max * mm,
                  a.surface_pass ? "" : " — surface tolerance not met");
  else
    std::snprintf(line, sizeof line, "surface tolerance  none stated: surface deviation max %.4g mm (not checked)",
                  a.surface_dev_max * mm);
  lines.emplace_back(line);
  if (a.joint_width > 0) {
    std::snprintf(line, sizeof line,
                  "joint width        %s  %.4g mm nominal, glass to glass %.4g–%.4g mm allowed: narrowest %.4g mm, "
                  "widest %.4g mm; %d clashes, %d joints out of range",
                  a.clashes == 0 && a.out_of_range == 0 ? "PASS" : "FAIL", a.joint_width * mm, a.joint_min * mm,
                  a.joint_max * mm, (a.joint_width - a.max_overlap) * mm, (a.joint_width + a.max_opening) * mm,
                  a.clashes, a.out_of_range);
    lines.emplace_back(line);
  }
  return lines;
}

}  // namespace tessella
