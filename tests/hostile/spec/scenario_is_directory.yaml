# expect: is a directory, not a file
seeds: [1]
planners: [stop]
scenarios: [../../../scenarios/regression]
