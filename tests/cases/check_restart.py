"""Restart equivalence: N steps straight equal N/2 + restart + N/2 (same rank count) to 1e-12 in
positions and velocities; a restart on 2 ranks from a 1-rank checkpoint matches to the solver
tolerance; the series files after a restart have neither duplicated nor lost rows, and the sums of
the energy budget (energy_budget.csv: what shifting and the walls gave the water) go on from the
checkpoint's values rather than from zero."""
import csv
import glob
import os
import cpmtest as t
import h5util

a = t.args()
yaml = t.case("restart_dambreak.yaml")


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

# A 1-rank checkpoint continued on 2 ranks.
straight = os.path.join(a.work, "straight_np1")
cross = os.path.join(a.work, "cross_1to2")
t.run(a, yaml, 2, cross, ["--restart", ckpts(straight)[0]])
A = h5util.last_fields(straight, ["position", "velocity"])
B = h5util.last_fields(cross, ["position", "velocity"])
dx, dv = h5util.rel_diff(A["position"], B["position"]), h5util.rel_diff(A["velocity"], B["velocity"])
t.check(dx < 1e-5 and dv < 1e-3, f"1-rank checkpoint on 2 ranks: positions {dx:.2e}, velocities {dv:.2e} (solver tolerance)")
t.done()
