# The paper's protocol (AAMAS 2025, Section 5; REFERENCE.md §7): every planner
# on the same 50 seeded episodes of the code's domain, the MCTS variants at
# m = 10 ... 400 simulations per step, the baselines once. Figure 3 compares
# MCTS_VO_TREE with MCTS, NMPC, DWA and VO_PLANNER; Figure 4 is the ablation
# of where VO enters MCTS.
#   vomcts sweep experiments/paper.yaml --out runs/paper && vomcts report runs/paper
name: paper
description: AAMAS 2025 Figures 3 and 4 on scenarios/paper.yaml (contact collisions), 50 seeds
scenarios:
  - ../scenarios/paper.yaml
seeds: {from: 0, count: 50}
planners:
  - name: mcts_vo_tree
    grid: {simulations: [10, 20, 50, 100, 200, 400]}
  - name: mcts
    grid: {simulations: [10, 20, 50, 100, 200, 400]}
  - name: mcts_vo_rollout
    grid: {simulations: [10, 20, 50, 100, 200, 400]}
  - name: mcts_vo2
    grid: {simulations: [10, 20, 50, 100, 200, 400]}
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
      title: "Figure 3"
      planners: [mcts_vo_tree, mcts, nmpc_reference, dwa_reference, vo_planner]
      no_band: [nmpc_reference]   # as the paper: its std would swamp the plot
    - name: ablation
      title: "Figure 4"
      planners: [mcts_vo_tree, mcts, mcts_vo2, mcts_vo_rollout]
    - name: baselines
      title: "Figure 3, vomcts baselines"
      planners: [mcts_vo_tree, mcts, nmpc, dwa, vo_planner]
