"""Shared helpers of the study scripts (error_ladder.py, stability_suite.py): reading cpm's CSV
outputs and the environment Open MPI needs to run as root. Standard library only."""
import os


def read_csv(path):
    """Columns of a cpm CSV (comment lines skipped) as {name: [float]}; 'nan' and '' read as NaN."""
    with open(path) as f:
        rows = [ln for ln in f if not ln.startswith("#")]
    head = rows[0].strip().split(",")
    cols = {h: [] for h in head}
    for ln in rows[1:]:
        parts = ln.strip().split(",")
        if len(parts) != len(head):
            continue
        for h, v in zip(head, parts):
            cols[h].append(float(v) if v not in ("", "nan") else float("nan"))
    return cols


def mpi_env():
    """The environment for mpiexec: root allowed (containers, CI), oversubscription allowed."""
    e = dict(os.environ)
    e.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    return e
