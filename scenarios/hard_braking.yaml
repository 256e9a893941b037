# Eight vehicles; the leader brakes hard without warning, then re-accelerates
# (Plexe's braking scenario). It brakes at 3 m/s^2 while every vehicle may
# brake at 4: followers that learn of it late need that margin to catch up
# (with equal limits the speed difference built while they did not know
# cannot be recovered during the braking). The cell serves every one of the
# seven predecessor-follower flows every step (eight hops each way), so this
# scenario shows braking, not contention (that is shared_cell's).
name: hard_braking
description: Eight vehicles; the leader brakes at -3 m/s^2 for 3 s without warning, then re-accelerates.
seed: 1
steps: 120
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: platoon
    lane: 0
    leader_position_m: 300
    cruise_speed_mps: 25
    vehicles:
      - id: v1
      - id: v2
      - id: v3
      - id: v4
      - id: v5
      - id: v6
      - id: v7
      - id: v8

references:
  - vehicle: v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -3.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 2.0, announced_steps_ahead: 3}
      - {step: 50, accel_mps2: 0.0, announced_steps_ahead: 3}

control:
  horizon_steps: 5
  # 15 m, so that the relative-state box (+-10 m) keeps at least 5 m between
  # bumpers even at its edge; paper.yaml keeps the paper's zero-gap reading.
  desired_gap_m: 15
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  # The largest unannounced jump is 3: the leader may promise that much.
  leader_box_mps2: 3.0

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs, x_m: 500, y_m: 50, receiver_capacity: 8, transmitter_capacity: 8}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
