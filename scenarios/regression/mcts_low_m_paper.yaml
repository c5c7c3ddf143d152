# Plain MCTS against MCTS with VO in the tree at the same low budget (m = 10)
# in the paper's domain (a copy of ../paper.yaml). Seed 5: plain MCTS drives
# into obstacle 23 in step 9, mcts_vo_tree reaches the goal. Seed 6: plain MCTS
# drives into obstacle 11 in step 21; mcts_vo_tree has stopped there and
# obstacle 11 runs into it: a collision, but not one while moving, and the
# obstacle's fault (what VO can and cannot promise: docs/planners.md, "Behaviour").
name: mcts_low_m_paper
description: plain MCTS and mcts_vo_tree at m = 10 in the paper domain
map: {width: 10, height: 10}
robot:
  start: [1, 1]
  heading: 0.39269908169872414   # pi/8
  goal: [9, 9]
  radius: 0.3
  max_speed: 0.3
  min_speed: -0.1
  max_turn_rate: 1.9
obstacles:
  - count: 40
    placement: {rule: grid, min_start_distance: 2.0}
    radius: 0.2
    max_speed: 0.2
    behaviour: {type: intention, full_speed_probability: 0.5, speed_noise: 0.15,
                heading_noise: 1.25, remove_radius: 1.0}
episode:
  dt: 1.0
  substeps: 20
  max_steps: 1000
  collision: contact
  seed: 1
  sensing_latency: 0
  action_set: code
reward: {goal: 100, collision: -100, out_of_bounds: -100, goal_tolerance: 0.3, gamma: 0.7}
expect:
  - {name: mcts_seed5, planner: mcts, params: {simulations: 10}, seed: 5, outcome: collision, collision: {body: obstacle, id: 23, step: 9, robot_moving: true}, hash: 56ab1db42059ecb5}
  - {name: vo_tree_seed5, planner: mcts_vo_tree, params: {simulations: 10}, seed: 5, outcome: success, contacts: 0, no_collision_while_moving: true, hash: a8d3ec4865160bc5}
  - {name: mcts_seed6, planner: mcts, params: {simulations: 10}, seed: 6, outcome: collision, collision: {body: obstacle, id: 11, step: 21, robot_moving: true}, hash: c676cf68faf6b529}
  - {name: vo_tree_seed6, planner: mcts_vo_tree, params: {simulations: 10}, seed: 6, outcome: collision, collision: {body: obstacle, id: 11, step: 21, robot_moving: false, fault: obstacle}, no_collision_while_moving: true, hash: 178092e7e4501ff6}
