# The paper's domain as its text describes it: obstacles at speed
# U(-v_max/2, v_max/2) heading for random goals with +-0.05 rad noise, the
# text's action set (5 speeds in [0, v_max]), and the text's 100-step limit.
name: paper_text
description: AAMAS 2025 domain, the text's variant
map: {width: 10, height: 10}
robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9], radius: 0.3,
        max_speed: 0.3, min_speed: 0.0, max_turn_rate: 1.9}
obstacles:
  - count: 40
    placement: {rule: uniform, min_start_distance: 2.0}
    radius: 0.2
    max_speed: 0.2
    behaviour: {type: intention_text, heading_noise: 0.05, remove_radius: 1.0}
episode: {dt: 1.0, substeps: 20, max_steps: 100, collision: contact, seed: 1, action_set: text}
reward: {goal: 100, collision: -100, out_of_bounds: -100, goal_tolerance: 0.3, gamma: 0.7}
