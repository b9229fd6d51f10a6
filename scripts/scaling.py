#!/usr/bin/env python3
"""Parallel scaling study: strong scaling (one problem on more ranks) and weak scaling (the same
number of particles per rank), with the per-phase breakdown of every run.

  scripts/scaling.py strong --ranks 1,2 --case dambreak --spacing 0.0005715 --steps 100
  scripts/scaling.py weak   --ranks 1,2,4 --case flume --per-rank 20000 --steps 50
  scripts/scaling.py strong --input INPUT.yaml --restart RUN/checkpoints/checkpoint_000002300.h5
                                           # time the steps of a later, breaking flow
  scripts/scaling.py report OUT            # rebuild the tables and the figure from OUT/runs/

On a cluster: jobscripts/slurm_scaling.sh (an allocation of N ranks runs the rank counts up to
N with `--launcher "srun -n {n}"`). Each run is `LAUNCHER cpm INPUT --max-steps STEPS`; its
summary.json gives the seconds per step (stepping only, set-up left out) and every phase's time
(PetscLogEvent, slowest and fastest rank). With `--repeat R` each rank count runs R times and
the median counts (the spread is kept). Written to OUT (default results/scaling):

  scaling.csv         mode, case, ranks, particles, per rank, L0, steps, s/step (median, min,
                      max), us/particle-step, KSP its/step, speed-up, efficiency, oversubscribed
  scaling_phases.csv  per rank count and phase: s/step on the slowest and fastest rank, the
                      imbalance (slowest / mean of slowest and fastest), share of the step, the
                      phase's own efficiency against the smallest rank count
  scaling.md          the same as Markdown tables
  scaling.png         s/step and efficiency against ranks, total and per phase (needs matplotlib)

Strong scaling: speed-up S(P) = t(P0) P0 / t(P) against the smallest rank count P0 (P0 = 1: the
serial run), efficiency S / P. Weak scaling: efficiency = per-rank throughput (particle-steps per
second per rank) at P over that at P0, which corrects for lattice counts that are not exactly
P times the base. A rank count above the machine's cores (`--cores`, default os.cpu_count())
runs with --oversubscribe and is flagged: its timing measures time sharing, not scaling.

Cases: dambreak (input/dambreak.yaml, the benchmark's case), flume (input/solitary_coarse.yaml,
the breakwater flume while the wavemaker starts), or any input with `--input FILE` (its
`particles.spacing` is replaced; dt, dt_max and for the flume parts.shifting.beta and parts.collision.contact_time scale with L0,
as in scripts/error_ladder.py). Standard library only, except the figure.
"""
import argparse
import csv
import json
import math
import os
import re
import shlex
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cpmio import mpi_env  # noqa: E402
from error_ladder import FLUME_L0_KEYS, Case  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name -> (input, default L0 of the strong study, whether parts.shifting.beta scales with L0)
CASES = {
    "dambreak": ("input/dambreak.yaml", 0.05715 / 100, False),
    "flume": ("input/solitary_coarse.yaml", 0.005, True),
}


def input_text(yaml_path, L0, flume_keys_scale):
    c = Case()
    c.yaml = yaml_path
    c.l0_keys = FLUME_L0_KEYS if flume_keys_scale else ()
    return c.text(L0)


def base_spacing(yaml_path):
    src = open(os.path.join(ROOT, yaml_path)).read()
    return float(re.search(r"spacing:\s*([0-9.eE+-]+)", src).group(1))


def launcher_cmd(template, n, cores):
    """The launch command for n ranks; above the core count, oversubscribed and unbound."""
    over = n > cores
    if template:
        cmd = shlex.split(template.replace("{n}", str(n)))
    elif over:
        cmd = ["mpiexec", "--oversubscribe", "--bind-to", "none", "-n", str(n)]
    else:
        cmd = ["mpiexec", "--bind-to", "core", "-n", str(n)]
    return cmd, over


