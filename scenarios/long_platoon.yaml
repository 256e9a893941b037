# A hundred vehicles behind Plexe's sinusoidal leader (sinusoid.yaml's
# reference, gap and boxes), to measure string behaviour: how a spacing
# error grows or shrinks down a long platoon. Under the paper's method, as
# this file runs it, errors grow from vehicle to vehicle until the relative
# boxes saturate and vehicles collide (docs/results.md "Long platoons").
# The extension that makes it collision-free is a time headway (docs/method.md
# 2.4a): `--set control.time_headway_s=1` (scenarios/campaigns/long_platoon.yaml
# runs both). The cell carries two packets per vehicle and step, so that
# contention does not add to what is measured.
name: long_platoon
description: 100 vehicles behind a sinusoidal leader (+-10 km/h at 0.2 Hz), to measure string stability.
seed: 1
steps: 200
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: platoon
    lane: 0
    # Room behind the leader for 100 vehicles at 45 m (a 1 s headway).
    leader_position_m: 5000
    cruise_speed_mps: 25
    vehicles:
      - id: v001
      - id: v002
      - id: v003
      - id: v004
      - id: v005
      - id: v006
      - id: v007
      - id: v008
      - id: v009
      - id: v010
      - id: v011
      - id: v012
      - id: v013
      - id: v014
      - id: v015
      - id: v016
      - id: v017
      - id: v018
      - id: v019
      - id: v020
      - id: v021
      - id: v022
      - id: v023
      - id: v024
      - id: v025
      - id: v026
      - id: v027
      - id: v028
      - id: v029
      - id: v030
      - id: v031
      - id: v032
      - id: v033
      - id: v034
      - id: v035
      - id: v036
      - id: v037
      - id: v038
      - id: v039
      - id: v040
      - id: v041
      - id: v042
      - id: v043
      - id: v044
      - id: v045
      - id: v046
      - id: v047
      - id: v048
      - id: v049
      - id: v050
      - id: v051
      - id: v052
      - id: v053
      - id: v054
      - id: v055
      - id: v056
      - id: v057
      - id: v058
      - id: v059
      - id: v060
      - id: v061
      - id: v062
      - id: v063
      - id: v064
      - id: v065
      - id: v066
      - id: v067
      - id: v068
      - id: v069
      - id: v070
      - id: v071
      - id: v072
      - id: v073
      - id: v074
      - id: v075
      - id: v076
      - id: v077
      - id: v078
      - id: v079
      - id: v080
      - id: v081
      - id: v082
      - id: v083
      - id: v084
      - id: v085
      - id: v086
      - id: v087
      - id: v088
      - id: v089
      - id: v090
      - id: v091
      - id: v092
      - id: v093
      - id: v094
      - id: v095
      - id: v096
      - id: v097
      - id: v098
      - id: v099
      - id: v100

references:
  - vehicle: v001
    kind: sinusoid
    amplitude_mps: 2.7778
    frequency_hz: 0.2
    start_step: 10

control:
  horizon_steps: 5
  desired_gap_m: 15
  # The paper's constant gap; the extension sets 1 s.
  time_headway_s: 0
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  leader_box_mps2: 0.5

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs, x_m: 3500, y_m: 50, receiver_capacity: 200, transmitter_capacity: 200}
  channel: {model: gilbert_elliott, p_success_good: 0.998, p_success_bad: 0.90, p_good_to_bad: 0.02, p_bad_to_good: 0.50}
