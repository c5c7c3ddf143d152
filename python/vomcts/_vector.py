"""vomcts.VectorEnv: N episodes of one scenario stepped by a C++ thread pool
(vomcts._core.VectorCore) behind Gymnasium's vector API (docs/python.md,
"VectorEnv"). The seed policy is vomcts.Env's, per sub-env, so a VectorEnv
runs the episodes a SyncVectorEnv of vomcts.Env with the same seeds runs."""
import os

import numpy as np

from . import _core
from ._env import (_OBS_ARRAY_KEYS, Env, _gym, check_seed, denormalize_action, draw_seed, load_scenario,
                   shape_observation)

#: The names of the outcome codes VectorCore writes (sim/record.hpp's Outcome order).
OUTCOMES = ("success", "collision", "out_of_bounds", "timeout", "invalid_action")

if _gym:
    from gymnasium.vector import AutoresetMode as _AutoresetMode
    from gymnasium.vector.utils import batch_space as _batch_space
    _VectorBase = _gym.vector.VectorEnv
else:  # pragma: no cover - depends on the machine
    _AutoresetMode = None
    _VectorBase = object


class VectorEnv(_VectorBase):
    """``num_envs`` episodes of ``scenario`` stepped together in C++ threads
    (``threads``: None = min(num_envs, os.cpu_count())), with Gymnasium 1.x
    next-step autoreset: the step after an episode ends starts the next one
    (its action ignored, reward 0). Observations are batched arrays (leading
    axis num_envs) written in place by the C++ threads; ``copy=False``
    returns those buffers themselves (overwritten by the next call).

    ``reset(seed=s)`` starts sub-env i on episode seed s + i (a list: one
    seed each) and seeds its own generator with it; later episodes draw
    their seeds from it, as vomcts.Env does, so sub-env i runs what
    ``Env(...).reset(seed=s + i)`` and its next resets run. The other
    options are vomcts.Env's. ``info``: ``episode_seed`` and ``step`` of
    every sub-env, and where an episode ended at this step its ``outcome``
    and ``episode_hash`` (each with Gymnasium's ``_key`` mask)."""

    metadata = {"render_modes": [], "autoreset_mode": _AutoresetMode.NEXT_STEP if _AutoresetMode else "next_step"}

    def __init__(self, scenario, num_envs=1, *, threads=None, max_steps=None, max_episode_steps=None,
                 obstacle_capacity=None, seed_sequence="random", obs_format="dict", dtype=np.float64,
                 action_format="native", obs_frame="world", copy=True, render_mode=None):
        if render_mode is not None:
            raise ValueError(f"VectorEnv draws nothing: render_mode must be None, got {render_mode!r}")
        num_envs = int(num_envs)
        if num_envs < 1:
            raise _core_error(f"VectorEnv: num_envs must be at least 1, got {num_envs}")
        if threads is None:
            threads = min(num_envs, os.cpu_count() or 1)
        if int(threads) < 1:
            raise _core_error(f"VectorEnv: threads must be at least 1, got {threads}")
        scenario = load_scenario(scenario)
        # One Env gives the spaces and the settings' checks (the same code as a single env).
        template = Env(scenario, max_steps=max_steps, max_episode_steps=max_episode_steps,
                       obstacle_capacity=obstacle_capacity, seed_sequence=seed_sequence, obs_format=obs_format,
                       dtype=dtype, action_format=action_format, obs_frame=obs_frame)
        self.scenario = scenario
        self.problem = template.problem
        self.num_envs = num_envs
        self.render_mode = None
        self.single_observation_space = template.observation_space
        self.single_action_space = template.action_space
        if _gym:
            self.observation_space = _batch_space(self.single_observation_space, num_envs)
            self.action_space = _batch_space(self.single_action_space, num_envs)
        self.metadata = dict(type(self).metadata, render_fps=template.metadata["render_fps"])
        self._seed_sequence = seed_sequence
        self._obs_format = obs_format
        self._dtype = np.dtype(dtype)
        self._action_format = action_format
        self._obs_frame = obs_frame
        self._copy = bool(copy)
        self._core = _core.VectorCore(scenario, num_envs, template.obstacle_capacity, int(threads),
                                      template._max_steps)
        self._arrays = self._core.arrays
        self._rngs = [None] * num_envs
        self._next_seeds = np.zeros(num_envs, dtype=np.uint64)
        self._started = False

    @property
    def threads(self):
        return self._core.threads

    @property
    def obstacle_capacity(self):
        return self._core.capacity

    def _rng(self, i):
        if self._rngs[i] is None:
            self._rngs[i] = np.random.default_rng()  # from entropy, as an unseeded gymnasium.Env
        return self._rngs[i]

    def _draw_next(self, i):
        if self._seed_sequence == "consecutive":
            self._next_seeds[i] = int(self._arrays["episode_seed"][i]) + 1
        else:
            self._next_seeds[i] = draw_seed(self._rng(i))

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError(f"VectorEnv.reset(options=...): no options (the step limit is max_steps=), "
                             f"got {sorted(options)}")
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (list, tuple, np.ndarray)):
            if len(seed) != self.num_envs:
                raise ValueError(f"reset(seed=[...]): {self.num_envs} seeds expected, got {len(seed)}")
            seeds = [None if s is None else check_seed(s) for s in seed]
        else:
            base = check_seed(seed)
            seeds = [check_seed(base + i) for i in range(self.num_envs)]
        if _gym:
            super().reset(seed=None if seed is None else seeds[0])
        episode_seeds = np.zeros(self.num_envs, dtype=np.uint64)
        for i, s in enumerate(seeds):
            if s is not None:
                self._rngs[i] = np.random.default_rng(s)
                episode_seeds[i] = s
            elif self._seed_sequence == "consecutive" and not self._started:
                episode_seeds[i] = self.scenario.seed
            elif self._seed_sequence == "consecutive":
                episode_seeds[i] = int(self._arrays["episode_seed"][i]) + 1
            else:
                episode_seeds[i] = draw_seed(self._rng(i))
        self._core.reset(episode_seeds)
        self._started = True
        for i in range(self.num_envs):
            self._draw_next(i)
        return self._observation(), self._info(None)

    def step(self, actions):
        if not self._started:
            raise _core_error("VectorEnv.step() before reset()")
        actions = np.asarray(actions, dtype=np.float64)
        if actions.shape != (self.num_envs, 2):
            raise ValueError(f"VectorEnv.step: actions must have shape ({self.num_envs}, 2), got {actions.shape}")
        if self._action_format == "normalized":
            actions = denormalize_action(self.problem, actions, self._arrays["robot_heading"])
        self._core.step(actions, self._next_seeds)
        a = self._arrays
        for i in np.flatnonzero(a["autoreset"]):
            self._draw_next(i)
        ended = a["terminated"] | a["truncated"]
        reward, terminated, truncated = a["reward"].copy(), a["terminated"].copy(), a["truncated"].copy()
        return self._observation(), reward, terminated, truncated, self._info(ended)

    def _observation(self):
        a = self._arrays
        if self._obs_format == "dict" and self._obs_frame == "world" and self._dtype == np.float64:
            return {key: a[key].copy() if self._copy else a[key] for key in _OBS_ARRAY_KEYS}
        return shape_observation({key: a[key].copy() for key in _OBS_ARRAY_KEYS}, self._obs_frame,
                                 self._obs_format, self._dtype)

    def _info(self, ended):
        a = self._arrays
        every = np.ones(self.num_envs, dtype=bool)
        info = {"episode_seed": a["episode_seed"].copy(), "_episode_seed": every,
                "step": a["step"].copy(), "_step": every.copy()}
        if ended is not None and ended.any():
            codes = a["outcome"]
            outcome = np.full(self.num_envs, None, dtype=object)
            hashes = np.full(self.num_envs, None, dtype=object)
            for i in np.flatnonzero(ended):
                outcome[i] = OUTCOMES[codes[i]]
                hashes[i] = format(int(a["episode_hash"][i]), "016x")
            info.update(outcome=outcome, _outcome=ended.copy(), episode_hash=hashes, _episode_hash=ended.copy())
        return info

    def close_extras(self, **kwargs):
        self._core = None

    def __getstate__(self):
        raise TypeError("vomcts.VectorEnv does not pickle (its episodes live in C++ threads); "
                        "pickle its settings and build another")


def _core_error(message):
    from ._types import Error
    return Error(message)
