# Overtaking: a slower obstacle ahead moves the same way (0.1 m/s against the
# robot's 0.3). Gap 3.55 - 2.0 - 0.5 = 1.05 m closing at 0.2 m/s: contact at
# t = 5.25 s (step 5, sub-step 5 or 6). The obstacle moves away along the
# normal, so the whole closing speed is the robot's.
name: overtaking
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [3.55, 5.0], behaviour: {type: linear, velocity: [0.1, 0.0]}}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: collision
  collision: {body: obstacle, id: 0, step: 5, substep: [5, 6], robot_moving: true, fault: robot}
  hash: 4c2e4adbd62bc801
