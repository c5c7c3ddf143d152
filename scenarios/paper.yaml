# The paper's domain as the authors' code runs it (REFERENCE.md §1-§3):
# 10x10 m map with border walls only, robot from (1,1) to (9,9), 40 obstacles
# on integer grid points moving towards random map corners ("intention").
name: paper
description: AAMAS 2025 domain, the code's variant (intention obstacles, code action set)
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
