#!/usr/bin/env bash
# Sets up, builds and runs every test (unit tests at 1, 2 and 4 ranks, and the case tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
source scripts/mpi_env.sh
cd build
# Slow tests (label "slow": the long flat flume, the coarse breakwater case at 1 and 2 ranks, the
# 10 mm breakwater at 1 and 2 ranks) run only with CPM_SLOW=1.
if [ "${CPM_SLOW:-0}" = 1 ]; then
  ctest --output-on-failure --timeout 3600 "$@"
else
  ctest --output-on-failure --timeout 1500 -LE slow "$@"
fi
