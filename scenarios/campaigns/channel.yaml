# From the good cell that paper.yaml uses, through the cell paper.yaml first
# had (success 0.95 / 0.30, transitions 0.05 / 0.20), to a bad one: the four
# Gilbert-Elliott parameters move together (zip), 20 seeds each.
name: channel
description: paper.yaml over five Gilbert-Elliott cells from good to bad, 20 seeds.
scenario: ../paper.yaml
methods: [predicted, worst-case, zero-delay, latest]
seeds: {first: 1, count: 20}
grid:
  network.channel.p_success_good: [0.998, 0.99, 0.97, 0.95, 0.90]
  network.channel.p_success_bad:   [0.90,  0.70, 0.50, 0.30, 0.20]
  network.channel.p_good_to_bad:   [0.02,  0.03, 0.04, 0.05, 0.10]
  network.channel.p_bad_to_good:   [0.50,  0.40, 0.30, 0.20, 0.15]
zip:
  - [network.channel.p_success_good, network.channel.p_success_bad, network.channel.p_good_to_bad,
     network.channel.p_bad_to_good]
