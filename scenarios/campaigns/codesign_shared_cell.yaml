# Where co-design pays (docs/results.md), on shared_cell.yaml: two platoons
# whose four scheduled flows contend for one base station, over the five
# Gilbert-Elliott cells of channel.yaml, from good to bad (zip), times the
# input weights, 20 seeds, codesign against the paper's predicted and the
# baselines. Its twin on the paper's own scenario is codesign.yaml.
# Read it with
#   tandem campaign report DIR --by network.channel.p_success_good
name: codesign_shared_cell
description: shared_cell.yaml, five channel cells x input weight {0.01, 0.1, 1}, 20 seeds; codesign against predicted, worst-case, zero-delay and latest.
scenario: ../../scenarios/shared_cell.yaml
methods: [codesign, predicted, worst-case, zero-delay, latest]
seeds: {first: 1, count: 20}
grid:
  network.channel.p_success_good: [0.998, 0.99, 0.97, 0.95, 0.90]
  network.channel.p_success_bad:   [0.90,  0.70, 0.50, 0.30, 0.20]
  network.channel.p_good_to_bad:   [0.02,  0.03, 0.04, 0.05, 0.10]
  network.channel.p_bad_to_good:   [0.50,  0.40, 0.30, 0.20, 0.15]
  control.weights.input: [0.01, 0.1, 1]
zip:
  - [network.channel.p_success_good, network.channel.p_success_bad, network.channel.p_good_to_bad,
     network.channel.p_bad_to_good]
