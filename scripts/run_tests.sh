#!/usr/bin/env bash
# Sets up, builds and runs every test (unit tests at 1, 2 and 4 ranks, and the case tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
source scripts/mpi_env.sh
cd build
ctest --output-on-failure --timeout 1500 "$@"
