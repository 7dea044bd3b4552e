"""A PettingZoo ``ParallelEnv`` over ``mvpm.Env``.

>>> from mvpm.pettingzoo import parallel_env
>>> env = parallel_env(map="map2", n_agents=6)
>>> obs, infos = env.reset(seed=0)
>>> actions = {a: env.action_space(a).sample(infos[a]["action_mask"]) for a in env.agents}
>>> obs, rewards, terminations, truncations, infos = env.step(actions)

Agents are ``agent_0`` ... ``agent_{N-1}``. Observations are the SPEC's
per-agent vectors (values in [-1, 1]); with ``action_mask_in_obs=True`` each
is a dict ``{"observation": ..., "action_mask": ...}``. Every info carries
the agent's ``action_mask`` (int8, 1 = available). Episodes never terminate;
they are truncated at the horizon T (or at ``max_cycles`` steps when set).
``state()`` is the global state a centralised critic or mixer takes.

Rewards are each agent's share of the team reward (they add up to it), or
the team reward for every agent with ``shared_reward=True``. An unavailable
action (a move into an obstacle or off the map) is replaced by "stay" and
reported as ``infos[agent]["invalid_action"]``, so unmasked random sampling
works; ``invalid_action="raise"`` makes it an error as in ``mvpm.Env``.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

try:
    from gymnasium import spaces
    from pettingzoo import ParallelEnv
except ImportError as missing:  # installed without the extra
    raise ImportError(
        f"mvpm.pettingzoo needs PettingZoo and Gymnasium ({missing}); "
        'install them with: pip install "./python[pettingzoo]" '
        '(or: pip install "mvpm[pettingzoo]")'
    ) from missing

from . import N_ACTIONS, Env

__all__ = ["parallel_env", "MvpmParallelEnv"]


def parallel_env(**kwargs: Any) -> "MvpmParallelEnv":
    """The environment as a PettingZoo ``ParallelEnv``; takes ``MvpmParallelEnv``'s keywords."""
    return MvpmParallelEnv(**kwargs)


class MvpmParallelEnv(ParallelEnv):
    metadata = {"render_modes": ["rgb_array"], "name": "mvpm_v0", "is_parallelizable": True}

    def __init__(
        self,
        map: Any = "map2",
        n_agents: int = 6,
        seed: int = 0,
        render_mode: Optional[str] = None,
        action_mask_in_obs: bool = False,
        shared_reward: bool = False,
        invalid_action: str = "stay",
        max_cycles: Optional[int] = None,
        config: Optional[str] = None,
        **settings: Any,
    ):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: {render_mode!r} is not supported (only 'rgb_array')")
        if invalid_action not in ("stay", "raise"):
            raise ValueError(f"invalid_action: expected 'stay' or 'raise', got {invalid_action!r}")
        self.env = Env(map, n_agents=n_agents, seed=seed, config=config, **settings)
        self.render_mode = render_mode
        self.action_mask_in_obs = action_mask_in_obs
        self.shared_reward = shared_reward
        self.invalid_action = invalid_action
        self.max_cycles = max_cycles
        self.possible_agents = [f"agent_{i}" for i in range(n_agents)]
        self.agents = []
        self._actions = np.zeros(n_agents, dtype=np.int64)
        obs_box = spaces.Box(-1.0, 1.0, shape=(self.env.obs_len,), dtype=np.float32)
        if action_mask_in_obs:
            obs_space = lambda: spaces.Dict(  # noqa: E731
                {"observation": obs_box, "action_mask": spaces.Box(0, 1, shape=(N_ACTIONS,), dtype=np.int8)}
            )
        else:
            obs_space = lambda: obs_box  # noqa: E731
        self.observation_spaces = {a: obs_space() for a in self.possible_agents}
        self.action_spaces = {a: spaces.Discrete(N_ACTIONS) for a in self.possible_agents}
        self.state_space = spaces.Box(-1.0, 1.0, shape=(self.env.state_len,), dtype=np.float32)

    def observation_space(self, agent: str) -> spaces.Space:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self.action_spaces[agent]

    def _observe(self, obs: np.ndarray, masks: np.ndarray):
        if self.action_mask_in_obs:
            return {a: {"observation": obs[i], "action_mask": masks[i]} for i, a in enumerate(self.agents)}
        return {a: obs[i] for i, a in enumerate(self.agents)}

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        obs = self.env.reset(seed)
        self.agents = self.possible_agents[:]
        masks = self.env.action_masks().astype(np.int8)
        infos = {a: {"action_mask": masks[i]} for i, a in enumerate(self.agents)}
        return self._observe(obs, masks), infos

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() called after the episode ended; call reset()")
        masks = self.env.action_masks()
        chosen = self._actions
        chosen[:] = 0
        invalid = []
        for i, agent in enumerate(self.agents):
            action = actions.get(agent, 0)
            action = int(action)
            if not (0 <= action < N_ACTIONS) or not masks[i, action]:
                if self.invalid_action == "raise":
                    raise ValueError(f"{agent}: action {action} is not available")
                invalid.append(i)
                action = 0
            chosen[i] = action
        obs, rewards, team_reward, done, info = self.env.step(chosen)
        truncated = done or (self.max_cycles is not None and self.env.t >= self.max_cycles)
        new_masks = self.env.action_masks().astype(np.int8)
        agents = self.agents
        observations = self._observe(obs, new_masks)
        if self.shared_reward:
            reward_of = {a: float(team_reward) for a in agents}
        else:
            reward_of = {a: float(rewards[i]) for i, a in enumerate(agents)}
        terminations = {a: False for a in agents}
        truncations = {a: truncated for a in agents}
        infos = {a: {"action_mask": new_masks[i]} for i, a in enumerate(agents)}
        for i in invalid:
            infos[agents[i]]["invalid_action"] = True
        if truncated:
            self.agents = []
        return observations, reward_of, terminations, truncations, infos

    def state(self) -> np.ndarray:
        return self.env.state()

    def render(self):
        if self.render_mode == "rgb_array":
            return self.env.render()
        return None

    def close(self):
        pass
