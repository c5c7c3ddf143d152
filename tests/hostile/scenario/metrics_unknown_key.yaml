# expect: metrics.near_mis: unknown key
robot: {start: [1, 1], goal: [9, 9]}
metrics: {near_mis: 0.3}
