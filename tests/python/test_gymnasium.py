"""vomcts against the real Gymnasium (1.4.0, ../shared/third_party/gymnasium,
put on sys.path by conftest): its env checker, the passive checker of
gymnasium.make, a wrapper chain, its vector envs and make_vec, and the
conventions they rely on (seeding, spaces, pickling, registration)."""
import copy
import multiprocessing
import pickle

import numpy as np
import pytest

import vomcts
from conftest import GYMNASIUM_DIR, PAPER, ROOT, SCENARIOS

if (GYMNASIUM_DIR / "gymnasium").is_dir():
    import gymnasium as gym  # must import: a failure here is a failure, not a skip
else:  # pragma: no cover - a checkout without ../shared
    gym = pytest.importorskip("gymnasium", reason=f"no Gymnasium: {GYMNASIUM_DIR} is missing")


def loadable(path):
    try:
        vomcts.Scenario.load(str(path))
        return True
    except vomcts.ScenarioError:
        return False


def scenario_params():
    out = []
    for path in SCENARIOS:
        marks = () if loadable(path) else (pytest.mark.skip(reason=f"{path.name}: its data files are missing here"),)
        out.append(pytest.param(path, id=path.stem, marks=marks))
    return out


def rollout(env, seed, steps, action_seed=0):
    """(obs trace, rewards, episode seeds) of `steps` random actions with resets."""
    env.action_space.seed(action_seed)
    obs, info = env.reset(seed=seed)
    trace, rewards, seeds = [obs], [], [info["episode_seed"]]
    for _ in range(steps):
        obs, reward, term, trunc, info = env.step(env.action_space.sample())
        trace.append(obs)
        rewards.append(reward)
        if term or trunc:
            obs, info = env.reset()
            trace.append(obs)
            seeds.append(info["episode_seed"])
    return trace, rewards, seeds


def same_obs(a, b):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)
    return np.array_equal(a, b)


# ---------------------------------------------------------------- seeding

def test_seeded_reset_then_unseeded_resets_draw_from_np_random():
    env = vomcts.Env(PAPER)
    _, info = env.reset(seed=3)
    assert info["episode_seed"] == 3
    rng = np.random.default_rng(3)  # what gymnasium.utils.seeding.np_random(3) is
    for _ in range(3):
        expected = int(rng.integers(0, vomcts.MAX_SEED, endpoint=True))
        assert env.reset()[1]["episode_seed"] == expected


def test_first_unseeded_reset_is_random():
    seeds = {vomcts.Env(PAPER).reset()[1]["episode_seed"] for _ in range(4)}
    assert len(seeds) == 4


def test_sub_envs_seeded_like_gymnasium_run_distinct_episodes():
    # Gymnasium seeds sub-env i with seed + i: 4 envs x 21 resets are 84 distinct episodes.
    envs = [vomcts.Env(PAPER) for _ in range(4)]
    seeds = []
    for i, env in enumerate(envs):
        seeds.append(env.reset(seed=i)[1]["episode_seed"])
        seeds += [env.reset()[1]["episode_seed"] for _ in range(20)]
    assert len(set(seeds)) == len(seeds) == 84


def test_episode_seed_in_info_reproduces_the_episode():
    env = vomcts.Env(PAPER, max_steps=10)
    env.reset(seed=11)
    _, info = env.reset()
    for _ in range(10):
        _, _, term, trunc, info = env.step((0.3, 0.7))
        if term or trunc:
            break
    again = vomcts.Env(PAPER, max_steps=10)
    again.reset(seed=info["episode_seed"])
    for _ in range(10):
        _, _, term, trunc, _ = again.step((0.3, 0.7))
        if term or trunc:
            break
    assert again.episode_hash == env.episode_hash


@pytest.mark.parametrize("bad", [-1, vomcts.MAX_SEED + 1, 2**64, 1.5, True])
def test_bad_seed_is_a_clear_error(bad):
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, "):
        vomcts.Env(PAPER).reset(seed=bad)


