"""A Python planner in vomcts.sweep with jobs=2: rows complete, a rerun
skips the done cells, `vomcts report` reads the folder."""
import json
import math

import vomcts
from conftest import PAPER, run_cli

SPEC = f"""
name: py_sweep
scenarios: [{PAPER}]
seeds: {{from: 0, count: 3}}
planners:
  - {{name: toward, max_steps: 12}}
  - {{name: vo_planner, max_steps: 12}}
"""


class Toward:
    def plan(self, obs):
        d = obs["goal"] - obs["robot_position"]
        return 0.3, math.atan2(d[1], d[0])


def make_toward():
    """Heads straight for the goal."""
    return Toward()


def test_python_planner_sweep_jobs2_resume_report(tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text(SPEC)
    out = tmp_path / "out"
    first = vomcts.sweep(spec, out, planners={"toward": make_toward}, jobs=2)
    assert first["cells"] == 6 and first["ran"] == 6
    rows = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert sorted(r["planner"] for r in rows) == ["toward"] * 3 + ["vo_planner"] * 3
    assert not (out / ".workers").exists()
    # the same rows as one process writes: a Python planner episode's hash is
    # its run_episode hash
    r0 = next(r for r in rows if r["planner"] == "toward" and r["seed"] == 0)
    assert vomcts.run_episode(str(PAPER), Toward(), seed=0, max_steps=12)["hash"] == r0["hash"]
    again = vomcts.sweep(spec, out, planners={"toward": make_toward}, jobs=2)
    assert again["ran"] == 0 and again["already_done"] == 6
    assert len((out / "episodes.jsonl").read_text().splitlines()) == 6
    report = run_cli("report", out)
    assert report.returncode == 0 and "toward" in (out / "summary.csv").read_text()


def test_resume_after_partial_run_single_process(tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text(SPEC.replace("count: 3", "count: 2"))
    out = tmp_path / "out"
    vomcts.sweep(spec, out, planners={"toward": make_toward}, jobs=1)
    spec.write_text(SPEC)  # one more seed: only its cells run
    more = vomcts.sweep(spec, out, planners={"toward": make_toward}, jobs=2)
    assert more["already_done"] == 4 and more["ran"] == 2
