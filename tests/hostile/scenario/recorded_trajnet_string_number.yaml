# expect: trajnet_string_number.ndjson:2: track.x
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/trajnet_string_number.ndjson, format: trajnet, fps: 15}