# ----------------------------------------------------------------- spaces

@pytest.mark.parametrize("obs_format", ["dict", "flat"])
def test_space_samples_lie_in_the_space(obs_format):
    env = vomcts.Env(PAPER, obs_format=obs_format)
    env.observation_space.seed(0)
    env.action_space.seed(0)
    for _ in range(200):
        assert env.observation_space.contains(env.observation_space.sample())
        assert env.action_space.contains(env.action_space.sample())
    for key, space in getattr(env.observation_space, "spaces", {}).items():
        assert np.all(np.isfinite(space.low)), key  # every lower bound is known


@pytest.mark.parametrize("path", scenario_params())
def test_every_observation_lies_in_the_space(path):
    for obs_format, dtype, frame in (("dict", np.float64, "world"), ("flat", np.float32, "world"),
                                     ("dict", np.float32, "egocentric")):
        env = vomcts.Env(path, obs_format=obs_format, dtype=dtype, obs_frame=frame)
        trace, _, _ = rollout(env, seed=1, steps=1500)
        outside = [i for i, obs in enumerate(trace) if not env.observation_space.contains(obs)]
        assert not outside, (path.name, obs_format, outside[:3], trace[outside[0]] if outside else None)


def test_mask_dtype_is_the_same_in_obs_and_space():
    env = vomcts.Env(PAPER)
    obs, _ = env.reset(seed=1)
    assert env.observation_space["obstacle_mask"].dtype == obs["obstacle_mask"].dtype == np.bool_
    assert env.observation_space["obstacle_mask"].sample().dtype == np.bool_
    assert "step" not in obs and "episode_seed" not in obs


def test_flat_layout():
    env = vomcts.Env(PAPER, obs_format="flat", dtype=np.float32)
    dict_env = vomcts.Env(PAPER)
    flat, _ = env.reset(seed=2)
    obs, _ = dict_env.reset(seed=2)
    k = env.obstacle_capacity
    assert flat.dtype == np.float32 and flat.shape == (7 + 5 * k,) == env.observation_space.shape
    assert np.allclose(flat[:2], obs["robot_position"]) and np.isclose(flat[2], obs["robot_heading"])
    assert np.allclose(flat[5:7], obs["goal"])
    slots = flat[7:].reshape(k, 5)
    assert np.allclose(slots[:, :2], obs["obstacle_positions"]) and np.allclose(slots[:, 2], obs["obstacle_radii"])
    assert np.array_equal(slots[:, 4] == 1.0, obs["obstacle_mask"])


def test_egocentric_frame():
    ego, world = vomcts.Env(PAPER, obs_frame="egocentric"), vomcts.Env(PAPER)
    for env in (ego, world):
        env.reset(seed=3)
    for _ in range(6):
        e, _, term, *_ = ego.step((0.3, 1.0))
        w, *_ = world.step((0.3, 1.0))
        if term:
            break
    h = float(w["robot_heading"])
    back = w["robot_position"] + e["goal"][0] * np.array([np.cos(h), np.sin(h)]) \
        + e["goal"][1] * np.array([-np.sin(h), np.cos(h)])
    assert np.allclose(back, w["goal"])  # x ahead, y to the left
    m = w["obstacle_mask"]
    assert np.allclose(np.linalg.norm(e["obstacle_positions"][m], axis=1),
                       np.linalg.norm(w["obstacle_positions"][m] - w["robot_position"], axis=1))
    assert np.all(e["obstacle_positions"][~m] == 0.0)


