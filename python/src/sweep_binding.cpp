// The compiled half of tessella.sweep (python/tessella/sweep.py, docs/design.md §9.2): the grid,
// one variant's run and the sweep record, each taking the sweep as its spec JSON text so that a
// task pickles as a few strings and runs the same on a local pool and on a Dask worker.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "binding.h"
#include "core/errors.h"
#include "io/atomic_output.h"
#include "package/owned_output_folder.h"
#include "package/sweep_grid.h"
#include "package/sweep_record.h"
#include "package/sweep_variant.h"

namespace tessella::python {
namespace {

// [(name, [values…])] in grid order, and the swept flags: what sweep.py shows and submits.
py::tuple grid_binding(const std::string& spec_json) {
  const SweepGrid grid = sweep_grid(sweep_spec_from_json(spec_json));
  py::list variants, flags;
  for (const SweepVariant& v : grid.variants) variants.append(py::make_tuple(v.name, v.values));
  for (const SweepAxis& axis : grid.axes) flags.append(axis.flag);
  return py::make_tuple(flags, variants);
}

// Runs variant `index`; Ctrl-C (a pending SIGINT, seen between iterations) stops it unwritten.
std::string run_variant_binding(const std::string& spec_json, int index, const std::string& folder, int threads,
                                bool force) {
  const SweepGrid grid = sweep_grid(sweep_spec_from_json(spec_json));
  if (index < 0 || index >= static_cast<int>(grid.variants.size()))
    throw py::index_error("variant index " + std::to_string(index) + " is not in the grid");
  py::gil_scoped_release release;
  ThreadLimit limit(threads);
  RunProgress progress;
  progress.stop_requested = [] {
    py::gil_scoped_acquire acquire;
    return PyErr_CheckSignals() != 0;
  };
  const VariantOutcome outcome = run_sweep_variant(grid, index, folder, progress, force);
  if (outcome.status == "stopped") {
    py::gil_scoped_acquire acquire;
    if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return variant_outcome_json(outcome);
}

std::optional<std::string> finished_variant_binding(const std::string& spec_json, int index, const std::string& folder,
                                                    const std::string& input_sha256) {
  const SweepGrid grid = sweep_grid(sweep_spec_from_json(spec_json));
  py::gil_scoped_release release;
  const std::optional<VariantOutcome> outcome = finished_sweep_variant(grid, index, folder, input_sha256);
  if (!outcome) return std::nullopt;
  return variant_outcome_json(*outcome);
}

void write_record_binding(const std::string& folder, const std::string& spec_json,
                          const std::vector<std::optional<std::string>>& outcome_texts, const std::string& input_sha256) {
  const SweepGrid grid = sweep_grid(sweep_spec_from_json(spec_json));
  if (outcome_texts.size() != grid.variants.size())
    throw py::value_error("one outcome per variant: " + std::to_string(grid.variants.size()) + " expected");
  std::vector<std::optional<VariantOutcome>> outcomes;
  for (const std::optional<std::string>& text : outcome_texts)
    outcomes.push_back(text ? std::optional<VariantOutcome>(variant_outcome_from_json(*text)) : std::nullopt);
  py::gil_scoped_release release;
  write_sweep_record(folder, grid, outcomes, input_sha256);
}

std::vector<bool> front_binding(const std::vector<std::optional<std::string>>& outcome_texts) {
  std::vector<std::optional<VariantOutcome>> outcomes;
  for (const std::optional<std::string>& text : outcome_texts)
    outcomes.push_back(text ? std::optional<VariantOutcome>(variant_outcome_from_json(*text)) : std::nullopt);
  return pareto_front(outcomes);
}

// A run folder a worker returned as {relative path: bytes}, written as write_run_output writes
// one (staged, its manifest made here from the same bytes, swapped in whole).
void write_run_files_binding(const std::string& folder, const std::map<std::string, py::bytes>& files, bool force) {
  std::vector<std::pair<std::filesystem::path, std::string>> contents;
  for (const auto& [relative, bytes] : files) {
    const std::filesystem::path path(relative);
    if (relative.empty() || path.is_absolute() || relative.find("..") != std::string::npos || relative.find('\\') != std::string::npos)
      throw InvalidInput(folder + ": a returned run file is named '" + relative + "', not a path inside the folder");
    contents.emplace_back(path, std::string(bytes));
  }
  py::gil_scoped_release release;
  write_owned_folder(folder, FolderKind::run, [&](const std::filesystem::path& staging) {
    for (const auto& [path, bytes] : contents) {
      std::filesystem::create_directories((staging / path).parent_path());
      write_file_atomically(staging / path, bytes);
    }
  }, force);
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("_default_sweep_spec", [] { return sweep_spec_json(SweepSpec{}); },
        "The spec JSON of a sweep with every default (tessella.sweep fills it in).");
  m.def("_sweep_grid", &grid_binding, py::arg("spec_json"),
        "(flags, [(name, values)]): the grid of a spec, every value checked (ValueError as the CLI's exit 2).");
  m.def("_run_sweep_variant", &run_variant_binding, py::arg("spec_json"), py::arg("index"), py::arg("folder"),
        py::arg("threads") = 0, py::arg("force") = false,
        "Runs one variant into folder/NAME and returns its outcome JSON.");
  m.def(
      "_check_sweep",
      [](const std::string& spec_json, const std::string& folder, bool force) {
        const SweepGrid grid = sweep_grid(sweep_spec_from_json(spec_json));
        check_sweep_output(grid, folder, force);
        py::gil_scoped_release release;
        return load_input(grid.spec.input, grid.spec.load).sha256;  // refused before any run, as the CLI does
      },
      py::arg("spec_json"), py::arg("folder"), py::arg("force") = false,
      "Before any run: ValueError/OSError for an input that cannot be read or is not a valid mesh, or a sweep "
      "folder whose variant folders are not tessella's to replace. Returns the input's SHA-256.");
  m.def("_finished_sweep_variant", &finished_variant_binding, py::arg("spec_json"), py::arg("index"),
        py::arg("folder"), py::arg("input_sha256"), "The outcome JSON of a whole run folder of this variant, or None.");
  m.def("_write_sweep_record", &write_record_binding, py::arg("folder"), py::arg("spec_json"), py::arg("outcomes"), py::arg("input_sha256"),
        "Writes sweep.json and sweep.html; outcomes: one JSON text (or None: not run) per variant.");
  m.def("_write_run_files", &write_run_files_binding, py::arg("folder"), py::arg("files"), py::arg("force") = false,
        "Writes a run folder a worker returned as {relative path: bytes} (its manifest made again).");
  m.def("_pareto_front", &front_binding, py::arg("outcomes"), "One flag per outcome JSON (None: not run).");
}

}  // namespace tessella::python
