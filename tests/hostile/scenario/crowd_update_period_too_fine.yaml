# expect: crowd updates per step; at most 1000 are allowed
map: {width: 10, height: 10}
robot: {start: [1, 1], goal: [9, 9]}
episode: {dt: 100, substeps: 200, max_steps: 2}
crowd: {update_period: 0.0001}
obstacles:
  - {position: [5, 5], radius: 0.3, max_speed: 1.0, behaviour: {type: orca, goal: [2, 8]}}
