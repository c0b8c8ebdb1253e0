#!/usr/bin/env bash
# Installs, from Debian's packages, whatever hopperflow needs that this machine lacks.
set -euo pipefail
packages=(build-essential cmake pkg-config git libbullet-dev libeigen3-dev libhdf5-dev
          libboost-program-options-dev libgtest-dev python3 python3-numpy python3-h5py python3-matplotlib
          paraview python3-paraview xvfb  # pvpython for the ParaView tests
          slurm-wlm munge procps  # these three: the local Slurm cluster of scripts/slurm_local.sh
          clang libclang-rt-14-dev libomp-14-dev)  # scripts/fuzz.sh: clang, libFuzzer and the sanitizers, OpenMP
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi
