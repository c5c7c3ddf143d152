# The paper's protocol on the reference's own obstacle motion: seed k replays
# obs_k.csv (REFERENCE.md §2) with the reference's step-end collision check,
# so every planner meets exactly the obstacles the authors' code met. A
# second scenario adds the reference's one step of sensing lag (REFERENCE.md
# §1: the planner at step k sees the obstacles of step k - 1), the closest
# match to how the reference numbers of §7 were made. The files live beside
# the project (../shared/paper/obstacles from the repo root); where they are
# absent the sweep says so and skips those cells.
#   vomcts sweep experiments/paper_playback.yaml --out runs/paper_playback
name: paper_playback
description: AAMAS 2025 Figures 3 and 4 on the reference's 50 obstacle files, step-end collisions, without and with sensing lag
scenarios:
  - name: playback
    file: ../scenarios/paper.yaml
    playback: ../../shared/paper/obstacles/obs_{seed:02}.csv
    if_missing: skip
    overrides: {episode: {collision: step_end}}
  - name: playback_lag1
    file: ../scenarios/paper.yaml
    playback: ../../shared/paper/obstacles/obs_{seed:02}.csv
    if_missing: skip
    overrides: {episode: {collision: step_end, sensing_latency: 1}}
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
      title: "Figure 3 (reference obstacles)"
      planners: [mcts_vo_tree, mcts, nmpc_reference, dwa_reference, vo_planner]
      no_band: [nmpc_reference]   # as the paper: its std would swamp the plot
    - name: ablation
      title: "Figure 4 (reference obstacles)"
      planners: [mcts_vo_tree, mcts, mcts_vo2, mcts_vo_rollout]
    - name: baselines
      title: "Figure 3, vomcts baselines"
      planners: [mcts_vo_tree, mcts, nmpc, dwa, vo_planner]
