"""The Python paths drive the same C++ loop as `vomcts run`: for every C++
planner and three seeds, the CLI's episode hash == run_episode's == a manual
Env loop's driven by make_planner(...).plan."""
import re

import pytest

import vomcts
from conftest import PAPER, run_cli

SEEDS = (0, 1, 2)
MAX_STEPS = 25  # enough to separate planners
# nmpc_reference (the authors' formulation, a global optimiser) costs ~0.25 s a step
STEPS_OF = {"nmpc_reference": 2}
CPP_PLANNERS = [p["name"] for p in vomcts.planners() if p["plugin"] is None]


def cli_hash(planner, seed):
    out = run_cli("run", PAPER, "--planner", planner, "--seed", seed, "--max-steps",
                  STEPS_OF.get(planner, MAX_STEPS)).stdout
    m = re.search(r"hash=([0-9a-f]{16})", out)
    assert m, out
    return m.group(1), out.split()[1]


def manual_loop(planner, seed):
    env = vomcts.Env(PAPER, max_steps=STEPS_OF.get(planner, MAX_STEPS))
    p = vomcts.make_planner(planner)
    obs, info = env.reset(seed=seed)
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(p.plan(obs))
        done = terminated or truncated
    return env.episode_hash, info["outcome"]


def test_every_cpp_planner_is_covered():
    assert {"mcts_vo_tree", "mcts", "vo_planner", "dwa", "nmpc", "straight"} <= set(CPP_PLANNERS)


@pytest.mark.parametrize("planner", CPP_PLANNERS)
def test_cli_run_episode_and_env_loop_agree(planner):
    for seed in SEEDS:
        expected_hash, expected_outcome = cli_hash(planner, seed)
        summary = vomcts.run_episode(str(PAPER), planner, seed=seed, max_steps=STEPS_OF.get(planner, MAX_STEPS))
        assert summary["hash"] == expected_hash, (planner, seed)
        assert summary["outcome"] == expected_outcome
        assert manual_loop(planner, seed) == (expected_hash, expected_outcome), (planner, seed)


def test_params_reach_the_planner_as_with_set():
    expected, _ = (lambda o: (re.search(r"hash=(\w+)", o).group(1), 0))(
        run_cli("run", PAPER, "--planner", "mcts_vo_tree", "--set", "simulations=20", "--seed", 3,
                "--max-steps", 20).stdout)
    assert vomcts.run_episode(str(PAPER), "mcts_vo_tree", seed=3, max_steps=20, simulations=20)["hash"] == expected
    other = vomcts.run_episode(str(PAPER), "mcts_vo_tree", seed=3, max_steps=20, simulations=40)["hash"]
    assert other != expected


def test_record_matches_the_cli_record(tmp_path):
    cli_out = tmp_path / "cli.json"
    run_cli("run", PAPER, "--planner", "vo_planner", "--seed", 4, "--max-steps", 15, "--out", cli_out)
    py_out = tmp_path / "py.json"
    vomcts.run_episode(str(PAPER), "vo_planner", seed=4, max_steps=15, record=py_out)
    import json
    a, b = json.loads(cli_out.read_text()), json.loads(py_out.read_text())
    for s in a["steps"] + b["steps"]:
        s.pop("planning_time")
    for r in (a, b):
        for k in ("mean_planning_time", "max_planning_time"):
            r["summary"].pop(k)
        values = r["summary"]["metrics"]["values"]
        r["summary"]["metrics"]["values"] = {k: v for k, v in values.items() if "planning" not in k}
    assert a == b
