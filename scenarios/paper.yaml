# The paper's scenario (Hahn et al., "Distributed MPC with Prediction of
# Time-Varying Communication Delay", sec. 5; docs/method.md 2.7).
#
# Three vehicles, H = 5, tau_bar = 4, tau^{2,3} pinned to 1, and tau^{1,2}
# from R-PNC, forced to 4 for the packets sent at k = 10..13 so that
# d_14^{2,1} = 4 (docs/method.md 2.7: forcing k = 10 alone is overtaken by later,
# faster packets). "Everything starts at zero": the paper's positions and
# speeds are deviations, here from a platoon cruising at 25 m/s with the
# desired gap, because SUMO vehicles cannot drive backwards (docs/method.md 3).
#
# Weights and run length. The paper gives neither. They were fixed when this
# file was written, before any method's comparison existed, and are not to be
# tuned against the paper's table:
# - position 1, speed 1: relative position (m) and speed (m/s) errors of a few
#   units are equally bad; the relative-state box is +-10 in both.
# - input 0.1: an acceleration of 1 m/s^2 costs as much as a position error
#   of about 0.3 m, so the controllers move rather than lag, while the input
#   term still keeps them from chattering at the bound of 4 m/s^2.
# - 60 steps (18 s): both reference steps (k = 10 and k = 40) and 20 steps of
#   settling after the second.
# docs/results.md reports the sensitivity to the input and speed weights.
name: paper
description: The paper's three-vehicle platoon; the leader's reference steps to 1.5 at k = 10 unannounced and back to 0 at k = 40, announced.
seed: 1
steps: 60
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: platoon
    lane: 0
    leader_position_m: 200
    cruise_speed_mps: 25
    vehicles:
      - id: cps1
      - id: cps2
      - id: cps3

references:
  - vehicle: cps1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.5, announced_steps_ahead: 0}
      - {step: 40, accel_mps2: 0.0, announced_steps_ahead: 5}

control:
  horizon_steps: 5
  desired_gap_m: 10
  input_bounds: {min_mps2: -4, max_mps2: 4}
  relative_state_bounds: {position_m: 10, speed_mps: 10}
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  # b_lead (docs/method.md 2.5): at least the largest unannounced jump of the
  # reference (1.5), so that the leader can follow it under worst-case.
  leader_box_mps2: 1.5

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: cn4, x_m: 300, y_m: 50}
  # A good cell, so that R-PNC can keep tau^{1,2} within tau_bar = 4 as the
  # paper assumes: in the good state one attempt per hop reaches sqrt(phi)
  # (docs/method.md 1.3; two hops through cn4), so the delay is mostly the two-step
  # minimum; a bad spell (one in fifty steps starts one, mean length 2 steps)
  # needs two or three attempts per hop.
  channel:
    model: gilbert_elliott
    p_success_good: 0.998
    p_success_bad: 0.90
    p_good_to_bad: 0.02
    p_bad_to_good: 0.50
  flows:
    - {from: cps1, to: cps2}
    - {from: cps2, to: cps3, fixed_delay_steps: 1}
  forced_delays:
    - {from: cps1, to: cps2, sent_step: 10, delay_steps: 4}
    - {from: cps1, to: cps2, sent_step: 11, delay_steps: 4}
    - {from: cps1, to: cps2, sent_step: 12, delay_steps: 4}
    - {from: cps1, to: cps2, sent_step: 13, delay_steps: 4}
