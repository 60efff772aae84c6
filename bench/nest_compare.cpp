// Issue 28's comparison of cutting_plan (our guillotine strip packer) with Debian's libnest2d
// (NFP placer, first-fit selection, clipper backend, parts turned in quarter turns as its default
// configuration does) on the cut triangles of a run folder's package:
//   nest_compare RUN [STOCK_W STOCK_H]   (mm, default 3210 6000; both less the 20 mm trim)
// Prints sheets, yield and wall time of each. libnest2d packs free outlines: its layouts need not
// obey the glass rule (docs/design.md §8.5), which is why the package uses its own packer; this
// program only measures what the free nesting would gain. Built only when libnest2d-dev is
// installed (bench/CMakeLists.txt); nothing else depends on it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "fabricate/build_package.h"
#include "fabricate/cutting_plan.h"
#include "package/run_folder.h"

namespace fs = std::filesystem;
using namespace tessella;

std::size_t libnest2d_bins(const std::vector<std::array<double, 6>>& triangles, double width_mm, double height_mm,
                           double distance_mm);  // bench/nest_compare_libnest2d.cpp

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: nest_compare RUN [STOCK_W_MM STOCK_H_MM]\n");
    return 2;
  }
  const double W = argc > 3 ? std::atof(argv[2]) : 3210.0, H = argc > 3 ? std::atof(argv[3]) : 6000.0;
  const RunFolder run = read_run_folder(argv[1]);
  JobInfo job;
  job.units = run.info.units;
  job.stock_sizes = {{W, H}};
  Package package = build_package(run.panelization, {.tolerance = run.info.tolerance,
                                                     .diagonal = run.info.input_diagonal,
                                                     .job = job});
  const double trim = CuttingPlanOptions{}.edge_margin_mm;
  const double sheet_area = W * H, trimmed_area = (W - 2 * trim) * (H - 2 * trim);

  auto start = std::chrono::steady_clock::now();
  const CuttingPlan plan = cutting_plan(package);
  const double ours_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<std::array<double, 6>> triangles;
  for (const TypeCutting& type : plan.types)
    for (int k = 0; k < package.types[type.type].count; ++k) {
      const auto& c = type.cut.cut_mm;
      triangles.push_back({c[0].x(), c[0].y(), c[1].x(), c[1].y(), c[2].x(), c[2].y()});
    }
  start = std::chrono::steady_clock::now();
  const size_t bins = libnest2d_bins(triangles, W - 2 * trim, H - 2 * trim, package.job.kerf_mm);
  const double theirs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const double glass = plan.glass_area_mm2;
  std::printf("| packer | sheets | area bound | yield [%%] | wall s |\n|---|---|---|---|---|\n");
  std::printf("| tessella strips (glass rule held) | %zu | %d | %.1f | %.3f |\n", plan.sheets.size(),
              plan.area_bound_sheets, plan.yield_pct, ours_s);
  std::printf("| libnest2d NFP, first fit | %zu | %d | %.1f | %.3f |\n", bins,
              static_cast<int>(std::ceil(glass / trimmed_area)), 100.0 * glass / (bins * sheet_area), theirs_s);
  std::printf("\n%zu parts of %zu types, stock %.0f x %.0f mm less %.0f mm trim, kerf %.1f mm\n", triangles.size(),
              plan.types.size(), W, H, trim, package.job.kerf_mm);
  return 0;
}
