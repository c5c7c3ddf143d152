"""vomcts.sweep: the CLI's sweep runner (sweep/runner.cpp) with Python
planners registered by name. One process runs C++ planners on threads; with
Python planners and jobs > 1, `jobs` forked worker processes each run one
shard of the cells (the GIL would serialise Python planners on threads) into
OUT/.workers/N, and the shards are merged into OUT as `vomcts merge` does."""
import json
import multiprocessing
import os
import shutil

from . import _core
from ._types import Error


class SweepError(Error):
    """Cells of a sweep failed: their error rows are in OUT/episodes.jsonl, the
    other rows too. ``counts`` holds what vomcts.sweep would have returned."""

    def __init__(self, message, counts):
        super().__init__(message)
        self.counts = counts

_WORKERS = ".workers"


def _shard(spec, out_dir, index, count, fail_fast, retry_failed):
    return _core.run_sweep(spec, out_dir, 1, index, count, False, fail_fast, retry_failed)


def _failed_cells(out):
    """(key, error, rerun) of every error row in OUT/episodes.jsonl."""
    path = os.path.join(out, "episodes.jsonl")
    found = []
    if os.path.isfile(path):
        with open(path, encoding="utf-8") as f:
            for line in f:
                try:
                    row = json.loads(line)
                except ValueError:
                    continue
                if isinstance(row, dict) and row.get("outcome") == "error":
                    found.append((row.get("key"), row.get("error"), row.get("rerun")))
    return found


def _checked(counts, out):
    """Raises SweepError when cells failed in this run (as `vomcts sweep` exits 1);
    the rows, error rows included, are written either way."""
    if counts.get("failed", 0) > 0:
        failed = _failed_cells(out)
        first = f"; first: {failed[0][0]}: {failed[0][1]}" if failed else ""
        raise SweepError(f"sweep: {counts['failed']} of {counts['ran']} cells run failed (error rows in "
                         f"{os.path.join(out, 'episodes.jsonl')}, each with its message and rerun command; "
                         f"retry_failed=True reruns only them){first}", counts)
    return counts


def _merge_leftovers(out):
    """Shards of an interrupted run go into OUT first, so their rows count as done."""
    work = os.path.join(out, _WORKERS)
    if not os.path.isdir(work):
        return
    dirs = [os.path.join(work, d) for d in sorted(os.listdir(work))
            if os.path.isfile(os.path.join(work, d, "episodes.jsonl"))]
    if dirs:
        _core.merge_runs(dirs, out)
    shutil.rmtree(work)


def sweep(spec, out, *, planners=None, jobs=1, progress=False, fail_fast=False, retry_failed=False):
    """Runs the sweep spec into ``out`` (episodes.jsonl and sweep.json, as
    `vomcts sweep SPEC --out OUT` writes them; `vomcts report OUT` reads
    them). Cells already in OUT are skipped (resume).

    ``planners`` maps a name the spec's planner entries may use to a factory:
    a callable returning a fresh object with ``plan(obs) -> (a, b)`` and
    optional ``reset(problem)``, one per episode. Returns counts: cells,
    already_done, ran, failed, failed_before, stale_rows, seconds.

    A cell whose planner fails becomes an error row (its message and a rerun
    command) and the other cells go on; then SweepError is raised, as
    `vomcts sweep` exits 1 (``fail_fast=True``: at the first failure).
    ``retry_failed=True`` reruns the cells of earlier error rows."""
    spec, out = os.fspath(spec), os.fspath(out)
    planners = dict(planners or {})
    for name, factory in planners.items():
        if not callable(factory):
            raise TypeError(f"sweep: planners[{name!r}] must be a callable returning a planner")
        _core.register_python_planner(name, (getattr(factory, "__doc__", None) or name).strip().splitlines()[0])
        _core.python_factories[name] = factory
    jobs = int(jobs)
    if jobs < 1:
        raise ValueError(f"sweep: jobs must be >= 1, got {jobs}")
    if not planners or jobs == 1:
        return _checked(_core.run_sweep(spec, out, jobs, 1, 1, progress, fail_fast, retry_failed), out)

    os.makedirs(out, exist_ok=True)
    _merge_leftovers(out)
    work = os.path.join(out, _WORKERS)
    done_rows = os.path.join(out, "episodes.jsonl")
    dirs = []
    for i in range(1, jobs + 1):
        d = os.path.join(work, str(i))
        os.makedirs(d)
        if os.path.isfile(done_rows):  # each shard skips the cells OUT already has
            shutil.copyfile(done_rows, os.path.join(d, "episodes.jsonl"))
        dirs.append(d)
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(jobs) as pool:
        shards = pool.starmap(_shard, [(spec, d, i, jobs, fail_fast, retry_failed) for i, d in enumerate(dirs, 1)])
    # The spec may have grown since OUT was written (more seeds): OUT's
    # sweep.json becomes this spec's, as `vomcts sweep` rewrites it.
    shutil.copyfile(os.path.join(dirs[0], "sweep.json"), os.path.join(out, "sweep.json"))
    _core.merge_runs(dirs, out)
    shutil.rmtree(work)
    total = {k: sum(s[k] for s in shards) for k in ("cells", "already_done", "ran", "failed")}
    total["failed_before"] = max(s["failed_before"] for s in shards)  # each shard reads every row of OUT
    total["stale_rows"] = max(s["stale_rows"] for s in shards)
    total["seconds"] = max(s["seconds"] for s in shards)
    return _checked(total, out)
