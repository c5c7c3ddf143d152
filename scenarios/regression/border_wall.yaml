# Wall contact at a map border: the goal sits on the right border and the
# goal tolerance is 0.1 m, so the robot's disc (r 0.3) touches the border
# (x = 9.7) before its centre gets within 0.1 m of the goal: out of bounds,
# the contact is with border wall 1 (borders: 0 bottom, 1 right, 2 top, 3 left).
name: border_wall
robot: {start: [8.0, 5.0], heading: 0.0, goal: [10.0, 5.0]}
reward: {goal_tolerance: 0.1}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: out_of_bounds
  collision: {body: wall, id: 1, step: 5, robot_moving: true}
  hash: 145e5f13c5748d7b