def test_normalized_action_maps_onto_the_limits():
    env = vomcts.Env(PAPER, action_format="normalized")
    assert env.action_space.dtype == np.float32 and np.all(env.action_space.low == -1)
    obs, _ = env.reset(seed=1)
    p = env.problem
    heading = float(obs["robot_heading"])
    _, _, _, _, info = env.step(np.array([1.0, 1.0], dtype=np.float32))
    # full speed, the largest turn of one step to the left: inside the window, nothing clamped
    assert info["executed"][0] == pytest.approx(p.robot_max_speed)
    turned = (info["executed"][1] - heading + np.pi) % (2 * np.pi) - np.pi
    assert turned == pytest.approx(p.robot_max_turn_rate * p.dt)
    assert info["requested"] is None and not info["warnings"]
    env.action_space.seed(0)
    for _ in range(50):  # random normalized actions are never clamped
        _, _, term, trunc, info = env.step(env.action_space.sample())
        assert info["requested"] is None, info
        if term or trunc:
            env.reset()


# --------------------------------------------------------------- pickling

def test_scenario_problem_observation_pickle_and_deepcopy():
    s = vomcts.Scenario.load(str(PAPER))
    env = vomcts.Env(s)
    obs, info = env.reset(seed=5)
    for x in (s, env.problem, obs, info):
        back = pickle.loads(pickle.dumps(x))
        assert type(back) is type(x)
        assert copy.deepcopy(x) is not None
    s2 = pickle.loads(pickle.dumps(s))
    assert s2.path == s.path and s2.seed == s.seed and s2.max_steps == s.max_steps
    p2 = pickle.loads(pickle.dumps(env.problem))
    assert p2.goal == env.problem.goal and np.array_equal(p2.walls, env.problem.walls)
    o2 = pickle.loads(pickle.dumps(obs))
    assert same_obs(o2, obs) and o2.step == 0 and o2.episode_seed == 5 and o2.problem.goal == env.problem.goal
    # a scenario from text pickles as its text
    text = vomcts.Scenario.from_yaml(PAPER.read_text(), name="mine.yaml", base_dir=str(ROOT / "scenarios"))
    assert pickle.loads(pickle.dumps(text)).path == "mine.yaml"


def test_step_info_pickles():
    env = vomcts.Env(PAPER)
    env.reset(seed=1)
    for _ in range(30):
        _, _, term, trunc, info = env.step((0.3, 0.2))
        pickle.dumps(info)
        if term or trunc:
            pickle.dumps(env.reset()[1])


@pytest.mark.parametrize("how", ["pickle", "deepcopy"])
def test_env_mid_episode_copies_and_continues_the_same_episode(how):
    env = vomcts.Env(PAPER, action_format="normalized")
    env.reset(seed=8)
    slow = np.array([-0.5, 0.0])  # speed 0 on paper.yaml ([-0.1, 0.3] m/s), turning: a long episode
    rng = np.random.default_rng(1)
    for _ in range(12):
        env.step(slow + [0.0, rng.uniform(-1, 1)])
    twin = pickle.loads(pickle.dumps(env)) if how == "pickle" else copy.deepcopy(env)
    for _ in range(12):
        a = slow + [0.5, rng.uniform(-1, 1)]
        o1, r1, t1, *_ = env.step(a)
        o2, r2, t2, *_ = twin.step(a)
        assert same_obs(o1, o2) and r1 == r2 and t1 == t2
        if t1:
            break
    assert twin.episode_hash == env.episode_hash and env.summary()["steps"] > 12
    assert twin.reset()[1]["episode_seed"] == env.reset()[1]["episode_seed"]  # np_random copied too


# ----------------------------------------------------------- registration

def test_registration_sets_the_step_limit_fps_and_vector_entry_point():
    ids = vomcts.register_gymnasium()
    assert "vomcts/Paper-v0" in ids
    spec = gym.spec("vomcts/Paper-v0")
    assert spec.max_episode_steps == vomcts.Scenario.load(str(PAPER)).max_steps
    assert spec.vector_entry_point == "vomcts:VectorEnv"
    env = gym.make("vomcts/Paper-v0", render_mode="rgb_array")
    assert env.metadata["render_fps"] == pytest.approx(1.0 / env.unwrapped.problem.dt)
    assert vomcts.Env("paper").scenario.path.endswith("scenarios/paper.yaml")  # found by name


# ------------------------------------------------- Gymnasium's own checks

