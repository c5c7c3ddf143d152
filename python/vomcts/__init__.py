"""vomcts: online motion planning among moving obstacles, from Python.

A thin layer over the C++ testbed: the world (Box2D contacts), the episode
loop, the planners, the record and its hash are the ones `vomcts run` uses,
so an episode driven from here has the CLI's hash bit for bit.
docs/python.md documents the API and the observation layout.
"""
import os

import numpy as np

from . import _core
from ._types import Error, Observation, ScenarioError

__version__ = _core.__version__

Scenario = _core.Scenario
Problem = _core.Problem

__all__ = [
    "Env", "VectorEnv", "Scenario", "ScenarioError", "Error", "Observation", "Problem", "Planner",
    "make_planner", "planners", "write_gif", "run_episode", "sweep", "register_gymnasium", "Box", "Dict",
    "find_scenario", "MAX_SEED", "SweepError",
]


def planners():
    """Every registered planner: name, doc and declared parameters (name,
    type, default, range or choices, doc), as `vomcts planners` lists them."""
    return _core.planners()


class Planner:
    """A C++ planner from the registry (vomcts.make_planner). ``plan(obs,
    info)`` plans for an Env's observation with the stream the CLI's loop
    gives that step; the step and episode seed come from ``info`` (the
    reset's or the last step's) or from the attributes a vomcts.Observation
    carries (``obs.step``, ``obs.episode_seed``). ``problem``: the Env's
    (needed when ``obs`` is a plain dict, e.g. after a wrapper)."""

    def __init__(self, core):
        self._core = core

    def plan(self, obs, info=None, problem=None):
        if info is not None and "step" in info and "episode_seed" in info:
            step, seed = info["step"], info["episode_seed"]
            if problem is None:
                problem = info.get("problem")
        else:
            step, seed = getattr(obs, "step", None), getattr(obs, "episode_seed", None)
            if step is None or seed is None:
                raise Error("plan(obs): the observation carries no step / episode seed (a plain dict): "
                            "pass plan(obs, info) with the info of the Env's reset() or step()")
        if problem is None:
            problem = getattr(obs, "problem", None)
        if problem is None:
            raise Error("plan(obs): no problem: pass plan(obs, info, problem=env.problem)")
        entries = dict(obs)
        entries["step"] = np.int64(step)
        entries["episode_seed"] = np.uint64(seed)
        return self._core.plan(entries, problem)

    def reset(self):
        self._core.reset()

    name = property(lambda self: self._core.name)
    params = property(lambda self: self._core.params)
    last_stats = property(lambda self: self._core.last_stats, doc="the record's per-step statistics")
    last_warnings = property(lambda self: self._core.last_warnings)
    last_planning_time = property(lambda self: self._core.last_planning_time, doc="s")

    def __repr__(self):
        return f"<vomcts.Planner {self.name}>"


def make_planner(name, **params):
    """A C++ planner from the registry with parameters set by name, e.g.
    ``make_planner("mcts_vo_tree", simulations=100)``. ``plan(obs, info)``
    returns the command; ``last_stats`` holds the record's per-step
    statistics."""
    return Planner(_core.make_planner(name, **params))


def write_gif(frames, path, delay_cs=10):
    """Writes render() frames (H x W x 3 uint8) as a looping GIF (the
    renderer's encoder, as `vomcts run --gif`), atomically."""
    _core.write_gif(list(frames), os.fspath(path), int(delay_cs))


def load_plugins(paths):
    """Loads C++ planner plugins (docs/sdk.md), as `--plugin` does."""
    _core.load_plugins([os.fspath(p) for p in paths])


class _CallablePlanner:
    """A plain callable obs -> (a, b) as a planner object (run_episode)."""

    def __init__(self, fn):
        self.plan = fn
        self.name = getattr(fn, "__name__", type(fn).__name__)


def run_episode(scenario, planner=None, *, seed=None, params=None, record=None, gif=None,
                max_steps=None, overlays="", obstacle_capacity=None, **param_values):
    """Runs one episode in the C++ loop and returns its summary (a dict with
    ``outcome``, ``steps``, ``hash``, ``metrics``, ...).

    ``planner`` is a registry name (parameters as ``params=`` or keywords,
    not the same one in both; None: the scenario's planner, as `vomcts run`
    without --planner), any object with ``plan(obs) -> (a, b)`` and optional
    ``reset(problem)``, or a plain callable ``obs -> (a, b)``. ``seed``: an
    integer in [0, MAX_SEED] (None: the scenario's). ``record`` / ``gif``:
    paths written when the episode completes (both or neither; a planner
    that raises leaves no file)."""
    from ._env import check_seed
    both = sorted(set(params or {}) & set(param_values))
    if both:
        raise ValueError(f"run_episode: {both} given both in params= and as keyword arguments")
    merged = dict(params or {})
    merged.update(param_values)
    if seed is not None:
        seed = check_seed(seed)
    if planner is not None and not isinstance(planner, str) and not hasattr(planner, "plan") and callable(planner):
        planner = _CallablePlanner(planner)
    return _core.run_episode(
        scenario if isinstance(scenario, Scenario) else find_scenario(scenario), planner, merged, seed,
        int(max_steps or 0), os.fspath(record) if record else "", os.fspath(gif) if gif else "",
        overlays, int(obstacle_capacity or 0))


from ._sweep import SweepError, sweep  # noqa: E402  (needs _core loaded)


from ._env import MAX_SEED, Box, Dict, Env  # noqa: E402
from ._env import _gym  # noqa: E402
from ._vector import VectorEnv  # noqa: E402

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


def find_scenario(name):
    """A scenario's path: `name` itself when it is a file, else a shipped
    scenario by name ("paper" or "paper.yaml" -> scenarios/paper.yaml)."""
    path = os.fspath(name)
    if os.path.exists(path) or os.sep in path:
        return path
    folder = _scenario_dir()
    candidate = os.path.join(folder, path if path.endswith(".yaml") else path + ".yaml") if folder else None
    if candidate and os.path.isfile(candidate):
        return candidate
    return path  # Scenario.load names the missing file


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
            path = os.path.join(folder, name)
            try:
                max_steps = Scenario.load(path).max_steps
            except ScenarioError:  # its data files are missing here: registered, fails at make()
                max_steps = None
            _gym.register(id=env_id, entry_point="vomcts:Env", vector_entry_point="vomcts:VectorEnv",
                          max_episode_steps=max_steps, kwargs={"scenario": path})
        ids.append(env_id)
    return ids
