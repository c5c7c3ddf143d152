# expect: max_gap: 0 is out of range [1, 1000000]
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/valid.txt, format: obsmat, fps: 15, max_gap: 0}
