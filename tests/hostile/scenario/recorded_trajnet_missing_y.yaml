# expect: trajnet_missing_y.ndjson:3: track.y
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/trajnet_missing_y.ndjson, format: trajnet, fps: 15}
