# A stopped robot on a trefoil obstacle's path (§2's formula, direction +1,
# phase 0, from (5, 5)): the obstacle is at (7.09, 4.82) after 10 steps and
# (7.40, 4.95) after 11, within 0.5 m of the robot at (7.4, 5.3). The robot
# never moves: a collision that is the obstacle's fault.
name: trefoil_stopped
robot: {start: [7.4, 5.3], heading: 0.0, goal: [9.0, 9.0]}
obstacles:
  - {id: 0, position: [5.0, 5.0], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 0}}
episode: {max_steps: 60}
expect:
  planner: stop
  outcome: collision
  collision: {body: obstacle, id: 0, step: 10, robot_moving: false, fault: obstacle}
  warnings: 0
  hash: 12808e85460b2559
