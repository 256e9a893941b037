#!/usr/bin/env bash
# The README works as written: in a fresh copy of the repository (its tracked
# files, no out/, the tandem just built as build/), runs `make demo` and then
# every line of the README's ```sh blocks, in order. Two substitutions, both
# visible in the trace: `sumo-gui` becomes `sumo` (same options, no window to
# close), and `make test` is skipped (it is the suite that runs this test).
# Usage: run_readme.sh REPO_DIR BUILD_DIR
set -euo pipefail
repo=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/tandem_readme.XXXXXX")
trap 'rm -rf "$work"' EXIT

clone="$work/tandem"
mkdir "$clone"
if git -C "$repo" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  # The tracked files as they are in the work tree: a clone of what is being tested.
  (cd "$repo" && git ls-files -z | xargs -0 tar --ignore-failed-read -cf - 2> /dev/null) | tar -xf - -C "$clone"
else
  (cd "$repo" && tar --exclude=./build --exclude=./out -cf - .) | tar -xf - -C "$clone"
fi
ln -s "$build" "$clone/build"

awk '/^[[:space:]]*```sh$/ { inside = 1; next } /^[[:space:]]*```/ { inside = 0 } inside' "$repo/README.md" |
  sed -e 's/^[[:space:]]*//' -e '/^$/d' > "$work/commands.txt"
grep -q '^make demo' "$work/commands.txt" || { echo "run_readme: README has no 'make demo' line" >&2; exit 1; }
{
  while IFS= read -r line; do
    case "$line" in
      "make test"*) echo "echo 'run_readme: skipped (this suite): make test'"; continue ;;
    esac
    echo "${line//sumo-gui/sumo}"
  done < "$work/commands.txt"
  echo "wait  # a server started with '&'"
} > "$work/readme.sh"
grep -c . "$work/commands.txt" | sed 's/^/run_readme: README lines to run: /'

cd "$clone"
bash -euo pipefail -x "$work/readme.sh" < /dev/null

# What the commands promise, checked on their outputs.
test -s out/paper/compare/comparison.json
grep -q '"completed": true' out/paper/predicted/summary.json
grep -q '"backend": "traci"' out/paper/predicted/summary.json  # the TraCI recipe ran last into it
grep -q '"completed": true' out/paper_r1/summary.json
grep -q '"completed": true' out/mixed_traffic/predicted/summary.json
grep -q '"clean": true' out/mixed_traffic/predicted/summary.json
test -s out/bad_cell/network/packets.csv
test -s out/campaigns/quickstart_seeds/report.csv
ls out/paper/predicted/video/*.mp4 > /dev/null
echo "run_readme: every command of README.md ran"