@pytest.mark.parametrize("path", scenario_params())
def test_check_env_on_every_shipped_scenario(path, recwarn):
    from gymnasium.utils.env_checker import check_env
    check_env(vomcts.Env(path), skip_render_check=True)
    check_env(vomcts.Env(path, obs_format="flat", dtype=np.float32, action_format="normalized"),
              skip_render_check=True)
    # The warnings that remain are the ones docs/python.md explains.
    explained = ("For Box action spaces, we recommend using a symmetric and normalized space",
                 "A Box observation space maximum value is infinity")
    unexplained = [str(w.message) for w in recwarn if "gymnasium" in str(w.filename).lower()
                   and not any(e in str(w.message) for e in explained)]
    assert not unexplained, unexplained


def test_passive_checker_via_make():
    vomcts.register_gymnasium()
    env = gym.make("vomcts/Paper-v0")  # PassiveEnvChecker + OrderEnforcing + TimeLimit
    trace, _, _ = rollout(env, seed=4, steps=300)
    assert len(trace) > 300


def test_wrapper_chain():
    from gymnasium.wrappers import (FlattenObservation, NormalizeObservation, RecordEpisodeStatistics,
                                    RescaleAction, TimeLimit)

    def make():
        env = vomcts.Env(PAPER, action_format="normalized", dtype=np.float32)
        env = FlattenObservation(env)
        env = NormalizeObservation(env)
        env = TimeLimit(env, max_episode_steps=50)
        env = RecordEpisodeStatistics(env)
        return RescaleAction(env, min_action=np.float32(0.0), max_action=np.float32(1.0))

    runs = []
    for _ in range(2):
        env = make()
        trace, rewards, _ = rollout(env, seed=2, steps=400)
        runs.append((trace, rewards))
        assert all(np.all(np.isfinite(o)) for o in trace)
    assert all(same_obs(a, b) for a, b in zip(runs[0][0], runs[1][0])) and runs[0][1] == runs[1][1]


# ------------------------------------------------------------ vector envs

def vector_rollout(envs, steps, seed=0):
    envs.action_space.seed(seed)
    obs, info = envs.reset(seed=seed)
    trace, seeds = [obs], [info["episode_seed"].copy()]
    for _ in range(steps):
        obs, reward, term, trunc, info = envs.step(envs.action_space.sample())
        trace.append((obs, reward, term, trunc))
        seeds.append(info["episode_seed"].copy())
    return trace, np.array(seeds)


def same_trace(a, b):
    for x, y in zip(a, b):
        if isinstance(x, tuple):
            if not (same_obs(x[0], y[0]) and all(np.array_equal(p, q) for p, q in zip(x[1:], y[1:]))):
                return False
        elif not same_obs(x, y):
            return False
    return len(a) == len(b)


def env_fn():
    return vomcts.Env(str(PAPER), action_format="normalized")


def test_sync_vector_env_deterministic_and_distinct():
    runs = [vector_rollout(gym.vector.SyncVectorEnv([env_fn] * 3), 400) for _ in range(2)]
    assert same_trace(runs[0][0], runs[1][0])
    seeds = runs[0][1]
    episodes = {(i, int(s)) for row in seeds for i, s in enumerate(row)}
    assert len({s for _, s in episodes}) == len(episodes)  # no sub-env replays another's episode


@pytest.mark.parametrize("context", ["fork", "spawn"])
def test_async_vector_env(context):
    assert context in multiprocessing.get_all_start_methods()
    runs = []
    for _ in range(2):
        envs = gym.vector.AsyncVectorEnv([env_fn] * 2, context=context)
        try:
            runs.append(vector_rollout(envs, 150))
        finally:
            envs.close()
    assert same_trace(runs[0][0], runs[1][0])
    sync = vector_rollout(gym.vector.SyncVectorEnv([env_fn] * 2), 150)
    assert same_trace(runs[0][0], sync[0])


