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
  desired_gap_m: 10
