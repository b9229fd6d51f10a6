"""Every file in tests/bad_inputs gives exit code 2 and one clear line on stderr naming the file
and the key (the expected text is in the file's first line, '# expect: ...'), at 1 and 2 ranks."""
import glob
import os
import cpmtest as t

a = t.args()
# Every run here stops in its input checks, before it writes anything: mpiexec need not wait the
# default 1 s between SIGTERM and SIGKILL after a rank exits with code 2 (with it each run took
# 2.6 s here, with 0 0.65 s; the tests that send signals keep the default).
os.environ["OMPI_MCA_odls_base_sigkill_timeout"] = "0"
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
# A good input whose output folder cannot be made (its parent is a regular file): exit 2, one
# line naming the input, the key and the folder, at 1 and 2 ranks (not an internal error, exit 4).
good = os.path.join(t.ROOT, "tests", "cases", "hydrostatic.yaml")
blocker = os.path.join(a.work, "a_file")
open(blocker, "w").write("not a folder\n")
bad_out = os.path.join(blocker, "out")
for ranks in (1, 2):
    r = t.run(a, good, ranks, bad_out, expect_code=None)
    lines = [l for l in r.stderr.splitlines() if l.startswith("cpm:")]
    ok = (r.returncode == 2 and len(lines) == 1 and good in lines[0] and "output.dir" in lines[0]
          and bad_out in lines[0])
    t.check(ok, f"unwritable output folder at {ranks} rank(s): exit {r.returncode}, "
                f"message {lines[0] if lines else r.stderr.strip()[:200]!r}")
t.done()
