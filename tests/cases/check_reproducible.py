"""Bitwise reproducibility across rank counts with `cpm.ppe_gather: true` (the pressure system
gathered onto rank 0 in particle-id order and solved there; docs/input.md, cpm).

Everything else in a step is built to be partition-independent (neighbour lists sorted by global
id, Jacobi-type collision impulses, per-particle operators, max reductions for the step), so
with the gathered solve a run must give the same state to the last bit at every rank count and
after a restart at another rank count. Checks, each for exact equality (difference 0) of the
positions, velocities and pressures of every particle, matched by global id, and of the step
count:
- the dam break of case_restart (tests/cases/restart_dambreak.yaml, 300 steps) at 1, 2 and 4
  ranks, and restarted at 3 ranks from the 1-rank run's first checkpoint;
- the 10 mm breakwater flume (tests/cases/breakwater_10mm.yaml to t = 1.0 s: the paddle, the
  mirror walls, the breakwater's fixed particles, shifting, collisions, the mixing-length closure
  with the wall law and the implicit viscous solve, gathered like the PPE) at 1 and 2 ranks.
The distributed solve (the default) is printed for comparison: it differs by round-off."""
import glob
import os
import subprocess
import sys
import cpmtest as t
import h5util

a = t.args()
NAMES = ["position", "velocity", "pressure"]


def variant(name, replace, extra_line=""):
    src = open(t.case(name)).read()
    for old, new in replace:
        if old not in src:
            t.fail(f"{name}: '{old}' not found")
        src = src.replace(old, new, 1)
    path = os.path.join(a.work, name.replace(".yaml", "_gather.yaml"))
    open(path, "w").write(src + extra_line)
    return path


def checkpoints(out):
    return sorted(glob.glob(os.path.join(out, "checkpoints", "checkpoint_*.h5")))


def state(out):
    return h5util.by_id(checkpoints(out)[-1], NAMES, "particles_")


def max_diff(A, B):
    if len(A["global_id"]) != len(B["global_id"]) or (A["global_id"] != B["global_id"]).any():
        return float("inf")
    return max(float(abs(A[n] - B[n]).max()) for n in NAMES)


def same(label, ref_out, out):
    A, B = state(ref_out), state(out)
    d = max_diff(A, B)
    sa, sb = t.summary(ref_out)["steps"], t.summary(out)["steps"]
    t.check(abs(A["time"] - B["time"]) == 0 and sa == sb,
            f"{label}: ends at t = {B['time']:.6f} s after {sb} steps (reference {A['time']:.6f} s, {sa})")
    t.check(d == 0.0, f"{label}: largest difference in position, velocity, pressure {d:.3e} (exactly 0)")


# Dam break at 1, 2, 4 ranks and a restart at 3.
db = variant("restart_dambreak.yaml", [("cpm: {max_speed: 5.0}", "cpm: {max_speed: 5.0, ppe_gather: true}")])
runs = {}
for ranks in (1, 2, 4):
    runs[ranks] = os.path.join(a.work, f"dambreak_np{ranks}")
    t.run(a, db, ranks, runs[ranks])
for ranks in (2, 4):
    same(f"dam break, {ranks} ranks against 1", runs[1], runs[ranks])
resumed = os.path.join(a.work, "dambreak_restart_np3")
t.run(a, db, 3, resumed, ["--restart", checkpoints(runs[1])[0]])
same(f"dam break restarted at 3 ranks from {os.path.basename(checkpoints(runs[1])[0])} of the 1-rank run",
     runs[1], resumed)
plain = os.path.join(a.work, "dambreak_distributed_np2")
t.run(a, t.case("restart_dambreak.yaml"), 1, plain + "1")
t.run(a, t.case("restart_dambreak.yaml"), 2, plain)
print(f"for comparison, the distributed solve at 1 and 2 ranks: largest difference "
      f"{max_diff(state(plain + '1'), state(plain)):.3e}")

# scripts/compare_runs.py --exact says so too (exit 0, "identical"), and reads the distributed
# pair without --exact (exit 0 whatever it finds).
script = os.path.join(t.ROOT, "scripts", "compare_runs.py")
r = subprocess.run([sys.executable, script, runs[1], runs[4], "--exact"], capture_output=True, text=True)
t.check(r.returncode == 0 and r.stdout.strip().endswith("identical"),
        f"compare_runs.py --exact on the 1- and 4-rank dam breaks: exit {r.returncode}, last line '{r.stdout.strip().splitlines()[-1] if r.stdout.strip() else ''}'")
r = subprocess.run([sys.executable, script, plain + "1", plain], capture_output=True, text=True)
t.check(r.returncode == 0 and "max |dx|" in r.stdout, f"compare_runs.py on the distributed pair: exit {r.returncode}")

# The breakwater flume at 10 mm to 1.0 s at 1 and 2 ranks.
bw = variant("breakwater_10mm.yaml",
             [("time: {end: 3.2,", "time: {end: 1.0,"), ("cpm: {max_speed: 5.0,", "cpm: {ppe_gather: true, max_speed: 5.0,"),
              # the flume inputs' closure with its implicit viscous solve (gathered too)
              ("viscosity: {nu: 1.0e-6, mixing_length: 0.004}",
               "viscosity: {nu: 1.0e-6, mixing_length: 0.015, kappa: 0.41, free_surface: mps, implicit: true, rate: vorticity}")],
             "checkpoint: {interval: 0.5, keep: 2}\n")
flume = {}
for ranks in (1, 2):
    flume[ranks] = os.path.join(a.work, f"flume_np{ranks}")
    t.run(a, bw, ranks, flume[ranks])
same("breakwater flume, 2 ranks against 1", flume[1], flume[2])
t.done()
