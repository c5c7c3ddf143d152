# Exactly the cell cap (10^6) as 1000 seeds x a 10x10x10 grid: it took 3.7 GB
# and ended in bad_alloc before cells shared their grid point's settings;
# now it must plan within the budget (tests/hostile/run.sh, "Budgets").
seeds: {from: 0, count: 1000}
planners:
  - name: mcts
    grid: {simulations: [1,2,3,4,5,6,7,8,9,10], depth: [1,2,3,4,5,6,7,8,9,10], c: [0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1.0]}
scenarios: [../../../scenarios/static.yaml]
