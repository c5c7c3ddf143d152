# A one-minute version of paper.yaml: the same planners and figure sets, three m
# values and 10 seeds, for checking a build or a change end to end.
#   vomcts sweep experiments/smoke.yaml --out runs/smoke && vomcts report runs/smoke
name: smoke
description: paper.yaml in small (m 10, 100 and 400, 10 seeds)
scenarios:
  - ../scenarios/paper.yaml
seeds: {from: 0, count: 10}
planners:
  - name: mcts_vo_tree
    grid: {simulations: [10, 100, 400]}
  - name: mcts
    grid: {simulations: [10, 100, 400]}
  - name: mcts_vo_rollout
    grid: {simulations: [10, 100, 400]}
  - name: mcts_vo2
    grid: {simulations: [10, 100, 400]}
  - vo_planner
  # The baselines twice: as the authors' code formulates them (REFERENCE.md §6,
  # what the paper's Figure 3 shows) and as vomcts' own, stronger versions
  # (docs/baselines.md).
  - {name: dwa, label: dwa_reference, params: {cost: reference}}
  - nmpc_reference
  - dwa
  - nmpc
report:
  x: simulations
  x_label: "m (MCTS simulations per step)"
  figures:
    - name: comparison
      title: "Figure 3 (smoke)"
      planners: [mcts_vo_tree, mcts, nmpc_reference, dwa_reference, vo_planner]
      no_band: [nmpc_reference]   # as the paper: its std would swamp the plot
    - name: ablation
      title: "Figure 4 (smoke)"
      planners: [mcts_vo_tree, mcts, mcts_vo2, mcts_vo_rollout]
    - name: baselines
      title: "Figure 3, vomcts baselines"
      planners: [mcts_vo_tree, mcts, nmpc, dwa, vo_planner]
