# expect: metrics.personal_space
robot: {start: [1, 1], goal: [9, 9]}
metrics: {personal_space: 1e9}
