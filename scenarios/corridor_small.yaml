# A small corridor of cells, for tests: three cells and ten platoons of ten.
# Written by scripts/make-corridor.py; edit that and run it again.
# 3 base stations every 2 km along the 20 km highway, 10
# platoons of 10 in its three lanes. Each vehicle is served by one cell
# at a time and hands over as it drives (network.cells, docs/method.md 1.7);
# the cells are joined by a wired backhaul, so a flow whose two ends are in
# different cells travels uplink, backhaul, downlink.
name: corridor_small
description: Ten platoons of ten over three cells with handover and backhaul.
seed: 1
steps: 200
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: p0
    lane: 0
    leader_position_m: 4400
    cruise_speed_mps: 25
    vehicles:
      - id: p0v1
      - id: p0v2
      - id: p0v3
      - id: p0v4
      - id: p0v5
      - id: p0v6
      - id: p0v7
      - id: p0v8
      - id: p0v9
      - id: p0v10
  - id: p1
    lane: 1
    leader_position_m: 4380
    cruise_speed_mps: 25
    vehicles:
      - id: p1v1
      - id: p1v2
      - id: p1v3
      - id: p1v4
      - id: p1v5
      - id: p1v6
      - id: p1v7
      - id: p1v8
      - id: p1v9
      - id: p1v10
  - id: p2
    lane: 2
    leader_position_m: 4360
    cruise_speed_mps: 25
    vehicles:
      - id: p2v1
      - id: p2v2
      - id: p2v3
      - id: p2v4
      - id: p2v5
      - id: p2v6
      - id: p2v7
      - id: p2v8
      - id: p2v9
      - id: p2v10
  - id: p3
    lane: 0
    leader_position_m: 4000
    cruise_speed_mps: 25
    vehicles:
      - id: p3v1
      - id: p3v2
      - id: p3v3
      - id: p3v4
      - id: p3v5
      - id: p3v6
      - id: p3v7
      - id: p3v8
      - id: p3v9
      - id: p3v10
  - id: p4
    lane: 1
    leader_position_m: 3980
    cruise_speed_mps: 25
    vehicles:
      - id: p4v1
      - id: p4v2
      - id: p4v3
      - id: p4v4
      - id: p4v5
      - id: p4v6
      - id: p4v7
      - id: p4v8
      - id: p4v9
      - id: p4v10
  - id: p5
    lane: 2
    leader_position_m: 3960
    cruise_speed_mps: 25
    vehicles:
      - id: p5v1
      - id: p5v2
      - id: p5v3
      - id: p5v4
      - id: p5v5
      - id: p5v6
      - id: p5v7
      - id: p5v8
      - id: p5v9
      - id: p5v10
  - id: p6
    lane: 0
    leader_position_m: 3600
    cruise_speed_mps: 25
    vehicles:
      - id: p6v1
      - id: p6v2
      - id: p6v3
      - id: p6v4
      - id: p6v5
      - id: p6v6
      - id: p6v7
      - id: p6v8
      - id: p6v9
      - id: p6v10
  - id: p7
    lane: 1
    leader_position_m: 3580
    cruise_speed_mps: 25
    vehicles:
      - id: p7v1
      - id: p7v2
      - id: p7v3
      - id: p7v4
      - id: p7v5
      - id: p7v6
      - id: p7v7
      - id: p7v8
      - id: p7v9
      - id: p7v10
  - id: p8
    lane: 2
    leader_position_m: 3560
    cruise_speed_mps: 25
    vehicles:
      - id: p8v1
      - id: p8v2
      - id: p8v3
      - id: p8v4
      - id: p8v5
      - id: p8v6
      - id: p8v7
      - id: p8v8
      - id: p8v9
      - id: p8v10
  - id: p9
    lane: 0
    leader_position_m: 3200
    cruise_speed_mps: 25
    vehicles:
      - id: p9v1
      - id: p9v2
      - id: p9v3
      - id: p9v4
      - id: p9v5
      - id: p9v6
      - id: p9v7
      - id: p9v8
      - id: p9v9
      - id: p9v10

references:
  - vehicle: p0v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p1v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p2v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p5v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}

control:
  horizon_steps: 5
  desired_gap_m: 15
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  leader_box_mps2: 1.5

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs1, x_m: 1000, y_m: 50, receiver_capacity: 100, transmitter_capacity: 100}
    - {id: bs2, x_m: 3000, y_m: 50, receiver_capacity: 100, transmitter_capacity: 100}
    - {id: bs3, x_m: 5000, y_m: 50, receiver_capacity: 100, transmitter_capacity: 100}
  cells: {hysteresis_db: 1, time_to_trigger_steps: 2, interruption_steps: 1}
  backhaul: {capacity: 40, latency_steps: 1, links: neighbours}
  channel:
    model: gilbert_elliott
    p_success_good: 0.998
    p_success_bad: 0.90
    p_good_to_bad: 0.02
    p_bad_to_good: 0.50
    path_loss: {midpoint_m: 1200, width_m: 100}
