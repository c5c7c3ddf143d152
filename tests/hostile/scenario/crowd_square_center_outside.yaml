# expect: obstacles[0].center: outside the map
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {generator: square_crossing, count: 4, side: 2, center: [50, 50], behaviour: orca}
