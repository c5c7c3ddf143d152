# expect: valid.txt: pedestrian 1 moves at up to 1.0000000000000033 m/s, above its declared max_speed 0.5 (planners trust max_speed)
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/valid.txt, format: obsmat, fps: 15, max_speed: 0.5}
