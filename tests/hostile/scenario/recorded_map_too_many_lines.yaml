# expect: map_many_lines.xml:10002: more than 10000 <Line> walls
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/valid.txt, format: obsmat, fps: 15, walls_from: ../recorded/map_many_lines.xml}
