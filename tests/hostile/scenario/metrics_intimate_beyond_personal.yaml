# expect: metrics.intimate_space: intimate_space (2 m) exceeds personal_space (1.2 m)
robot: {start: [1, 1], goal: [9, 9]}
metrics: {intimate_space: 2}
