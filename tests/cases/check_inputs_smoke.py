"""Every input/**/*.yaml runs a few steps at 2 ranks (examples cannot rot)."""
import glob
import os
import cpmtest as t

a = t.args()
for path in sorted(glob.glob(os.path.join(t.ROOT, "input", "**", "*.yaml"), recursive=True)):
    name = os.path.splitext(os.path.relpath(path, os.path.join(t.ROOT, "input")))[0]
    out = os.path.join(a.work, name.replace("/", "_"))
    r = t.run(a, path, 2, out, ["--max-steps", "5"], expect_code=None)
    s = t.summary(out) if r.returncode == 0 else {}
    t.check(r.returncode == 0 and s.get("steps") == 5, f"input/{name}.yaml: exit {r.returncode}, {s.get('steps')} steps")
t.done()
