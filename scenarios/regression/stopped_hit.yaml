# A stopped robot hit by an obstacle: the robot never moves (planner stop),
# the obstacle drives into it. Gap 1.03 m at 0.2 m/s: contact at t = 5.15 s.
# It is a collision (the episode ends, -100) but not one while moving: the
# paper's collision rate does not count it, and the fault is the obstacle's.
name: stopped_hit
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 4, position: [3.53, 5.0], behaviour: {type: linear, velocity: [-0.2, 0.0]}}
episode: {max_steps: 60}
expect:
  planner: stop
  outcome: collision
  collision: {body: obstacle, id: 4, step: 5, substep: [3, 4], robot_moving: false, fault: obstacle}
  no_collision_while_moving: true
  hash: f11f222ef9e92a46
