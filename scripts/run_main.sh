#!/usr/bin/env bash
# Sets up, builds and runs the main job on 2 ranks. Until the wave flume (input/solitary.yaml)
# exists, the main job is the dam break.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
source scripts/mpi_env.sh
case_file=input/solitary.yaml
[ -f "$case_file" ] || case_file=input/dambreak.yaml
mpirun -n 2 cpm "$case_file" "$@"
