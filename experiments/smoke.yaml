# A one-minute version of paper.yaml: the same planners and figure sets, two m
# values and a few seeds, for checking a build or a change end to end.
#   vomcts sweep experiments/smoke.yaml --out runs/smoke && vomcts report runs/smoke
name: smoke
description: paper.yaml in small (m 10 and 50, 4 seeds)
scenarios:
  - ../scenarios/paper.yaml
seeds: {from: 0, count: 4}
planners:
  - name: mcts_vo_tree
    grid: {simulations: [10, 50]}
  - name: mcts
    grid: {simulations: [10, 50]}
  - name: mcts_vo_rollout
    grid: {simulations: [10, 50]}
  - name: mcts_vo2
    grid: {simulations: [10, 50]}
  - vo_planner
  - dwa
  - nmpc
report:
  x: simulations
  x_label: "m (MCTS simulations per step)"
  figures:
    - name: comparison
      title: "Figure 3 (smoke)"
      planners: [mcts_vo_tree, mcts, nmpc, dwa, vo_planner]
    - name: ablation
      title: "Figure 4 (smoke)"
      planners: [mcts_vo_tree, mcts, mcts_vo2, mcts_vo_rollout]
