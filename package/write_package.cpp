#include "package/write_package.h"

#include <tbb/parallel_invoke.h>

#include "core/errors.h"
#include "package/fabrication_record.h"
#include "package/owned_output_folder.h"
#include "formats/write_assembly_glb.h"
#include "formats/write_assembly_ifc.h"
#include "formats/write_cutting_plans.h"
#include "package/write_package_tables.h"
#include "formats/write_report_html.h"
#include "formats/write_schedule_xlsx.h"

namespace tessella {

void write_package_exports(const std::filesystem::path& folder, const Package& package,
                           const PackageLayouts& layouts, const ExportSettings& settings) {
  const CuttingPlan& plan = layouts.cutting_plan;
  // Each writer reads the package and writes only its own files, so they run side by side (the
  // schedule and the set the longest); the bytes do not depend on the order (--threads 1 runs
  // them in turn).
  std::error_code error;
  std::filesystem::create_directories(folder / "drawings", error);  // set.pdf may come before the type drawings
  if (error) throw IoError((folder / "drawings").string() + ": cannot create the folder (" + error.message() + ")");
  tbb::parallel_invoke(
      [&] { write_schedule_xlsx((folder / "schedule.xlsx").string(), package, plan); },
      [&] {
        const int set_sheets = write_drawing_set_pdf(folder / "drawings" / "set.pdf", package, plan, layouts.key_plan,
                                                     {.sheet = settings.sheet_size, .type_sheets = settings.type_sheets});
        // After the set: the report states its sheet count, and the glass order of the plan.
        write_report_html((folder / "report.html").string(), package,
                          {.links_ifc = settings.ifc, .cutting_plan = &plan, .drawing_set_sheets = set_sheets});
      },
      [&] {
        CuttingPlanFilesOptions sheets;
        sheets.dxf_version = settings.dxf_version;
        write_cutting_plans(package, plan, folder / "cutting", sheets);
      },
      [&] {
        DrawingOptions drawing;
        drawing.dxf_version = settings.dxf_version;
        write_drawings(package, folder / "drawings", drawing);
        write_assembly_glb((folder / "assembly.glb").string(), package, {.gpu_instancing = settings.gpu_instancing});
      },
      [&] {
        if (!settings.ifc) return;
        write_assembly_ifc((folder / "assembly.ifc").string(), package, plan,
                           {.member_width_mm = settings.member_width_mm,
                            .member_depth_mm = settings.member_depth_mm,
                            .timestamp_unix = settings.timestamp_unix});
      });
}

PackageLayouts package_layouts(const Package& package, const CuttingPlanOptions& cutting, const KeyPlanOptions& key) {
  // The two plans read the package only: computed side by side (the glass nesting is the longer).
  PackageLayouts layouts{.cutting_plan = {}, .key_plan = {}, .cutting_options = cutting, .key_options = key};
  tbb::parallel_invoke([&] { layouts.cutting_plan = cutting_plan(package, cutting); },
                       [&] { layouts.key_plan = key_plan(package, key); });
  return layouts;
}

void write_package_contents(const std::filesystem::path& folder, const Package& package,
                            const PackageLayouts& layouts, const ExportSettings& settings) {
  tbb::parallel_invoke(
      [&] {
        write_run_folder(folder.string(), {.panelization = package.panelization, .info = package.run}, panel_table(package.panelization));
        write_package_tables(folder.string(), package);
        FabricationRecord record{package.options, layouts.cutting_options, layouts.key_options, settings};
        record.build.job = package.job;
        write_fabrication_record(folder / kFabricationRecordName, record);
      },
      [&] { write_package_exports(folder, package, layouts, settings); });
}

void write_package(const std::filesystem::path& output, const Package& package,
                   const PackageLayouts& layouts, const ExportSettings& settings, bool replace_changed) {
  write_owned_folder(
      output, FolderKind::package,
      [&](const std::filesystem::path& staging) { write_package_contents(staging, package, layouts, settings); },
      replace_changed);
}

}  // namespace tessella
