# The dashboard test's sweep: three planners on the viewer scenario, six seeds,
# records kept (a row then opens its replay page).
name: viewer_sweep
description: straight, stop and vo_planner on tests/viewer/mixed.yaml
scenarios:
  - mixed.yaml
seeds: {from: 0, count: 6}
planners:
  - straight
  - stop
  - vo_planner
records: true
