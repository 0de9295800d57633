#!/usr/bin/env bash
# Installs rebdyn's build dependencies from Debian 12 packages (idempotent; run as root).
# scripts/sanitize-and-fuzz.sh installs its own (clang-14 and its runtimes).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libsundials-dev libsuitesparse-dev libeigen3-dev libceres-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libhdf5-dev libboost-dev libfftw3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib python3-h5py
  pybind11-dev python3-dev python3-numpy python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi
