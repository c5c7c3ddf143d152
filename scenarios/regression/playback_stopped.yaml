# Playback and the reference's step-end check: a stopped robot, an obstacle
# replayed from data/approach.csv coming at it at 0.2 m/s along y = 5. The
# step-end check sees the centres within 0.5 m first at t = 13 (x = 2.4): a
# collision in step 12. Obstacle 1 leaves after step 5 (its rows end there).
name: playback_stopped
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 9.0]}
obstacles:
  - {playback: data/approach.csv, radius: 0.2, max_speed: 0.2}
episode: {max_steps: 40, collision: step_end}
expect:
  planner: stop
  outcome: collision
  collision: {body: obstacle, id: 0, step: 12, substep: 20, robot_moving: false, fault: obstacle}
  no_collision_while_moving: true
  warnings: 0
  hash: 7237960bb5ec35e5
