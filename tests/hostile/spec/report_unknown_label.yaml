# expect: report.figures[0].planners
seeds: [1]
planners: [stop]
scenarios: [../../../scenarios/static.yaml]
report:
  figures: [{name: a, planners: [nosuch]}]
