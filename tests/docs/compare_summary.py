#!/usr/bin/env python3
"""Compares a rerun's summary.csv with a published one (docs/results/*.csv), row by row.

Usage: compare_summary.py RERUN.csv PUBLISHED.csv
Every row of RERUN (a group: scenario, planner label, params) must be in PUBLISHED with the same value in
every column both files have, except the wall-clock ones (TIMING_COLUMNS), which no rerun reproduces.
Numbers compare as written (the report prints them with fixed precision), so a rerun of a whole group with
the same seeds gives the same text. Prints one line per group compared; exit 1 on any difference.
"""
import csv
import sys

TIMING_COLUMNS = ("plan_time_", "planning_time_")
"""Column prefixes measured with the steady clock: never compared."""

KEY_COLUMNS = ("scenario", "planner", "params")
"""The columns that name a group."""


def read(path):
    """(column names, {group key: {column: value}}); a name that occurs twice in the header (the report's
    `success_ci95_lo` and the metric `success`'s) counts by its first occurrence, as a spreadsheet shows it."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    first = {}
    for i, name in enumerate(rows[0]):
        first.setdefault(name, i)
    table = {}
    for r in rows[1:]:
        row = {name: r[i] for name, i in first.items()}
        table[tuple(row[k] for k in KEY_COLUMNS)] = row
    return list(first), table


def main():
    if len(sys.argv) != 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    rerun_cols, rerun = read(sys.argv[1])
    published_cols, published = read(sys.argv[2])
    compared = [c for c in rerun_cols if c in published_cols and c not in KEY_COLUMNS
                and not c.startswith(TIMING_COLUMNS)]
    failures = 0
    for key, row in rerun.items():
        name = "/".join(k for k in key if k)
        if key not in published:
            print(f"{name}: not in {sys.argv[2]}")
            failures += 1
            continue
        diffs = [f"{c} {published[key][c]} -> {row[c]}" for c in compared if row[c] != published[key][c]]
        print(f"{name}: {'same ' + str(len(compared)) + ' columns' if not diffs else 'differs: ' + '; '.join(diffs)}")
        failures += bool(diffs)
    return 1 if failures or not rerun else 0


if __name__ == "__main__":
    sys.exit(main())
