#pragma once
#include <string>

#include "fabricate/cutting_plan.h"
#include "fabricate/package.h"

namespace tessella {

struct ScheduleOptions {
  double glass_density_kg_m3 = 2500.0;  ///< float glass; weights use job.glass_thickness_mm
};

/// Writes schedule.xlsx (docs/architecture.md §5.13) with libxlsxwriter: sheets Summary, Types, Panels (the
/// placement schedule in installation order), Joints, Nodes, Members and Cutting (sheets per type
/// from `plan`, the package's cutting plan as the drawings show it). A table over Excel's 1,048,576 rows continues on "Joints (2)",
/// "Joints (3)", … with the header repeated, and the Summary's formulas cover all of its sheets.
/// The Summary states the package's repeat figures (AuditSummary::repeat: types repeated, unique
/// panels, the share of panels that repeat in %) as formulas over the Types counts; a remeshed
/// run's Summary has "Layout" and package.run.layout's note as its first row.
/// Lengths in mm, areas in m², weights in kg, the unit in every header; numbers are numbers;
/// header row and ID column frozen; one autofilter per sheet. Prints on A4 with no text below
/// 7 pt (each sheet at one scale ≥ 65 %, orientation and scale for fewest pages, column groups
/// split by page breaks, header row and ID column repeated); software columns are collapsed and
/// Joints, Nodes and Members hidden, so printing the workbook prints the schedule a site reads.
/// Panels name the installation face "Face mark" (F/B) and the OBJ index "Mesh triangle". Totals are formulas stored with
/// their computed values; the document date is fixed, so the same package gives the same bytes.
/// Written atomically. Throws InvalidInput when the package is inconsistent, IoError when
/// libxlsxwriter or the file system fails.
void write_schedule_xlsx(const std::string& path, const Package& package, const CuttingPlan& plan,
                         const ScheduleOptions& options = {});

}  // namespace tessella
