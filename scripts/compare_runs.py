#!/usr/bin/env python3
"""Where two runs of one input differ: their checkpoints at the same step, particle by particle.

    scripts/compare_runs.py RUN1 RUN2 [--exact]

For every checkpoint file name (checkpoints/checkpoint_<STEP>.h5) found in both run folders,
the particles are matched by global id and the largest difference over all particles of the
position [m], velocity [m/s] and pressure [Pa] is printed, with the number of particles whose
position differs by more than 1e-9, 1e-6 and 1e-4 m, the x range of the most displaced ones and
how many free-surface flags differ. Then both summaries' K_T, K_R, steps and wall time, where
present. Two rank counts with the distributed pressure solve part by round-off; with
`cpm.ppe_gather: true` every line must read 0 (docs/running.md).

--exact: exit 1 unless every compared checkpoint is the same to the last bit (and at least one
was compared).
"""
import argparse
import glob
import json
import os
import sys

import h5py
import numpy as np

FIELDS = ("position", "velocity", "pressure")


def load(path):
    with h5py.File(path, "r") as f:
        gid = f["particles_global_id"][...]
        order = np.argsort(gid)
        out = {"global_id": gid[order], "time": float(np.atleast_1d(f.attrs["time"])[0])}
        for n in FIELDS + ("free_surface",):
            out[n] = f["particles_" + n][...][order]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run1")
    ap.add_argument("run2")
    ap.add_argument("--exact", action="store_true")
    a = ap.parse_args()
    names = [sorted(os.path.basename(p) for p in glob.glob(os.path.join(r, "checkpoints", "checkpoint_*.h5")))
             for r in (a.run1, a.run2)]
    common = sorted(set(names[0]) & set(names[1]))
    if not common:
        print(f"no checkpoint of the same step in {a.run1} and {a.run2}")
        return 1 if a.exact else 0
    identical = True
    for name in common:
        A = load(os.path.join(a.run1, "checkpoints", name))
        B = load(os.path.join(a.run2, "checkpoints", name))
        if len(A["global_id"]) != len(B["global_id"]) or (A["global_id"] != B["global_id"]).any():
            print(f"{name}: the particle sets differ ({len(A['global_id'])} / {len(B['global_id'])})")
            identical = False
            continue
        d = {n: np.abs(A[n] - B[n]).reshape(len(A["global_id"]), -1).max(axis=1) for n in FIELDS}
        line = f"{name} t = {A['time']:.6f} / {B['time']:.6f} s: max |dx| {d['position'].max():.3e} m, " \
               f"|du| {d['velocity'].max():.3e} m/s, |dp| {d['pressure'].max():.3e} Pa"
        counts = [int((d["position"] > thr).sum()) for thr in (1e-9, 1e-6, 1e-4)]
        line += f"; particles off by > 1e-9 / 1e-6 / 1e-4 m: {counts[0]} / {counts[1]} / {counts[2]}"
        if counts[0]:
            sel = d["position"] >= 0.1 * d["position"].max()
            xs = A["position"].reshape(len(A["global_id"]), -1)[sel, 0]
            line += f" (the most displaced at x = {xs.min():.3f} ... {xs.max():.3f} m)"
        line += f"; surface flags differ: {int((A['free_surface'] != B['free_surface']).sum())}"
        print(line)
        if A["time"] != B["time"] or any(d[n].max() != 0 for n in FIELDS):
            identical = False
    for r in (a.run1, a.run2):
        p = os.path.join(r, "summary.json")
        if not os.path.exists(p):
            continue
        s = json.load(open(p))
        g = s.get("results", {}).get("gauges", {})
        kt, kr = g.get("K_T"), g.get("K_R")
        print(f"{r}: {s.get('status')} at t = {s.get('time')} s, {s.get('steps')} steps, {s.get('ranks')} rank(s), "
              f"{s.get('wall_seconds', 0):.0f} s"
              + (f", K_T {kt:.6f}, K_R {kr:.6f}" if isinstance(kt, float) and isinstance(kr, float) else ""))
    print("identical" if identical else "different")
    return 0 if identical or not a.exact else 1


if __name__ == "__main__":
    sys.exit(main())
