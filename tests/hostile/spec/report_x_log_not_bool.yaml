# expect: report.x_log
seeds: [1]
planners: [{name: mcts, grid: {simulations: [10, 20]}}]
scenarios: [../../../scenarios/static.yaml]
report: {x: simulations, x_label: "robot's m", x_log: maybe}
