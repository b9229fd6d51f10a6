"""The coarse breakwater case (input/solitary_coarse.yaml) to 5 s at 1 and 2 ranks (slow test,
1-2 h on the 2-core machine; session 36: 3,438 s + 3,337 s beside the rest of the suite,
passed): it completes, no particle passes a wall or enters the breakwater, and K_T and K_R at
2 ranks lie within 1 % of 1 rank.

Both runs set `cpm.ppe_gather: true` (the pressure system gathered onto rank 0 in particle-id
order): everything else in a step is partition-independent, so the two runs must then be the
same to the last bit, and the test also checks the step count and the last checkpoint's
positions, velocities and pressures for exact equality. With the distributed solve (the input as
committed) they cannot be: BoomerAMG's hierarchy depends on the partition, the two solves differ
by about 1e-13, and this breaking flow amplifies that to millimetres within 1.5 s (two converged
solvers at 1 rank part the same way; docs/validation.md, session 35), so single runs at 1 and
2 ranks land K_T 3 % apart (session 34)."""
import glob
import os
import cpmtest as t
import h5util

a = t.args()
src = open(os.path.join(t.ROOT, "input", "solitary_coarse.yaml")).read()
if "\ncpm: {" not in src:
    t.fail("input/solitary_coarse.yaml: no 'cpm: {' mapping to add ppe_gather to")
yaml = os.path.join(a.work, "solitary_coarse_gather.yaml")
os.makedirs(a.work, exist_ok=True)
open(yaml, "w").write(src.replace("\ncpm: {", "\ncpm: {ppe_gather: true, ", 1))
res, steps, last = {}, {}, {}
for ranks in (1, 2):
    out = os.path.join(a.work, f"np{ranks}")
    # 5,336 steps, about 45-60 min at each rank count on the 2-core machine: the default 900 s limit stopped it
    t.run(a, yaml, ranks, out, timeout=3 * 3600)
    s = t.summary(out)
    g = s["results"]["gauges"]
    res[ranks], steps[ranks] = g, s["steps"]
    last[ranks] = sorted(glob.glob(os.path.join(out, "checkpoints", "checkpoint_*.h5")))[-1]
    t.check(s["status"] == "completed" and s["time"] >= 5.0 - 1e-9, f"{ranks} rank(s): reached t = {s['time']:.3f} s")
    t.check(s["wall_crossings"] == 0, f"{ranks} rank(s): wall crossings {s['wall_crossings']}")
    t.check(s["results"]["structures"]["particles_entered"] == 0,
            f"{ranks} rank(s): particles into the breakwater {s['results']['structures']['particles_entered']}")
    print(f"{ranks} rank(s): K_T = {g['K_T']:.6f}, K_R = {g['K_R']:.6f}, H_i = {g['H_incident']:.6f} m, "
          f"{s['steps']} steps, {s['wall_seconds']:.0f} s")
for k in ("K_T", "K_R"):
    d = abs(res[2][k] - res[1][k]) / res[1][k]
    t.check(d < 0.01, f"{k}: 1 rank {res[1][k]:.6f}, 2 ranks {res[2][k]:.6f}: {100*d:.2e} % (< 1 %)")
t.check(steps[1] == steps[2], f"steps: {steps[1]} at 1 rank, {steps[2]} at 2")
t.check(os.path.basename(last[1]) == os.path.basename(last[2]),
        f"last checkpoints {os.path.basename(last[1])} / {os.path.basename(last[2])}")
names = ["position", "velocity", "pressure"]
A = h5util.by_id(last[1], names, "particles_")
B = h5util.by_id(last[2], names, "particles_")
t.check((A["global_id"] == B["global_id"]).all(), "the same particles in both last checkpoints")
for n in names:
    d = float(abs(A[n] - B[n]).max())
    t.check(d == 0.0, f"{n} at t = {A['time']:.4f} s: 1 and 2 ranks differ by at most {d:.3e} (exactly 0)")
t.done()
