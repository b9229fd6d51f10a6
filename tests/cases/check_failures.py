"""Induced failures stop with a clear diagnosis, a non-zero exit and a dump, never a hang: a NaN
injected by a test option (also with retries at half the step), and an impossible solver
tolerance."""
import glob
import os
import shutil
import cpmtest as t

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
t.done()
