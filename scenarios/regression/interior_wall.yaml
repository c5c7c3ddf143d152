# Wall contact with an interior wall between start and goal: a collision with
# wall 4 (the first interior wall). The disc reaches x = 4.7 at t = 8.83 s.
name: interior_wall
walls:
  - [[5.0, 2.0], [5.0, 8.0]]
robot: {start: [2.05, 5.0], heading: 0.0, goal: [9.0, 5.0]}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: collision
  collision: {body: wall, id: 4, step: 8, substep: [16, 18], robot_moving: true, fault: robot}
  hash: fb853b0d10e97b61
