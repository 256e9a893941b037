#!/usr/bin/env bash
# Installs the Debian packages that Tandem needs, and only those that are missing.
# Idempotent: when everything is present it prints nothing and exits 0.
set -euo pipefail

packages=(
  build-essential cmake pkgconf
  libeigen3-dev
  coinor-libipopt-dev coinor-libclp-dev coinor-libcbc-dev
  sumo
  libopencv-dev libopencv-contrib-dev libcairo2-dev libfreetype-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  openmpi-bin libopenmpi-dev libsqlite3-dev sqlite3
  ffmpeg xvfb
  clang-format python3 python3-pandas python3-pytest python3-yaml
  chromium fonts-dejavu-core libxml2-utils
)

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2
