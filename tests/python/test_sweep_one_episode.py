"""(Named to run after test_planners: its sweep registers a Python planner in the
process.) One episode, whoever starts it (sim/planner_choice.hpp, Episode owning the
planner's reset and stream): for seeds other than 0, a sweep row's hash equals
`vomcts run`'s, `run_episode`'s and a manual Env loop's, for every C++ planner,
on a scenario with a `planner:` block and on a grid cell; a Python planner
that wraps make_planner("mcts") sees the cell's real episode seed in a sweep,
with jobs=1 and jobs=2."""
import json
import re

import pytest

import vomcts
from conftest import PAPER, run_cli

SEEDS = (3, 5, 7)
MAX_STEPS = 10
STEPS_OF = {"nmpc_reference": 2}  # ~0.25 s a step
CPP_PLANNERS = [p["name"] for p in vomcts.planners() if p["plugin"] is None]


def cli_hash(*args):
    out = run_cli("run", *args).stdout
    m = re.search(r"hash=([0-9a-f]{16})", out)
    assert m, out
    return m.group(1)


def rows_of(out):
    return {r["key"]: r for r in map(json.loads, (out / "episodes.jsonl").read_text().splitlines())}


def env_loop(scenario, planner, seed, max_steps, **params):
    env = vomcts.Env(str(scenario), max_steps=max_steps)
    p = vomcts.make_planner(planner, **params)
    obs, info = env.reset(seed=seed)
    done = False
    while not done:
        obs, _, terminated, truncated, info = env.step(p.plan(obs))
        done = terminated or truncated
    return env.episode_hash


def test_every_cpp_planner_agrees_across_sweep_run_run_episode_and_env(tmp_path):
    entries = "".join(f"  - {{name: {p}, max_steps: {STEPS_OF.get(p, MAX_STEPS)}}}\n" for p in CPP_PLANNERS)
    spec = tmp_path / "spec.yaml"
    spec.write_text(f"scenarios: [{PAPER}]\nseeds: [{', '.join(map(str, SEEDS))}]\nplanners:\n{entries}")
    out = tmp_path / "out"
    vomcts.sweep(spec, out, jobs=2)
    rows = rows_of(out)
    assert len(rows) == len(CPP_PLANNERS) * len(SEEDS)
    for planner in CPP_PLANNERS:
        steps = STEPS_OF.get(planner, MAX_STEPS)
        for seed in SEEDS:
            row = rows[f"paper/{planner}/-/{seed}"]
            expected = cli_hash(PAPER, "--planner", planner, "--seed", seed, "--max-steps", steps)
            assert row["hash"] == expected, (planner, seed)
            assert vomcts.run_episode(str(PAPER), planner, seed=seed, max_steps=steps)["hash"] == expected
            assert env_loop(PAPER, planner, seed, steps) == expected, (planner, seed)


@pytest.fixture
def block_scenario(tmp_path):
    path = tmp_path / "block.yaml"
    path.write_text(PAPER.read_text() + "\nplanner: {name: mcts, params: {simulations: 7, depth: 20}}\n")
    return path


def test_scenario_planner_block_and_grid_cells_agree(tmp_path, block_scenario):
    spec = tmp_path / "spec.yaml"
    spec.write_text(f"scenarios: [{block_scenario}]\nseeds: [3, 5]\nplanners:\n"
                    f"  - {{name: mcts, max_steps: {MAX_STEPS}}}\n"
                    f"  - {{name: mcts, label: grid, grid: {{simulations: [4, 9]}}, max_steps: {MAX_STEPS}}}\n")
    out = tmp_path / "out"
    vomcts.sweep(spec, out)
    rows = rows_of(out)
    for seed in (3, 5):
        # the block's 7 simulations, whoever starts the episode
        expected = cli_hash(block_scenario, "--planner", "mcts", "--seed", seed, "--max-steps", MAX_STEPS)
        assert rows[f"block/mcts/-/{seed}"]["hash"] == expected
        assert vomcts.run_episode(str(block_scenario), "mcts", seed=seed, max_steps=MAX_STEPS)["hash"] == expected
        assert vomcts.run_episode(str(block_scenario), None, seed=seed, max_steps=MAX_STEPS)["hash"] == expected
        assert env_loop(block_scenario, "mcts", seed, MAX_STEPS, simulations=7, depth=20) == expected
        assert expected != cli_hash(PAPER, "--planner", "mcts", "--seed", seed, "--max-steps", MAX_STEPS)
        for sims in (4, 9):
            grid = cli_hash(block_scenario, "--planner", "mcts", "--set", f"simulations={sims}", "--seed", seed,
                            "--max-steps", MAX_STEPS)
            assert rows[f"block/grid/simulations={sims}/{seed}"]["hash"] == grid
            assert vomcts.run_episode(str(block_scenario), "mcts", seed=seed, max_steps=MAX_STEPS,
                                      simulations=sims)["hash"] == grid


class WrapsMcts:
    """Plans with the registry's mcts (its stream comes from obs' episode seed and step)."""

    def __init__(self):
        self.inner = vomcts.make_planner("mcts", simulations=20)

    def plan(self, obs):
        return self.inner.plan(obs)


@pytest.mark.parametrize("jobs", [1, 2])
def test_python_planner_wrapping_mcts_sees_the_cells_seed(tmp_path, jobs):
    spec = tmp_path / "spec.yaml"
    spec.write_text(f"scenarios: [{PAPER}]\nseeds: [3, 5]\nplanners:\n"
                    f"  - {{name: wraps_mcts, max_steps: {MAX_STEPS}}}\n")
    out = tmp_path / "out"
    vomcts.sweep(spec, out, planners={"wraps_mcts": WrapsMcts}, jobs=jobs)
    rows = rows_of(out)
    for seed in (3, 5):
        expected = vomcts.run_episode(str(PAPER), WrapsMcts(), seed=seed, max_steps=MAX_STEPS)["hash"]
        assert rows[f"paper/wraps_mcts/-/{seed}"]["hash"] == expected, seed
        # ... which is the episode mcts itself runs at those settings
        assert expected == cli_hash(PAPER, "--planner", "mcts", "--set", "simulations=20", "--seed", seed,
                                    "--max-steps", MAX_STEPS)
