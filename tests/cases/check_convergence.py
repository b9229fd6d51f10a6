"""Observed order of convergence at small sizes (issue 5): the quick ladder of one case of
scripts/error_ladder.py (three spacings, each half the last), and a check that each measure the
method should converge in falls at least at the expected order between the two finest levels."""
import math
import os
import sys
import cpmtest as t

a = t.args(["--case"])
sys.path.insert(0, os.path.join(t.ROOT, "scripts"))
import error_ladder as el  # noqa: E402

case = el.CASES[a.case]
rows = el.ladder([a.case], a.work, a.cpm, a.mpiexec, quick=True, force=True)
ords = el.write_outputs(rows, a.work, plot=False)
for r in rows:
    t.check(r["status"] == "completed", f"{a.case} L0 {r['L0']:.4g} at {r['ranks']} rank(s) completed")
for measure, least in case.expect.items():
    for ranks in sorted({r["ranks"] for r in rows}):
        mine = [o for o in ords if o["measure"] == measure and o["ranks"] == ranks]
        if not mine:
            t.check(False, f"{measure} at {ranks} rank(s): no order (a level missing or an error of 0)")
            continue
        o = min(mine, key=lambda x: x["L0_fine"])
        t.check(o["order"] >= least, f"{measure} at {ranks} rank(s): observed order {o['order']:.2f} between "
                f"L0 {o['L0_coarse']:.4g} and {o['L0_fine']:.4g} (>= {least})")
t.done()
