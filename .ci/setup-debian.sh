#!/usr/bin/env bash
# Installs the Debian 12 packages rhizo needs (design §9). Idempotent: when
# everything is installed already it only runs dpkg-query and exits.
set -euo pipefail
packages=(
  cmake ninja-build g++ ccache pkg-config
  libeigen3-dev libyaml-cpp-dev libboost-dev libboost-filesystem-dev libhdf5-dev
  libopenmpi-dev openmpi-bin trilinos-all-dev libptscotch-dev libscotch-dev
  libmumps-dev libopenblas0-pthread libmetis-dev
  libgmsh-dev gmsh libmuparser-dev libgtest-dev libbenchmark-dev
  python3 python3-matplotlib python3-h5py
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
