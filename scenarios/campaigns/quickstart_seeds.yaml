# A campaign small enough to try at once (15 runs, a few seconds on two
# cores): the quickstart scenario under three methods over five seeds.
name: quickstart_seeds
description: quickstart.yaml, 5 seeds, predicted against its two baselines.
scenario: ../quickstart.yaml
methods: [predicted, worst-case, latest]
seeds: {first: 1, count: 5}