def run_one(run_dir, text, n, steps, a):
    """One cpm run; returns its summary.json (raises with the log's tail on failure)."""
    os.makedirs(run_dir, exist_ok=True)
    inp = os.path.join(run_dir, "input.yaml")
    with open(inp, "w") as f:
        f.write(text)
    cmd, over = launcher_cmd(a.launcher, n, a.cores)
    first = 0
    if a.restart:
        # The checkpoint's step (its name: checkpoint_<step>.h5); --max-steps counts from step 0.
        m = re.search(r"checkpoint_(\d+)\.h5$", a.restart)
        if not m:
            raise SystemExit(f"scaling.py: --restart {a.restart}: not a cpm checkpoint name (checkpoint_<step>.h5)")
        first = int(m.group(1))
        cmd += [a.cpm, inp, "--output", run_dir, "--restart", os.path.abspath(a.restart)]
    else:
        cmd += [a.cpm, inp, "--output", run_dir]
    cmd += ["--max-steps", str(first + steps)] + shlex.split(a.cpm_args)
    r = subprocess.run(cmd, capture_output=True, text=True, env=mpi_env(), timeout=a.timeout)
    with open(os.path.join(run_dir, "run.log"), "w") as f:
        f.write(" ".join(cmd) + "\n" + r.stdout + r.stderr)
    summ = os.path.join(run_dir, "summary.json")
    if r.returncode != 0 or not os.path.exists(summ):
        lines = (r.stdout + r.stderr).strip().splitlines()
        errs = [ln for ln in lines if ln.startswith(("cpm: error", "cpm: run failed"))] or lines[-3:]
        raise SystemExit(f"scaling.py: run in {run_dir} failed (exit {r.returncode}): " + " | ".join(errs[:3]))
    s = json.load(open(summ))
    with open(os.path.join(run_dir, "scaling_meta.json"), "w") as f:
        json.dump({"oversubscribed": over, "command": cmd}, f)
    return s


def study(a):
    if a.input:
        yaml_path, L0_strong, beta = os.path.relpath(os.path.abspath(a.input), ROOT), None, False
    else:
        yaml_path, L0_strong, beta = CASES[a.case]
    ranks = sorted({int(x) for x in a.ranks.split(",") if x})
    if a.mode == "strong":
        L0 = a.spacing or L0_strong or base_spacing(yaml_path)
        plan = [(n, L0) for n in ranks]
    else:
        # Weak: a 1-rank probe of a few steps gives the count at the base spacing; in 2D the
        # count goes as 1 / L0^2, so L0(P) = L0_b sqrt(N_b / (P N_target)).
        Lb = a.spacing or L0_strong or base_spacing(yaml_path)
        probe = run_one(os.path.join(a.out, "runs", "probe"), input_text(yaml_path, Lb, beta), 1, 1, a)
        Nb = probe["particles"]
        plan = [(n, Lb * math.sqrt(Nb / (n * a.per_rank))) for n in ranks]
    # A study replaces the runs of its mode in OUT (stale rank counts or repeats of another
    # problem would otherwise enter its tables); the other mode's runs stay.
    runs_dir = os.path.join(a.out, "runs")
    for name in os.listdir(runs_dir) if os.path.isdir(runs_dir) else []:
        if name.startswith(f"{a.mode}_np"):
            shutil.rmtree(os.path.join(runs_dir, name))
    for n, L0 in plan:
        text = input_text(yaml_path, L0, beta)
        for k in range(a.repeat):
            d = os.path.join(a.out, "runs", f"{a.mode}_np{n}_r{k}")
            s = run_one(d, text, n, a.steps, a)
            meta = json.load(open(os.path.join(d, "scaling_meta.json")))
            meta.update(mode=a.mode, case=a.case if not a.input else yaml_path, L0=L0, repeat=k)
            with open(os.path.join(d, "scaling_meta.json"), "w") as f:
                json.dump(meta, f)
            print(f"{a.mode} np {n} (repeat {k}): {s['particles']} particles, L0 {L0:.5g} m, "
                  f"{s['seconds_per_step']:.4f} s/step, {s['us_per_particle_step']:.3f} us/particle-step"
                  + ("  [oversubscribed]" if meta["oversubscribed"] else ""), flush=True)
    report(a.out)


# ---------------------------------------------------------------------------------------------
# Tables from the run folders (also `report OUT` on its own)

def collect(out):
    """{(mode, ranks): [(summary, meta), ...]} of OUT/runs/*/ (the probe left out)."""
    groups = {}
    root = os.path.join(out, "runs")
    for name in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        d = os.path.join(root, name)
        sp, mp = os.path.join(d, "summary.json"), os.path.join(d, "scaling_meta.json")
        if name == "probe" or not (os.path.exists(sp) and os.path.exists(mp)):
            continue
        s, m = json.load(open(sp)), json.load(open(mp))
        if "mode" not in m:
            continue
        groups.setdefault((m["mode"], s["ranks"]), []).append((s, m))
    return groups


def phase_per_step(s):
    steps = max(1, s["steps_this_run"])
    return {p: (v["seconds_max"] / steps, v["seconds_min"] / steps) for p, v in s["phases"].items()}


