# The same encounter under the reference's step-end check: the contact is
# recorded (and flagged missed_by_step_end) but the episode goes on and ends
# in success. This is the blind spot the contact mode closes.
name: missed_by_step_end_reference
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [2.25, 5.49], behaviour: {type: linear, velocity: [-0.2, 0.0]}}
episode: {max_steps: 60, collision: step_end}
expect:
  planner: straight
  outcome: success
  contacts: 1
  contacts_missed_by_step_end: 1
  hash: 9361d24fddc89ea5
