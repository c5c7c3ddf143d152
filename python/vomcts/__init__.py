"""vomcts: online motion planning among moving obstacles, from Python.

A thin layer over the C++ testbed: the world (Box2D contacts), the episode
loop, the planners, the record and its hash are the ones `vomcts run` uses,
so an episode driven from here has the CLI's hash bit for bit.
docs/python.md documents the API and the observation layout.
"""
import math
import os

from . import _core
from ._types import Error, Observation, ScenarioError

__version__ = _core.__version__

Scenario = _core.Scenario
Problem = _core.Problem
Planner = _core.Planner

try:  # Gymnasium is optional (Debian has no package): the same class stands alone without it.
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _spaces = None

__all__ = [
    "Env", "Scenario", "ScenarioError", "Error", "Observation", "Problem", "Planner",
    "make_planner", "planners", "write_gif", "run_episode", "sweep", "register_gymnasium", "Box", "Dict",
]


def planners():
    """Every registered planner: name, doc and declared parameters (name,
    type, default, range or choices, doc), as `vomcts planners` lists them."""
    return _core.planners()


def make_planner(name, **params):
    """A C++ planner from the registry with parameters set by name, e.g.
    ``make_planner("mcts_vo_tree", simulations=100)``. ``plan(obs)`` returns
    the command; ``last_stats`` holds the record's per-step statistics."""
    return _core.make_planner(name, **params)


def write_gif(frames, path, delay_cs=10):
    """Writes render() frames (H x W x 3 uint8) as a looping GIF (the
    renderer's encoder, as `vomcts run --gif`), atomically."""
    _core.write_gif(list(frames), os.fspath(path), int(delay_cs))


def load_plugins(paths):
    """Loads C++ planner plugins (docs/sdk.md), as `--plugin` does."""
    _core.load_plugins([os.fspath(p) for p in paths])


def run_episode(scenario, planner=None, *, seed=None, params=None, record=None, gif=None,
                max_steps=None, overlays="", obstacle_capacity=None, **param_values):
    """Runs one episode in the C++ loop and returns its summary (a dict with
    ``outcome``, ``steps``, ``hash``, ``metrics``, ...).

    ``planner`` is a registry name (parameters as ``params=`` or keywords;
    None: the scenario's planner, as `vomcts run` without --planner) or any
    object with ``plan(obs) -> (a, b)`` and optional ``reset(problem)``.
    ``record`` / ``gif``: paths written when the episode completes (both or
    neither; a planner that raises leaves no file)."""
    merged = dict(params or {})
    merged.update(param_values)
    return _core.run_episode(
        scenario if isinstance(scenario, Scenario) else os.fspath(scenario), planner, merged, seed,
        int(max_steps or 0), os.fspath(record) if record else "", os.fspath(gif) if gif else "",
        overlays, int(obstacle_capacity or 0))


from ._sweep import sweep  # noqa: E402  (needs _core loaded)


# ---------------------------------------------------------------- spaces

class Box:
    """A plain description of a box space (gymnasium.spaces.Box when
    gymnasium is installed): ``low``, ``high``, ``shape``, ``dtype``."""

    def __init__(self, low, high, shape, dtype):
        import numpy as np
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        import numpy as np
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        import numpy as np
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        if self.dtype.kind == "b":
            return self._rng.integers(0, 2, self.shape).astype(bool)
        if self.dtype.kind in "iu":
            return self._rng.integers(low, high, self.shape, endpoint=True).astype(self.dtype)
        return self._rng.uniform(low, high, self.shape).astype(self.dtype)

    def contains(self, x):
        import numpy as np
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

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


def _spaces_for(problem, capacity):
    import numpy as np
    box = _spaces.Box if _spaces else Box
    inf = np.inf
    lo, hi = problem.map_min, problem.map_max
    k = capacity
    obs = {
        "robot_position": box(np.array(lo), np.array(hi), (2,), np.float64),
        "robot_heading": box(-math.pi, math.pi, (), np.float64),
        "robot_speed": box(-inf, inf, (), np.float64),
        "robot_turn_rate": box(-inf, inf, (), np.float64),
        "goal": box(np.array(lo), np.array(hi), (2,), np.float64),
        "obstacle_positions": box(-inf, inf, (k, 2), np.float64),
        "obstacle_radii": box(0.0, inf, (k,), np.float64),
        "obstacle_max_speeds": box(0.0, inf, (k,), np.float64),
        "obstacle_ids": box(-1, np.iinfo(np.int64).max, (k,), np.int64),
        "obstacle_mask": box(0, 1, (k,), np.bool_) if not _spaces else _spaces.MultiBinary(k),
        "step": box(0, np.iinfo(np.int64).max, (), np.int64),
        "episode_seed": box(0, np.iinfo(np.uint64).max, (), np.uint64),
    }
    model = problem.kinematics
    if model == "heading_jump":
        a_lo, a_hi = [problem.robot_min_speed, -math.pi], [problem.robot_max_speed, math.pi]
    elif model == "unicycle":
        a_lo = [problem.robot_min_speed, -problem.robot_max_turn_rate]
        a_hi = [problem.robot_max_speed, problem.robot_max_turn_rate]
    else:
        a_lo, a_hi = [-problem.max_wheel_speed] * 2, [problem.max_wheel_speed] * 2
    action = box(np.array(a_lo), np.array(a_hi), (2,), np.float64)
    return (_spaces.Dict(obs) if _spaces else Dict(obs)), action


