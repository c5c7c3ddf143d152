# 40 static obstacles placed uniformly (per seed), away from start and goal:
# a safety check for the VO planners, which must never collide here.
name: static
description: 40 static obstacles, uniform placement
map: {width: 10, height: 10}
robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9]}
obstacles:
  - count: 40
    placement: {rule: uniform, min_start_distance: 1.0, min_goal_distance: 1.0}
    radius: 0.2
    max_speed: 0.0
    behaviour: static
episode: {dt: 1.0, substeps: 20, max_steps: 300, collision: contact, seed: 1}
