# VO planners surviving a dense static field: 60 static obstacles (half as
# many again as scenarios/static.yaml) placed uniformly per seed, away from
# start and goal. Static obstacles are exactly what VO guarantees safety
# against: no VO planner may touch one, in any seed; reaching the goal within
# 300 steps is not asked (mcts_vo_tree often times out here), but moving is:
# each case travels at least 5 m, so a planner that stood still (which never
# touches anything either) fails.
name: vo_dense_static
map: {width: 10, height: 10}
robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9]}
obstacles:
  - count: 60
    placement: {rule: uniform, min_start_distance: 1.0, min_goal_distance: 1.0}
    radius: 0.2
    max_speed: 0.0
    behaviour: static
episode: {dt: 1.0, substeps: 20, max_steps: 300, collision: contact, seed: 1}
expect:
  - {name: vo_planner, planner: vo_planner, seeds: [1, 2, 3, 4, 5, 6, 7, 8], outcome: [success, timeout], contacts: 0, no_collision_while_moving: true, path_length: {at_least: 5.0}}
  - {name: mcts_vo_tree, planner: mcts_vo_tree, seeds: [1, 2, 3, 4, 5, 6, 7, 8], outcome: [success, timeout], contacts: 0, no_collision_while_moving: true, path_length: {at_least: 5.0}}
  - {name: mcts_vo2, planner: mcts_vo2, params: {simulations: 50}, seeds: [1, 2, 3, 4, 5, 6, 7, 8], outcome: [success, timeout], contacts: 0, no_collision_while_moving: true, path_length: {at_least: 5.0}}
  - {name: vo_planner_pinned, planner: vo_planner, seed: 1, hash: cf0253b060cd6f32}
  - {name: mcts_vo_tree_pinned, planner: mcts_vo_tree, seed: 1, hash: d16de299271a4142}
  - {name: mcts_vo2_pinned, planner: mcts_vo2, params: {simulations: 50}, seed: 1, hash: 3850d14a37a632c5}
