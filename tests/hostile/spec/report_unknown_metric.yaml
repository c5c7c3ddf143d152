# expect: report.figures[0].metric
seeds: [1]
planners: [stop]
scenarios: [../../../scenarios/static.yaml]
report:
  figures: [{name: a, planners: [stop], metric: warp}]
