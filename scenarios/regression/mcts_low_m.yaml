# Plain MCTS (no VO) at a low simulation budget, m = 10, collides: in
# scenarios/static.yaml's field (40 static obstacles) with seed 1 it drives
# into obstacle 34 in step 47 while moving. The VO planners never do in this
# kind of field (vo_dense_static.yaml); this pins the contrast, and the exact
# episode, for the baseline the paper compares against.
name: mcts_low_m
map: {width: 10, height: 10}
robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9]}
obstacles:
  - count: 40
    placement: {rule: uniform, min_start_distance: 1.0, min_goal_distance: 1.0}
    radius: 0.2
    max_speed: 0.0
    behaviour: static
episode: {dt: 1.0, substeps: 20, max_steps: 300, collision: contact, seed: 1}
expect:
  - name: static_m10
    planner: mcts
    params: {simulations: 10}
    seed: 1
    outcome: collision
    collision: {body: obstacle, id: 34, step: 47, robot_moving: true, fault: robot}
    hash: c77f2d390681e61d
