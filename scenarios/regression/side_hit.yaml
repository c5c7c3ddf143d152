# Crossing, the other way round: the obstacle runs into the side of the
# moving robot. Robot (2 + 0.3t, 5), obstacle (5.3, 2.5 + 0.2t): they touch at
# t = 10.27 s with the obstacle below and a little ahead (normal (0.43, -0.9)):
# the obstacle closes at 0.18 m/s, the robot at 0.13, so a collision while
# moving that is the obstacle's fault.
name: side_hit
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [5.3, 2.5], behaviour: {type: linear, velocity: [0.0, 0.2]}}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: collision
  collision: {body: obstacle, id: 0, step: 10, robot_moving: true, fault: obstacle}
  hash: b7794ed89fa337e5
