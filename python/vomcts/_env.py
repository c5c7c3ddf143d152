"""vomcts.Env and its spaces: the Gymnasium face of one C++ Episode
(docs/python.md, "Env"). Every world decision is the C++ loop's; this file
picks episode seeds (Gymnasium's convention), shapes observations and
actions, and pickles."""
import math
import os

import numpy as np

from . import _core
from ._types import Error

try:  # Gymnasium is optional (Debian has no package): the same class stands alone without it.
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _spaces = None

Scenario = _core.Scenario

#: The largest episode seed, as `vomcts run --seed` takes it.
MAX_SEED = _core.MAX_SEED
#: The obstacle ids' stated range (ObstacleView::id is a C++ int); -1 marks padding.
MAX_OBSTACLE_ID = 2**31 - 1
#: How the next episode seed is chosen by reset() without a seed.
SEED_SEQUENCES = ("random", "consecutive")
OBS_FORMATS = ("dict", "flat")
#: The frame of goal and obstacle positions: the map's, or the robot's (x ahead, y to its left).
OBS_FRAMES = ("world", "egocentric")
ACTION_FORMATS = ("native", "normalized")
#: The dict observation's float entries, in the flat layout's order of the robot part.
_ROBOT_KEYS = ("robot_position", "robot_heading", "robot_speed", "robot_turn_rate", "goal")
#: Every entry of the dict observation, in its order.
_OBS_ARRAY_KEYS = _ROBOT_KEYS + ("obstacle_positions", "obstacle_radii", "obstacle_max_speeds", "obstacle_ids",
                                 "obstacle_mask")
#: Per obstacle slot in the flat layout: x, y, radius, max speed, present (1.0) or padding (0.0).
FLAT_ROBOT_SIZE = 7
FLAT_SLOT_SIZE = 5


# ---------------------------------------------------------------- spaces

class Box:
    """A plain description of a box space (gymnasium.spaces.Box when
    gymnasium is installed): ``low``, ``high``, ``shape``, ``dtype``."""

    def __init__(self, low, high, shape, dtype):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        if self.dtype.kind == "b":
            return self._rng.integers(0, 2, self.shape).astype(bool)
        if self.dtype.kind in "iu":
            return self._rng.integers(self.low, self.high, self.shape, endpoint=True).astype(self.dtype)
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, low + 1.0)
        return self._rng.uniform(low, high, self.shape).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low) and np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Dict:
    """A plain description of a dict space (gymnasium.spaces.Dict when
    gymnasium is installed): ``spaces`` maps each key to its Box."""

    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def seed(self, seed=None):
        for i, s in enumerate(self.spaces.values()):
            s.seed(None if seed is None else seed + i)

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return isinstance(x, dict) and set(x) == set(self.spaces) and all(
            s.contains(x[k]) for k, s in self.spaces.items())

    __contains__ = contains

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {s!r}" for k, s in self.spaces.items()) + ")"


def _box(low, high, shape, dtype):
    if np.dtype(dtype).kind == "f":  # bounds in the space's dtype (rounding is monotone: obs stay inside)
        low = np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
        high = np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
    return (_spaces.Box if _spaces else Box)(low, high, shape, dtype)


def _limits(problem):
    """(speed range, turn rate bound) of what the world executes (rad/s)."""
    model = problem.kinematics
    if model == "diff_drive":
        w = problem.max_wheel_speed
        return (-w, w), 2.0 * w / problem.wheel_base
    return (problem.robot_min_speed, problem.robot_max_speed), problem.robot_max_turn_rate


def position_bounds(problem, margin=0.0):
    """(low, high) of positions in an observation, m: the map widened by
    `margin` on every side, and holding (0, 0), where padding puts absent
    obstacles (inside every shipped map)."""
    lo = np.minimum(np.asarray(problem.map_min, dtype=np.float64) - margin, 0.0)
    hi = np.maximum(np.asarray(problem.map_max, dtype=np.float64) + margin, 0.0)
    return lo, hi


