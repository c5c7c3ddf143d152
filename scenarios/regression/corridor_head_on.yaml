# Head-on in a corridor: interior walls at y = 4 and y = 6 leave a 2 m lane;
# a waypoint obstacle comes down the lane against the robot. The straight
# planner hits the obstacle, not the walls: gap 7.9 - 1.0 - 0.5 = 6.4 m
# closing at 0.5 m/s, contact at t = 12.8 s.
name: corridor_head_on
walls:
  - [[1.5, 4.0], [8.5, 4.0]]
  - [[1.5, 6.0], [8.5, 6.0]]
robot: {start: [1.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [7.9, 5.0], behaviour: {type: waypoints, speed: 0.2, points: [[0.5, 5.0], [0.5, 8.0], [9.5, 8.0], [9.5, 5.0]]}}
episode: {max_steps: 60}
expect:
  planner: straight
  outcome: collision
  collision: {body: obstacle, id: 0, step: 12, robot_moving: true, fault: robot}
  hash: 860b56580d19962f