def tables(groups):
    """Rows of scaling.csv and scaling_phases.csv, from the grouped runs."""
    rows, prows = [], []
    for mode in sorted({k[0] for k in groups}):
        ranks = sorted(n for (m, n) in groups if m == mode)
        med = {}
        for n in ranks:
            runs = groups[(mode, n)]
            t = [s["seconds_per_step"] for s, _ in runs]
            tm = statistics.median(t)
            # The member nearest the median gives particles, KSP its and the phases.
            s, m = min(runs, key=lambda r: abs(r[0]["seconds_per_step"] - tm))
            med[n] = (tm, s, m, t)
        P0 = ranks[0]
        t0, s0, _, _ = med[P0]
        if mode == "strong" and len({med[n][1]["particles"] for n in ranks}) > 1:
            raise SystemExit("scaling.py: the strong runs in this folder are not one problem (particle counts "
                             + ", ".join(str(med[n][1]["particles"]) for n in ranks) + "): rerun the study")
        ph0 = phase_per_step(s0)
        thr0 = s0["particles"] / (P0 * t0)
        for n in ranks:
            tm, s, m, t = med[n]
            N = s["particles"]
            if mode == "strong":
                speedup = t0 * P0 / tm
                eff = speedup / n
            else:
                speedup = (N / tm) / (s0["particles"] / t0)
                eff = (N / (n * tm)) / thr0
            rows.append({
                "mode": mode, "case": m["case"], "ranks": n, "particles": N,
                "particles_per_rank": round(N / n), "L0": m["L0"], "steps": s["steps_this_run"],
                "s_per_step": tm, "s_per_step_min": min(t), "s_per_step_max": max(t), "repeats": len(t),
                "us_per_particle_step": 1e6 * tm / N,
                # This invocation's iterations over its steps (a restart's total starts at step 0).
                "ksp_its_per_step": s.get("ksp_iterations_this_run", s["ksp_iterations_total"])
                / max(1, s["steps_this_run"]),
                "speedup": speedup, "efficiency": eff, "oversubscribed": int(bool(m["oversubscribed"])),
            })
            ph = phase_per_step(s)
            for p in s.get("phase_names", list(ph)):
                mx, mn = ph[p]
                ref = ph0.get(p, (float("nan"),))[0]
                if mode == "strong":
                    peff = ref * P0 / (mx * n) if mx > 0 else float("nan")
                else:
                    peff = (ref / mx) * (N / (n * s0["particles"] / P0)) if mx > 0 else float("nan")
                prows.append({
                    "mode": mode, "ranks": n, "phase": p, "s_per_step_max": mx, "s_per_step_min": mn,
                    "imbalance": mx / ((mx + mn) / 2) if mx + mn > 0 else float("nan"),
                    "share": mx / s["seconds_per_step"] if s["seconds_per_step"] > 0 else float("nan"),
                    "efficiency": peff,
                })
    return rows, prows


def write_csv(path, rows):
    if not rows:
        return
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def markdown(rows, prows):
    out = []
    for mode in sorted({r["mode"] for r in rows}):
        out += [f"### {mode} scaling", "",
                "| ranks | particles | per rank | L0 [m] | s/step (min–max) | us/particle-step | KSP its/step | speed-up | efficiency |",
                "|---|---|---|---|---|---|---|---|---|"]
        for r in (r for r in rows if r["mode"] == mode):
            flag = " (oversubscribed)" if r["oversubscribed"] else ""
            out.append(f"| {r['ranks']}{flag} | {r['particles']} | {r['particles_per_rank']} | {r['L0']:.5g} | "
                       f"{r['s_per_step']:.4f} ({r['s_per_step_min']:.4f}–{r['s_per_step_max']:.4f}) | "
                       f"{r['us_per_particle_step']:.2f} | {r['ksp_its_per_step']:.1f} | {r['speedup']:.2f} | "
                       f"{100 * r['efficiency']:.0f} % |")
        ranks = sorted({p["ranks"] for p in prows if p["mode"] == mode})
        phases = []
        for p in prows:
            if p["mode"] == mode and p["phase"] not in phases:
                phases.append(p["phase"])
        out += ["", "phase: s/step on the slowest rank, share of the step, imbalance, efficiency", "",
                "| phase | " + " | ".join(f"np {n}" for n in ranks) + " |", "|---|" + "---|" * len(ranks)]
        for ph in phases:
            cells = []
            for n in ranks:
                p = next((q for q in prows if q["mode"] == mode and q["ranks"] == n and q["phase"] == ph), None)
                cells.append("–" if p is None else
                             f"{p['s_per_step_max']:.4f} s, {100 * p['share']:.0f} %, {p['imbalance']:.2f}, {100 * p['efficiency']:.0f} %")
            out.append(f"| {ph} | " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out) + "\n"


