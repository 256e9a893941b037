# The weight grid of docs/method.md 2.7 on the paper's scenario: input
# weight x speed weight, 20 seeds each, the DMPC methods and the bound.
name: paper_weights
description: paper.yaml, input weight {0.01, 0.1, 1} x speed weight {0.1, 1}, 20 seeds.
scenario: ../paper.yaml
methods: [predicted, worst-case, zero-delay, latest]
seeds: {first: 1, count: 20}
grid:
  control.weights.input: [0.01, 0.1, 1]
  control.weights.speed: [0.1, 1]