def dict_observation_space(problem, capacity, dtype=np.float64, frame="world"):
    """The Dict space of the dict observation (docs/python.md has the
    table); finite bounds wherever the problem states them."""
    k = capacity
    lo, hi = position_bounds(problem)
    (v_lo, v_hi), w = _limits(problem)
    # The step that ends an episode out of bounds leaves the robot at most one step's travel past the border.
    r_lo, r_hi = position_bounds(problem, max(abs(v_lo), abs(v_hi)) * problem.dt)
    inf = np.inf
    spaces = {
        "robot_position": _box(r_lo, r_hi, (2,), dtype),
        "robot_heading": _box(-math.pi, math.pi, (), dtype),
        "robot_speed": _box(min(v_lo, 0.0), max(v_hi, 0.0), (), dtype),
        "robot_turn_rate": _box(-w, w, (), dtype),
        "goal": _box(lo, hi, (2,), dtype),
        "obstacle_positions": _box(np.broadcast_to(lo, (k, 2)), np.broadcast_to(hi, (k, 2)), (k, 2), dtype),
        "obstacle_radii": _box(0.0, inf, (k,), dtype),
        "obstacle_max_speeds": _box(0.0, inf, (k,), dtype),
        "obstacle_ids": _box(-1, MAX_OBSTACLE_ID, (k,), np.int64),
        "obstacle_mask": _box(0, 1, (k,), np.bool_),
    }
    if frame == "egocentric":  # relative to the robot: within the widened map's diagonal
        reach = float(np.hypot(*(r_hi - r_lo)))
        spaces["goal"] = _box(-reach, reach, (2,), dtype)
        spaces["obstacle_positions"] = _box(-reach, reach, (k, 2), dtype)
    return (_spaces.Dict if _spaces else Dict)(spaces)


def to_egocentric(obs):
    """`obs` (a dict observation, or a batch with a leading axis) with goal
    and obstacle positions in the robot's frame: x ahead, y to its left, m.
    Padding stays (0, 0)."""
    p = np.asarray(obs["robot_position"], dtype=np.float64)
    h = np.asarray(obs["robot_heading"], dtype=np.float64)
    c, s = np.cos(h)[..., None], np.sin(h)[..., None]

    def rotate(d):
        return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)

    out = dict(obs) if not hasattr(obs, "problem") else obs
    out["goal"] = rotate((np.asarray(obs["goal"]) - p)[..., None, :])[..., 0, :]
    rel = np.asarray(obs["obstacle_positions"]) - p[..., None, :]
    ego = np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]], axis=-1)
    out["obstacle_positions"] = np.where(np.asarray(obs["obstacle_mask"])[..., None], ego, 0.0)
    return out


def flat_bounds(dict_space, capacity):
    """(low, high) of the flat layout, from the dict space's bounds."""
    def part(key):
        return dict_space[key].low.astype(np.float64).ravel(), dict_space[key].high.astype(np.float64).ravel()

    robot = [part(key) for key in _ROBOT_KEYS]
    k = capacity
    slot_lo = np.column_stack([dict_space["obstacle_positions"].low.astype(np.float64),
                               np.zeros(k), np.zeros(k), np.zeros(k)])
    slot_hi = np.column_stack([dict_space["obstacle_positions"].high.astype(np.float64),
                               np.full(k, np.inf), np.full(k, np.inf), np.ones(k)])
    low = np.concatenate([r[0] for r in robot] + [slot_lo.ravel()])
    high = np.concatenate([r[1] for r in robot] + [slot_hi.ravel()])
    return low, high


