# A platoon among SUMO's traffic on the three-lane highway (docs/method.md
# 2.8): background flows in lanes 1 and 2, a truck at 20 m/s ahead in the
# platoon's lane, and a car that cuts in between the leader and the first
# follower 5 s in. The leader gives way to the truck; the follower's radar
# sees the car (steps.csv cut_in_gap_m; summary.json health.cut_ins) and it
# rejoins once the car has left the road.
name: mixed_traffic
description: A four-vehicle platoon behind a slow truck, with background traffic and a cut-in, on the three-lane highway.
seed: 1
steps: 300
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]
  route_files: [../sumo_networks/highway/mixed_traffic.rou.xml]

platoons:
  - id: platoon
    lane: 0
    leader_position_m: 200
    cruise_speed_mps: 25
    vehicles:
      - id: v1
      - id: v2
      - id: v3
      - id: v4

control:
  horizon_steps: 5
  desired_gap_m: 15

network:
  base_stations:
    - {id: bs, x_m: 700, y_m: 50, receiver_capacity: 3, transmitter_capacity: 3}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
