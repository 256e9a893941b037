#!/usr/bin/env bash
# Runs every shipped scenario under every method on both plants (and
# `tandem network` on each), into DIR, then strips what measures wall-clock
# time (docs/outputs.md), so that two snapshots compare with `diff -r`.
# Used to show that a refactor leaves the outputs byte-identical:
#   scripts/snapshot-outputs.sh build/tandem /tmp/before   (on the old tree)
#   scripts/snapshot-outputs.sh build/tandem /tmp/after    (on the new tree)
#   diff -r /tmp/before /tmp/after
set -euo pipefail
tandem=$(realpath "${1:?usage: snapshot-outputs.sh TANDEM DIR [SCENARIO...]}")
out=${2:?usage: snapshot-outputs.sh TANDEM DIR [SCENARIO...]}
shift 2
cd "$(dirname "$0")/.."
scenarios=("$@")
[[ ${#scenarios[@]} -gt 0 ]] || scenarios=(scenarios/*.yaml)
mkdir -p "$out"
jobs=()
for s in "${scenarios[@]}"; do
  name=$(basename "$s" .yaml)
  for plant in sumo model; do
    jobs+=("compare $s --plant $plant --no-render --quiet --force --out $out/$name/$plant")
  done
  jobs+=("network $s --quiet --force --out $out/$name/network")
done
printf '%s\n' "${jobs[@]}" | xargs -P "${JOBS:-2}" -I{} sh -c "$tandem {} > /dev/null || echo 'failed: {}' >&2"
# Wall-clock figures and SUMO's date comment are the only parts allowed to differ.
find "$out" \( -name timing.csv -o -name rpnc_timing.csv -o -name provenance.json -o -name sumo.log \
  -o -name .tandem-run -o -name .tandem.lock -o -name index.html \) -delete
find "$out" -name fcd.xml -exec sed -i '/^<!-- generated on/,/-->/d' {} +
find "$out" \( -name summary.json -o -name comparison.json \) -print0 | xargs -0 python3 -c '
import json, sys
drop = {"wall_s", "real_time_factor", "timing", "network_solve_ms"}
def clean(v):
    if isinstance(v, dict): return {k: clean(x) for k, x in v.items() if k not in drop}
    if isinstance(v, list): return [clean(x) for x in v]
    return v
for f in sys.argv[1:]:
    with open(f) as h: data = json.load(h)
    with open(f, "w") as h: json.dump(clean(data), h, indent=1)
'
