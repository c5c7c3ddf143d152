# Crossing: an obstacle crosses the robot's path from below, and the robot
# drives into its flank. Robot (2 + 0.3t, 5), obstacle (4, 3.5 + 0.2t):
# |d|^2 = 0.25 at 0.13t^2 - 1.8t + 6 = 0, t = 5.59 s (step 5). The robot's
# closing speed along the normal (0.19 m/s) exceeds the obstacle's (0.15).
name: crossing
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [4.0, 3.5], behaviour: {type: linear, velocity: [0.0, 0.2]}}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: collision
  collision: {body: obstacle, id: 0, step: 5, substep: [11, 13], robot_moving: true, fault: robot}
  hash: 6449d96fba52374d
