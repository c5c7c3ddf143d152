# expect: obstacles[0]: cannot place 400 pedestrians
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {generator: circle_crossing, count: 400, radius: 0.3, circle_radius: 3, behaviour: orca}
