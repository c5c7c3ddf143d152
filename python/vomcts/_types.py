"""Plain Python types the C++ module creates and raises (kept apart from
__init__ so that vomcts._core can import them while vomcts loads)."""


class Error(ValueError):
    """Any error vomcts reports about its input: the message is the CLI's."""


class ScenarioError(Error):
    """A scenario that does not load: ``file:line:col: field: what``."""


class Observation(dict):
    """The observation: a plain dict of NumPy arrays (docs/python.md) that
    also carries the static problem it belongs to as ``obs.problem`` and its
    ``obs.step`` and ``obs.episode_seed`` (attributes, not entries: they are
    not inputs of a policy), so a planner given only ``obs`` can rebuild the
    C++ Snapshot and its stream."""

    __slots__ = ("problem", "step", "episode_seed")
