"""A sweep survives a failing Python planner cell: the cell becomes an error
row (message, rerun command), the other cells run, and vomcts.sweep raises
SweepError afterwards (as `vomcts sweep` exits 1); retry_failed reruns only
the failed cell; fail_fast stops at the first."""
import json
import math

import pytest

import vomcts
from conftest import PAPER

SPEC = f"scenarios: [{PAPER}]\nseeds: [1, 2, 3]\nplanners:\n  - {{name: fragile, max_steps: 8}}\n"
BROKEN = {"seed": 2}


class Fragile:
    """Heads for the goal; raises on the episode seed BROKEN['seed']."""

    def plan(self, obs):
        if int(obs.episode_seed) == BROKEN["seed"]:
            raise RuntimeError("fragile planner: broken on purpose")
        d = obs["goal"] - obs["robot_position"]
        return 0.3, math.atan2(d[1], d[0])


def rows(out):
    return [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]


@pytest.mark.parametrize("jobs", [1, 2])
def test_failing_cell_is_an_error_row_and_the_rest_run(tmp_path, jobs):
    BROKEN["seed"] = 2
    spec = tmp_path / "spec.yaml"
    spec.write_text(SPEC)
    out = tmp_path / "out"
    with pytest.raises(vomcts.SweepError, match=r"1 of 3 cells run failed.*broken on purpose") as err:
        vomcts.sweep(spec, out, planners={"fragile": Fragile}, jobs=jobs)
    assert err.value.counts["ran"] == 3 and err.value.counts["failed"] == 1
    got = {r["seed"]: r for r in rows(out)}
    assert sorted(got) == [1, 2, 3]
    assert got[2]["outcome"] == "error" and "broken on purpose" in got[2]["error"]
    assert all(got[s]["outcome"] != "error" for s in (1, 3))
    # A resume keeps the error row; retry_failed reruns that cell only.
    BROKEN["seed"] = None
    again = vomcts.sweep(spec, out, planners={"fragile": Fragile}, jobs=jobs)
    assert again["ran"] == 0 and again["failed_before"] == 1
    fixed = vomcts.sweep(spec, out, planners={"fragile": Fragile}, jobs=jobs, retry_failed=True)
    assert fixed["ran"] == 1 and fixed["failed"] == 0
    assert sorted(r["outcome"] != "error" for r in rows(out)) == [True] * 3


def test_fail_fast_stops_at_the_first_failure(tmp_path):
    BROKEN["seed"] = 1
    spec = tmp_path / "spec.yaml"
    spec.write_text(SPEC)
    with pytest.raises(vomcts.Error, match="broken on purpose"):
        vomcts.sweep(spec, tmp_path / "out", planners={"fragile": Fragile}, fail_fast=True)
    assert not any(r["outcome"] == "error" for r in rows(tmp_path / "out")) if (tmp_path / "out" / "episodes.jsonl").exists() else True
