"""mvpm: multi-agent visibility-based persistent monitoring, from Python.

Several drones patrol a grid map with obstacles; each sees the 3x3 block
around it. Every free cell carries the probability lambda that an intruder
hides there, reset to 0 when seen and growing again by 1/T per step. The
team is rewarded for the entropy it removes (SPEC sections 3-8 of the mvpm
repository). The environment is the Rust one, bit for bit: the same seed
gives the same episode as ``mvpm rollout``.

- ``Env``: one environment, numpy arrays in and out.
- ``VecEnv``: ``n_envs`` environments stepped together in Rust with the GIL
  released, resetting themselves at the horizon.
- ``Planner``: the classic planners (``random``, ``gbnn``, ``darp``,
  ``darp-cell``, ``greedy``) acting on an ``Env``.
- ``Policy``: a trained ``mvpm train`` run acting on an ``Env``.
- ``mvpm.pettingzoo.parallel_env``: a PettingZoo ``ParallelEnv``.

Every array returned is a fresh copy that the environment never writes again.
"""

from __future__ import annotations

import os
from typing import Optional, Union

from ._native import N_ACTIONS, Actor as _Actor, Env, VecEnv, paper_maps

__all__ = ["Env", "VecEnv", "Planner", "Policy", "N_ACTIONS", "ACTION_NAMES", "paper_maps"]

#: Action indices: 0 stays, 1-8 move to a neighbour clockwise from up.
ACTION_NAMES = ("stay", "up", "up_right", "right", "down_right", "down", "down_left", "left", "up_left")


class Planner:
    """A classic planner acting on ``env``.

    >>> env = Env("map2", n_agents=6, seed=0)
    >>> planner = Planner("greedy", env)
    >>> obs, rewards, team_reward, done, info = env.step(planner.act())

    The planner reads the whole environment (it is a centralised baseline)
    and starts over whenever ``env`` has been reset since it last acted.
    """

    def __init__(self, name: str, env: Env):
        self._actor = _Actor.classic(name)
        self.env = env

    @property
    def name(self) -> str:
        return self._actor.name

    def act(self):
        """One action index per agent, ``(n_agents,)`` int64."""
        return self._actor.act(self.env)

    def __repr__(self) -> str:
        return repr(self._actor)


class Policy:
    """A trained policy: the latest checkpoint of a ``mvpm train`` run.

    ``Policy.load(run_dir)`` reads the run's learner and environment
    configs; ``policy.make_env()`` builds the environment it trained on and
    ``policy.act(env)`` picks the greedy actions from each agent's
    observation alone, as ``mvpm eval`` does.
    """

    def __init__(self, actor: _Actor, run_dir: str, map: str, n_agents: int, settings: dict):
        self._actor = actor
        self.run_dir = run_dir
        self.map = map
        self.n_agents = n_agents
        #: The environment settings the run trained on (its ``[env]`` table).
        self.settings = settings

    @classmethod
    def load(
        cls,
        run_dir: Union[str, os.PathLike],
        map: Optional[Union[str, os.PathLike]] = None,
        n_agents: Optional[int] = None,
        split_decisions: bool = False,
    ) -> "Policy":
        """Loads ``run_dir``; ``map`` and ``n_agents`` evaluate it on another
        map file and team size (any, for a run of the universal layout;
        ``models/universal/`` holds pretrained ones). ``split_decisions``
        decides as training acts, as ``mvpm eval --split-decisions`` does:
        faster for a KAN agent; a tie within rounding may break the other
        way."""
        actor, map_path, n_agents, settings = _Actor.learned(
            os.fspath(run_dir), None if map is None else os.fspath(map), n_agents, split_decisions
        )
        return cls(actor, os.fspath(run_dir), map_path, n_agents, settings)

    @property
    def name(self) -> str:
        return self._actor.name

    def make_env(self, seed: int = 0) -> Env:
        """The environment the run trained on (its map, agents and settings)."""
        return Env(self.map, n_agents=self.n_agents, seed=seed, **self.settings)

    def act(self, env: Env):
        """One action index per agent, ``(n_agents,)`` int64."""
        return self._actor.act(env)

    def __repr__(self) -> str:
        return repr(self._actor)
