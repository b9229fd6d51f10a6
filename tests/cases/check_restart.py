"""Restart equivalence: N steps straight equal N/2 + restart + N/2 (same rank count) to 1e-12 in
positions and velocities; a restart on 2 ranks from a 1-rank checkpoint matches to the solver
tolerance; the series files after a restart have neither duplicated nor lost rows, and the sums of
the energy budget (energy_budget.csv: what shifting and the walls gave the water) go on from the
checkpoint's values rather than from zero. performance.csv (one row per log line: the interval's
seconds per step, memory, per-phase seconds) is kept up to the checkpoint and continued the same way."""
import csv
import glob
import os
import cpmtest as t
import h5util

a = t.args()
# The test input with log lines every 25 steps (they drive performance.csv; nothing else changes).
yaml = os.path.join(a.work, "restart_dambreak_logged.yaml")
os.makedirs(a.work, exist_ok=True)
text = open(t.case("restart_dambreak.yaml")).read()
t.check("log_interval: 0" in text, "the test input has `log_interval: 0` to replace")
open(yaml, "w").write(text.replace("log_interval: 0", "log_interval: 25"))


def ckpts(out):
    return sorted(glob.glob(os.path.join(out, "checkpoints", "checkpoint_*.h5")))


def rows(path):
    with open(path) as f:
        return [r for r in csv.reader(l for l in f if not l.startswith("#"))][1:]


for ranks in (1, 2):
    straight = os.path.join(a.work, f"straight_np{ranks}")
    t.run(a, yaml, ranks, straight)
    ck = ckpts(straight)
    t.check(len(ck) >= 1, f"{ranks} rank(s): checkpoints written: {[os.path.basename(c) for c in ck]}")
    first = ck[0]
    # The restarted run writes into a copy of the straight run's folder state at the checkpoint:
    # start from a fresh folder holding the series files, then restart there.
    resumed = os.path.join(a.work, f"resumed_np{ranks}")
    os.makedirs(resumed, exist_ok=True)
    for name in ("diagnostics.csv", "energy_budget.csv"):
        open(os.path.join(resumed, name), "w").write(open(os.path.join(straight, name)).read())
    # performance.csv's rows after the checkpoint get a rate of -1: the restart must drop them
    # (and write its own), else the check below sees them.
    ck_step = int(os.path.basename(first).split("_")[1].split(".")[0])
    with open(os.path.join(straight, "performance.csv")) as f:
        lines = f.read().splitlines()
    marked = [lines[0]] + [",".join(c[:3] + ["-1"] + c[4:]) if int(c[1]) > ck_step else l
                           for l in lines[1:] for c in [l.split(",")]]
    open(os.path.join(resumed, "performance.csv"), "w").write("\n".join(marked) + "\n")
    t.run(a, yaml, ranks, resumed, ["--restart", first])
    A = h5util.last_fields(straight, ["position", "velocity"])
    B = h5util.last_fields(resumed, ["position", "velocity"])
    t.check(abs(A["time"] - B["time"]) < 1e-12, f"{ranks} rank(s): both end at t = {A['time']:.6f} / {B['time']:.6f}")
    dx, dv = h5util.rel_diff(A["position"], B["position"]), h5util.rel_diff(A["velocity"], B["velocity"])
    t.check(dx < 1e-12 and dv < 1e-12, f"{ranks} rank(s): straight vs restart: positions {dx:.2e}, velocities {dv:.2e} (< 1e-12)")
    ra, rb = rows(os.path.join(straight, "diagnostics.csv")), rows(os.path.join(resumed, "diagnostics.csv"))
    ta, tb = [r[0] for r in ra], [r[0] for r in rb]
    t.check(ta == tb, f"{ranks} rank(s): diagnostics.csv rows after restart: {len(tb)} (straight {len(ta)}), times identical: {ta == tb}")
    ba, bb = rows(os.path.join(straight, "energy_budget.csv")), rows(os.path.join(resumed, "energy_budget.csv"))
    bdev = max((abs(float(x) - float(y)) for p, q in zip(ba, bb) for x, y in zip(p[3:], q[3:])), default=float("inf"))
    head = [l for l in open(os.path.join(straight, "energy_budget.csv")) if not l.startswith("#")][0].strip().split(",")
    shift = max((abs(float(r[head.index("shifting")])) for r in ba), default=0.0) if "shifting" in head else 0.0
    t.check(len(ba) == len(bb) and [r[0] for r in ba] == [r[0] for r in bb] and bdev < 1e-9 and shift > 0,
            f"{ranks} rank(s): energy_budget.csv after restart: {len(bb)} rows (straight {len(ba)}), sums differ by "
            f"{bdev:.1e} J/m (< 1e-9; shifting gave up to {shift:.2e} J/m)")
    pa = list(csv.DictReader(open(os.path.join(straight, "performance.csv"))))
    pb = list(csv.DictReader(open(os.path.join(resumed, "performance.csv"))))
    sane = all(None not in r and None not in r.values() and float(r["seconds_per_step"]) > 0 and float(r["rss_mib_max"]) > 0 and
               float(r["rss_mib_total"]) >= float(r["rss_mib_max"]) and
               float(r["peak_rss_mib_max"]) >= float(r["rss_mib_max"]) and
               0 < float(r["solve"]) <= 1.05 * float(r["seconds_per_step"]) and float(r["ksp_iterations_per_step"]) > 0
               for r in pa + pb)
    t.check(len(pa) > 0 and [(r["time"], r["step"]) for r in pa] == [(r["time"], r["step"]) for r in pb] and sane,
            f"{ranks} rank(s): performance.csv after restart: {len(pb)} rows (straight {len(pa)}; "
            f"{sum(int(r['step']) > ck_step for r in pb)} after the checkpoint's step {ck_step} rewritten), the same "
            f"times and steps; every rate, memory and the solve phase positive and solve <= the step: {sane}")

# A 1-rank checkpoint continued on 2 ranks.
straight = os.path.join(a.work, "straight_np1")
cross = os.path.join(a.work, "cross_1to2")
t.run(a, yaml, 2, cross, ["--restart", ckpts(straight)[0]])
A = h5util.last_fields(straight, ["position", "velocity"])
B = h5util.last_fields(cross, ["position", "velocity"])
dx, dv = h5util.rel_diff(A["position"], B["position"]), h5util.rel_diff(A["velocity"], B["velocity"])
t.check(dx < 1e-5 and dv < 1e-3, f"1-rank checkpoint on 2 ranks: positions {dx:.2e}, velocities {dv:.2e} (solver tolerance)")
t.done()