def test_native_vector_env_is_the_sync_vector_env():
    # The same seeds per sub-env as vomcts.Env (seed + i, then np_random draws) and next-step autoreset.
    native = vomcts.VectorEnv(str(PAPER), 3, threads=2, action_format="normalized")
    sync = gym.vector.SyncVectorEnv([env_fn] * 3)
    a, sa = vector_rollout(native, 400)
    b, sb = vector_rollout(sync, 400)
    assert np.array_equal(sa, sb) and len(set(sa.ravel().tolist())) > 3
    assert same_trace(a, b)


def test_native_vector_env_rl_options_are_the_env_options():
    options = dict(obs_format="flat", dtype=np.float32, obs_frame="egocentric", action_format="normalized")
    native = vomcts.VectorEnv(str(PAPER), 2, threads=2, **options)
    sync = gym.vector.SyncVectorEnv([lambda: vomcts.Env(str(PAPER), **options)] * 2)
    assert native.single_observation_space == sync.single_observation_space
    a, _ = vector_rollout(native, 150)
    b, _ = vector_rollout(sync, 150)
    assert a[0].dtype == np.float32 and same_trace(a, b)


def test_native_vector_env_same_whatever_the_thread_count():
    runs = [vector_rollout(vomcts.VectorEnv(str(PAPER), 5, threads=t), 300) for t in (1, 2, 3, 8)]
    assert all(same_trace(runs[0][0], r[0]) for r in runs[1:])  # 8 threads: more than sub-envs
    assert all(np.array_equal(runs[0][1], r[1]) for r in runs)


def test_native_vector_env_autoreset_and_episode_info():
    envs = vomcts.VectorEnv(str(PAPER), 2, max_steps=5, threads=2)
    envs.reset(seed=7)
    single = vomcts.Env(PAPER, max_steps=5)
    single.reset(seed=7)
    for t in range(5):
        obs, reward, term, trunc, info = envs.step(np.array([[0.3, 0.5], [0.0, 0.0]]))
        single.step((0.3, 0.5))
    assert trunc.all() and not term.any() and list(info["outcome"]) == ["timeout"] * 2
    assert info["episode_hash"][0] == single.episode_hash
    obs, reward, term, trunc, info = envs.step(np.zeros((2, 2)))  # the next step resets, action ignored
    assert not (term | trunc).any() and np.all(reward == 0) and np.all(info["step"] == 0)
    assert "outcome" not in info and info["episode_seed"][0] != 7


def test_make_vec_uses_the_native_vector_env():
    vomcts.register_gymnasium()
    envs = gym.make_vec("vomcts/Paper-v0", num_envs=4)
    assert isinstance(envs.unwrapped, vomcts.VectorEnv) and envs.num_envs == 4
    runs = [vector_rollout(gym.make_vec("vomcts/Paper-v0", num_envs=4), 200) for _ in range(2)]
    assert same_trace(runs[0][0], runs[1][0])
    async_envs = gym.make_vec("vomcts/Paper-v0", num_envs=2, vectorization_mode="async")
    try:
        vector_rollout(async_envs, 50)
    finally:
        async_envs.close()


def test_native_vector_env_bad_input():
    envs = vomcts.VectorEnv(str(PAPER), 2, threads=2)
    with pytest.raises(vomcts.Error, match="before reset"):
        envs.step(np.zeros((2, 2)))
    envs.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(2, 2\)"):
        envs.step(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="env 1 must be finite"):
        envs.step(np.array([[0.1, 0.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError, match="2 seeds expected"):
        envs.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match="seed must be an integer"):
        envs.reset(seed=vomcts.MAX_SEED)  # sub-env 1 would get MAX_SEED + 1
    with pytest.raises(vomcts.Error, match="num_envs must be at least 1"):
        vomcts.VectorEnv(str(PAPER), 0)
    with pytest.raises(TypeError, match="does not pickle"):
        pickle.dumps(envs)
    obs, *_ = envs.step(np.zeros((2, 2)))  # still usable after the refusals
    assert obs["robot_position"].shape == (2, 2)
