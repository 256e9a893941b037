#!/usr/bin/env python3
"""Writes scenarios/corridor.yaml and scenarios/corridor_small.yaml.

A corridor lists every vehicle, so its files are long; this script is their
source. Edit the numbers here and run it from the repository's root:

    python3 scripts/make-corridor.py
"""

import pathlib

HEADER = """# {title}
# Written by scripts/make-corridor.py; edit that and run it again.
# {stations} base stations every 2 km along the 20 km highway, {platoons}
# platoons of {size} in its three lanes. Each vehicle is served by one cell
# at a time and hands over as it drives (network.cells, docs/method.md 1.7);
# the cells are joined by a wired backhaul, so a flow whose two ends are in
# different cells travels uplink, backhaul, downlink.
name: {name}
description: {description}
seed: 1
steps: {steps}
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
"""

FOOTER = """
control:
  horizon_steps: 5
  desired_gap_m: 15
  weights: {{position: 1, speed: 1, input: 0.1, terminal_scale: 1}}
  leader_box_mps2: 1.5

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
{stations}
  cells: {{hysteresis_db: 1, time_to_trigger_steps: 2, interruption_steps: 1}}
  backhaul: {{capacity: {backhaul}, latency_steps: 1, links: neighbours}}
  channel:
    model: gilbert_elliott
    p_success_good: 0.998
    p_success_bad: 0.90
    p_good_to_bad: 0.02
    p_bad_to_good: 0.50
    path_loss: {{midpoint_m: 1200, width_m: 100}}
"""


def write(path, name, title, description, stations, platoons, size, front_m, spacing_m, steps, capacity, backhaul):
    lines = [HEADER.format(title=title, stations=stations, platoons=platoons, size=size, name=name,
                           description=description, steps=steps)]
    for p in range(platoons):
        lane, row = p % 3, p // 3
        lines.append(f"  - id: p{p}\n    lane: {lane}\n    leader_position_m: {front_m - spacing_m * row - 20 * lane}\n"
                     f"    cruise_speed_mps: 25\n    vehicles:\n")
        lines.extend(f"      - id: p{p}v{v + 1}\n" for v in range(size))
    # The front platoon of each lane speeds up and settles, as the paper's
    # leader does; every tenth platoon brakes gently and recovers.
    lines.append("\nreferences:\n")
    for p in range(platoons):
        if p < 3:
            lines.append(f"  - vehicle: p{p}v1\n    kind: steps\n    steps:\n"
                         f"      - {{step: 10, accel_mps2: 1.0, announced_steps_ahead: 0}}\n"
                         f"      - {{step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}}\n")
        elif p % 10 == 5:
            lines.append(f"  - vehicle: p{p}v1\n    kind: steps\n    steps:\n"
                         f"      - {{step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}}\n"
                         f"      - {{step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}}\n")
    station_lines = "\n".join(
        f"    - {{id: bs{b + 1}, x_m: {1000 + 2000 * b}, y_m: 50, receiver_capacity: {capacity}, "
        f"transmitter_capacity: {capacity}}}" for b in range(stations))
    lines.append(FOOTER.format(stations=station_lines, backhaul=backhaul))
    pathlib.Path(path).write_text("".join(lines))


write("scenarios/corridor_small.yaml", "corridor_small",
      "A small corridor of cells, for tests: three cells and ten platoons of ten.",
      "Ten platoons of ten over three cells with handover and backhaul.",
      stations=3, platoons=10, size=10, front_m=4400, spacing_m=400, steps=200, capacity=100, backhaul=40)
write("scenarios/corridor.yaml", "corridor",
      "A corridor of cells: 1000 vehicles in 100 platoons over 10 base stations.",
      "100 platoons of ten over ten cells along 20 km, with handover and backhaul.",
      stations=10, platoons=100, size=10, front_m=17500, spacing_m=500, steps=200, capacity=150, backhaul=60)
