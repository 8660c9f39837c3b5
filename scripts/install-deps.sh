#!/usr/bin/env bash
# Installs every Debian 12 package forage needs to build, test and benchmark.
# Idempotent: packages already present are left alone, and apt is only consulted
# when something is missing, so a second run costs a fraction of a second.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libode-dev libeigen3-dev libsqlite3-dev sqlite3 libfmt-dev libzstd-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev librandom123-dev libxxhash-dev libstb-dev libsleef-dev
  libopenmpi-dev openmpi-bin
  libjs-three chromium python3-pandas
  libcairo2-dev fonts-dejavu-core libcpp-httplib-dev
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
