#!/usr/bin/python3
"""K_T against the mixing length (vorticity rate) on the short flume, 5 and 2.5 mm (session 53).
Usage: plot_screen.py screen.csv OUT.png"""
import csv, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1])))
fig, ax = plt.subplots(figsize=(6, 4))
for L0, c in ((0.005, "C0"), (0.0025, "C3")):
    sel = [r for r in rows if abs(float(r["L0"]) - L0) < 1e-9]
    ls = sorted({float(r["mixing_length"]) for r in sel})
    for r in sel:
        ax.plot(float(r["mixing_length"]), 100 * float(r["K_T"]), "o", color=c, alpha=0.35, ms=4)
    m = [np.mean([100 * float(r["K_T"]) for r in sel if float(r["mixing_length"]) == l]) for l in ls]
    ax.plot(ls, m, "-", color=c, label=f"L0 = {L0*1000:g} mm (mean over seeds)")
ax.axhspan(89.8, 95.4, color="0.85", label="issue 3 band (92.6 % ± 3 %)")
ax.axhline(92.6, color="k", lw=0.8, ls="--", label="Ren et al. 2019")
ax.set_xlabel("mixing length l [m] (rate: vorticity)")
ax.set_ylabel("K_T at E3 [%]")
ax.set_title("short flume (Grimshaw start; not the paper's flume), K_T against l", fontsize=10)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