def plot(rows, prows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("scaling.py: matplotlib not found, no figure", file=sys.stderr)
        return
    from matplotlib.ticker import FixedLocator, NullLocator, ScalarFormatter

    def ticks(ax, n):
        ax.xaxis.set_major_locator(FixedLocator(n))
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_locator(NullLocator())

    modes = sorted({r["mode"] for r in rows})
    fig, axes = plt.subplots(len(modes), 2, figsize=(11, 4 * len(modes)), squeeze=False)
    for i, mode in enumerate(modes):
        mr = [r for r in rows if r["mode"] == mode]
        n = [r["ranks"] for r in mr]
        t = [r["s_per_step"] for r in mr]
        ax = axes[i][0]
        ax.loglog(n, t, "ko-", label="step")
        ideal = [t[0] * n[0] / k for k in n] if mode == "strong" else [t[0]] * len(n)
        ax.loglog(n, ideal, "k:", label="ideal")
        for ph in sorted({p["phase"] for p in prows if p["mode"] == mode}):
            pr = [p for p in prows if p["mode"] == mode and p["phase"] == ph]
            if max(p["share"] for p in pr) < 0.03:
                continue
            ax.loglog([p["ranks"] for p in pr], [p["s_per_step_max"] for p in pr], ".--", label=ph)
        ticks(ax, n)
        ax.set_xlabel("ranks")
        ax.set_ylabel("seconds per step (slowest rank)")
        ax.set_title(f"{mode} scaling, {mr[-1]['case']}")
        ax.legend(fontsize=7)
        ax = axes[i][1]
        ax.semilogx(n, [100 * r["efficiency"] for r in mr], "ko-")
        for r in mr:
            if r["oversubscribed"]:
                ax.annotate("oversubscribed", (r["ranks"], 100 * r["efficiency"]), fontsize=7)
        ticks(ax, n)
        ax.axhline(100, color="k", ls=":")
        ax.set_ylim(0, 120)
        ax.set_xlabel("ranks")
        ax.set_ylabel("parallel efficiency [%]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def report(out):
    rows, prows = tables(collect(out))
    if not rows:
        raise SystemExit(f"scaling.py: no runs under {os.path.join(out, 'runs')}")
    write_csv(os.path.join(out, "scaling.csv"), rows)
    write_csv(os.path.join(out, "scaling_phases.csv"), prows)
    md = markdown(rows, prows)
    with open(os.path.join(out, "scaling.md"), "w") as f:
        f.write(md)
    plot(rows, prows, os.path.join(out, "scaling.png"))
    print(md)
    print(f"wrote {os.path.join(out, 'scaling.csv')}, scaling_phases.csv, scaling.md, scaling.png")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["strong", "weak", "report"])
    p.add_argument("out_dir", nargs="?", help="(report) the study's folder")
    p.add_argument("--case", default="dambreak", choices=list(CASES))
    p.add_argument("--input", default=None, help="any cpm input instead of --case")
    p.add_argument("--ranks", default="1,2", help="comma-separated rank counts")
    p.add_argument("--spacing", type=float, default=None,
                   help="L0 [m]: the problem of the strong study, the base of the weak study's probe")
    p.add_argument("--per-rank", type=int, default=20000, help="(weak) particles per rank")
    p.add_argument("--steps", type=int, default=50)
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--out", default=os.path.join(ROOT, "results", "scaling"))
    p.add_argument("--cpm", default=os.path.join(ROOT, "build", "cpm"))
    p.add_argument("--restart", default=None,
                   help="start every run from this checkpoint (with --input, the run's own input; no --spacing)")
    p.add_argument("--cpm-args", default="", help="extra cpm/PETSc options, e.g. '-ppe_ksp_rtol 1e-8'")
    p.add_argument("--launcher", default="",
                   help="launch template with {n}, e.g. 'srun -n {n}' (default: mpiexec, bound to cores)")
    p.add_argument("--cores", type=int, default=os.cpu_count() or 1,
                   help="cores available; more ranks than this are flagged oversubscribed")
    p.add_argument("--timeout", type=float, default=3600.0, help="seconds per run")
    a = p.parse_args()
    if a.mode == "report":
        if not a.out_dir:
            p.error("report needs the study's folder")
        report(a.out_dir)
        return
    if a.input and not os.path.exists(a.input):
        p.error(f"--input: no file {a.input}")
    if a.restart and (a.mode != "strong" or not a.input or a.spacing):
        p.error("--restart: a strong study with --input (the checkpoint's own input) and no --spacing")
    if a.restart and not os.path.exists(a.restart):
        p.error(f"--restart: no file {a.restart}")
    if a.steps < 1 or a.repeat < 1 or a.per_rank < 1:
        p.error("--steps, --repeat and --per-rank must be at least 1")
    if not os.path.exists(a.cpm):
        p.error(f"--cpm: no executable {a.cpm} (build first, or give --cpm)")
    os.makedirs(a.out, exist_ok=True)
    study(a)


if __name__ == "__main__":
    main()
