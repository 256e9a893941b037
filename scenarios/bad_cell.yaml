# A base station 3 km away over a bad channel: with path loss and long bad
# spells, reliable schedules rarely fit in the horizon, predicted delays are
# long, and best-effort attempts carry much of the information.
name: bad_cell
description: The paper's platoon under a distant base station and a bad Gilbert-Elliott channel.
seed: 1
steps: 80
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
      - id: c1
      - id: c2
      - id: c3

references:
  - vehicle: c1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.5, announced_steps_ahead: 0}
      - {step: 40, accel_mps2: 0.0, announced_steps_ahead: 5}

control:
  horizon_steps: 5
  # 15 m, so that the relative-state box (+-10 m) keeps at least 5 m between
  # bumpers even at its edge; paper.yaml keeps the paper's zero-gap reading.
  desired_gap_m: 15
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  leader_box_mps2: 1.5

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs, x_m: 3000, y_m: 500}
  channel:
    model: gilbert_elliott
    p_success_good: 0.95
    p_success_bad: 0.40
    p_good_to_bad: 0.10
    p_bad_to_good: 0.20
    path_loss: {midpoint_m: 3500, width_m: 400}
