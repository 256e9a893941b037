# What the held plan is worth without co-design (docs/method.md 2.6a):
# codesign.yaml's grid with every DMPC method holding its predecessor's last
# planned input beyond a message's horizon (control.beyond_horizon: hold),
# so that codesign meets baselines that know the same trick. The paper's
# methods run with the paper's reading (zero) in codesign.yaml.
name: codesign_held
description: paper.yaml with control.beyond_horizon hold for every method, five channel cells x input weight {0.01, 0.1, 1}, 20 seeds.
scenario: ../paper.yaml
methods: [codesign, predicted, worst-case, zero-delay, latest]
seeds: {first: 1, count: 20}
set:
  control.beyond_horizon: hold
grid:
  network.channel.p_success_good: [0.998, 0.99, 0.97, 0.95, 0.90]
  network.channel.p_success_bad:   [0.90,  0.70, 0.50, 0.30, 0.20]
  network.channel.p_good_to_bad:   [0.02,  0.03, 0.04, 0.05, 0.10]
  network.channel.p_bad_to_good:   [0.50,  0.40, 0.30, 0.20, 0.15]
  control.weights.input: [0.01, 0.1, 1]
zip:
  - [network.channel.p_success_good, network.channel.p_success_bad, network.channel.p_good_to_bad,
     network.channel.p_bad_to_good]
