# What the reproduction's choices do to the headline numbers: the paper's
# domain under four variants of one setting each (docs/results.md, "why"):
#   contact      vomcts' default: a Box2D contact in any sub-step ends the episode
#   step_end     the reference's check: centre distance at step ends only
#   lag1         one step of sensing lag (planners see obstacles one step old)
#   text_actions the paper text's action set (5 speeds in [0, v_max], no reversing)
#   vomcts sweep experiments/semantics.yaml --out runs/semantics && vomcts report runs/semantics
name: semantics
description: paper.yaml under contact / step-end collisions, sensing lag, and the text's action set
scenarios:
  - {name: contact, file: ../scenarios/paper.yaml}
  - {name: step_end, file: ../scenarios/paper.yaml, overrides: {episode: {collision: step_end}}}
  - {name: lag1, file: ../scenarios/paper.yaml, overrides: {episode: {sensing_latency: 1}}}
  - {name: text_actions, file: ../scenarios/paper.yaml, overrides: {episode: {action_set: text}}}
seeds: {from: 0, count: 50}
planners:
  - name: mcts_vo_tree
    grid: {simulations: [10, 100]}
  - name: mcts
    grid: {simulations: [10, 100]}
  - vo_planner
report:
  x: simulations
  x_label: "m (MCTS simulations per step)"
