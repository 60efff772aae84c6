#include "package/audit_package.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "core/errors.h"
#include "core/topology.h"
#include "fabricate/audit_joints.h"
#include "io/atomic_output.h"
#include "package/audit_run_record.h"
#include "package/compare_folder_files.h"
#include "package/fabrication_record.h"
#include "package/make_package.h"
#include "package/owned_output_folder.h"
#include "package/package_manifest.h"
#include "package/read_package.h"
#include "package/run_folder.h"
#include "io/staging_registry.h"
#include "package/write_package.h"

namespace tessella {
namespace {

void compare(std::vector<std::string>& differences, const std::string& what, double stored, double recomputed) {
  if (stored != recomputed) {
    char line[160];
    std::snprintf(line, sizeof line, "%s: stored %.17g, recomputed %.17g", what.c_str(), stored, recomputed);
    differences.emplace_back(line);
  }
}

void compare_summaries(std::vector<std::string>& d, const AuditSummary& s, const AuditSummary& r) {
  compare(d, "audit.json tolerance.absolute", s.tolerance_absolute, r.tolerance_absolute);
  compare(d, "audit.json counts.panels", s.panels, r.panels);
  compare(d, "audit.json counts.types", s.types, r.types);
  compare(d, "audit.json counts.joints", s.joints, r.joints);
  compare(d, "audit.json counts.types_repeated", s.repeat.types_repeated, r.repeat.types_repeated);
  compare(d, "audit.json counts.unique_panels", s.repeat.unique_panels, r.repeat.unique_panels);
  compare(d, "audit.json counts.repeat_share", s.repeat.repeat_share, r.repeat.repeat_share);
  compare(d, "audit.json joint_dev.max", s.dev_max, r.dev_max);
  compare(d, "audit.json joint_dev.mean", s.dev_mean, r.dev_mean);
  compare(d, "audit.json joint_dev.rms", s.dev_rms, r.dev_rms);
  compare(d, "audit.json joint_dev.p95", s.dev_p95, r.dev_p95);
  compare(d, "audit.json gap.max_opening", s.max_opening, r.max_opening);
  compare(d, "audit.json gap.max_overlap", s.max_overlap, r.max_overlap);
  compare(d, "audit.json slip.max", s.max_slip, r.max_slip);
  compare(d, "audit.json step.max", s.max_step, r.max_step);
  compare(d, "audit.json corner_dev.max", s.corner_dev_max, r.corner_dev_max);
  compare(d, "audit.json corner_dev.mean", s.corner_dev_mean, r.corner_dev_mean);
  compare(d, "audit.json corner_dev.rms", s.corner_dev_rms, r.corner_dev_rms);
  compare(d, "audit.json violations", s.violations, r.violations);
  compare(d, "audit.json joint_width.clashes", s.clashes, r.clashes);
  compare(d, "audit.json joint_width.out_of_range", s.out_of_range, r.out_of_range);
  if (s.surface_pass != r.surface_pass)
    d.emplace_back("audit.json surface_tolerance.pass: stored " + std::string(s.surface_pass ? "true" : "false"));
  if (s.pass != r.pass) d.emplace_back("audit.json pass: stored " + std::string(s.pass ? "true" : "false"));
  if (s.worst.size() != r.worst.size()) {
    d.emplace_back("audit.json worst: " + std::to_string(s.worst.size()) + " entries, recomputed " +
                   std::to_string(r.worst.size()));
  } else {
    for (size_t i = 0; i < s.worst.size(); ++i)
      if (s.worst[i].joint_id != r.worst[i].joint_id || s.worst[i].dev != r.worst[i].dev)
        d.emplace_back("audit.json worst[" + std::to_string(i) + "]: stored " + s.worst[i].joint_id +
                       ", recomputed " + r.worst[i].joint_id);
  }
}

void compare_joints(std::vector<std::string>& d, const std::vector<Joint>& stored, const std::vector<Joint>& r) {
  if (stored.size() != r.size()) {
    d.emplace_back("joints.csv: " + std::to_string(stored.size()) + " joints, recomputed " + std::to_string(r.size()));
    return;
  }
  for (size_t j = 0; j < r.size(); ++j) {
    const Joint& s = stored[j];
    const std::string at = "joints.csv " + r[j].id;
    if (s.id != r[j].id || s.panel_a != r[j].panel_a || s.panel_b != r[j].panel_b || s.node_u != r[j].node_u ||
        s.node_v != r[j].node_v) {
      d.emplace_back(at + ": stored joint " + s.id + " joins other panels or nodes");
      continue;
    }
    compare(d, at + " length", s.length, r[j].length);
    compare(d, at + " dev_u", s.dev_u, r[j].dev_u);
    compare(d, at + " dev_v", s.dev_v, r[j].dev_v);
    compare(d, at + " dev", s.dev, r[j].dev);
    compare(d, at + " gap", s.gap, r[j].gap);
    compare(d, at + " slip", s.slip, r[j].slip);
    compare(d, at + " step", s.step, r[j].step);
    if (s.pass != r[j].pass) d.emplace_back(at + " status differs");
  }
}

// A package written before fabrication.json: only joints.csv and audit.json can be rechecked
// (from panels.csv), and the audit fails, since the other files cannot be verified.
PackageAudit audit_pre_record_package(const AuditPackageOptions& options) {
  const Package package = read_package(options.package_folder);
  const Mesh& surface = package.panelization.surface;
  const double diagonal = package.run.input_diagonal > 0 ? package.run.input_diagonal : bounding_box_diagonal(surface);
  const Tolerance tolerance = options.tolerance.empty()
                                  ? Tolerance{.value = package.audit.tolerance_absolute, .is_relative = false}
                                  : parse_tolerance(options.tolerance, package.run.units);
  const Topology topology = build_topology(surface);
  JointAudit audit = audit_joints(surface, topology, package.panels,
                                  {.tolerance = tolerance,
                                   .diagonal = diagonal,
                                   .surface_dev_max = std::max(package.run.surface_dev_max, package.run.boundary_dev_max),
                                   .surface_dev_mean = package.run.surface_dev_mean,
                                   .joint_width = package.audit.joint_width,
                                   .joint_min = package.audit.joint_min,
                                   .joint_max = package.audit.joint_max,
                                   .surface_tolerance = package.audit.surface_tolerance});
  PackageAudit result;
  result.units = package.run.units;
  result.summary = std::move(audit.summary);
  result.joints = std::move(audit.joints);
  result.differences.push_back(std::string(kFabricationRecordName) +
                               ": missing (a package from before tessella recorded its options): its drawings, "
                               "exports and tables cannot be rebuilt and verified; run fabricate again");
  compare_joints(result.differences, package.joints, result.joints);
  if (options.tolerance.empty()) compare_summaries(result.differences, package.audit, result.summary);
  return result;
}

// The record's figures that come from the run must be the run's.
void check_record_against_run(std::vector<std::string>& d, const FabricationRecord& record, const RunRecord& run) {
  const auto check = [&](const char* field, double recorded, double from_run) {
    if (recorded != from_run) {  // both are read from the same printed digits: equal or edited
      char line[256];
      std::snprintf(line, sizeof line, "%s build.%s: stored %.17g, rationalization.json gives %.17g",
                    kFabricationRecordName, field, recorded, from_run);
      d.emplace_back(line);
    }
  };
  check("diagonal", record.build.diagonal, run.input_diagonal);
  check("surface_dev_max", record.build.surface_dev_max, std::max(run.surface_dev_max, run.boundary_dev_max));
  check("surface_dev_mean", record.build.surface_dev_mean, run.surface_dev_mean);
  check("surface_tolerance", record.build.surface_tolerance,
        run.surface_tolerance.value > 0 ? run.surface_tolerance.absolute(run.input_diagonal) : 0.0);
  if (record.build.job.units != run.units) d.emplace_back(std::string(kFabricationRecordName) + " job.units differs from rationalization.json");
  if (record.build.job.input_sha256 != run.input_sha256)
    d.emplace_back(std::string(kFabricationRecordName) + " job.input_sha256 differs from rationalization.json");
}

// The manifest must list exactly the files of the rebuild, with the checksums of the files there.
void check_manifest(std::vector<std::string>& d, const std::filesystem::path& dir, const FolderManifest& rebuilt) {
  const std::string at = std::string(kManifestFileName) + ": ";
  std::optional<FolderManifest> stored;
  try {
    stored = read_folder_manifest(dir);
  } catch (const InvalidInput& error) {
    d.emplace_back(error.what());
    return;
  }
  if (!stored) {
    d.push_back(at + "missing (written before the manifest, or not by tessella)");
    return;
  }
  if (stored->kind != FolderKind::package) d.push_back(at + "says this is a run folder, not a package");
  std::set<std::string> listed, expected;
  for (const ManifestEntry& entry : stored->files) listed.insert(entry.path);
  for (const ManifestEntry& entry : rebuilt.files) expected.insert(entry.path);
  for (const std::string& path : expected)
    if (!listed.count(path)) d.push_back(at + "does not list " + path);
  for (const std::string& path : listed)
    if (!expected.count(path)) d.push_back(at + "lists " + path + ", which the rebuilt package does not have");
  for (std::string& line : verify_folder_manifest(dir, *stored)) d.push_back(std::move(line));
}

// What the package holds beyond the rebuild: a file with the name of a tessella output that the
// rebuild does not write (a copied cutting sheet) is a difference, and so is a symbolic link where
// tessella writes a file or a folder (drawings/ linked to a folder elsewhere). Files a user added
// under other names (NOTES.txt, photos/) are theirs and are not compared.
void check_extra_entries(std::vector<std::string>& d, const std::filesystem::path& dir,
                         const std::vector<std::string>& rebuilt_files) {
  namespace fs = std::filesystem;
  const std::set<std::string> rebuilt(rebuilt_files.begin(), rebuilt_files.end());
  std::error_code error;
  std::vector<std::string> lines;
  for (fs::recursive_directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string relative = it->path().lexically_relative(dir).generic_string();
    const fs::file_status status = it->symlink_status(error);
    if (fs::is_symlink(status)) {
      if (rebuilt.count(relative) || has_tessella_output_name(relative))
        lines.push_back(relative + ": a symbolic link where tessella writes a " +
                        (rebuilt.count(relative) ? "file" : "file or folder"));
    } else if (fs::is_regular_file(status) && !rebuilt.count(relative) && relative != kManifestFileName &&
               has_tessella_output_name(relative)) {
      lines.push_back(relative + ": has the name of a tessella output, but the rebuilt package does not have it");
    }
  }
  std::sort(lines.begin(), lines.end());  // directory order is the filesystem's, not ours
  d.insert(d.end(), lines.begin(), lines.end());
}

// A scratch folder in the system's temporary folder (.tessella-audit.tmp-PID-TOKEN-N, marked as
// tessella's), removed however the audit ends; those of audits that died by SIGKILL are swept by
// the next one. N keeps audits that run side by side in one process (Python threads) apart.
std::filesystem::path scratch_path() {
  static std::atomic<unsigned> counter{0};
  return staging_sibling(std::filesystem::temp_directory_path() / "tessella-audit", "tmp",
                         "-" + std::to_string(counter++));
}

struct ScratchFolder {
  std::filesystem::path path;
  StagingRegistration registration;
  ScratchFolder() : path(scratch_path()), registration(path) {
    remove_stale_staging(std::filesystem::temp_directory_path() / "tessella-audit");
    std::error_code error;
    std::filesystem::remove_all(path, error);
    if (!std::filesystem::create_directory(path, error) || error)
      throw IoError(path.string() + ": cannot create the audit's scratch folder (" + error.message() + ")");
    mark_staging_folder(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

}  // namespace

PackageAudit audit_package(const AuditPackageOptions& options) {
  if (options.package_folder.empty()) throw InvalidInput("audit: give a package folder");
  const std::filesystem::path dir(options.package_folder);
  std::error_code error;
  if (!std::filesystem::exists(dir / kFabricationRecordName, error)) return audit_pre_record_package(options);
  // types.csv's counts are derived: the rebuild writes them from the panels, so a tampered count
  // is a difference from it (exit 1), not an unreadable package.
  const RunFolder run = read_run_folder(options.package_folder, {.declared_counts = false});
  const FabricationRecord record = read_fabrication_record(dir / kFabricationRecordName);
  // A bad --tolerance is refused before the seconds the rebuild takes.
  const std::optional<Tolerance> explicit_tolerance =
      options.tolerance.empty() ? std::nullopt : std::optional(parse_tolerance(options.tolerance, run.info.units));
  PackageAudit result;
  result.units = run.info.units;
  check_record_against_run(result.differences, record, run.info);

  // The package again from its run files and options, written as fabricate writes it.
  MadePackage made = make_package(run, record);
  const ScratchFolder scratch;
  write_package_contents(scratch.path, made.package, made.layouts, record.exports);
  const FolderManifest rebuilt = make_folder_manifest(scratch.path, FolderKind::package);
  std::vector<std::string> files;
  for (const ManifestEntry& entry : rebuilt.files) files.push_back(entry.path);
  result.files_compared = static_cast<int>(files.size());
  for (std::string& line : compare_folder_files(dir, scratch.path, files)) result.differences.push_back(std::move(line));
  check_manifest(result.differences, dir, rebuilt);
  check_extra_entries(result.differences, dir, files);
  for (std::string& line : check_run_record(made.package)) result.differences.push_back(std::move(line));

  const Package& package = made.package;
  if (!explicit_tolerance) {
    result.summary = package.audit;
    result.joints = package.joints;
    return result;
  }
  const Mesh& surface = package.panelization.surface;
  JointAudit audit = audit_joints(surface, build_topology(surface), package.panels,
                                  {.tolerance = *explicit_tolerance,
                                   .diagonal = record.build.diagonal > 0 ? record.build.diagonal : bounding_box_diagonal(surface),
                                   .surface_dev_max = record.build.surface_dev_max,
                                   .surface_dev_mean = record.build.surface_dev_mean,
                                   .joint_width = package.audit.joint_width,
                                   .joint_min = package.audit.joint_min,
                                   .joint_max = package.audit.joint_max,
                                   .surface_tolerance = package.audit.surface_tolerance});
  result.summary = std::move(audit.summary);
  result.joints = std::move(audit.joints);
  return result;
}

}  // namespace tessella
