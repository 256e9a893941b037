# The DMPC methods on a small corridor of cells (docs/method.md 1.7): ten
# platoons of ten over three cells, handing over as they drive, 10 seeds
# (50 runs, about 4 minutes on two cores). docs/results.md "A corridor".
name: corridor_small
description: corridor_small.yaml, 10 seeds, the five DMPC methods across handovers.
scenario: ../corridor_small.yaml
methods: [predicted, worst-case, zero-delay, latest, codesign]
seeds: {first: 1, count: 10}
