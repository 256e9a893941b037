#!/usr/bin/env python3
"""Checks a corridor run's folder from its files alone (docs/method.md 1.7):

  - no conflict group over its capacity at any step (hops.csv, with the
    capacities of scenario.resolved.yaml);
  - no radio hop attempting on a link to a cell its vehicle was not attached
    to at that step, nor while a handover had its radio down (hops.csv and
    handovers.csv);
  - the on-time share of promised packets against phi - 3 sigma, over all of
    them and over those whose flow's sender or receiver handed over between
    the packet's sending and its promise (packets.csv, handovers.csv).

Prints the figures and exits 1 if a check fails:

    /usr/bin/python3 scripts/check-corridor.py out/corridor/predicted
"""

import collections
import math
import sys
from pathlib import Path

import pandas as pd
import yaml


def main(folder: Path) -> int:
    scenario = yaml.safe_load((folder / "scenario.resolved.yaml").read_text())
    network = scenario["network"]
    vehicles = {v["id"] for p in scenario["platoons"] for v in p["vehicles"]}
    capacity = {}
    for bs in network["base_stations"]:
        capacity[bs["id"] + ".rx"] = bs["receiver_capacity"]
        capacity[bs["id"] + ".tx"] = bs["transmitter_capacity"]
    backhaul = network["backhaul"]["capacity"]
    interruption = network["cells"]["interruption_steps"]

    hops = pd.read_csv(folder / "hops.csv", dtype={"link": str, "groups": str})
    attachments = pd.read_csv(folder / "handovers.csv", dtype=str, keep_default_na=False)
    attachments["step"] = attachments["step"].astype(int)
    packets = pd.read_csv(folder / "packets.csv", dtype={"origin": str, "destination": str})

    # Group use per step: a hop occupies its groups at each step it attempts.
    load = collections.Counter()
    for groups, start, attempts in zip(hops["groups"], hops["start_step"], hops["attempts"]):
        for group in groups.split(";"):
            for step in range(start, start + attempts):
                load[group, step] += 1
    def capacity_of(group):
        return capacity.get(group, backhaul if "->" in group else 1)
    over = [(g, k, n) for (g, k), n in load.items() if n > capacity_of(g)]

    # Serving cell and radio state per vehicle, from its attachment rows.
    changes = collections.defaultdict(list)
    for step, vehicle, before, after in attachments[["step", "vehicle", "from", "to"]].itertuples(index=False):
        changes[vehicle].append((step, before, after))
    def serving(vehicle, step):
        cell, down = "", False
        for at, before, after in changes[vehicle]:
            if at <= step:
                cell, down = after, before != "" and step < at + interruption
        return cell, down
    wrong, radio_attempts = [], 0
    for link, start, attempts in zip(hops["link"], hops["start_step"], hops["attempts"]):
        a, b = link.split("->")
        if a not in vehicles and b not in vehicles:
            continue  # the backhaul
        vehicle, station = (a, b) if a in vehicles else (b, a)
        for step in range(start, start + attempts):
            radio_attempts += 1
            cell, down = serving(vehicle, step)
            if cell != station or down:
                wrong.append((link, step, cell, down))

    handover_steps = collections.defaultdict(list)
    for step, vehicle, before in attachments[["step", "vehicle", "from"]].itertuples(index=False):
        if before:
            handover_steps[vehicle].append(step)
    promised = packets[packets["predicted_arrival_step"].notna() & packets["on_time"].notna()]
    def across(row):
        ends = handover_steps[row.origin] + handover_steps[row.destination]
        return any(row.sent_step < s <= row.predicted_arrival_step for s in ends)
    crossing = promised[promised.apply(across, axis=1)]
    phi = network["phi"]
    def verdict(frame):
        n = len(frame)
        share = frame["on_time"].astype(bool).mean() if n else float("nan")
        floor = phi - 3 * math.sqrt(phi * (1 - phi) / n) if n else float("nan")
        return n, share, floor

    n, share, floor = verdict(promised)
    nx, share_x, floor_x = verdict(crossing)
    print(f"{folder}: {len(hops)} hops, {radio_attempts} radio attempts, "
          f"{len(attachments) - len(changes)} handovers")
    print(f"  groups over capacity: {len(over)} group-steps")
    print(f"  radio attempts on a link to a cell not serving the vehicle (or with its radio down): {len(wrong)}")
    print(f"  on time: {share:.4f} of {n} promised packets (phi {phi}, phi - 3 sigma {floor:.4f})")
    print(f"  across a handover: {share_x:.4f} of {nx} (phi - 3 sigma {floor_x:.4f})")
    for g, k, used in over[:5]:
        print(f"    over: {g} at step {k}: {used} > {capacity_of(g)}")
    for link, step, cell, down in wrong[:5]:
        print(f"    wrong: {link} at step {step}: serving {cell or 'none'}{', radio down' if down else ''}")
    ok = not over and not wrong and share >= floor and (nx == 0 or share_x >= floor_x)
    print("  all checks hold" if ok else "  A CHECK FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        sys.exit(2)
    sys.exit(main(Path(sys.argv[1])))
