"""Induced failures stop with a clear diagnosis, a non-zero exit and a dump, never a hang: a NaN
injected by a test option (also with retries at half the step), and an impossible solver
tolerance. Each leaves a restart checkpoint of the state at the start of the failed step, and a
run continued from it (without the injected NaN) is the straight run's."""
import csv
import glob
import os
import shutil
import cpmtest as t
import h5util

a = t.args()
base = open(t.case("restart_dambreak.yaml")).read()


def variant(name, text):
    path = os.path.join(a.work, name + ".yaml")
    open(path, "w").write(text)
    return path


cases = [
    ("nan", base.replace("cpm: {max_speed: 5.0}", "cpm: {max_speed: 5.0, inject_nan_at_step: 7}"), [],
     "NaN or Inf in position, velocity or pressure in step 7"),
    ("nan_retry", base.replace("cpm: {max_speed: 5.0}", "cpm: {max_speed: 5.0, inject_nan_at_step: 7}")
                      .replace("dt_max: 2.0e-4}", "dt_max: 2.0e-4, retries: 2}"), [],
     "NaN or Inf"),
    ("solver", base, ["-ppe_ksp_rtol", "1e-30", "-ppe_ksp_atol", "1e-300", "-ppe_ksp_max_it", "2"],
     "pressure solver did not converge (KSP reason DIVERGED_ITS"),
]
for name, text, extra, expect in cases:
    out = os.path.join(a.work, name)
    for ranks in (1, 2):
        shutil.rmtree(out, ignore_errors=True)
        r = t.run(a, variant(name, text), ranks, out, extra, expect_code=None)
        lines = [l for l in r.stderr.splitlines() if l.startswith("cpm: run failed")]
        dumps = glob.glob(os.path.join(out, "failure_state.rank*.csv"))
        t.check(r.returncode == 3 and len(lines) == 1 and expect in lines[0] and len(dumps) == ranks,
                f"{name} at {ranks} rank(s): exit {r.returncode}, {len(dumps)} dump(s), {lines[0] if lines else r.stderr[-300:]!r}")
        if name == "nan_retry":
            t.check(r.stdout.count("retrying with dt") == 2, f"nan_retry: {r.stdout.count('retrying with dt')} retries logged")
        s = t.summary(out)
        t.check(s["status"].startswith("failed"), f"{name}: summary status {s['status'][:60]!r}")
        # The failed step's start as a checkpoint: step 6 for the NaN in step 7, step 0 for the
        # solver (its first solve fails).
        ck = glob.glob(os.path.join(out, "failure_checkpoint_*.h5"))
        want = os.path.join(out, "failure_checkpoint_%09d.h5" % (6 if name.startswith("nan") else 0))
        t.check(ck == [want] and lines and f"--restart {want} (t = " in lines[0] and want in s["status"],
                f"{name} at {ranks} rank(s): restart checkpoint {[os.path.basename(c) for c in ck]}, named in the message and the summary")
        if name == "nan":
            # Continued without the NaN: the straight run's flow at step 20, the order of the
            # particles aside (the restart partitions afresh), so to round-off.
            straight = os.path.join(a.work, f"straight_np{ranks}")
            cont = os.path.join(a.work, f"continued_np{ranks}")
            t.run(a, variant("base", base), ranks, straight, ["--max-steps", "20"])
            t.run(a, variant("base", base), ranks, cont, ["--max-steps", "20", "--restart", want])
            A = h5util.last_fields(straight, ["position", "velocity"])
            B = h5util.last_fields(cont, ["position", "velocity"])
            dx, dv = h5util.rel_diff(A["position"], B["position"]), h5util.rel_diff(A["velocity"], B["velocity"])
            t.check(abs(A["time"] - B["time"]) < 1e-12 and dx < 1e-12 and dv < 1e-9,
                    f"continued from the failure checkpoint at {ranks} rank(s): t = {B['time']:.6f} s "
                    f"(straight {A['time']:.6f}), positions {dx:.1e} (< 1e-12), velocities {dv:.1e} (< 1e-9)")

# The same solver failure where the dumps cannot be written (a folder in the way of
# failed_ppe.petsc and of rank 0's failure_state file): still exit 3 with the KSP diagnosis, which
# says what could not be written (before, rank 0's failed open of the PETSc file aborted the run
# as an internal error, exit 4).
out = os.path.join(a.work, "solver_blocked")
for ranks in (1, 2):
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.join(out, "failed_ppe.petsc"))
    os.makedirs(os.path.join(out, "failure_state.rank0.csv"))
    os.makedirs(os.path.join(out, "failure_checkpoint_000000000.h5"))
    r = t.run(a, variant("solver", base), ranks, out, cases[2][2], expect_code=None)
    lines = [l for l in r.stderr.splitlines() if l.startswith("cpm: run failed")]
    ok = (r.returncode == 3 and len(lines) == 1 and cases[2][3] in lines[0]
          and "the system could not be written to" in lines[0]
          and "the last good state could not be written" in lines[0]
          and "the restart checkpoint could not be written to" in lines[0])
    t.check(ok, f"solver failure, dumps blocked, at {ranks} rank(s): exit {r.returncode}, "
                f"{lines[0] if lines else r.stderr[-300:]!r}")

# The fallback solver (ppe_fallback_: BoomerAMG strong threshold 0.5): with the default solver
# capped at one iteration every solve fails, the fallback (its own 500) converges, the run completes
# with every solve counted and logged, and the flow is the default run's to the solver tolerance.
def last_row(out):
    return list(csv.DictReader(open(os.path.join(out, "diagnostics.csv"))))[-1]


ref_out = os.path.join(a.work, "fallback_ref")
t.run(a, variant("fallback", base), 2, ref_out, ["--max-steps", "30"])
fb_out = os.path.join(a.work, "fallback")
r = t.run(a, variant("fallback", base), 2, fb_out,
          ["--max-steps", "30", "-ppe_ksp_max_it", "1", "-ppe_fallback_ksp_max_it", "500"])
s, s_ref = t.summary(fb_out), t.summary(ref_out)
solves = 2 * s["steps"]  # the pressure and the density-correction solve of every step
t.check(s["status"] == "completed" and s["steps"] == 30, f"fallback: {s['status']}, {s['steps']} steps")
t.check(s["ksp_fallbacks"] == solves and s_ref["ksp_fallbacks"] == 0,
        f"fallback: {s['ksp_fallbacks']} solves rescued of {solves} (the default run: {s_ref['ksp_fallbacks']})")
t.check(r.stdout.count("the fallback solver (ppe_fallback_") == solves,
        f"fallback: {r.stdout.count('the fallback solver (ppe_fallback_')} log lines")
e, e_ref = last_row(fb_out), last_row(ref_out)
for col in ("kinetic_energy", "potential_energy"):
    d = abs(float(e[col]) - float(e_ref[col])) / abs(float(e_ref[col]))
    t.check(d < 1e-6, f"fallback: {col} {float(e[col]):.9g} against {float(e_ref[col]):.9g} without ({d:.1e}, < 1e-6)")
t.done()
