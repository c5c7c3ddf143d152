"""The standard Gymnasium loop on vomcts.Env, its render() frames written to
a GIF with the renderer's own encoder (vomcts.write_gif).
    PYTHONPATH=build/python /usr/bin/python3 examples/python/gym_loop.py [--out loop.gif] [--steps 60]
"""
import argparse, math, os, sys
import numpy as np
import vomcts

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="gym_loop.gif")
    ap.add_argument("--steps", type=int, default=60)
    ap.add_argument("--size", type=int, default=320)
    args = ap.parse_args()
    env = vomcts.Env(os.path.join(ROOT, "scenarios", "paper.yaml"), render_mode="rgb_array",
                     render_size=(args.size, args.size), max_steps=args.steps)
    planner = vomcts.make_planner("mcts_vo_tree", simulations=50)
    obs, info = env.reset(seed=1)
    frames = [env.render()]
    terminated = truncated = False
    total = 0.0
    while not (terminated or truncated):
        action = planner.plan(obs, info)  # or env.action_space.sample()
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        frames.append(env.render())
    env.close()
    print(f"{info['outcome']} after {len(frames) - 1} steps, return {total:.3f}, hash {env.episode_hash}")
    vomcts.write_gif(frames, args.out)
    print(f"wrote {args.out} ({len(frames)} frames of {frames[0].shape})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
