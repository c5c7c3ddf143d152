"""The Gymnasium contract of vomcts.Env (standalone: Debian has no
gymnasium; the gymnasium path is tested where the package is importable)."""
import json
import math

import numpy as np
import pytest

import vomcts
from conftest import PAPER, ROOT

KEYS = {
    "robot_position": ((2,), np.float64), "robot_heading": ((), np.float64),
    "robot_speed": ((), np.float64), "robot_turn_rate": ((), np.float64), "goal": ((2,), np.float64),
    "obstacle_positions": (None, np.float64), "obstacle_radii": (None, np.float64),
    "obstacle_max_speeds": (None, np.float64), "obstacle_ids": (None, np.int64),
    "obstacle_mask": (None, np.bool_),
}


def check_obs(obs, k):
    assert isinstance(obs, dict) and set(obs) == set(KEYS)
    for key, (shape, dtype) in KEYS.items():
        a = obs[key]
        assert isinstance(a, np.ndarray) and a.dtype == dtype, key
        if shape is None:
            shape = (k, 2) if key == "obstacle_positions" else (k,)
        assert a.shape == shape, key
    assert "obstacle_velocities" not in obs and not any("vel" in key for key in obs)


def test_reset_and_step_types_and_shapes():
    env = vomcts.Env(PAPER)
    k = env.obstacle_capacity
    assert k == 40
    obs, info = env.reset(seed=1)
    check_obs(obs, k)
    assert info["step"] == 0 and info["episode_seed"] == 1 and obs.step == 0 and obs.episode_seed == 1
    assert isinstance(info, dict) and info["problem"].robot_radius == pytest.approx(0.3)
    assert env.problem.dt == 1.0 and env.problem.walls.shape[1] == 4
    obs, reward, terminated, truncated, info = env.step((0.3, 0.8))
    check_obs(obs, k)
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert info["step"] == 1 and obs.step == 1 and info["episode_seed"] == 1
    assert {"outcome", "contacts", "executed", "event", "warnings"} <= set(info)
    assert env.observation_space.contains(obs)
    assert env.action_space.shape == (2,)


def test_reset_seed_reproduces_and_seeds_differ():
    env = vomcts.Env(PAPER)
    rng = np.random.default_rng(7)
    actions = [(0.3, float(a)) for a in rng.uniform(-math.pi, math.pi, 30)]

    def rollout(seed):
        obs, _ = env.reset(seed=seed)
        trace = [obs["obstacle_positions"].copy()]
        for a in actions:
            obs, _, term, trunc, _ = env.step(a)
            trace.append(obs["obstacle_positions"].copy())
            if term or trunc:
                break
        return env.episode_hash, trace

    h1, t1 = rollout(5)
    h2, t2 = rollout(5)
    h3, _ = rollout(6)
    assert h1 == h2 and all(np.array_equal(a, b) for a, b in zip(t1, t2))
    assert h1 != h3
    # seed_sequence="consecutive", seed None: the scenario's seed first, then the next one
    fresh = vomcts.Env(PAPER, seed_sequence="consecutive")
    assert fresh.reset()[1]["episode_seed"] == fresh.scenario.seed
    assert fresh.reset()[1]["episode_seed"] == fresh.scenario.seed + 1
    assert fresh.reset(seed=40)[1]["episode_seed"] == 40 and fresh.reset()[1]["episode_seed"] == 41


def test_terminated_vs_truncated():
    env = vomcts.Env(PAPER, max_steps=3)
    env.reset(seed=1)
    for _ in range(3):
        _, _, terminated, truncated, info = env.step((0.0, 0.0))
    assert not terminated and truncated and info["outcome"] == "timeout"
    with pytest.raises(ValueError, match="after the episode ended"):
        env.step((0.0, 0.0))
    # driving into the border wall ends the episode: terminated, not truncated
    env = vomcts.Env(PAPER)
    obs, _ = env.reset(seed=1)
    heading = math.atan2(-obs["robot_position"][1], -obs["robot_position"][0])  # towards the (0, 0) corner
    for _ in range(200):
        _, _, terminated, truncated, info = env.step((0.3, heading))
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["outcome"] in ("out_of_bounds", "collision")


def test_obs_shapes_fixed_while_obstacles_are_removed():
    # Obstacles walking to their goals are removed near them (remove_radius):
    # the arrays keep their shape and the mask drops them.
    env = vomcts.Env(PAPER)
    obs, _ = env.reset(seed=3)
    k = env.obstacle_capacity
    present = [int(obs["obstacle_mask"].sum())]
    for _ in range(300):
        obs, _, term, trunc, _ = env.step((0.0, 0.0))
        check_obs(obs, k)
        present.append(int(obs["obstacle_mask"].sum()))
        assert not obs["obstacle_mask"][present[-1]:].any()  # present ones first, padding after
        if term or trunc:
            break
    assert present[0] == k and min(present) < k


