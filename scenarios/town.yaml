# The tutorial's town (4 x 4 blocks of 250 m, two lanes each way) with a
# traffic light at every junction: sumo_networks/town/. Written by tandem
# init, then given the run length to drive the whole route with the waits
# at red lights (docs/method.md 2.8): the run ends where the leader's route
# ends. The route turns left, so the platoon changes lanes on the way.
name: town
description: A platoon of 4 through a grid of traffic lights, with turns and lane changes, to the end of its route (1850 m).
seed: 1
steps: 1600
step_length_s: 0.3

sumo:
  network: ../sumo_networks/town/town.net.xml
  route: ["A1A0", "A0B0", "B0B1", "B1B2", "B2C2", "C2D2", "D2D3", "D3C3"]

platoons:
  - id: platoon
    lane: 0
    leader_position_m: 61
    cruise_speed_mps: 11
    vehicles:
      - {id: v1, length_m: 5}
      - {id: v2, length_m: 5}
      - {id: v3, length_m: 5}
      - {id: v4, length_m: 5}

# The leader slows by 1 m/s^2 for 3 s, unannounced, then holds its speed.
references:
  - vehicle: v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 20, accel_mps2: 0.0, announced_steps_ahead: 5}

control:
  horizon_steps: 5
  desired_gap_m: 10

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs, x_m: 260, y_m: 545, receiver_capacity: 3, transmitter_capacity: 3}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.9, p_good_to_bad: 0.02, p_bad_to_good: 0.5}
