// Fabrication-export measurements of issue 7, one writer at a time, in one process:
//   export_table membrane N OUT.obj   the form-found membrane (examples/membrane.h) nearest to N
//                                     triangles as OBJ, the surface the scale series fabricates;
//   export_table time RUN OUT [STEP]  reads a run folder (e.g. `tessella rationalize --mode fixed`
//                                     of that OBJ), builds the package as `tessella fabricate`
//                                     does and writes each table and export into OUT (replaced),
//                                     then write_package_exports whole; prints a Markdown table of
//                                     wall s, CPU s (all threads) and each step's own peak RSS
//                                     (/proc/self/clear_refs 5 before, VmHWM after); with STEP,
//                                     only the steps whose name contains it (for perf record).
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "package/write_package.h"
#include "examples/membrane.h"
#include "fabricate/build_package.h"
#include "fabricate/cutting_plan.h"
#include "package/run_folder.h"
#include "formats/write_assembly_glb.h"
#include "formats/write_assembly_ifc.h"
#include "formats/write_cutting_plans.h"
#include "fabricate/key_plan.h"
#include "formats/write_drawing_set_pdf.h"
#include "formats/write_drawings.h"
#include "package/write_package_tables.h"
#include "formats/write_report_html.h"
#include "formats/write_schedule_xlsx.h"

namespace {

namespace fs = std::filesystem;
using namespace tessella;

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

long status_kb(const std::string& key) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind(key + ":", 0) == 0) return std::atol(line.c_str() + key.size() + 1);
  return -1;
}

std::string g_only;  // run only the steps whose name contains this (and the reading and building)

void step(const char* name, const std::function<void()>& body) {
  const std::string text = name;
  if (!g_only.empty() && text != "read run folder" && text != "build package" && text != "cutting plan" &&
      text.find(g_only) == std::string::npos)
    return;
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
  const double cpu0 = cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  body();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("| %s | %.3f | %.3f | %.0f |\n", name, wall, cpu_seconds() - cpu0, status_kb("VmHWM") / 1024.0);
  std::fflush(stdout);
}

int write_membrane(int triangles, const char* path) {
  const Mesh mesh = make_membrane(triangles);
  std::FILE* out = std::fopen(path, "w");
  if (out == nullptr) {
    std::perror(path);
    return 2;
  }
  for (long v = 0; v < mesh.V.rows(); ++v)
    std::fprintf(out, "v %.17g %.17g %.17g\n", mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  for (long f = 0; f < mesh.F.rows(); ++f)
    std::fprintf(out, "f %d %d %d\n", mesh.F(f, 0) + 1, mesh.F(f, 1) + 1, mesh.F(f, 2) + 1);
  const bool ok = std::fclose(out) == 0;
  std::fprintf(stderr, "%s: %ld vertices, %ld triangles\n", path, static_cast<long>(mesh.V.rows()),
               static_cast<long>(mesh.F.rows()));
  return ok ? 0 : 2;
}

int time_exports(const std::string& run_path, const fs::path& out) {
  fs::remove_all(out);
  fs::create_directories(out / "steps");
  fs::create_directories(out / "whole");
  RunFolder run;
  Package package;
  CuttingPlan plan;
  std::printf("| step | wall s | CPU s | peak RSS MB |\n|---|---|---|---|\n");
  step("read run folder", [&] { run = read_run_folder(run_path); });
  step("build package", [&] {
    JobInfo job;
    job.input_path = fs::path(run.info.input_path).filename().string();
    job.input_sha256 = run.info.input_sha256;
    job.units = run.info.units;
    job.tool_version = TESSELLA_VERSION;
    package = build_package(run.panelization, {.tolerance = run.info.tolerance,
                                               .diagonal = run.info.input_diagonal,
                                               .surface_dev_max = run.info.surface_dev_max,
                                               .surface_dev_mean = run.info.surface_dev_mean,
                                               .job = job});
    package.run.history = run.info.history;
    // As the scale series: the default 12 mm joint where it fits, else half the smallest type's
    // incircle diameter (a 1M-panel membrane has panels a few cm across).
    double incircle_mm = 1e300;
    for (const PanelType& t : package.types)
      incircle_mm = std::min(incircle_mm, 1000.0 * metres_per_unit(package.job.units) * 4.0 * t.area /
                                              (t.edge_lengths[0] + t.edge_lengths[1] + t.edge_lengths[2]));
    package.job.joint_width_mm = std::min(12.0, 0.5 * incircle_mm);
  });
  const fs::path steps = out / "steps";
  step("write run folder", [&] { write_run_folder(steps.string(), {package.panelization, run.info}, panel_table(package.panelization)); });
  step("write tables", [&] { write_package_tables(steps.string(), package); });
  step("cutting plan", [&] { plan = cutting_plan(package); });
  step("drawings", [&] { write_drawings(package, steps / "drawings", {}); });
  step("set.pdf (key plan + cairo)", [&] {
    const auto area = drawing_area_mm(SheetSize::a1);
    const KeyPlan key = key_plan(package, {.area_width_mm = area[0], .area_height_mm = area[1]});
    fs::create_directories(steps / "drawings");
    write_drawing_set_pdf(steps / "drawings" / "set.pdf", package, plan, key, {});
  });
  step("cutting dxf/svg", [&] { write_cutting_plans(package, plan, steps / "cutting", {}); });
  step("assembly.glb", [&] { write_assembly_glb((steps / "assembly.glb").string(), package, {}); });
  step("assembly.ifc", [&] { write_assembly_ifc((steps / "assembly.ifc").string(), package, plan, {}); });
  step("schedule.xlsx", [&] { write_schedule_xlsx((steps / "schedule.xlsx").string(), package, plan); });
  step("report.html", [&] { write_report_html((steps / "report.html").string(), package); });
  step("**write_package_exports**", [&] {
    const KeyPlanOptions key_options{.area_width_mm = drawing_area_mm(SheetSize::a1)[0],
                                     .area_height_mm = drawing_area_mm(SheetSize::a1)[1]};
    write_package_exports(out / "whole", package,
                          {.cutting_plan = plan, .key_plan = key_plan(package, key_options), .cutting_options = {},
                           .key_options = key_options},
                          {});
  });
  std::printf("\n%zu panels, %zu joints, %zu types, joint %.1f mm\n", package.panels.size(), package.joints.size(),
              package.types.size(), package.job.joint_width_mm);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "membrane" && argc == 4) return write_membrane(std::atoi(argv[2]), argv[3]);
    if (mode == "time" && (argc == 4 || argc == 5)) {
      if (argc == 5) g_only = argv[4];
      return time_exports(argv[2], argv[3]);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "export_table: %s\n", error.what());
    return 2;
  }
  std::fprintf(stderr, "usage: export_table membrane N OUT.obj | export_table time RUN OUT [STEP]\n");
  return 2;
}
