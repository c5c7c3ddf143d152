"""Figures of the Python package (docs/python.md, "Step cost"): prints them,
asserts nothing. Run from the checkout after scripts/setup.sh:
    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--quick]
1. Env.step overhead above the C++ world step: the same episodes (fixed
   seeds, a constant command) stepped by vomcts.Env and by a C++ loop of the
   same Episode object (vomcts._core.bench_world_steps).
2. Env steps/s with random actions on scenarios/paper.yaml (resets included).
3. run_episode vs `vomcts run` wall time, mcts_vo_tree simulations=100.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import vomcts

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = os.path.join(ROOT, "scenarios", "paper.yaml")
CLI = os.environ.get("VOMCTS_BINARY", os.path.join(ROOT, "build", "tools", "vomcts"))


def env_steps(env, seeds, max_steps, action):
    steps = 0
    t0 = time.perf_counter()
    for s in seeds:
        env.reset(seed=s, options={"max_steps": max_steps})
        done = False
        while not done:
            _, _, term, trunc, _ = env.step(action)
            done = term or trunc
            steps += 1
    return steps, time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    reps = 2 if args.quick else args.repeats
    seeds = list(range(5 if args.quick else 20))
    env = vomcts.Env(PAPER)
    action = (0.0, 0.0)  # stop: long episodes among moving obstacles

    # 1. overhead: medians over repeats, alternating the two loops
    py_us, cpp_us = [], []
    for _ in range(reps):
        n, t = env_steps(env, seeds, 100, action)
        py_us.append(t / n * 1e6)
        n2, t2 = vomcts._core.bench_world_steps(PAPER, seeds, 100, *action)
        assert n2 == n, (n, n2)
        cpp_us.append(t2 / n2 * 1e6)
    py, cpp = statistics.median(py_us), statistics.median(cpp_us)
    print(f"env.step: {py:.1f} us/step, C++ world step (same episodes): {cpp:.1f} us/step, "
          f"overhead {py - cpp:.1f} us/step ({n} steps x {reps})")

    # 2. random actions, with resets
    rng = np.random.default_rng(1)
    lo, hi = env.action_space.low, env.action_space.high
    total, t0 = 0, time.perf_counter()
    budget = 2.0 if args.quick else 10.0
    seed = 0
    while time.perf_counter() - t0 < budget:
        obs, _ = env.reset(seed=seed)
        seed += 1
        done = False
        while not done:
            _, _, term, trunc, _ = env.step(rng.uniform(lo, hi))
            done = term or trunc
            total += 1
    rate = total / (time.perf_counter() - t0)
    print(f"random actions on paper.yaml: {rate:,.0f} env steps/s ({total} steps, {seed} episodes)")

    # 3. run_episode vs vomcts run (the whole process of each)
    cmd_cli = [CLI, "run", PAPER, "--planner", "mcts_vo_tree", "--set", "simulations=100", "--seed", "1"]
    code = ("import vomcts; print(vomcts.run_episode(%r, 'mcts_vo_tree', seed=1, simulations=100)['hash'])"
            % PAPER)
    cmd_py = [sys.executable, "-c", code]
    envp = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(vomcts.__file__)))
    walls = {"cli": [], "py": [], "inproc": []}
    hashes = set()
    for _ in range(reps):
        t = time.perf_counter()
        out = subprocess.run(cmd_cli, capture_output=True, text=True, check=True).stdout
        walls["cli"].append(time.perf_counter() - t)
        hashes.add(out.split("hash=")[1].split()[0])
        t = time.perf_counter()
        out = subprocess.run(cmd_py, capture_output=True, text=True, check=True, env=envp).stdout
        walls["py"].append(time.perf_counter() - t)
        hashes.add(out.strip())
        t = time.perf_counter()
        vomcts.run_episode(PAPER, "mcts_vo_tree", seed=1, simulations=100)
        walls["inproc"].append(time.perf_counter() - t)
    cli, pyw, inproc = (statistics.median(walls[k]) for k in ("cli", "py", "inproc"))
    print(f"mcts_vo_tree m=100 seed 1: vomcts run {cli * 1e3:.0f} ms, python -c run_episode {pyw * 1e3:.0f} ms "
          f"({(pyw / cli - 1) * 100:+.1f}%), run_episode in process {inproc * 1e3:.0f} ms "
          f"({(inproc / cli - 1) * 100:+.1f}%); hashes {'identical' if len(hashes) == 1 else hashes}")


if __name__ == "__main__":
    main()
