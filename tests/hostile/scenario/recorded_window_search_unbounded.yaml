# expect: window_stride: the search for a window start clear of the robot would try
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 0.4, substeps: 4, max_steps: 20}
obstacles:
  - {recorded: ../recorded/standing_far_frames.txt, format: obsmat, fps: 15, window_stride: 1000000000, start_clearance: 1000}
