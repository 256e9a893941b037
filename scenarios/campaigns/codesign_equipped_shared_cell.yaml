# What codesign's on-board mechanisms are worth without co-design
# on the contended cell (docs/method.md 2.6a, 2.6b):
# codesign_shared_cell.yaml's grid with every DMPC method
# given codesign's equipment: the predecessor measured on board
# (control.predecessor_state: measured), its last planned input held beyond
# a message's horizon (control.beyond_horizon: hold) and the sound safety
# brake (control.safety_brake: sound). What codesign still gains against
# these baselines is what the network's knowledge buys: path deadlines and
# the choice of commitment. Its twin on the paper's scenario is
# codesign_equipped.yaml.
name: codesign_equipped_shared_cell
description: shared_cell.yaml with every method measuring its predecessor, holding plans and braking by the sound reading, five channel cells x input weight {0.01, 0.1, 1}, 20 seeds.
scenario: ../../scenarios/shared_cell.yaml
methods: [codesign, predicted, worst-case, zero-delay, latest]
seeds: {first: 1, count: 20}
set:
  control.predecessor_state: measured
  control.beyond_horizon: hold
  control.safety_brake: sound
grid:
  network.channel.p_success_good: [0.998, 0.99, 0.97, 0.95, 0.90]
  network.channel.p_success_bad:   [0.90,  0.70, 0.50, 0.30, 0.20]
  network.channel.p_good_to_bad:   [0.02,  0.03, 0.04, 0.05, 0.10]
  network.channel.p_bad_to_good:   [0.50,  0.40, 0.30, 0.20, 0.15]
  control.weights.input: [0.01, 0.1, 1]
zip:
  - [network.channel.p_success_good, network.channel.p_success_bad, network.channel.p_good_to_bad,
     network.channel.p_bad_to_good]
