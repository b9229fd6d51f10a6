"""Stability on stiff and extreme cases (issue 5): the short version of every case of
scripts/stability_suite.py runs to its end without NaN or a hang, nothing passes a wall, no
energy is created beyond the work put in, still water stays still, the stiff viscous case limits
dt and says so. The figures are printed (the full suite's table is in docs/stability.md).
Without --cases: the cases the method passes today (stability_suite.PASSING: all of them since
session 9; stability_suite.OPEN names any that does not, docs/stability.md)."""
import os
import sys
import cpmtest as t

a = t.args(["--cases"])
sys.path.insert(0, os.path.join(t.ROOT, "scripts"))
import stability_suite as ss  # noqa: E402

names = a.cases.split(",") if a.cases else ss.PASSING
rows = ss.suite(names, a.work, a.cpm, a.mpiexec, short=True, timeout=900)
ss.write(rows, a.work)
for r in rows:
    for ok, what in r["_checks"]:
        t.check(ok, f"{r['case']}: {what}")
t.done()
