# Grazing head-on, no contact: an obstacle comes the other way on a line
# 0.51 m beside the robot's (1 cm of clearance at the pass).
name: grazing_head_on
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [6.0, 4.49], behaviour: {type: linear, velocity: [-0.2, 0.0]}}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: success
  contacts: 0
  min_clearance: [0.0, 0.06]
  hash: e77402a8428f8dbe
