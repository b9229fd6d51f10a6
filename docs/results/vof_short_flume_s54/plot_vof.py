#!/usr/bin/python3
"""The short flume (input/ladder/breakwater_short.yaml) in cpm and in OpenFOAM's interFoam
(scripts/reference/openfoam_flume.py): eta at E1 and E3 against the time from the E1 crest,
at 5 and 2.5 mm, and compare.csv (crests, K_T, averaged K_T, crest shape; scripts/gauge_crests.py's
measures; the record ends 0.83 s after the E1 crest, before E3 falls to half its crest, so
the rear and the energy of the transmitted crest are not measured). Reads the run folders beside this file; writes vof_e3.png and compare.csv there.
  docs/results/vof_short_flume_s54/plot_vof.py"""
import glob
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
from gauge_crests import crest_shape, moving_average, peak  # noqa: E402

rows = []
fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), sharey=True)
for ax, level in zip(axes, ("5mm", "2.5mm")):
    for run in sorted(glob.glob(os.path.join(here, f"*_{level}*"))):
        name = os.path.basename(run)
        g = json.load(open(os.path.join(run, "summary.json")))["results"]["gauges"]
        c = read_csv(os.path.join(run, "gauges.csv"))
        t = np.array(c["time"]) - g["time_origin"]
        e1, e3 = np.array(c["E1"]), np.array(c["E3"])
        hi, ht = g["crests"]["E1"]["crest_height"], g["K_T"] * g["crests"]["E1"]["crest_height"]
        kw = dict(lw=1.8, color="k") if name.startswith("vof_laminar") else \
            (dict(lw=1.2, color="tab:green", ls="--") if name.startswith("vof_sst") else dict(lw=0.9, color="tab:blue", alpha=0.7))
        label = name.replace(f"_{level}", "").replace("_", " ")
        ax.plot(t, e1, **kw)
        ax.plot(t, e3, label=f"{label}: K_T {100 * g['K_T']:.1f} %", **kw)
        kts = []
        for w in (0.05, 0.1):
            a1, a3 = moving_average(t, e1, w), moving_average(t, e3, w)
            kts.append(peak(t, a3, 0.0, t[-1])[0] / peak(t, a1, -0.5, 0.5)[0])
        si = crest_shape(t, e1, -0.5, 0.5, 0.14)
        st = crest_shape(t, e3, 0.0, t[-1], 0.14)
        rows.append([level, name, hi, g["crests"]["E1"]["crest_time"], ht, g["crests"]["E3"]["crest_time"] - g["time_origin"], g["K_T"], kts[0], kts[1], st[2]])
    ax.axhline(0.07 * 0.926, color="tab:red", lw=0.8, ls=":")
    ax.text(0.15, 0.07 * 0.926 - 0.003, "0.926 x 0.07 m (the paper's K_T)", color="tab:red", fontsize=8)
    ax.set_title(f"short flume, L0 = {level}: E1 (left) and E3 (right)")
    ax.set_xlabel("time from the E1 crest [s]")
    ax.set_xlim(-0.5, 1.1)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="center left")
axes[0].set_ylabel("eta [m]")
fig.tight_layout()
fig.savefig(os.path.join(here, "vof_e3.png"), dpi=120)
with open(os.path.join(here, "compare.csv"), "w") as f:
    f.write("L0,run,E1_crest,E1_time,E3_crest,E3_after_E1,K_T,K_T_W0.05,K_T_W0.1,E3_front\n")
    for r in rows:
        f.write(",".join([r[0], r[1]] + [f"{v:.5g}" for v in r[2:]]) + "\n")
for r in rows:
    print(f"{r[0]:>6s} {r[1]:22s} E1 {r[2]:.5f} m at {r[3]:.4f} s, E3 {r[4]:.5f} m at +{r[5]:.3f} s, K_T {100*r[6]:6.2f} %, W 0.05 / 0.1 s {100*r[7]:6.2f} / {100*r[8]:6.2f} %, E3 front {r[9]:.3f}")
