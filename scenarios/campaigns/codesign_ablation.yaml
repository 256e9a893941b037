# codesign with each of its mechanisms switched off or back alone
# (docs/method.md 2.6a): the full method; the estimate from the message
# instead of the radar; the likely and the paper's phi-reliable commitment
# instead of none; the paper's per-hop deadlines instead of the path's; the
# paper's zero beyond a message's horizon instead of the held plan; the
# emergency reading of the safety brake and no brake (2.6b); and the
# session-15 method (likely commitment, estimate, emergency brake). On
# paper.yaml over the five cells of codesign.yaml and the three input
# weights, 10 seeds, against latest and worst-case. Its report has a row
# per variant; docs/results.md pools them per mechanism and cell from
# runs.csv (python/tandem_results, docs/python.md).
name: codesign_ablation
description: paper.yaml, codesign with one mechanism changed at a time, five channel cells x input weight {0.01, 0.1, 1}, 10 seeds.
scenario: ../paper.yaml
methods: [codesign, worst-case, latest]
seeds: {first: 1, count: 10}
grid:
  control.codesign.measure_predecessor: [true,  false, true,   true,     true,  true,  true,      true,  false]
  control.codesign.commitment:          [none,  none,  likely, reliable, none,  none,  none,      none,  likely]
  control.codesign.path_deadlines:      [true,  true,  true,   true,     false, true,  true,      true,  true]
  control.codesign.hold_beyond_horizon: [true,  true,  true,   true,     true,  false, true,      true,  true]
  control.codesign.safety_brake:        [sound, sound, sound,  sound,    sound, sound, emergency, off,   emergency]
  network.channel.p_success_good: [0.998, 0.99, 0.97, 0.95, 0.90]
  network.channel.p_success_bad:   [0.90,  0.70, 0.50, 0.30, 0.20]
  network.channel.p_good_to_bad:   [0.02,  0.03, 0.04, 0.05, 0.10]
  network.channel.p_bad_to_good:   [0.50,  0.40, 0.30, 0.20, 0.15]
  control.weights.input: [0.01, 0.1, 1]
zip:
  - [control.codesign.measure_predecessor, control.codesign.commitment, control.codesign.path_deadlines,
     control.codesign.hold_beyond_horizon, control.codesign.safety_brake]
  - [network.channel.p_success_good, network.channel.p_success_bad, network.channel.p_good_to_bad,
     network.channel.p_bad_to_good]