def test_render_rgb_array():
    env = vomcts.Env(PAPER, render_mode="rgb_array", render_size=(160, 120))
    env.reset(seed=1)
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    env.step((0.3, 0.8))
    frame2 = env.render()
    assert frame2.shape == frame.shape and not np.array_equal(frame, frame2)
    assert vomcts.Env(PAPER).render() is None  # no render_mode: nothing drawn
    env.close()


def test_record_and_save_record(tmp_path):
    env = vomcts.Env(PAPER)
    env.reset(seed=2)
    for _ in range(5):
        env.step((0.2, 1.0))
    rec = env.record()
    assert len(rec["steps"]) == 5 and rec["summary"]["hash"] == env.episode_hash
    out = tmp_path / "r.json"
    env.save_record(out)
    assert json.loads(out.read_text())["summary"]["hash"] == env.episode_hash


@pytest.mark.parametrize("bad", [(0.3,), (0.3, 0.1, 0.2), [[0.3, 0.1]], "ab", None])
def test_wrong_action_shape(bad):
    env = vomcts.Env(PAPER)
    env.reset(seed=1)
    with pytest.raises(ValueError, match="two numbers"):
        env.step(bad)


@pytest.mark.parametrize("bad", [(float("nan"), 0.0), (0.1, float("inf"))])
def test_non_finite_action(bad):
    env = vomcts.Env(PAPER)
    env.reset(seed=1)
    with pytest.raises(ValueError, match="finite.*(nan|inf)"):
        env.step(bad)


def test_limits_applied_as_the_cli_does():
    env = vomcts.Env(PAPER)
    env.reset(seed=1)
    _, _, _, _, info = env.step((5.0, 0.0))
    assert info["executed"][0] == pytest.approx(0.3) and info["requested"][0] == 5.0


def test_step_before_reset():
    with pytest.raises(vomcts.Error, match="before reset"):
        vomcts.Env(PAPER).step((0.0, 0.0))


def test_bad_scenario_text_names_line_and_column():
    text = (ROOT / "scenarios" / "paper.yaml").read_text().replace("max_steps:", "max_steps: -5 #", 1)
    with pytest.raises(vomcts.ScenarioError) as e:
        vomcts.Scenario.from_yaml(text, name="mine.yaml")
    assert __import__("re").match(r"mine\.yaml:\d+:\d+: ", str(e.value)), str(e.value)
    with pytest.raises(vomcts.ScenarioError, match=r"robot:\s*\[\]|:\d+:\d+:"):
        vomcts.Scenario.from_yaml("robot: []\n", name="x.yaml")
    with pytest.raises(vomcts.ScenarioError, match="nope.yaml"):
        vomcts.Env("nope.yaml")


def test_scenario_object_shared_by_envs():
    s = vomcts.Scenario.load(str(PAPER))
    a, b = vomcts.Env(s), vomcts.Env(s)
    a.reset(seed=9)
    b.reset(seed=9)
    assert a.step((0.3, 0.5))[0]["robot_position"].tolist() == b.step((0.3, 0.5))[0]["robot_position"].tolist()


def test_gymnasium_path():
    gym = pytest.importorskip("gymnasium", reason="gymnasium is not installed (Debian has no package)")
    assert isinstance(vomcts.Env(PAPER), gym.Env)
    ids = vomcts.register_gymnasium()
    assert "vomcts/Paper-v0" in ids
    env = gym.make("vomcts/Paper-v0")
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)


def test_render_without_header_down_to_64_px():
    env = vomcts.Env(PAPER, render_mode="rgb_array", render_size=(64, 64))
    env.reset(seed=1)
    with pytest.raises(vomcts.Error, match="too small for a header"):
        env.render()  # the text header needs 84 px
    frame = env.render(header=False)
    assert frame.shape == (64, 64, 3) and frame.dtype == np.uint8
    small = vomcts.Env(PAPER, render_mode="rgb_array", render_size=(96, 64), render_header=False)
    small.reset(seed=1)
    assert small.render().shape == (64, 96, 3)  # render_size is (W, H), the frame (H, W, 3)
    big = vomcts.Env(PAPER, render_mode="rgb_array", render_size=(160, 160))
    big.reset(seed=1)
    with_header, without = big.render(), big.render(header=False)
    header_rows = with_header[:40]
    assert (header_rows == header_rows[0, 0]).mean() > 0.8  # the header strip: mostly its background
    assert not np.array_equal(with_header, without)
