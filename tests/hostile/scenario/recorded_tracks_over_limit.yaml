# expect: many_ids.txt:100001: more than 100000 pedestrians
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/many_ids.txt, format: obsmat, fps: 15}
