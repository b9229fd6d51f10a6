"""Every file in tests/bad_inputs gives exit code 2 and one clear line on stderr naming the file
and the key (the expected text is in the file's first line, '# expect: ...'), at 1 and 2 ranks."""
import glob
import os
import cpmtest as t

a = t.args()
files = sorted(glob.glob(os.path.join(t.ROOT, "tests", "bad_inputs", "*.yaml")))
t.check(len(files) >= 10, f"{len(files)} bad inputs (at least 10)")
cases = [(f, open(f).readline().split("# expect:", 1)[1].strip()) for f in files]
cases.append((os.path.join(a.work, "does_not_exist.yaml"), "cannot open the input file"))
for path, expect in cases:
    for ranks in (1, 2):
        r = t.run(a, path, ranks, os.path.join(a.work, "out"), expect_code=None)
        lines = [l for l in r.stderr.splitlines() if l.startswith("cpm:")]
        ok = (r.returncode == 2 and len(lines) == 1 and expect in lines[0] and path in lines[0])
        t.check(ok, f"{os.path.basename(path)} at {ranks} rank(s): exit {r.returncode}, "
                    f"message {lines[0] if lines else r.stderr.strip()[:200]!r}")
t.done()
