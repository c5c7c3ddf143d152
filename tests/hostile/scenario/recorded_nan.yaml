# expect: nan.txt:3: field 3 is not finite
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/nan.txt, format: obsmat, fps: 15}
