# Issue 15: mcts_vo_plus (docs/mcts_vo_plus.md) against the paper's method and
# vomcts' NMPC on the same seeds, with the ablation of its three ideas.
# Parameters were chosen on paper.yaml seeds 100..199 only; these are the
# report seeds 0..99 (playback: 0..49, the seeds with a reference file).
#   vomcts sweep experiments/mcts_vo_plus.yaml --out runs/plus --jobs 1
#   vomcts report runs/plus
#   vomcts compare runs/plus --baseline mcts_vo_tree --against mcts_vo_plus
# Targets: paper success >= 95 of 100, 0 collisions while moving, <= 5 any,
# median planning time <= 1 ms per step at m 50; playback >= 47 of 50 and 0
# collisions while moving; static 0 collisions, success >= mcts_vo_tree's.
name: mcts_vo_plus
description: mcts_vo_plus vs mcts_vo_tree and nmpc, and its ablation (issue 15)
scenarios:
  - ../scenarios/paper.yaml
  - name: playback
    file: ../scenarios/paper.yaml
    playback: ../../shared/paper/obstacles/obs_{seed:02}.csv
    if_missing: skip
    overrides: {episode: {collision: step_end}}
  - ../scenarios/static.yaml
seeds: {from: 0, count: 100}
planners:
  # The planner as tuned (all three ideas; defaults: m 50, depth 5).
  - mcts_vo_plus
  # Baselines: the paper's method at the same m and at its default m, and NMPC.
  - {name: mcts_vo_tree, label: mcts_vo_tree, params: {simulations: 50}}
  - {name: mcts_vo_tree, label: mcts_vo_tree_m100, params: {simulations: 100}}
  - nmpc
  # Ablation. Idea 1: velocity_window (estimates); idea 2: the moving model
  # (uncertainty_speed, tree_vo predicted, trap_penalty); idea 3: the
  # no-safe rule and evading early (no_safe_rule, two_step).
  - {name: mcts_vo_plus, label: plus_none,
     params: {velocity_window: 0, uncertainty_speed: 0, tree_vo: observed, trap_penalty: 0, no_safe_rule: stop, two_step: "off"}}
  - {name: mcts_vo_plus, label: plus_only_1,
     params: {uncertainty_speed: 0, tree_vo: observed, trap_penalty: 0, no_safe_rule: stop, two_step: "off"}}
  - {name: mcts_vo_plus, label: plus_only_2,
     params: {velocity_window: 0, no_safe_rule: stop, two_step: "off"}}
  - {name: mcts_vo_plus, label: plus_only_3,
     params: {velocity_window: 0, uncertainty_speed: 0, tree_vo: observed, trap_penalty: 0}}
  - {name: mcts_vo_plus, label: plus_without_1, params: {velocity_window: 0}}
  - {name: mcts_vo_plus, label: plus_without_2,
     params: {uncertainty_speed: 0, tree_vo: observed, trap_penalty: 0}}
  - {name: mcts_vo_plus, label: plus_without_3, params: {no_safe_rule: stop, two_step: "off"}}
  # The same planner at other m (planning time vs m).
  - {name: mcts_vo_plus, label: plus_m20, params: {simulations: 20}}
  - {name: mcts_vo_plus, label: plus_m100, params: {simulations: 100}}
