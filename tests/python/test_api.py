"""The friendlier calls a new user tries first (issue 25, item 5)."""
import math

import pytest

import vomcts
from conftest import PAPER


def toward_goal(obs):
    d = obs["goal"] - obs["robot_position"]
    return 0.3, math.atan2(d[1], d[0])


class TowardGoal:
    def plan(self, obs):
        return toward_goal(obs)


def test_run_episode_takes_a_plain_callable():
    a = vomcts.run_episode(str(PAPER), toward_goal, seed=2, max_steps=20)
    b = vomcts.run_episode(str(PAPER), TowardGoal(), seed=2, max_steps=20)
    assert a["hash"] == b["hash"] and a["steps"] >= 1


def test_conflicting_params_and_keywords_raise():
    with pytest.raises(ValueError, match=r"\['simulations'\] given both"):
        vomcts.run_episode(str(PAPER), "mcts_vo_tree", params={"simulations": 10}, simulations=20)


@pytest.mark.parametrize("bad", [2**64, -1, vomcts.MAX_SEED + 1])
def test_out_of_range_seed_is_a_clear_error(bad):
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 4611686018427387904\]"):
        vomcts.run_episode(str(PAPER), "straight", seed=bad, max_steps=2)


def test_scenarios_by_name():
    assert vomcts.find_scenario("paper") == vomcts.find_scenario("paper.yaml")
    assert vomcts.Env("paper").scenario.seed == vomcts.Scenario.load(str(PAPER)).seed
    assert vomcts.run_episode("paper", "straight", seed=1, max_steps=3)["steps"] == 3
    with pytest.raises(vomcts.ScenarioError, match="no_such_scenario"):
        vomcts.Env("no_such_scenario")
