#pragma once
#include <string>

#include "fabricate/cutting_plan.h"
#include "fabricate/package.h"

namespace tessella {

struct ReportOptions {
  std::string paper = "A4";              ///< print size: "A4" or "A3"
  std::string drawings_folder = "drawings";  ///< relative link target of the type drawings
  int histogram_bins = 24;
  int worst_joints = 20;                 ///< rows in the worst-joint table
  bool links_ifc = false;                ///< the package holds assembly.ifc: link it too
  /// The package's cutting plan: its glass order gets a section of its own. Null: none shown.
  const CuttingPlan* cutting_plan = nullptr;
  int drawing_set_sheets = 0;            ///< sheets of drawings/set.pdf, stated beside its link (0: not stated)
};

/// Writes report.html, the tolerance audit report an engineer signs off: one self-contained,
/// well-formed XHTML5 file (inline CSS and SVG, no scripts, no network) with, for a remeshed run
/// (package.run.layout), its note as the first line under the title; the job header (project,
/// client, the drawing set with its sheet count, revision, status and issue date, the counts, and
/// beside the type count the repeat figures of AuditSummary::repeat), PASS/FAIL banner, the checks,
/// for a remeshed run "Layouts side by side" (the architect's and the remeshed layout's figures
/// from the record, or "not compared"), definitions (docs/design.md §2), summary
/// figures, histograms of joint deviation and gap against ε, a plan-view heat map of joint
/// deviation, the per-type table, the worst joints, the rationalize convergence plot, the glass
/// order of options.cutting_plan, links to the drawings and a sign-off block. Every figure carries its number as text and as
/// data-key/data-value attributes (lengths in mm). Deterministic: no dates, and no timings but the
/// run's own, as recorded. Throws InvalidInput for an inconsistent package or a paper size other
/// than A4/A3, IoError when writing fails. Written atomically.
void write_report_html(const std::string& path, const Package& package, const ReportOptions& options = {});

}  // namespace tessella
