"""Environment steps per second from Python, beside `mvpm bench env`.

    python python/benches/env_steps.py [--seconds S] [--mvpm target/release/mvpm]

One env step moves all agents of one environment. Rows:

- Env: one environment, one `step` call per env step.
- VecEnv 8 / 64: one `step` call per n_envs env steps (GIL released
  while Rust steps them).
- PettingZoo: the ParallelEnv wrapper, dicts in and out.
- mvpm bench env: the same step in Rust alone (random planner, observations
  and state written), for reference.

Actions are uniformly random among each agent's available ones. "fixed"
rows reuse one action array of stays, which shows the cost of the call
without the Python-side sampling.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import subprocess
import time

import numpy as np

import mvpm

MAP, N_AGENTS = "map2", 6


def random_available(masks: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """One uniformly random available action per row of boolean masks (..., 9)."""
    keys = rng.random(masks.shape) * masks
    return keys.argmax(axis=-1)


def timed(step, seconds: float) -> float:
    """Calls `step()` (which returns env steps done) for about `seconds`; env steps/s."""
    for _ in range(50):
        step()
    done, start = 0, time.perf_counter()
    while True:
        for _ in range(100):
            done += step()
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return done / elapsed


def bench_env(seconds, rng, fixed):
    env = mvpm.Env(MAP, n_agents=N_AGENTS, seed=0)
    stay = np.zeros(N_AGENTS, dtype=np.int64)

    def step():
        actions = stay if fixed else random_available(env.action_masks(), rng)
        *_, done, _ = env.step(actions)
        if done:
            env.reset()
        return 1

    return timed(step, seconds)


def bench_vec(n_envs, seconds, rng, fixed):
    vec = mvpm.VecEnv(n_envs, MAP, n_agents=N_AGENTS, seed=0)
    stay = np.zeros((n_envs, N_AGENTS), dtype=np.int64)

    def step():
        actions = stay if fixed else random_available(vec.action_masks(), rng)
        vec.step(actions)
        return n_envs

    return timed(step, seconds)


def bench_pettingzoo(seconds, rng):
    from mvpm.pettingzoo import parallel_env

    env = parallel_env(map=MAP, n_agents=N_AGENTS, seed=0)
    state = {"infos": env.reset(seed=0)[1]}

    def step():
        infos = state["infos"]
        actions = {a: int(random_available(infos[a]["action_mask"].astype(bool), rng)) for a in env.agents}
        _, _, _, truncations, infos = env.step(actions)
        if not env.agents:
            infos = env.reset()[1]
        state["infos"] = infos
        return 1

    return timed(step, seconds)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0)
    parser.add_argument("--mvpm", default=str(pathlib.Path(__file__).resolve().parents[2] / "target/release/mvpm"))
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    rows = [
        ("Env, random available actions", bench_env(args.seconds, rng, fixed=False)),
        ("Env, fixed actions", bench_env(args.seconds, rng, fixed=True)),
        ("VecEnv 8, random available actions", bench_vec(8, args.seconds, rng, fixed=False)),
        ("VecEnv 8, fixed actions", bench_vec(8, args.seconds, rng, fixed=True)),
        ("VecEnv 64, random available actions", bench_vec(64, args.seconds, rng, fixed=False)),
        ("PettingZoo ParallelEnv, random available actions", bench_pettingzoo(args.seconds, rng)),
    ]
    if pathlib.Path(args.mvpm).is_file():
        out = subprocess.run(
            [args.mvpm, "bench", "env", "--map", str(pathlib.Path(__file__).resolve().parents[2] / "maps/map2.txt"),
             "--agents", str(N_AGENTS), "--steps", "500000"],
            check=True, capture_output=True, text=True,
        )
        record = json.loads(out.stdout.strip().splitlines()[-1])
        rows.append(("mvpm bench env (Rust, no Python)", record["env_steps_per_s"]))
    print(f"{MAP}, {N_AGENTS} agents, one thread")
    for name, rate in rows:
        print(f"  {name:<50} {rate:>12,.0f} env steps/s")


if __name__ == "__main__":
    main()
