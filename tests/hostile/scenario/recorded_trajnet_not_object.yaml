# expect: trajnet_not_object.ndjson:2: not a JSON object
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/trajnet_not_object.ndjson, format: trajnet, fps: 15}