def flatten_observation(obs, dtype):
    """The flat layout of a dict observation (or a batch of them, leading
    axis kept): robot x, y, heading, speed, turn rate, goal x, y, then per
    obstacle slot x, y, radius, max speed, mask (1.0 present, 0.0 padding)."""
    pos = np.asarray(obs["robot_position"])
    batch = pos.shape[:-1]
    robot = [pos, np.asarray(obs["robot_heading"])[..., None], np.asarray(obs["robot_speed"])[..., None],
             np.asarray(obs["robot_turn_rate"])[..., None], np.asarray(obs["goal"])]
    slots = np.concatenate([np.asarray(obs["obstacle_positions"]),
                            np.asarray(obs["obstacle_radii"])[..., None],
                            np.asarray(obs["obstacle_max_speeds"])[..., None],
                            np.asarray(obs["obstacle_mask"])[..., None]], axis=-1)
    return np.concatenate(robot + [slots.reshape(batch + (-1,))], axis=-1).astype(dtype, copy=False)


def shape_observation(obs, frame, obs_format, dtype):
    """The observation the options ask for, from the C++ dict (float64,
    world frame); a batch keeps its leading axis."""
    if frame == "egocentric":
        obs = to_egocentric(obs)
    if obs_format == "flat":
        return flatten_observation(obs, dtype)
    if dtype != np.float64:
        for key in _ROBOT_KEYS + ("obstacle_positions", "obstacle_radii", "obstacle_max_speeds"):
            obs[key] = np.asarray(obs[key]).astype(dtype)
    return obs


def native_action_space(problem):
    """The command space in the scenario's own semantics: heading_jump
    (speed, absolute heading), unicycle (v, omega), diff_drive (left, right)."""
    model = problem.kinematics
    if model == "heading_jump":
        lo, hi = [problem.robot_min_speed, -math.pi], [problem.robot_max_speed, math.pi]
    elif model == "unicycle":
        lo = [problem.robot_min_speed, -problem.robot_max_turn_rate]
        hi = [problem.robot_max_speed, problem.robot_max_turn_rate]
    else:
        lo, hi = [-problem.max_wheel_speed] * 2, [problem.max_wheel_speed] * 2
    return _box(np.array(lo), np.array(hi), (2,), np.float64)


def denormalize_action(problem, action, heading):
    """A normalized action in [-1, 1]^2 (clipped there) as the native command
    (a batch: leading axis kept). heading_jump: (speed over [min, max],
    a turn within the step's window: heading + a1 * max_turn_rate * dt);
    unicycle: (v over [min, max], omega = a1 * max_turn_rate); diff_drive:
    each wheel = a * max_wheel_speed. `heading` is the robot's, rad."""
    a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
    model = problem.kinematics
    if model == "diff_drive":
        return a * problem.max_wheel_speed
    v_lo, v_hi = problem.robot_min_speed, problem.robot_max_speed
    speed = v_lo + (a[..., 0] + 1.0) * 0.5 * (v_hi - v_lo)
    if model == "heading_jump":
        second = heading + a[..., 1] * problem.robot_max_turn_rate * problem.dt
        second = (second + math.pi) % (2.0 * math.pi) - math.pi
    else:
        second = a[..., 1] * problem.robot_max_turn_rate
    return np.stack([speed, second], axis=-1)


def check_choice(what, value, choices):
    if value not in choices:
        raise ValueError(f"{what} must be one of {list(choices)}, got {value!r}")


def check_seed(seed):
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= int(seed) <= MAX_SEED:
        raise ValueError(f"seed must be an integer in [0, {MAX_SEED}] (as vomcts run --seed takes), got {seed!r}")
    return int(seed)


def draw_seed(rng):
    """The next episode seed drawn from a NumPy Generator (reset() without a
    seed, seed_sequence="random")."""
    return int(rng.integers(0, MAX_SEED, endpoint=True))


def load_scenario(scenario):
    if isinstance(scenario, Scenario):
        return scenario
    from . import find_scenario
    return Scenario.load(find_scenario(scenario))


# ------------------------------------------------------------------- Env

_EnvBase = _gym.Env if _gym else object


