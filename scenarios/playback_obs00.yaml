# Replays the reference's obstacle trajectories for scenario 0 (REFERENCE.md §2)
# with the reference's step-end collision check, for like-for-like comparison.
# The path is relative to this file: the paper folder sits beside the project.
name: playback_obs00
description: the reference's obstacle motion of scenario 0 (obs_00.csv)
map: {width: 10, height: 10}
robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9], min_speed: -0.1}
obstacles:
  - {playback: ../../shared/paper/obstacles/obs_00.csv, radius: 0.2, max_speed: 0.2}
episode: {dt: 1.0, substeps: 20, max_steps: 1000, collision: step_end, seed: 1}
