#!/usr/bin/env bash
# Benchmark: the dam break at a given spacing (default a/100, about 20,000 particles) for a fixed
# number of steps on N ranks. Prints particles, steps, seconds per step, microseconds per
# particle-step and the per-phase breakdown (PetscLogEvent; add -log_view for PETSc's own).
#   scripts/benchmark.sh [RANKS] [COLUMN_DIVISIONS] [STEPS] [extra cpm/PETSc options]
# e.g. scripts/benchmark.sh 2 224 50     (about 100,000 particles)
set -euo pipefail
cd "$(dirname "$0")/.."
ranks=${1:-1}; div=${2:-100}; steps=${3:-50}; shift $(( $# > 3 ? 3 : $# )) || true
source scripts/mpi_env.sh
work=$(mktemp -d)
python3 - "$div" "$work/bench.yaml" <<'PY'
import sys
div, path = int(sys.argv[1]), sys.argv[2]
a = 0.05715
text = open("input/dambreak.yaml").read()
text = text.replace("spacing: 0.00142875", f"spacing: {a / div!r}")
text = text.replace("reference: data/", "reference: " + __import__("os").path.abspath("input/data") + "/")
open(path, "w").write(text)
PY
cpm_bin=${CPM_BIN:-build/cpm}; [ -x "$cpm_bin" ] || cpm_bin=cpm
mpirun -n "$ranks" "$cpm_bin" "$work/bench.yaml" --output "$work/out" --max-steps "$steps" "$@" | grep -v '^step'
rm -rf "$work"
