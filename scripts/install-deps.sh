#!/usr/bin/env bash
# Installs the Debian packages that rub's build, tests and plots need (GNU parallel:
# the rubstudy recipe and its test; libhdf5: results.h5; slurm-wlm and munge, for the `cluster` test only,
# are installed by tests/cluster/test_study_slurm.sh itself).
# Idempotent: packages already present are skipped; runs apt-get update only
# when something is missing. Run as root (or through sudo) on Debian 12.
set -euo pipefail

packages=(
  cmake g++ make pkg-config git ca-certificates
  libeigen3-dev libfftw3-dev libceres-dev libboost-program-options-dev
  doctest-dev libtomlplusplus-dev libspectra-dev libsuitesparse-dev
  python3 python3-matplotlib python3-numpy
  gmsh calculix-ccx
  parallel libhdf5-dev python3-h5py
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
