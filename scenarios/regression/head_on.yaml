# Head-on: the robot drives straight at an obstacle coming the other way.
# Gap 3.965 - 2.0 - 0.5 = 1.465 m, closing at 0.3 + 0.2 m/s: contact at
# t = 2.93 s, in macro-step 2 (t in [2, 3)), sub-step 19 of 20.
name: head_on
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [3.965, 5.0], behaviour: {type: linear, velocity: [-0.2, 0.0]}}
episode: {max_steps: 50}
expect:
  planner: straight
  seed: 1
  outcome: collision
  collision: {body: obstacle, id: 0, step: 2, substep: [18, 20], robot_moving: true, fault: robot}
  hash: 16828302d55a6295
