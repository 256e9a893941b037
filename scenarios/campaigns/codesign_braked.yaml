# What the safety brake is worth without co-design (docs/method.md 2.6b):
# codesign_shared_cell.yaml's grid with every DMPC method braking by the
# emergency reading (control.safety_brake: emergency), so that codesign
# meets baselines that have the same brake. In codesign_shared_cell.yaml
# only codesign has it.
name: codesign_braked
description: shared_cell.yaml with control.safety_brake emergency for every method, five channel cells x input weight {0.01, 0.1, 1}, 20 seeds.
scenario: ../../scenarios/shared_cell.yaml
methods: [codesign, predicted, worst-case, zero-delay, latest]
seeds: {first: 1, count: 20}
set:
  control.safety_brake: emergency
grid:
  network.channel.p_success_good: [0.998, 0.99, 0.97, 0.95, 0.90]
  network.channel.p_success_bad:   [0.90,  0.70, 0.50, 0.30, 0.20]
  network.channel.p_good_to_bad:   [0.02,  0.03, 0.04, 0.05, 0.10]
  network.channel.p_bad_to_good:   [0.50,  0.40, 0.30, 0.20, 0.15]
  control.weights.input: [0.01, 0.1, 1]
zip:
  - [network.channel.p_success_good, network.channel.p_success_bad, network.channel.p_good_to_bad,
     network.channel.p_bad_to_good]
