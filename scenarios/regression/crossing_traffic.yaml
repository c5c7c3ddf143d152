# Crossing traffic: three obstacles cross the robot's line at x = 3, 5 and 7.
# The first crosses well ahead of the robot, the second well behind it; the
# third reaches y = 5 when the robot does (t = 20 s) and is the one hit. Pins
# that the report names the right body among several.
name: crossing_traffic
robot: {start: [1.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [3.0, 4.6], behaviour: {type: linear, velocity: [0.0, 0.2]}}
  - {id: 1, position: [5.0, 8.6], behaviour: {type: linear, velocity: [0.0, -0.2]}}
  - {id: 2, position: [7.0, 1.0], behaviour: {type: linear, velocity: [0.0, 0.2]}}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: collision
  collision: {body: obstacle, id: 2, step: [17, 19], robot_moving: true}
  hash: a64eec578a2e2c70
