"""Shared helpers of the study scripts (error_ladder.py, stability_suite.py): reading cpm's CSV
outputs and the environment Open MPI needs to run as root. Standard library only."""
import os
import subprocess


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


def study_args(parser, names, root, out, default=None):
    """The options both study scripts share: --cases (checked against `names`; `default`, or all
    of them, when not given), --out, --cpm, --mpiexec. Returns a function that parses and returns
    (args, the chosen case names)."""
    parser.add_argument("--cases", default=",".join(default or names), help="comma-separated: " + ", ".join(names))
    parser.add_argument("--out", default=os.path.join(root, "results", out))
    parser.add_argument("--cpm", default=os.path.join(root, "build", "cpm"))
    parser.add_argument("--mpiexec", default="mpiexec")

    def parse():
        a = parser.parse_args()
        chosen = [n for n in a.cases.split(",") if n]
        for n in chosen:
            if n not in names:
                parser.error(f"--cases: unknown case '{n}'; allowed: {', '.join(names)}")
        return a, chosen
    return parse


def run_cpm(mpiexec, ranks, cpm, inp, out, timeout, extra=None):
    """Runs `mpiexec -n RANKS cpm INP --output OUT [EXTRA...]`; returns (exit code, stdout +
    stderr), with code 124 on a timeout (a hang); the log is also written to OUT/run.log."""
    cmd = [mpiexec, "--oversubscribe", "--bind-to", "none", "-n", str(ranks), cpm, inp, "--output", out] + list(extra or [])
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, env=mpi_env(), timeout=timeout)
        code, log = r.returncode, r.stdout + r.stderr
    except subprocess.TimeoutExpired:
        code, log = 124, f"timed out after {timeout} s (a hang?)"
    with open(os.path.join(out, "run.log"), "w") as f:
        f.write(log)
    return code, log