# ------------------------------------------------------------------- Env

_EnvBase = _gym.Env if _gym else object


class Env(_EnvBase):
    """A Gymnasium environment over the C++ episode loop.

    ``scenario``: a path or a vomcts.Scenario. ``reset(seed=s)`` starts the
    episode `vomcts run --seed s` runs (seed None: the scenario's seed first,
    then the previous seed + 1). ``step(action)`` takes the scenario's
    command (heading_jump: (speed, heading); unicycle: (v, omega);
    diff_drive: (left, right) wheel speeds); the world applies the limits as
    for the CLI. ``terminated`` on goal, collision, out of bounds or a
    refused command; ``truncated`` at the step limit.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario, *, render_mode=None, max_steps=None, obstacle_capacity=None,
                 render_size=(640, 640), overlays=""):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if not isinstance(scenario, Scenario):
            scenario = Scenario.load(os.fspath(scenario))
        self.scenario = scenario
        self.render_mode = render_mode
        self._max_steps = int(max_steps or 0)
        self._render_size = tuple(render_size)
        self._overlays = overlays
        self._core = _core.EnvCore(scenario, int(obstacle_capacity or 0))
        self._seed = None
        # The spaces need the static problem: it is that of the scenario's seed.
        self._core.reset(scenario.seed, 1)
        self.observation_space, self.action_space = _spaces_for(self._core.problem, self._core.capacity)
        self._started = False

    @property
    def problem(self):
        """The static problem (map, walls, goal, dt, robot radius and limits)."""
        return self._core.problem

    @property
    def obstacle_capacity(self):
        """K, the padded length of the obstacle arrays."""
        return self._core.capacity

    def reset(self, *, seed=None, options=None):
        if _gym:
            super().reset(seed=seed)
        max_steps = self._max_steps
        if options:
            unknown = set(options) - {"max_steps"}
            if unknown:
                raise ValueError(f"reset(options=...): unknown option(s) {sorted(unknown)}; known: ['max_steps']")
            max_steps = int(options.get("max_steps", max_steps))
        if seed is None:
            seed = self.scenario.seed if self._seed is None else self._seed + 1
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
        self._seed = seed
        self._started = True
        return self._core.reset(seed, max_steps)

    def step(self, action):
        if not self._started:
            raise Error("step() before reset()")
        return self._core.step(action)

    def render(self):
        """The current state as an H x W x 3 uint8 array (the OSMesa renderer,
        the same scene and overlays as `vomcts run --gif`)."""
        if self.render_mode != "rgb_array":
            return None
        w, h = self._render_size
        return self._core.render(w, h, self._overlays)

    def close(self):
        pass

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


def _scenario_dir():
    env = os.environ.get("VOMCTS_SCENARIOS")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for start in (here, os.getcwd()):
        d = start
        while True:
            candidate = os.path.join(d, "scenarios")
            if os.path.isfile(os.path.join(candidate, "paper.yaml")):
                return candidate
            parent = os.path.dirname(d)
            if parent == d:
                break
            d = parent
    return None


def register_gymnasium():
    """Registers every shipped scenario as ``vomcts/<Name>-v0`` (paper.yaml ->
    vomcts/Paper-v0) for ``gymnasium.make``. Needs gymnasium; the scenarios
    folder is found upward from the package or the working directory, or
    named by VOMCTS_SCENARIOS. Returns the ids registered."""
    if _gym is None:
        raise ImportError("register_gymnasium() needs the gymnasium package (not in Debian bookworm)")
    folder = _scenario_dir()
    if folder is None:
        raise Error("register_gymnasium(): no scenarios/ folder found; set VOMCTS_SCENARIOS")
    ids = []
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".yaml"):
            continue
        env_id = "vomcts/" + "".join(p.capitalize() for p in name[:-5].split("_")) + "-v0"
        if env_id not in _gym.registry:
            _gym.register(id=env_id, entry_point="vomcts:Env",
                          kwargs={"scenario": os.path.join(folder, name)})
        ids.append(env_id)
    return ids
