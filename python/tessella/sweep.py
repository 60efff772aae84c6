"""Design sweeps from Python (docs/design.md §9.2): the grid of `tessella sweep`, each variant one
task, on a local process pool by default or on a Dask cluster given a dask.distributed.Client::

    import tessella
    result = tessella.sweep("roof.obj", "roof-sweep", tolerance=["2mm", "3mm", "4mm"],
                            surface_tolerance=["20mm", "50mm", "100mm"])
    result.front()          # the variants on the trade-off front
    # on a cluster: tessella.sweep(..., client=distributed.Client("tcp://scheduler:8786"))

A task carries the sweep as a few strings (its spec JSON, the variant's index, the folder), so it
pickles small and runs the same library call everywhere: a variant's run files are the same bytes
whichever worker ran it (timings aside). Run folders are written by the worker into `output`,
which must then be a path every worker sees (a shared folder), or, with write_runs="caller",
returned to this process and written here. A worker that dies mid-variant has its task run
again elsewhere (Dask reschedules it; the local pool is rebuilt once per death); a variant that fails
is recorded with its message and the sweep goes on; Ctrl-C stops the sweep, cancels what has not
finished and leaves every finished variant whole and recorded in sweep.json.
"""
import concurrent.futures
import json
import multiprocessing
import os
import tempfile

from . import _tessella

__all__ = ["sweep", "SweepResult"]

# Python keyword → the spec's settings key (package/sweep_grid.h sweep_spec_json).
_SETTINGS = {
    "mode": "mode", "max_types": "max_types", "min_types": "min_types", "merge_types": "merge_types",
    "merge_budget": "merge_budget", "design_classes": "design_classes", "allow_mirror": "allow_mirror",
    "custom_share": "custom_share", "fairness": "fairness", "alpha": "alpha", "beta": "beta",
    "max_iterations": "max_iterations", "stall_iterations": "stall_iterations", "weights": "weights",
    "crease_angle": "crease_angle_deg", "accelerate": "accelerate", "fair": "fair",
    "compare_layouts": "compare_layouts", "remesh_direction_deg": "remesh_direction_deg",
}
_AXES = ("tolerance", "surface_tolerance", "remesh", "types", "joint")
_RETRIES_AFTER_POOL_DEATH = 2


class SweepResult:
    """A finished (or stopped) sweep: one entry per variant in grid order, each a dict with name,
    values ({flag: value}), outcome (the figures and status of sweep.json, None: not run) and
    pareto (on the trade-off front)."""

    def __init__(self, folder, flags, variants):
        self.folder = folder
        self.flags = flags
        self.variants = variants

    def front(self):
        """Names of the variants on the trade-off front, in grid order."""
        return [v["name"] for v in self.variants if v["pareto"]]

    def outcome(self, name):
        """The outcome dict of variant `name` (None: not run); KeyError for a name not in the grid."""
        for v in self.variants:
            if v["name"] == name:
                return v["outcome"]
        raise KeyError(f"{name}: not a variant of this sweep ({self.variants[0]['name']} … {self.variants[-1]['name']})")

    def to_dict(self):
        """Plain Python values: json.dump()-able."""
        return dict(folder=self.folder, flags=list(self.flags), variants=self.variants, front=self.front())

    def __repr__(self):
        done = sum(v["outcome"] is not None for v in self.variants)
        return f"<tessella.SweepResult {len(self.variants)} variants, {done} run, front {self.front()}>"


def _axis_text(name, values):
    """A list (or a comma-separated text) of one axis as the flag's list text."""
    if values is None:
        return ""
    items = values.split(",") if isinstance(values, str) else [str(v) for v in values]
    if not items:
        raise ValueError(f"{name}: an empty list (give at least one value, or None to leave the axis unswept)")
    if any("," in item for item in items):
        raise ValueError(f"{name}: a value holds a comma: {items!r}")
    return ",".join(items)


def _spec_json(input, axes, settings, load):
    spec = json.loads(_tessella._default_sweep_spec())
    spec["input"] = os.fspath(input)
    spec["load"].update(load)
    for name, values in axes.items():
        spec["axes"][name] = _axis_text(name, values)
    for name, value in settings.items():
        if name not in _SETTINGS:
            raise TypeError(f"sweep() got an unexpected keyword argument '{name}'")
        spec["settings"][_SETTINGS[name]] = 0 if (name == "max_types" and value is None) else value
    return json.dumps(spec)


def _variant_task(spec_json, index, folder, threads, write_runs, force=False):
    """One variant, on whichever worker runs it: its outcome JSON, and with write_runs="caller" its
    run folder's files ({relative path: bytes}, the manifest left to the caller) instead of writing."""
    if write_runs == "worker":
        return _tessella._run_sweep_variant(spec_json, index, folder, threads, force), None
    with tempfile.TemporaryDirectory(prefix="tessella-variant-") as scratch:
        outcome = _tessella._run_sweep_variant(spec_json, index, scratch, threads)
        run = os.path.join(scratch, json.loads(outcome)["name"])
        files = {}
        for root, _, names in os.walk(run):
            for name in names:
                path = os.path.join(root, name)
                relative = os.path.relpath(path, run).replace(os.sep, "/")
                if relative != "tessella-manifest.json":
                    with open(path, "rb") as f:
                        files[relative] = f.read()
        return outcome, files


def _failed(name, message):
    return json.dumps({"name": name, "status": "failed", "message": message})


