#!/bin/sh
# One TraCI run of paper.yaml for docs/benchmarks.md: starts a sumo server
# with `tandem sumo-args` on a port of its own, runs the scenario over TraCI
# against it, and removes the run folder. Usage: bench/traci_run.sh TANDEM
# (time it with farm-bench, against another build's TANDEM with --vs).
set -e
tandem=$1
root=$(cd "$(dirname "$0")/.." && pwd)
port=$((20000 + $$ % 20000))
out=$(mktemp -d "${TMPDIR:-/tmp}/tandem_traci_bench.XXXXXX")
sumo $("$tandem" sumo-args "$root/scenarios/paper.yaml" --port "$port" --out "$out" | cut -d' ' -f2-) > /dev/null 2>&1 &
server=$!
# A run that fails leaves no server waiting for a client.
trap 'kill "$server" 2> /dev/null || true; rm -rf "$out"' EXIT
status=0
"$tandem" run "$root/scenarios/paper.yaml" --traci "$port" --quiet --no-render --out "$out" --force > /dev/null 2>&1 ||
  status=$?
wait "$server" || true  # the server's own code says how TraCI closed it
exit "$status"
