# A corridor between two interior walls with head-on traffic: obstacles loop
# along the corridor against the robot's direction of travel.
name: corridor
description: interior walls forming a 2 m corridor, head-on traffic
map: {width: 10, height: 10}
walls:
  - [[1.5, 4.0], [8.5, 4.0]]
  - [[1.5, 6.0], [8.5, 6.0]]
robot: {start: [1.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [8.0, 4.6], behaviour: {type: waypoints, speed: 0.2, points: [[0.5, 4.6], [0.5, 1.0], [9.5, 1.0], [9.5, 4.6]]}}
  - {id: 1, position: [6.0, 5.4], behaviour: {type: waypoints, speed: 0.15, points: [[0.5, 5.4], [0.5, 9.0], [9.5, 9.0], [9.5, 5.4]]}}
  - {id: 2, position: [9.0, 5.0], behaviour: {type: waypoints, speed: 0.2, points: [[0.5, 5.0], [0.5, 8.0], [9.5, 8.0], [9.5, 5.0]]}}
  - {id: 3, position: [4.0, 4.5], behaviour: {type: waypoints, speed: 0.1, points: [[0.5, 4.5], [0.5, 2.0], [9.5, 2.0], [9.5, 4.5]]}}
  - count: 8
    placement: {rule: uniform, min_start_distance: 1.5, min_goal_distance: 1.5}
    behaviour: {type: linear, velocity: [0.0, 0.15]}
episode: {dt: 1.0, substeps: 20, max_steps: 300, collision: contact, seed: 1}
