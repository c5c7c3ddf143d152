# 40 static obstacles placed uniformly per seed (as scenarios/static.yaml) and
# a robot that stays put: a timeout with no contact. The hash pins the
# placement stream for three seeds.
name: stop_static_field
robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9]}
obstacles:
  - count: 40
    placement: {rule: uniform, min_start_distance: 1.0, min_goal_distance: 1.0}
    radius: 0.2
    max_speed: 0.0
    behaviour: static
episode: {max_steps: 20}
expect:
  - {name: seed1, planner: stop, seed: 1, outcome: timeout, steps: 20, contacts: 0, min_clearance: {at_least: 0.0}, hash: 5dd3363ec25bac0e}
  - {name: seed2, planner: stop, seed: 2, outcome: timeout, steps: 20, contacts: 0, min_clearance: {at_least: 0.0}, hash: e1b0fbb382876e2f}
  - {name: seed3, planner: stop, seed: 3, outcome: timeout, steps: 20, contacts: 0, min_clearance: {at_least: 0.0}, hash: 97f995c9e4f8e593}
