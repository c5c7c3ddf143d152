"""C++ planners from Python and Python planners in the C++ loop."""
import math
import re

import numpy as np
import pytest

import vomcts
from conftest import PAPER, run_cli


def test_planners_list_matches_the_cli():
    listed = run_cli("planners").stdout
    names = re.findall(r"^(\S+): ", listed, re.M)
    assert [p["name"] for p in vomcts.planners()] == names
    tree = next(p for p in vomcts.planners() if p["name"] == "mcts_vo_tree")
    sims = next(q for q in tree["params"] if q["name"] == "simulations")
    assert sims["type"] == "int" and f"simulations (int, default {sims['default']}" in listed


def test_unknown_planner_and_parameter_list_the_known_ones():
    with pytest.raises(vomcts.Error, match="mcts_vo_tree"):
        vomcts.make_planner("no_such_planner")
    with pytest.raises(vomcts.Error, match="simulations"):
        vomcts.make_planner("mcts_vo_tree", no_such_param=3)
    with pytest.raises(vomcts.Error, match="outside"):
        vomcts.make_planner("mcts_vo_tree", simulations=-1)
    with pytest.raises(vomcts.Error, match="mcts_vo_tree"):
        vomcts.run_episode(str(PAPER), "no_such_planner")


def test_plan_fills_last_stats_and_is_reproducible():
    env = vomcts.Env(PAPER)
    obs, info = env.reset(seed=1)
    p = vomcts.make_planner("mcts_vo_tree", simulations=50)
    a = p.plan(obs)
    stats = p.last_stats
    assert isinstance(stats["scalars"], dict) and stats["scalars"]
    assert p.plan(obs) == a  # same step, same stream
    assert len(a) == 2 and all(math.isfinite(x) for x in a)
    plain = dict(obs)  # a plain dict carries no step, seed or problem: info and the problem give them
    with pytest.raises(ValueError, match=r"plan\(obs, info\)"):
        p.plan(plain)
    assert p.plan(plain, info, problem=env.problem) == a
    assert p.plan(plain, info) == a  # the reset's info carries the problem too


class Toward:
    """Heads for the goal at full speed."""

    def __init__(self):
        self.resets = 0

    def reset(self, problem):
        self.resets += 1
        self.v = problem.robot_max_speed

    def plan(self, obs):
        d = obs["goal"] - obs["robot_position"]
        return self.v, math.atan2(d[1], d[0])


def test_python_planner_in_run_episode(tmp_path):
    p = Toward()
    gif = tmp_path / "e.gif"
    s = vomcts.run_episode(str(PAPER), p, seed=1, max_steps=30, gif=gif, record=tmp_path / "r.json")
    assert p.resets == 1 and s["steps"] >= 1 and re.fullmatch(r"[0-9a-f]{16}", s["hash"])
    assert gif.read_bytes()[:6] == b"GIF89a"
    # the same commands through the Env give the same hash
    env = vomcts.Env(PAPER, max_steps=30)
    obs, info = env.reset(seed=1)
    q = Toward()
    q.reset(info["problem"])
    done = False
    while not done:
        obs, _, term, trunc, _ = env.step(q.plan(obs))
        done = term or trunc
    assert env.episode_hash == s["hash"]


class Raises:
    def plan(self, obs):
        if obs.step == 3:
            raise RuntimeError("planner broke at step 3")
        return 0.0, 0.0


def test_python_planner_that_raises_leaves_no_record(tmp_path):
    out = tmp_path / "r.json"
    with pytest.raises(RuntimeError, match="broke at step 3"):
        vomcts.run_episode(str(PAPER), Raises(), seed=1, record=out)
    assert not out.exists() and list(tmp_path.iterdir()) == []


class ReturnsNan:
    def plan(self, obs):
        return float("nan"), 0.0


def test_python_planner_returning_nan_is_an_invalid_action():
    s = vomcts.run_episode(str(PAPER), ReturnsNan(), seed=1)
    assert s["outcome"] == "invalid_action" and s["steps"] == 1


class WrongShape:
    def plan(self, obs):
        return np.zeros(3)


def test_python_planner_wrong_shape():
    with pytest.raises(ValueError, match="two numbers"):
        vomcts.run_episode(str(PAPER), WrongShape(), seed=1)


def test_run_episode_refuses_the_scenario_as_its_record(tmp_path):
    # The CLI's output guard: an output that is an input is refused before any work.
    scenario = tmp_path / "paper.yaml"
    scenario.write_bytes(PAPER.read_bytes())
    before = scenario.read_bytes()
    with pytest.raises(Exception, match="record"):
        vomcts.run_episode(str(scenario), "straight", seed=1, max_steps=5, record=scenario)
    assert scenario.read_bytes() == before
