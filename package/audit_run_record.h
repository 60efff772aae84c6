#pragma once
#include <string>
#include <vector>

#include "fabricate/package.h"

namespace tessella {

/// The figures of the run record (rationalization.json) that the package's own files determine,
/// checked against them, one line per contradiction ("rationalization.json status.max_joint_dev:
/// stored …, the panels give …"); empty when all agree. `package` is the one the audit rebuilt
/// from its base files, `package.run` the record as read. Checked: the joint deviations (max, mean)
/// against the joints recomputed from the panel corners; the verdicts (met_joint_tolerance,
/// met_surface_tolerance, met_tolerance) against those figures, ε and the surface tolerance; the
/// surface deviation against surface_dev.csv's largest vertex deviation; the history entry of the
/// kept iteration against the status; the recorded options (tolerance, surface tolerance, units,
/// caps, mirror allowance) against the record's parsed values. Lengths agree within 1e-9 model
/// units plus 64 units in the last place of the largest coordinate: the same figure computed along
/// another path, never a relative tolerance. Not derivable from the package, and so guarded by the
/// manifest alone: timings, energies, iteration counts, the input's path and welding counts.
std::vector<std::string> check_run_record(const Package& package);

}  // namespace tessella
