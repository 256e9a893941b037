# A long run on the ring road: five vehicles, and a leader whose speed swings
# like Plexe's sinusoidal leader (0.2 Hz, +-10 km/h) for ten laps.
name: ring
description: Five vehicles for 10 minutes on the 2.5 km ring road behind a sinusoidal leader.
seed: 1
steps: 2000
step_length_s: 0.3

sumo:
  network: ../sumo_networks/ring/ring.net.xml
  route: [ring_0, ring_1, ring_2, ring_3]
  loop: true

platoons:
  - id: ring
    lane: 0
    leader_position_m: 200
    cruise_speed_mps: 25
    vehicles:
      - id: r1
      - id: r2
      - id: r3
      - id: r4
      - id: r5

references:
  - vehicle: r1
    kind: sinusoid
    amplitude_mps: 2.7778
    frequency_hz: 0.2
    start_step: 20

control:
  horizon_steps: 5
  # 15 m, so that the relative-state box (+-10 m) keeps at least 5 m between
  # bumpers even at its edge; paper.yaml keeps the paper's zero-gap reading.
  desired_gap_m: 15
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  leader_box_mps2: 0.5

# The base station stands at the ring's centre (SUMO's coordinates).
network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs, x_m: 400, y_m: 400, receiver_capacity: 4, transmitter_capacity: 4}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
