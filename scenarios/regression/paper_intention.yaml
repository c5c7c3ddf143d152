# The paper's domain (a copy of ../paper.yaml: 40 intention obstacles on the
# grid) with episodes pinned per seed: the straight planner drives into
# obstacles, and a stopped robot is eventually hit (the obstacle's fault).
# These pin the placement and intention streams end to end.
name: paper_intention
description: the paper domain with pinned straight and stop episodes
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
  - {name: straight1, planner: straight, seed: 1, outcome: collision, collision: {body: obstacle, id: 25, step: 15, robot_moving: true}, hash: cf364beba7d7a544}
  - {name: straight2, planner: straight, seed: 2, outcome: collision, collision: {body: obstacle, id: 34, step: 6, robot_moving: true}, hash: 839a8c3920b946c4}
  - {name: straight3, planner: straight, seed: 3, outcome: collision, collision: {body: obstacle, id: 9, step: 6, robot_moving: true}, hash: 26bf61ef106c32ac}
  - {name: stop5, planner: stop, seed: 5, outcome: collision, collision: {body: obstacle, id: 23, step: 20, robot_moving: false, fault: obstacle}, no_collision_while_moving: true, hash: f2142ca80a37e644}
