# expect: report.figures[1].name: 'x' would write x_metric_success.png, as report.figures[0] ('x_metric') does
seeds: [1]
planners: [stop, straight]
scenarios: [../../../scenarios/static.yaml]
report:
  figures:
    - {name: x_metric, planners: [stop]}
    - {name: x, planners: [straight], metric: success}
