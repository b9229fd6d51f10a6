#!/usr/bin/env bash
# Installs the dependencies (Debian 12), builds cpm in build/ and installs it on the PATH
# (CPM_PREFIX, default /usr/local). Safe to run again: it only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
$SUDO cmake --install build --prefix "${CPM_PREFIX:-/usr/local}" >/dev/null
echo "cpm built and installed as $(command -v cpm || echo "${CPM_PREFIX:-/usr/local}/bin/cpm")"
