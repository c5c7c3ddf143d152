# No obstacles: the straight planner reaches the goal. Pins the step count and
# the discounted return of §1: after step k (0-based) the robot is
# 8 sqrt(2) - 0.3 (k + 1) from the goal, the reward is minus that over
# d_max = 10 sqrt(2), gamma = 0.7, and step 36 ends within 0.3 m (+100):
# sum_{k<36} 0.7^k r_k + 0.7^36 100 = -2.43097 + 0.00027 = -2.43070.
name: goal_reached
robot: {start: [1.0, 1.0], heading: 0.785398163397448, goal: [9.0, 9.0]}
episode: {max_steps: 100}
expect:
  planner: straight
  outcome: success
  steps: 37
  contacts: 0
  discounted_return: [-2.4308, -2.4306]
  hash: c43a0f483b268d61
