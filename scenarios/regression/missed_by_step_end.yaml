# A contact the step-end check misses: head-on with a 0.49 m lateral offset,
# the discs overlap for 0.4 s around t = 0.5 s and are apart again at the
# step end (t = 1 s). Contact mode ends the episode on it.
name: missed_by_step_end
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [2.25, 5.49], behaviour: {type: linear, velocity: [-0.2, 0.0]}}
episode: {max_steps: 60, collision: contact}
expect:
  planner: straight
  outcome: collision
  collision: {body: obstacle, id: 0, step: 0, substep: [5, 11], missed_by_step_end: true}
  contacts_missed_by_step_end: 1
  hash: 5825f82284990229
