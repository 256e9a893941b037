#!/usr/bin/env bash
# Runs every ```bash block of docs/tutorial.md, in order, in a fresh folder,
# with the tandem just built first on the PATH: the tutorial works as written.
# Usage: run_tutorial.sh TUTORIAL.md TANDEM_DIR
set -euo pipefail
tutorial=$1
tandem_dir=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/tandem_tutorial.XXXXXX")
trap 'rm -rf "$work"' EXIT
export PATH="$tandem_dir:$PATH"
awk '/^```bash$/ { inside = 1; next } /^```/ { inside = 0 } inside' "$tutorial" > "$work/tutorial.sh"
if [[ ! -s "$work/tutorial.sh" ]]; then
  echo "run_tutorial: no bash blocks in $tutorial" >&2
  exit 1
fi
cd "$work"
bash -euo pipefail -x tutorial.sh
grep -q '"completed": true' out/town/predicted/summary.json
# The full-length run of the town drives its route to the end, cleanly.
grep -q '"clean": true' out/town/predicted/summary.json
grep -q '"route_end_vehicle": "v1"' out/town/predicted/summary.json
echo "run_tutorial: every block of $tutorial ran"
