"""Figures of the native vector env (docs/python.md, "Vector env speed"):
prints them, asserts nothing. From the checkout after scripts/setup.sh:
    PYTHONPATH=build/python:../shared/third_party/gymnasium /usr/bin/python3 bench/python_vector_bench.py
Every figure is steps of all sub-envs per second of wall time, random
normalized actions on scenarios/paper.yaml, resets (autoreset) included,
measured in one run so that the ratios share the machine's load:
1. vomcts.VectorEnv with 1 and 2 threads;
2. gymnasium.vector.AsyncVectorEnv (one worker process per sub-env)
   and SyncVectorEnv over vomcts.Env, the same num_envs;
3. per-env overhead of VectorEnv above the C++ Episode::step loop of the
   same episodes (vomcts._core.bench_world_steps, constant command).
"""
import argparse
import os
import statistics
import sys
import time

import numpy as np

import vomcts

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = os.path.join(ROOT, "scenarios", "paper.yaml")


def rate(envs, seconds, seed=0):
    """(steps/s of wall time, us of this process's CPU time a step)."""
    rng = np.random.default_rng(seed)
    envs.reset(seed=seed)
    n = envs.num_envs
    steps, t0, c0 = 0, time.perf_counter(), time.process_time()
    while time.perf_counter() - t0 < seconds:
        envs.step(rng.uniform(-1.0, 1.0, (n, 2)).astype(np.float32))
        steps += n
    return steps / (time.perf_counter() - t0), (time.process_time() - c0) / steps * 1e6


def env_fn():
    return vomcts.Env(PAPER, action_format="normalized")


def full_length_seeds(count, steps):
    """The first `count` seeds whose constant-command episode lasts `steps`
    steps, so that both loops below step the same episodes, without resets."""
    seeds, seed = [], 0
    while len(seeds) < count:
        if vomcts._core.bench_world_steps(PAPER, [seed], steps, 0.0, 0.0)[0] == steps:
            seeds.append(seed)
        seed += 1
    return seeds


def overhead_us(num_envs, steps_per_episode, reps):
    """us per sub-env step of VectorEnv(threads=1) above the C++ loop of the same episodes."""
    seeds = full_length_seeds(num_envs, steps_per_episode)
    out = []
    for _ in range(reps):
        envs = vomcts.VectorEnv(PAPER, num_envs, threads=1, max_steps=steps_per_episode + 1)
        envs.reset(seed=seeds)
        action = np.zeros((num_envs, 2))
        t0 = time.perf_counter()
        for _ in range(steps_per_episode):
            envs.step(action)
        vec = (time.perf_counter() - t0) / (num_envs * steps_per_episode)
        n, t = vomcts._core.bench_world_steps(PAPER, seeds, steps_per_episode, 0.0, 0.0)
        assert n == num_envs * steps_per_episode, n
        out.append((vec - t / n) * 1e6)
    return statistics.median(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--num-envs", type=int, default=8)
    ap.add_argument("--seconds", type=float, default=5.0, help="per figure")
    args = ap.parse_args()
    n = args.num_envs
    try:
        import gymnasium as gym
    except ImportError:
        gym = None
    figures = {}
    for threads in (1, 2):
        figures[f"VectorEnv threads={threads}"] = rate(
            vomcts.VectorEnv(PAPER, n, threads=threads, action_format="normalized"), args.seconds)
    if gym:
        asyncs = gym.vector.AsyncVectorEnv([env_fn] * n)
        try:
            figures["AsyncVectorEnv"] = rate(asyncs, args.seconds)
        finally:
            asyncs.close()
        figures["SyncVectorEnv"] = rate(gym.vector.SyncVectorEnv([env_fn] * n), args.seconds)
    for name, (r, cpu) in figures.items():
        print(f"{name:24s} {r:10,.0f} steps/s, {cpu:6.1f} us CPU of this process a step "
              f"(num_envs={n}, paper.yaml, random normalized actions)")
    figures = {name: r for name, (r, _) in figures.items()}
    one, two = figures["VectorEnv threads=1"], figures["VectorEnv threads=2"]
    print(f"2 threads / 1 thread: {two / one:.2f}x")
    if "AsyncVectorEnv" in figures:
        print(f"VectorEnv threads=2 / AsyncVectorEnv: {two / figures['AsyncVectorEnv']:.2f}x")
    print(f"VectorEnv per-env overhead above Episode::step: {overhead_us(n, 100, 3):.2f} us/step "
          f"(constant command, {n} episodes x 100 steps, median of 3)")
    print(f"cpus {os.cpu_count()}, load average {os.getloadavg()[0]:.2f}", file=sys.stderr)


if __name__ == "__main__":
    main()
