# The paper's planners among crowds (issue 12): pedestrians that react to each
# other and to the robot (ORCA circle crossing, social-force bidirectional flow
# in a walled corridor) and real recorded pedestrians among the scenes' walls
# (ETH, HOTEL, ZARA01, ZARA02, UCY students03; ../shared/datasets beside the
# checkout). MCTS with and without VO at m 10 and 100, the reactive VO planner,
# both DWAs and both NMPCs (the authors' formulation and vomcts' own).
# Contact collisions. 50 seeds per cell (nmpc_reference 20): 12 planner
# configurations x 7 scenes x 50 + 7 x 20 = 4340 episodes (time:
# docs/results_crowds.md).
#   nice vomcts sweep experiments/crowds.yaml --out runs/crowds --jobs 1 && vomcts report runs/crowds
name: crowds
description: paper planners among ORCA, social-force and recorded (ETH/UCY) pedestrians, 50 seeds
scenarios:
  - ../scenarios/crowd_orca.yaml
  - ../scenarios/crowd_social_force.yaml
  - ../scenarios/eth.yaml
  - ../scenarios/hotel.yaml
  - ../scenarios/zara01.yaml
  - ../scenarios/zara02.yaml
  - ../scenarios/students03.yaml
seeds: {from: 0, count: 50}
planners:
  - name: mcts_vo_tree
    grid: {simulations: [10, 100]}
  - name: mcts
    grid: {simulations: [10, 100]}
  - name: mcts_vo_rollout
    grid: {simulations: [10, 100]}
  - name: mcts_vo2
    grid: {simulations: [10, 100]}
  - vo_planner
  - {name: dwa, label: dwa_reference, params: {cost: reference}}
  # The authors' NMPC (NLopt's global solver) costs ~16 s of planning per
  # crowd episode, 30x the rest together: 20 seeds here, 50 for the others.
  - {name: nmpc_reference, seeds: {from: 0, count: 20}}
  - dwa
  - nmpc
report:
  x: simulations
  x_label: "m (MCTS simulations per step)"
  figures:
    - name: crowds
      title: "Crowds"
      planners: [mcts_vo_tree, mcts, vo_planner, dwa, nmpc]
    - name: crowds_ablation
      title: "Crowds, VO placements"
      planners: [mcts_vo_tree, mcts, mcts_vo2, mcts_vo_rollout]
    - name: crowds_reference
      title: "Crowds, the authors' baselines"
      planners: [mcts_vo_tree, dwa_reference, nmpc_reference, dwa, nmpc]
