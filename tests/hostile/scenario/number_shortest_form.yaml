# expect: reward.gamma: 1.2 is out of range [0, 1]
robot: {start: [1, 1], goal: [9, 9]}
reward: {gamma: 1.2}
