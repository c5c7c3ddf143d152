# expect: one_frame.txt: every annotation is at one time
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/one_frame.txt, format: obsmat, fps: 15}
