"""A 30-line Python planner evaluated against mcts_vo_tree with vomcts.sweep
and `vomcts report`.  Run from the checkout:
    PYTHONPATH=build/python /usr/bin/python3 examples/python/my_planner.py [--seeds 20] [--max-steps N]
"""
import argparse, math, os, subprocess, sys, tempfile
import numpy as np
import vomcts

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Repulsive:
    """Heads for the goal, turned away from obstacles closer than 1.5 m."""

    def reset(self, problem):
        self.v_max = problem.robot_max_speed

    def plan(self, obs):
        p = obs["robot_position"]
        pull = obs["goal"] - p
        pull /= max(np.linalg.norm(pull), 1e-9)
        away = p - obs["obstacle_positions"][obs["obstacle_mask"]]
        d = np.linalg.norm(away, axis=1, keepdims=True) - obs["obstacle_radii"][obs["obstacle_mask"], None]
        near = (d[:, 0] < 1.5)
        push = (away[near] / np.maximum(d[near], 0.05) ** 2).sum(axis=0) * 0.3 if near.any() else 0.0
        f = pull + push
        return self.v_max, math.atan2(f[1], f[0])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--max-steps", type=int, default=0, help="0: the scenario's")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    limit = f", max_steps: {args.max_steps}" if args.max_steps else ""
    out = tempfile.mkdtemp(prefix="my_planner_")
    spec = os.path.join(out, "spec.yaml")
    with open(spec, "w") as f:
        f.write(f"name: my_planner\nscenarios: [{ROOT}/scenarios/paper.yaml]\n"
                f"seeds: {{from: 0, count: {args.seeds}}}\nplanners:\n"
                f"  - {{name: repulsive{limit}}}\n  - {{name: mcts_vo_tree, params: {{simulations: 100}}{limit}}}\n")
    runs = os.path.join(out, "runs")
    vomcts.sweep(spec, runs, planners={"repulsive": Repulsive}, jobs=args.jobs)
    cli = os.environ.get("VOMCTS_BINARY", os.path.join(ROOT, "build", "tools", "vomcts"))
    report = subprocess.run([cli, "report", runs, "--no-figures"], capture_output=True, text=True)
    sys.stdout.write(report.stdout)
    sys.stderr.write(report.stderr)
    print(f"the sweep folder stays: {out} (spec.yaml, runs/episodes.jsonl, runs/summary.csv)")
    return report.returncode


if __name__ == "__main__":
    sys.exit(main())