class Env(_EnvBase):
    """A Gymnasium environment over the C++ episode loop (docs/python.md).

    ``scenario``: a path, a shipped scenario's name ("paper") or a
    vomcts.Scenario. ``reset(seed=s)`` seeds ``np_random`` and starts the
    episode `vomcts run --seed s` runs; ``reset()`` then draws the next
    episode seed from ``np_random`` (a first unseeded reset: from entropy);
    ``seed_sequence="consecutive"``: the scenario's seed first, then the
    previous + 1. ``info["episode_seed"]`` is the CLI seed of the episode.
    ``step(action)`` takes the scenario's command (heading_jump: (speed,
    heading); unicycle: (v, omega); diff_drive: (left, right) wheel speeds),
    or with ``action_format="normalized"`` a float32 action in [-1, 1]^2;
    the world applies the limits as for the CLI. ``terminated`` on goal,
    collision, out of bounds or a refused command; ``truncated`` at the step
    limit. ``obs_format="flat"``: one Box of the layout flatten_observation
    documents; ``dtype``: the float dtype of the observation.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(self, scenario, *, render_mode=None, max_steps=None, obstacle_capacity=None,
                 render_size=(640, 640), overlays="", render_header=True, seed_sequence="random",
                 obs_format="dict", dtype=np.float64, action_format="native", obs_frame="world",
                 max_episode_steps=None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        check_choice("seed_sequence", seed_sequence, SEED_SEQUENCES)
        check_choice("obs_format", obs_format, OBS_FORMATS)
        check_choice("action_format", action_format, ACTION_FORMATS)
        check_choice("obs_frame", obs_frame, OBS_FRAMES)
        dtype = np.dtype(dtype)
        if dtype not in (np.float32, np.float64):
            raise ValueError(f"dtype must be float32 or float64, got {dtype}")
        if max_steps is not None and max_episode_steps is not None and int(max_steps) != int(max_episode_steps):
            raise ValueError(f"max_steps={max_steps} and max_episode_steps={max_episode_steps} disagree")
        scenario = load_scenario(scenario)
        self.scenario = scenario
        self.render_mode = render_mode
        # gymnasium.make_vec passes the registered limit as max_episode_steps.
        self._max_steps = int(max_steps or max_episode_steps or 0)
        self._render_size = tuple(render_size)
        self._overlays = overlays
        self._render_header = bool(render_header)
        self._seed_sequence = seed_sequence
        self._obs_format = obs_format
        self._dtype = dtype
        self._action_format = action_format
        self._obs_frame = obs_frame
        self._settings = dict(render_mode=render_mode, max_steps=self._max_steps or None,
                              obstacle_capacity=obstacle_capacity, render_size=self._render_size,
                              overlays=overlays, render_header=self._render_header, seed_sequence=seed_sequence,
                              obs_format=obs_format, dtype=dtype.name, action_format=action_format,
                              obs_frame=obs_frame)
        self._core = _core.EnvCore(scenario, int(obstacle_capacity or 0))
        # The spaces need the static problem: it is that of the scenario's seed.
        self._core.reset(scenario.seed, 1)
        problem = self._core.problem
        self._dict_space = dict_observation_space(problem, self._core.capacity, dtype, obs_frame)
        if obs_format == "flat":
            low, high = flat_bounds(self._dict_space, self._core.capacity)
            self.observation_space = _box(low, high, low.shape, dtype)
        else:
            self.observation_space = self._dict_space
        if action_format == "normalized":
            self.action_space = _box(-1.0, 1.0, (2,), np.float32)
        else:
            self.action_space = native_action_space(problem)
        self.metadata = dict(type(self).metadata, render_fps=1.0 / problem.dt)
        self._heading = 0.0
        self._started = False
        if not _gym:
            self._np_random = None

    # -------------------------------------------------------------- seeding

    if not _gym:  # the same np_random contract as gymnasium.Env
        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random = np.random.default_rng()
            return self._np_random

        @np_random.setter
        def np_random(self, value):
            self._np_random = value

    @property
    def problem(self):
        """The static problem (map, walls, goal, dt, robot radius and limits)."""
        return self._core.problem

    @property
    def obstacle_capacity(self):
        """K, the padded length of the obstacle arrays."""
        return self._core.capacity

    def _next_seed(self):
        if self._seed_sequence == "consecutive":
            return self.scenario.seed if not self._started else self._core.seed + 1
        return draw_seed(self.np_random)

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            seed = check_seed(seed)
        if _gym:
            super().reset(seed=seed)
        elif seed is not None:
            self._np_random = np.random.default_rng(seed)
        max_steps = self._max_steps
        if options:
            unknown = set(options) - {"max_steps"}
            if unknown:
                raise ValueError(f"reset(options=...): unknown option(s) {sorted(unknown)}; known: ['max_steps']")
            max_steps = int(options.get("max_steps", max_steps))
        episode_seed = seed if seed is not None else self._next_seed()
        self._started = True
        obs, info = self._core.reset(episode_seed, max_steps)
        return self._shape(obs), info

    def step(self, action):
        if not self._started:
            raise Error("step() before reset()")
        if self._action_format == "normalized":
            action = denormalize_action(self._core.problem, action, self._heading)
        obs, reward, terminated, truncated, info = self._core.step(action)
        return self._shape(obs), reward, terminated, truncated, info

    def _shape(self, obs):
        self._heading = float(obs["robot_heading"])
        return shape_observation(obs, self._obs_frame, self._obs_format, self._dtype)

    # ------------------------------------------------------------ rendering

    def render(self, header=None):
        """The current state as an H x W x 3 uint8 array (the OSMesa renderer,
        the same scene and overlays as `vomcts run --gif`); render_size is
        (W, H), from 64 px. ``header=False`` (or ``render_header=False``):
        no text header, the map fills the frame (a header needs 84 px)."""
        if self.render_mode != "rgb_array":
            return None
        w, h = self._render_size
        return self._core.render(w, h, self._overlays, self._render_header if header is None else bool(header))

    def close(self):
        pass

    # -------------------------------------------------------------- records

    def record(self):
        """The episode record so far: the dict `vomcts run --out` writes."""
        return self._core.record()

    def save_record(self, path):
        """Writes the record as JSON, atomically (temporary file, rename)."""
        self._core.save_record(os.fspath(path))

    @property
    def episode_hash(self):
        """The record's hash (16 hex digits), as `vomcts run` prints it."""
        return self._core.episode_hash()

    def summary(self):
        return self._core.summary()

    # ------------------------------------------------------------- pickling

    def __getstate__(self):
        """The scenario, the settings, the np_random state and, mid-episode,
        (episode seed, step limit, the commands given): unpickling replays
        them, so the copy continues the same episode bit for bit."""
        rng = self.__dict__.get("_np_random")
        episode = None
        if self._started:
            episode = (self._core.seed, self._core.max_steps, self._core.commands())
        return {"scenario": self.scenario, "settings": self._settings,
                "np_random": None if rng is None else rng.bit_generator.state, "episode": episode,
                "spec": getattr(self, "spec", None)}

    def __setstate__(self, state):
        settings = dict(state["settings"])
        self.__init__(state["scenario"], **settings)
        if state.get("spec") is not None:
            self.spec = state["spec"]
        if state["np_random"] is not None:
            rng = np.random.Generator(np.random.PCG64())
            rng.bit_generator.state = state["np_random"]
            self.np_random = rng
        if state["episode"] is not None:
            seed, max_steps, commands = state["episode"]
            obs, _ = self._core.reset(seed, max_steps)
            for command in commands:
                obs = self._core.step(command)[0]
            self._heading = float(obs["robot_heading"])
            self._started = True
