# The paper's scenario with a relative position box of +-3 m instead of
# +-10 m: the smallest box at which the robust rows of the followers'
# problems bind (on paper.yaml they never do: a box of +-1000 gives the same
# numbers). Everything else is paper.yaml's. Here the disturbance feedback,
# and so the predicted ages that shape it, matter (docs/results.md); setting
# control.disturbance_feedback: false shows by how much.
name: tight_box
description: The paper's scenario with a relative position box of +-3 m, where the robust constraints bind.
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
  relative_state_bounds: {position_m: 3, speed_mps: 10}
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
