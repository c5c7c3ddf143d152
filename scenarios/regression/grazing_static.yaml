# Grazing, no contact: the robot passes a static obstacle whose centre is
# 0.51 m off its line, 1 cm more than the sum of the radii. Box2D must report
# no contact; the closest step-end gap is 2 cm (at t = 7 s, x = 4.1).
name: grazing_static
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [4.0, 5.51], behaviour: static}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: success
  steps: 23
  contacts: 0
  min_clearance: [0.015, 0.025]
  no_collision_while_moving: true
  hash: 4f88b905c0e1475d
