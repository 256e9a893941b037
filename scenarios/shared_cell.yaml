# Two platoons side by side share one base station whose receiver and
# transmitter serve two hops per step each: four flows contend for it, so
# delays grow and vary, and R-PNC's predictions matter.
name: shared_cell
description: Two three-vehicle platoons in adjacent lanes share one base station serving two hops each way per step.
seed: 1
steps: 80
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: left
    lane: 1
    leader_position_m: 200
    cruise_speed_mps: 25
    vehicles:
      - id: a1
      - id: a2
      - id: a3
  - id: right
    lane: 0
    leader_position_m: 190
    cruise_speed_mps: 25
    vehicles:
      - id: b1
      - id: b2
      - id: b3

references:
  - vehicle: a1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.5, announced_steps_ahead: 0}
      - {step: 40, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: b1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.5, announced_steps_ahead: 0}
      - {step: 45, accel_mps2: 0.0, announced_steps_ahead: 5}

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
    - {id: bs, x_m: 400, y_m: 50, receiver_capacity: 2, transmitter_capacity: 2}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
