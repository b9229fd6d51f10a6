#!/usr/bin/env python3
"""The energy budget of a run (docs/output.md, energy_budget.csv): at about N evenly spaced rows,
the change of the fluid's energy since t = 0, the paddle's work (wavemaker.csv, if there is one),
what each change outside the projection step gave the water, and what is left for the projection
step itself, all in J/m:

  scripts/energy_budget.py RUN_DIR [--rows N] [--csv OUT.csv]

  dE          energy(t) - energy(0)
  work        the paddle's work to t (pressure force times velocity; 0 without a wavemaker)
  <columns>   energy_budget.csv's sums (density_term, shifting, collision, wall_push_<wall>, ...)
  projection  dE - work - sum of the columns: the projection step's own gain beyond the work
  net         dE - work - the paddle's push-back: what the scheme created (> 0) or lost (< 0)
"""
import argparse
import bisect
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cpmio import read_csv  # noqa: E402


def budget(run):
    b = read_csv(os.path.join(run, "energy_budget.csv"))
    wm = os.path.join(run, "wavemaker.csv")
    wt, ww, wp = [], [], []
    if os.path.exists(wm):
        w = read_csv(wm)
        wt, ww, wp = w["time"], w["work"], w["push_work"]

    def at(series, t):
        if not wt or t < wt[0]:
            return 0.0
        return series[min(bisect.bisect_right(wt, t + 1e-12) - 1, len(series) - 1)]
    keys = [k for k in b if k not in ("time", "step", "energy")]
    rows = []
    for i, t in enumerate(b["time"]):
        dE = b["energy"][i] - b["energy"][0]
        work, push = at(ww, t), at(wp, t)
        r = {"time": t, "dE": dE, "work": work}
        for k in keys:
            r[k] = b[k][i]
        r["projection"] = dE - work - sum(b[k][i] for k in keys)
        r["net"] = dE - work - push
        rows.append(r)
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="a run's output folder (with energy_budget.csv)")
    p.add_argument("--rows", type=int, default=12, help="about how many rows to print")
    p.add_argument("--csv", help="write every row to this CSV as well")
    a = p.parse_args()
    path = os.path.join(a.run, "energy_budget.csv")
    if not os.path.exists(path):
        sys.exit(f"energy_budget.py: no {path} (a run of this cpm writes it with diagnostics.csv)")
    rows = budget(a.run)
    if len(rows) < 2:
        sys.exit(f"energy_budget.py: {path} has fewer than two rows")
    cols = list(rows[0].keys())
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=cols)
            w.writeheader()
            w.writerows(rows)
    print("  ".join(f"{c[:12]:>12s}" for c in cols) + "   [J/m]")
    step = max(1, (len(rows) - 1) // max(1, a.rows))
    for r in rows[1::step] + ([rows[-1]] if (len(rows) - 2) % step else []):
        print("  ".join(f"{r[c]:12.4f}" if c == "time" else f"{r[c]:12.3f}" for c in cols))


if __name__ == "__main__":
    main()
