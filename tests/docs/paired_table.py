#!/usr/bin/env python3
"""The markdown table of docs/results.md's paired comparisons, made from a `vomcts compare` CSV.

Usage: paired_table.py COMPARE.csv SHORT_NAME
One line per grid point of the `against` planner: success rates, the difference with its bootstrap 95%
interval, McNemar's p and the discordant pairs, then the paired difference [95%] of the metrics in COLUMNS.
docs/results.md marks each table with `<!-- generated: ... -->`; the docs test compares the table with this
script's output and `run_docs.py --regenerate` rewrites it.
"""
import csv
import sys

COLUMNS = [("collision_at_fault", "collision_at_fault"), ("spl", "spl"), ("clearance_min", "clearance_min (m)"),
           ("time_to_collision_min", "time_to_collision_min (s)"), ("jerk_mean", "jerk_mean (m/s^3)"),
           ("path_irregularity", "path_irregularity (rad/m)"), ("time_to_goal", "time_to_goal (s) (pairs)")]
"""(metric, column heading) after the success column, in order."""


def signed(text):
    """A difference as the table prints it: three significant digits, with its sign."""
    return f"{float(text):+.3g}"


def interval(row):
    return f"{signed(row['difference'])} [{signed(row['difference_ci95_lo'])}, {signed(row['difference_ci95_hi'])}]"


def main():
    if len(sys.argv) != 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    with open(sys.argv[1], newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    short = sys.argv[2]
    groups = {}
    for r in rows:
        groups.setdefault(r["against_params"], {})[r["metric"]] = r
    print(f"| m | success tree / {short}, difference [95%], McNemar p (discordant) | "
          + " | ".join(h for _, h in COLUMNS) + " |")
    print("|" + "---|" * (len(COLUMNS) + 2))
    for params, by_metric in groups.items():
        s = by_metric["success"]
        m = params.split("=", 1)[1] if "=" in params else "-"
        cells = [m, f"{float(s['against_mean']):.2f} / {float(s['baseline_mean']):.2f}, {interval(s)}, "
                    f"p = {float(s['mcnemar_p']):.2g} ({s['against_only']}:{s['baseline_only']})"]
        for metric, _ in COLUMNS:
            cell = interval(by_metric[metric])
            cells.append(cell + (f" ({by_metric[metric]['pairs']})" if metric == "time_to_goal" else ""))
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
