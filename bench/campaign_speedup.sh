#!/usr/bin/env bash
# The speed-up of two workers over one on a campaign of 40 runs
# (paper.yaml, predicted and worst-case, 20 seeds): local processes
# (--jobs) and MPI ranks (mpirun -n). Writes bench/results/campaign.json.
# Usage: bench/campaign_speedup.sh [build dir]   (make bench runs it)
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/forty.yaml" <<YAML
name: forty
scenario: $root/scenarios/paper.yaml
methods: [predicted, worst-case]
seeds: {first: 1, count: 20}
YAML
mpirun=(mpirun --oversubscribe)
[[ $(id -u) -eq 0 ]] && mpirun+=(--allow-run-as-root)

seconds() {  # wall time of a command, in seconds
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}
campaign() { "$build/tandem" campaign "$work/forty.yaml" --quiet --force "$@"; }

local1=$(seconds campaign --jobs 1 --out "$work/l1")
local2=$(seconds campaign --jobs 2 --out "$work/l2")
mpi1=$(seconds "${mpirun[@]}" -n 1 "$build/tandem" campaign "$work/forty.yaml" --quiet --force --out "$work/m1")
mpi2=$(seconds "${mpirun[@]}" -n 2 "$build/tandem" campaign "$work/forty.yaml" --quiet --force --out "$work/m2")
mkdir -p "$root/bench/results"
cat > "$root/bench/results/campaign.json" <<JSON
{
  "runs": 40,
  "cores": $(nproc),
  "local_jobs1_s": $local1,
  "local_jobs2_s": $local2,
  "local_speedup": $(awk -v a="$local1" -v b="$local2" 'BEGIN { printf "%.3f", a / b }'),
  "mpi_n1_s": $mpi1,
  "mpi_n2_s": $mpi2,
  "mpi_speedup": $(awk -v a="$mpi1" -v b="$mpi2" 'BEGIN { printf "%.3f", a / b }')
}
JSON
cat "$root/bench/results/campaign.json"
