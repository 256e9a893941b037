# Plexe's sinusoidal leader: a speed deviation of +-10 km/h at 0.2 Hz, fully
# known in advance, so the leader promises small boxes.
name: sinusoid
description: Five vehicles behind a leader whose speed swings +-10 km/h at 0.2 Hz for 60 s.
seed: 1
steps: 200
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
      - id: s1
      - id: s2
      - id: s3
      - id: s4
      - id: s5

references:
  - vehicle: s1
    kind: sinusoid
    amplitude_mps: 2.7778
    frequency_hz: 0.2
    start_step: 10

control:
  horizon_steps: 5
  # 15 m, so that the relative-state box (+-10 m) keeps at least 5 m between
  # bumpers even at its edge; paper.yaml keeps the paper's zero-gap reading.
  desired_gap_m: 15
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  leader_box_mps2: 0.5

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs, x_m: 800, y_m: 50, receiver_capacity: 4, transmitter_capacity: 4}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
