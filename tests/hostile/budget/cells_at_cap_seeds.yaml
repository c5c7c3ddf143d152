# Exactly the cell cap (10^6) as one planner on 10^6 seeds: must plan within
# the budget (tests/hostile/run.sh, "Budgets").
seeds: {from: 0, count: 1000000}
planners: [stop]
scenarios: [../../../scenarios/static.yaml]
