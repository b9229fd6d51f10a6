#!/usr/bin/python3
"""cpm and OpenFOAM's interFoam (scripts/reference/openfoam_flume.py) on the long flume
(input/ladder/breakwater_long.yaml: the Grimshaw start, a record that holds the reflection
window) and on the paper's flume with the Goring paddle (input/solitary.yaml and its 5 mm twin
input/solitary_coarse.yaml; interFoam with `--flume full`). Reads the run folders beside this
file (gauges.csv, summary.json, used_config.yaml; named FLUME_L0 or SOLVER_FLUME_L0_seedN) and
writes compare.csv (crests, K_T and K_R raw and after the W = 0.05 / 0.1 s moving average, the
reflected crest's time, the transmitted crest's front and rear over a solitary wave's and its
energy K_T; scripts/gauge_crests.py's measures) and vof_flumes.png (eta at E1 and E3 against the
time from the E1 crest).
  docs/results/vof_flume_s55/plot_vof.py"""
import contextlib
import glob
import io
import json
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "scripts"))
from cpmio import read_csv  # noqa: E402
import gauge_crests as gc  # noqa: E402

WINDOWS = (0.0, 0.05, 0.1)
rows = []
panels = (("long", ("5mm",)), ("full", ("5mm", "2.5mm")))
fig, axes = plt.subplots(2, 2, figsize=(13, 8.2), sharey="row")
for col, (flume, levels) in enumerate(panels):
    a1, a3 = axes[0][col], axes[1][col]
    for level in levels:
        for run in sorted(glob.glob(os.path.join(here, f"*_{flume}_{level}*"))):
            name = os.path.basename(run)
            with contextlib.redirect_stdout(io.StringIO()):
                res = gc.analyse(run, WINDOWS)
            shp = gc.shape(run)
            g = json.load(open(os.path.join(run, "summary.json")))["results"]["gauges"]
            c = read_csv(os.path.join(run, "gauges.csv"))
            t = np.array(c["time"]) - g["time_origin"]
            ra, rb = gc.reflection_window(run)
            kr_ok = t[-1] >= rb  # the record holds the reflection window
            tr = gc.peak(t, np.array(c["E1"]), ra, rb)[1]
            vof = name.startswith("vof")
            kw = dict(lw=1.8, color="k" if level == "2.5mm" else "0.45") if vof else \
                dict(lw=0.9, alpha=0.75, color="tab:blue" if level == "2.5mm" else "tab:orange")
            if name.endswith("two_stage"):  # the mesh moving only until the paddle stops
                kw.update(ls="--", color="tab:red", lw=1.2)
            who = ("interFoam" + (" (static from 1.4 s)" if name.endswith("two_stage") else "")) if vof \
                else "cpm " + name.split("_")[-1]
            lab = f"{who} {level}: K_T {100 * res[0][1]:.1f} %" + \
                (f", K_R {100 * res[0][2]:.1f} %" if kr_ok else "")
            a1.plot(t, c["E1"], label=lab, **kw)
            a3.plot(t, c["E3"], label=lab, **kw)
            rows.append([flume, level, name, g["crests"]["E1"]["crest_height"], res[0][1] * g["crests"]["E1"]["crest_height"]]
                        + [r[1] for r in res] + ([r[2] for r in res] + [tr] if kr_ok else [float("nan")] * 4)
                        + ([shp[1][2], shp[1][3], shp[2]] if shp else [float("nan")] * 3))
    a3.axhline(0.07 * 0.926, color="tab:red", lw=0.8, ls=":")
    a3.text(0.32, 0.07 * 0.926 + 0.001, "0.926 x 0.07 m (the paper's K_T)", color="tab:red", fontsize=8)
    a1.set_title(f"{flume} flume, E1: the incident crest at 0, the reflected one near +1.1 s", fontsize=9)
    a3.set_title(f"{flume} flume, E3: the transmitted crest", fontsize=9)
    a1.set_xlim(-0.5, 1.7)
    a3.set_xlim(0.3, 1.5)
    for ax in (a1, a3):
        ax.set_xlabel("time from the E1 crest [s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
for row in axes:
    row[0].set_ylabel("eta [m]")
fig.tight_layout()
fig.savefig(os.path.join(here, "vof_flumes.png"), dpi=120)
head = ["flume", "L0", "run", "E1_crest", "E3_crest"] + [f"K_T_W{w:g}" for w in WINDOWS] + \
    [f"K_R_W{w:g}" for w in WINDOWS] + ["reflected_after_E1", "E3_front", "E3_rear", "energy_K_T"]
with open(os.path.join(here, "compare.csv"), "w") as f:
    f.write(",".join(head) + "\n")
    for r in rows:
        f.write(",".join(r[:3] + [f"{v:.5g}" for v in r[3:]]) + "\n")
for r in rows:
    print(f"{r[0]:4s} {r[1]:>5s} {r[2]:22s} E1 {r[3]:.5f} E3 {r[4]:.5f}  K_T {100 * r[5]:6.2f} / {100 * r[6]:6.2f} / {100 * r[7]:6.2f} %"
          f"  K_R {100 * r[8]:5.2f} / {100 * r[10]:5.2f} % at +{r[11]:.3f} s  front {r[12]:.3f} rear {r[13]:.3f} energy K_T {100 * r[14]:.1f} %")
