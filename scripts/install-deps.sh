#!/usr/bin/env bash
# Installs everything Pendular needs on Debian 12, from Debian's packages only.
# Idempotent: packages already present are skipped.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsundials-dev libgsl-dev libyaml-cpp-dev libspdlog-dev
  libgtest-dev libcli11-dev libbenchmark-dev nlohmann-json3-dev libhwy-dev
  python3 python3-matplotlib
  openmpi-bin libopenmpi-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
