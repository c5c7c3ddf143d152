#!/usr/bin/env bash
# The main job: set up, build, run the default scenario (paper.yaml) with the
# best planner available, print its summary and write a GIF replay.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
build/tools/vomcts run scenarios/paper.yaml --seed 1 --out out/paper.json --gif out/paper.gif --overlay vo,radii "$@"
