#!/bin/bash
# Generic Slurm batch script for cpm (see docs/running.md, "Clusters").
#
# Submit from the cpm folder (the one holding input/):
#   sbatch --ntasks=8 jobscripts/slurm_cpm.sh dambreak          # runs input/dambreak.yaml
#   CASE=hydrostatic CPM_ARGS="-log_view" sbatch --export=ALL jobscripts/slurm_cpm.sh
# Results: $SLURM_SUBMIT_DIR/out_$SLURM_JOB_ID/ (summary.json, diagnostics.csv, ...).
#
# Adjust the resources to your site (partition, account, wall time). Make --time long enough for
# the whole run (use the ETA of a short trial run), or split a long run into a chain of jobs with
# checkpoints and --restart (docs/running.md, "Long runs on clusters"). At the time limit Slurm
# sends SIGTERM: cpm then writes a checkpoint at the end of its current step and exits with 5,
# if it can do so before the SIGKILL that follows.
#SBATCH --job-name=cpm
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=cpm_%j.log
##SBATCH --partition=...
##SBATCH --account=...

set -uo pipefail

CASE=${1:-${CASE:-dambreak}}
CPM=${CPM:-cpm}              # path to the cpm executable if it is not on the PATH
CPM_ARGS=${CPM_ARGS:-}       # extra cpm/PETSc options, e.g. "--max-steps 100 -log_view"

# Environment: load what cpm was built against (MPI, PETSc with hypre, METIS, yaml-cpp,
# parallel HDF5). Module names are site-specific, for example:
#   module load <compiler> <mpi> <petsc>
# or activate a Spack environment, or put a self-built cpm on the PATH:
#   export PATH=$HOME/opt/cpm/bin:$PATH
export OMP_NUM_THREADS=1     # one MPI rank per core; cpm uses no threads

cd "${SLURM_SUBMIT_DIR:-$PWD}"
input=input/$CASE.yaml
out=${SLURM_SUBMIT_DIR:-$PWD}/out_${SLURM_JOB_ID:-local}
if [ ! -f "$input" ]; then
  echo "slurm_cpm.sh: no input file $input (submit from the cpm folder)" >&2
  exit 2
fi
echo "cpm: case $input, output $out, ${SLURM_NTASKS:-?} rank(s) on ${SLURM_JOB_NODELIST:-?}"

# srun needs an MPI built with Slurm (PMI/PMIx) support; otherwise use
#   mpirun -n "$SLURM_NTASKS" "$CPM" ...
# shellcheck disable=SC2086  # CPM_ARGS is meant to split into words
srun "$CPM" "$input" --output "$out" $CPM_ARGS
rc=$?

case $rc in
  0) echo "cpm: completed; results in $out" ;;
  2) echo "cpm: input error (exit 2): see the 'cpm: error:' line above" >&2 ;;
  3) echo "cpm: run failed (exit 3): see $out/summary.json and $out/failure_state.rank*.csv" >&2 ;;
  5) newest=$(ls "$out"/checkpoints/checkpoint_*.h5 2>/dev/null | tail -n 1)
     echo "cpm: stopped with a checkpoint (exit 5); continue with: CPM_ARGS=\"--restart $newest\"" >&2 ;;
  *) echo "cpm: internal error or killed (exit $rc)" >&2 ;;
esac
exit $rc
