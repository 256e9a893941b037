# A short run to check a set-up: three vehicles on the highway; the leader
# accelerates for 3 s, then brakes back to cruise speed.
name: quickstart
description: Three-vehicle platoon on the straight highway, leader speeds up and back.
seed: 1
steps: 100
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: p1
    lane: 0
    leader_position_m: 100
    cruise_speed_mps: 25
    vehicles:
      - id: v1
      - id: v2
      - id: v3

references:
  - vehicle: v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.5}
      - {step: 20, accel_mps2: -1.5, announced_steps_ahead: 5}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}

control:
  horizon_steps: 5
  desired_gap_m: 10

network:
  base_stations:
    - {id: bs, x_m: 300, y_m: 50, receiver_capacity: 2, transmitter_capacity: 2}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
