"""cpm.density_relaxation_time makes the density term's rate a physical one: from a lattice
perturbed by 0.25 L0, the density error of still water at a given time is the same at three
time steps (1, 0.5, 0.25 ms), while with cpm.gamma (a fraction per step) it follows the step
count instead. At dt = 1 ms, gamma 0.05 and a relaxation time of 0.02 s are the same run."""
import csv
import os
import cpmtest as t

a = t.args()
BASE = """scene: perturbed still water
domain: {lo: [-0.05, -0.05], hi: [0.45, 0.4]}
particles: {spacing: 0.01, perturbation: 0.25, seed: 5}
fluid:
  - {lo: [0.0, 0.0], hi: [0.4, 0.2]}
walls:
  - {name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}
  - {name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}
  - {name: right, point: [0.4, 0.0], normal: [-1.0, 0.0]}
physics: {density: 1000.0, gravity: [0.0, -9.81]}
time: {end: 0.04, dt: %s}
cpm: {%s}
output: {log_interval: 1000, diagnostics_interval: 1}
"""
TIMES = (0.01, 0.02, 0.04)
COLS = ("kinetic_energy", "potential_energy", "volume_error", "pnd_drift", "density_drift")


def run(name, dt, cpm, ranks=2):
    path = os.path.join(a.work, name + ".yaml")
    open(path, "w").write(BASE % (dt, cpm))
    out = os.path.join(a.work, name)
    t.run(a, path, ranks, out)
    return list(csv.DictReader(open(os.path.join(out, "diagnostics.csv"))))


def at(rows, time, col="volume_error"):
    r = min(rows, key=lambda r: abs(float(r["time"]) - time))
    t.check(abs(float(r["time"]) - time) < 1e-9, f"a diagnostics row at t = {time}")
    return float(r[col])


runs = {}
for dt in ("1.0e-3", "5.0e-4", "2.5e-4"):
    runs["tau", dt] = run(f"tau_{dt}", dt, "density_relaxation_time: 0.02")
for dt in ("1.0e-3", "2.5e-4"):  # gamma needs only the two ends of the ladder
    runs["gamma", dt] = run(f"gamma_{dt}", dt, "gamma: 0.05")

# The same run: every diagnostic of every step to the digit.
same = all(r1[c] == r2[c] for r1, r2 in zip(runs["tau", "1.0e-3"], runs["gamma", "1.0e-3"]) for c in COLS)
t.check(same and len(runs["tau", "1.0e-3"]) == len(runs["gamma", "1.0e-3"]),
        "dt 1 ms: density_relaxation_time 0.02 s gives the gamma 0.05 run exactly")

e0 = at(runs["tau", "1.0e-3"], 0.0 + 0.001)  # the density error after the first step
for T in TIMES:
    ref = at(runs["tau", "1.0e-3"], T)
    t.check(ref < e0, f"t = {T}: the density error falls ({e0:.4f} after one step, {ref:.4f} now)")
    for dt in ("5.0e-4", "2.5e-4"):
        e = at(runs["tau", dt], T)
        t.check(abs(e / ref - 1) < 0.02, f"relaxation time, t = {T}: dt {dt} {e:.4f} against dt 1 ms {ref:.4f} "
                                         f"({100 * (e / ref - 1):+.2f} %, within 2 %)")
    # With a fraction per step, the finer steps relax faster: the case the option is for.
    g = at(runs["gamma", "2.5e-4"], T)
    t.check(g / at(runs["gamma", "1.0e-3"], T) < 0.9,
            f"gamma, t = {T}: dt 0.25 ms {g:.4f} against dt 1 ms {at(runs['gamma', '1.0e-3'], T):.4f} (more than 10 % apart)")
t.done()
