# The viewer tests' scenario: one obstacle group of each scripted kind, an
# interior wall, so the page's colours by kind, walls and arrows are all drawn.
name: viewer_mixed
description: static, linear, waypoints, trefoil and intention obstacles, one interior wall
map: {width: 10, height: 10}
walls:
  - [[4.5, 8.0], [6.5, 8.0]]
robot: {start: [1, 1], heading: 0.785398, goal: [9, 9]}
obstacles:
  - {id: 0, position: [2.0, 6.0], max_speed: 0.0, behaviour: static}
  - {id: 1, position: [7.5, 2.0], max_speed: 0.0, behaviour: static}
  - {id: 2, position: [1.5, 8.5], max_speed: 0.2, behaviour: {type: linear, velocity: [0.15, 0.0]}}
  - {id: 3, position: [8.5, 4.5], max_speed: 0.3, behaviour: {type: waypoints, points: [[8.5, 4.5], [8.5, 7.0], [6.5, 6.0]], speed: 0.25}}
  - {id: 4, position: [5.0, 3.5], max_speed: 0.42, behaviour: {type: trefoil, direction: 1, phase: 0}}
  - {id: 5, position: [3.0, 3.0], max_speed: 0.2, behaviour: {type: intention, goal: [6.0, 6.0]}}
episode: {dt: 1.0, substeps: 20, max_steps: 60, collision: contact, seed: 1}