class _Recorder:
    """The outcomes so far, written to sweep.json/sweep.html after each variant."""

    def __init__(self, folder, spec_json, count, write_runs, force, input_sha256):
        self.folder, self.spec_json, self.write_runs, self.force = folder, spec_json, write_runs, force
        self.input_sha256 = input_sha256  # hashed once: the record is written after every variant
        self.outcomes = [None] * count

    def record(self, index, outcome_json, files):
        if files is not None and json.loads(outcome_json)["status"] != "failed":
            _tessella._write_run_files(os.path.join(self.folder, json.loads(outcome_json)["name"]), files, self.force)
        self.outcomes[index] = outcome_json
        self.write()

    def write(self):
        _tessella._write_sweep_record(self.folder, self.spec_json, self.outcomes, self.input_sha256)


def _run_on_dask(client, recorder, pending, threads):
    import distributed  # only when a client is given: Dask is optional

    futures = {}
    for index in pending:
        future = client.submit(_variant_task, recorder.spec_json, index, recorder.folder, threads,
                               recorder.write_runs, recorder.force, pure=False, retries=1)
        futures[future] = index
    try:
        for future in distributed.as_completed(list(futures)):
            index = futures[future]
            try:
                outcome, files = future.result()
            except (KeyboardInterrupt, SystemExit):
                raise
            except Exception as error:  # a task that raised, or was lost past the scheduler's retries
                outcome, files = _failed(_variant_name(recorder, index), f"{type(error).__name__}: {error}"), None
            recorder.record(index, outcome, files)
    except BaseException:
        client.cancel(list(futures))
        raise


def _variant_name(recorder, index):
    return _tessella._sweep_grid(recorder.spec_json)[1][index][0]


def _run_on_pool(max_workers, recorder, pending, threads):
    """The local pool; a worker process that dies breaks the pool: it is rebuilt and the variants
    not finished run again (at most _RETRIES_AFTER_POOL_DEATH times)."""
    context = multiprocessing.get_context("spawn")  # no fork of a process running TBB threads
    for attempt in range(_RETRIES_AFTER_POOL_DEATH + 1):
        if not pending:
            return
        with concurrent.futures.ProcessPoolExecutor(max_workers, mp_context=context) as pool:
            futures = {pool.submit(_variant_task, recorder.spec_json, i, recorder.folder, threads,
                                   recorder.write_runs, recorder.force): i for i in pending}
            broken = []
            try:
                for future in concurrent.futures.as_completed(futures):
                    index = futures[future]
                    try:
                        outcome, files = future.result()
                    except concurrent.futures.process.BrokenProcessPool:
                        broken.append(index)
                        continue
                    except Exception as error:
                        outcome, files = _failed(_variant_name(recorder, index), f"{type(error).__name__}: {error}"), None
                    recorder.record(index, outcome, files)
            except BaseException:
                pool.shutdown(wait=False, cancel_futures=True)
                raise
        pending = sorted(broken)
    for index in pending:
        recorder.record(index, _failed(_variant_name(recorder, index), "its worker process died, again on every retry"), None)


def sweep(input, output, *, tolerance=None, surface_tolerance=None, remesh=None, types=None, joint=None,
          units="m", triangulate=False, weld="0.0001%", client=None, max_workers=None, threads=None,
          resume=True, write_runs="worker", force=False, **settings):
    """Rationalizes every variant of the grid (`tessella sweep`, same grid, files and record).

    tolerance, surface_tolerance ("none" allowed), remesh ("architect" for the input's own layout,
    or edges "1.5m"), types (fixed mode: class counts) and joint (each variant's parts nested at
    that width for its glass order): lists of values, or comma-separated text; None leaves an axis
    unswept. settings: the rationalize() keywords every variant shares (mode, max_types,
    max_iterations, custom_share, allow_mirror, …). client: a dask.distributed.Client (None: a
    local process pool of max_workers). threads: each variant's worker threads (None: the cores
    shared out among the local workers; 0: all cores). resume: keep variants whose run folders are
    whole and were run for them. write_runs: "worker" (workers write into output, which they
    must all see) or "caller" (workers return the files; this process writes them). force: replace
    run files of earlier variants that changed since tessella wrote them (`--force`); without it
    such a sweep folder is refused before any run.

    Returns a SweepResult; raises ValueError for a bad grid or option before any run, and
    KeyboardInterrupt after recording what finished when stopped."""
    if write_runs not in ("worker", "caller"):
        raise ValueError(f"write_runs '{write_runs}' must be worker or caller")
    axes = dict(tolerance=tolerance, surface_tolerance=surface_tolerance, remesh=remesh, types=types, joint=joint)
    spec_json = _spec_json(input, axes, settings, dict(units=units, triangulate=triangulate, weld=weld))
    flags, variants = _tessella._sweep_grid(spec_json)
    folder = os.fspath(output)
    input_sha256 = _tessella._check_sweep(spec_json, folder, force)
    os.makedirs(folder, exist_ok=True)
    recorder = _Recorder(folder, spec_json, len(variants), write_runs, force, input_sha256)
    if resume:
        for index in range(len(variants)):
            recorder.outcomes[index] = _tessella._finished_sweep_variant(spec_json, index, folder, input_sha256)
    recorder.write()
    pending = [i for i, outcome in enumerate(recorder.outcomes) if outcome is None]
    if client is not None:
        _run_on_dask(client, recorder, pending, 0 if threads is None else threads)
    elif pending:
        workers = max_workers or os.cpu_count() or 1
        shared = threads if threads is not None else max(1, (os.cpu_count() or 1) // min(workers, len(pending)))
        _run_on_pool(workers, recorder, pending, shared)
    return _result(folder, flags, variants, recorder.outcomes)


def _result(folder, flags, variants, outcomes):
    front = _tessella._pareto_front(outcomes)
    entries = []
    for (name, values), outcome, pareto in zip(variants, outcomes, front):
        entries.append(dict(name=name, values=dict(zip(flags, values)),
                            outcome=None if outcome is None else json.loads(outcome), pareto=pareto))
    return SweepResult(folder, flags, entries)
