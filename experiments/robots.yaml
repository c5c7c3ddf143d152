# The paper's planners on the three robot models (issue 13): the same 50
# seeded episodes of the paper domain with the paper's robot (heading_jump),
# a TurtleBot3-limited unicycle and the same robot as a differential drive
# (scenarios/paper_unicycle.yaml, paper_diff_drive.yaml). The MCTS variants
# at m 20 and 100; nmpc on every model (its prediction model is the robot's
# own: docs/baselines.md); nmpc_reference is the paper's robot's only.
#   vomcts sweep experiments/robots.yaml --out runs/robots && vomcts report runs/robots
name: robots
description: paper planners x heading_jump / unicycle / diff_drive on the paper domain, 50 seeds
scenarios:
  - ../scenarios/paper.yaml
  - ../scenarios/paper_unicycle.yaml
  - ../scenarios/paper_diff_drive.yaml
seeds: {from: 0, count: 50}
planners:
  - name: mcts_vo_tree
    grid: {simulations: [20, 100]}
  - name: mcts
    grid: {simulations: [20, 100]}
  - name: mcts_vo_rollout
    grid: {simulations: [20, 100]}
  - name: mcts_vo2
    grid: {simulations: [20, 100]}
  - vo_planner
  - {name: dwa, label: dwa_reference, params: {cost: reference}}
  - dwa
  - nmpc
  - straight
report:
  x: simulations
  x_label: "m (MCTS simulations per step)"
  figures:
    - name: comparison
      title: "Robot models"
      planners: [mcts_vo_tree, mcts, mcts_vo2, mcts_vo_rollout, vo_planner, dwa, nmpc]
