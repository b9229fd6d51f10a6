#!/usr/bin/env bash
# Installs the Debian 12 packages cpm needs to build, run, test and post-process.
set -euo pipefail
pkgs=(build-essential cmake pkg-config petsc-dev libhypre-dev libmetis-dev libhdf5-openmpi-dev
      libopenmpi-dev openmpi-bin libyaml-cpp-dev libgtest-dev python3 python3-numpy python3-h5py
      python3-matplotlib python3-meshio python3-yaml python3-scipy)
missing=()
for p in "${pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
