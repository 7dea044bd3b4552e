"""Independent DQN with a shared network, trained in PyTorch on mvpm.VecEnv.

    pip install ./python torch
    python python/examples/independent_dqn.py --env-steps 200000

Every agent picks its action from its own observation with one shared
Q-network (the agent's one-hot id is part of the observation), learns from
its own share of the team reward, and never picks an unavailable action
(masked in acting and in the bootstrap target). Episodes end only at the
time limit, so every target bootstraps, as in the mvpm learners. At the end
the greedy team is scored on fresh episodes beside the greedy planner.

This is the intended use of the Python module: the environment steps in
Rust (n_envs at a time, GIL released), the learning happens in Python.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch
from torch import nn

import mvpm


class QNet(nn.Module):
    def __init__(self, obs_len: int, hidden: int):
        super().__init__()
        self.net = nn.Sequential(
            nn.Linear(obs_len, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, mvpm.N_ACTIONS)
        )

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs)


def masked_argmax(q: torch.Tensor, masks: torch.Tensor) -> torch.Tensor:
    return q.masked_fill(~masks, float("-inf")).argmax(dim=-1)


class Replay:
    """Per-agent transitions (obs, action, reward, next obs, next mask) in a ring."""

    def __init__(self, capacity: int, obs_len: int):
        self.obs = np.zeros((capacity, obs_len), np.float32)
        self.next_obs = np.zeros((capacity, obs_len), np.float32)
        self.actions = np.zeros(capacity, np.int64)
        self.rewards = np.zeros(capacity, np.float32)
        self.next_masks = np.zeros((capacity, mvpm.N_ACTIONS), bool)
        self.capacity, self.size, self.at = capacity, 0, 0

    def add(self, obs, actions, rewards, next_obs, next_masks):
        n = len(actions)
        idx = (self.at + np.arange(n)) % self.capacity
        self.obs[idx], self.actions[idx], self.rewards[idx] = obs, actions, rewards
        self.next_obs[idx], self.next_masks[idx] = next_obs, next_masks
        self.at = (self.at + n) % self.capacity
        self.size = min(self.size + n, self.capacity)

    def sample(self, batch: int, rng: np.random.Generator):
        idx = rng.integers(0, self.size, batch)
        return (torch.from_numpy(self.obs[idx]), torch.from_numpy(self.actions[idx]),
                torch.from_numpy(self.rewards[idx]), torch.from_numpy(self.next_obs[idx]),
                torch.from_numpy(self.next_masks[idx]))


def evaluate(q: QNet, episodes: int, seed: int, map_name: str, n_agents: int) -> float:
    total = 0.0
    for e in range(episodes):
        env = mvpm.Env(map_name, n_agents=n_agents, seed=seed + e)
        obs, done = env.reset(), False
        while not done:
            with torch.no_grad():
                actions = masked_argmax(q(torch.from_numpy(obs)), torch.from_numpy(env.action_masks()))
            obs, _, _, done, _ = env.step(actions.numpy())
        total += env.metrics()["total_reward"]
    return total / episodes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default="map2")
    parser.add_argument("--agents", type=int, default=6)
    parser.add_argument("--n-envs", type=int, default=8)
    parser.add_argument("--env-steps", type=int, default=200_000)
    parser.add_argument("--hidden", type=int, default=128)
    parser.add_argument("--lr", type=float, default=5e-4)
    parser.add_argument("--gamma", type=float, default=0.99)
    parser.add_argument("--batch", type=int, default=256)
    parser.add_argument("--buffer", type=int, default=200_000)
    parser.add_argument("--target-every", type=int, default=500)
    parser.add_argument("--eval-episodes", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    vec = mvpm.VecEnv(args.n_envs, args.map, n_agents=args.agents, seed=args.seed)
    q, target = QNet(vec.obs_len, args.hidden), QNet(vec.obs_len, args.hidden)
    target.load_state_dict(q.state_dict())
    optimiser = torch.optim.Adam(q.parameters(), lr=args.lr)
    replay = Replay(args.buffer, vec.obs_len)

    obs, masks = vec.reset(), vec.action_masks()
    anneal = max(1, args.env_steps // 2)
    start, updates, steps = time.perf_counter(), 0, 0
    while steps < args.env_steps:
        epsilon = max(0.05, 1.0 - steps / anneal)
        flat_obs, flat_masks = obs.reshape(-1, vec.obs_len), masks.reshape(-1, mvpm.N_ACTIONS)
        with torch.no_grad():
            greedy = masked_argmax(q(torch.from_numpy(flat_obs)), torch.from_numpy(flat_masks)).numpy()
        explore = rng.random(len(greedy)) < epsilon
        random_actions = (rng.random(flat_masks.shape) * flat_masks).argmax(axis=1)
        actions = np.where(explore, random_actions, greedy)
        next_obs, rewards, _, dones, info = vec.step(actions.reshape(args.n_envs, args.agents))
        # At the time limit the transition's next state is the episode's last
        # observation, not the next episode's first.
        next_masks = vec.action_masks()
        last_obs = info["final_obs"] if dones[0] else next_obs
        last_masks = info["final_action_masks"] if dones[0] else next_masks
        replay.add(flat_obs, actions, rewards.reshape(-1), last_obs.reshape(-1, vec.obs_len),
                   last_masks.reshape(-1, mvpm.N_ACTIONS))
        obs, masks = next_obs, next_masks
        steps += args.n_envs

        if replay.size >= args.batch * 4:
            o, a, r, o2, m2 = replay.sample(args.batch, rng)
            with torch.no_grad():
                best = masked_argmax(q(o2), m2)
                bootstrap = target(o2).gather(1, best[:, None]).squeeze(1)
                y = r + args.gamma * bootstrap
            loss = nn.functional.smooth_l1_loss(q(o).gather(1, a[:, None]).squeeze(1), y)
            optimiser.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(q.parameters(), 10.0)
            optimiser.step()
            updates += 1
            if updates % args.target_every == 0:
                target.load_state_dict(q.state_dict())
        if dones[0]:
            mean = np.mean([m["total_reward"] for m in info["final_metrics"]])
            print(f"{steps:>9} env steps  eps {epsilon:.2f}  episode reward {mean:8.1f}  "
                  f"{steps / (time.perf_counter() - start):,.0f} env steps/s", flush=True)

    learned = evaluate(q, args.eval_episodes, 10_000, args.map, args.agents)
    env = mvpm.Env(args.map, n_agents=args.agents, seed=10_000)
    planner, greedy_total = mvpm.Planner("greedy", env), 0.0
    for e in range(args.eval_episodes):
        env.reset(10_000 + e)
        while not env.done:
            env.step(planner.act())
        greedy_total += env.metrics()["total_reward"]
    print(f"greedy evaluation over {args.eval_episodes} episodes: independent DQN {learned:.1f}, "
          f"greedy planner {greedy_total / args.eval_episodes:.1f}")


if __name__ == "__main__":
    main()
