# Ten platoons of five share one base station that serves 20 hops each way
# per step: 40 flows for 20 hops, so the cell is contended and R-PNC solves
# its whole MILP most steps. Platoons run in the three lanes, 300 m apart
# in each; the front platoon of lane 0 follows the paper's reference, that
# of lane 1 brakes, the others cruise. For the speed of a crowded cell
# (docs/benchmarks.md), and as a start for studies of many platoons.
name: ten_platoons
description: Ten five-vehicle platoons in three lanes share one base station serving 20 hops each way per step.
seed: 1
steps: 100
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: p0
    lane: 0
    leader_position_m: 3000
    cruise_speed_mps: 25
    vehicles:
      - id: p0v1
      - id: p0v2
      - id: p0v3
      - id: p0v4
      - id: p0v5
  - id: p1
    lane: 1
    leader_position_m: 2980
    cruise_speed_mps: 25
    vehicles:
      - id: p1v1
      - id: p1v2
      - id: p1v3
      - id: p1v4
      - id: p1v5
  - id: p2
    lane: 2
    leader_position_m: 2960
    cruise_speed_mps: 25
    vehicles:
      - id: p2v1
      - id: p2v2
      - id: p2v3
      - id: p2v4
      - id: p2v5
  - id: p3
    lane: 0
    leader_position_m: 2700
    cruise_speed_mps: 25
    vehicles:
      - id: p3v1
      - id: p3v2
      - id: p3v3
      - id: p3v4
      - id: p3v5
  - id: p4
    lane: 1
    leader_position_m: 2680
    cruise_speed_mps: 25
    vehicles:
      - id: p4v1
      - id: p4v2
      - id: p4v3
      - id: p4v4
      - id: p4v5
  - id: p5
    lane: 2
    leader_position_m: 2660
    cruise_speed_mps: 25
    vehicles:
      - id: p5v1
      - id: p5v2
      - id: p5v3
      - id: p5v4
      - id: p5v5
  - id: p6
    lane: 0
    leader_position_m: 2400
    cruise_speed_mps: 25
    vehicles:
      - id: p6v1
      - id: p6v2
      - id: p6v3
      - id: p6v4
      - id: p6v5
  - id: p7
    lane: 1
    leader_position_m: 2380
    cruise_speed_mps: 25
    vehicles:
      - id: p7v1
      - id: p7v2
      - id: p7v3
      - id: p7v4
      - id: p7v5
  - id: p8
    lane: 2
    leader_position_m: 2360
    cruise_speed_mps: 25
    vehicles:
      - id: p8v1
      - id: p8v2
      - id: p8v3
      - id: p8v4
      - id: p8v5
  - id: p9
    lane: 0
    leader_position_m: 2100
    cruise_speed_mps: 25
    vehicles:
      - id: p9v1
      - id: p9v2
      - id: p9v3
      - id: p9v4
      - id: p9v5

references:
  # The front platoons of lanes 0 and 1; the others cruise, so that no
  # platoon closes on the one ahead in its lane.
  - vehicle: p0v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.5, announced_steps_ahead: 0}
      - {step: 40, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p1v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.5, announced_steps_ahead: 0}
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
    - {id: bs, x_m: 2500, y_m: 50, receiver_capacity: 20, transmitter_capacity: 20}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
