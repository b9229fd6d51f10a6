#!/usr/bin/python3
"""Particle-scale velocity noise of a run's field output: for each snapshot, the RMS over the
fluid particles in a box of |v_i - V_i|, V_i the value at x_i of the weighted linear
least-squares fit of the velocities of i's fluid neighbours within r_e (i itself left out, weight
1 - (r/r_e)^2; particles with fewer than six neighbours are skipped). A smooth flow gives almost
0 (a linear field exactly), what remains is the noise at the scale of the spacing
(docs/validation.md, Error against run time, session 58: 40-60 mm/s beside the gentle
breakwater's block at 10 mm, where interFoam's field is smooth).

  scripts/velocity_noise.py RUN_DIR [RUN_DIR ...] --spacing L0 [--box X0 X1 Y0 Y1] [--re 2.1]
      [--every N]

Needs `fields:` output with `velocity` and `kind` (docs/input.md). Prints one line per snapshot:
time [s], particles in the box, noise [mm/s]."""
import argparse
import os

import h5py
import numpy as np
from scipy.spatial import cKDTree


def noise(path, L0, box, re):
    with h5py.File(path, "r") as f:
        if "velocity" not in f or "kind" not in f:
            raise SystemExit(f"{path}: needs the fields 'velocity' and 'kind' (fields.names)")
        t = float(np.ravel(f.attrs["time"])[0])
        P, V, k = f["position"][:, :2], f["velocity"][:, :2], f["kind"][:]
    fl = k == 0
    P, V = P[fl], V[fl]
    tree = cKDTree(P)
    inside = (P[:, 0] > box[0]) & (P[:, 0] < box[1]) & (P[:, 1] > box[2]) & (P[:, 1] < box[3])
    r_e = re * L0
    res = []
    for i in np.flatnonzero(inside):
        nb = [j for j in tree.query_ball_point(P[i], r_e) if j != i]
        if len(nb) < 6:
            continue
        d = P[nb] - P[i]
        w = 1 - (np.hypot(d[:, 0], d[:, 1]) / r_e) ** 2
        A = np.c_[np.ones(len(nb)), d] * w[:, None]
        c, *_ = np.linalg.lstsq(A, V[nb] * w[:, None], rcond=None)
        res.append(np.sum((V[i] - c[0]) ** 2))
    return t, len(res), (float(np.sqrt(np.mean(res))) if res else float("nan"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="run folders with fields/fields_*.h5")
    ap.add_argument("--spacing", type=float, required=True, help="L0 [m]")
    ap.add_argument("--box", type=float, nargs=4, default=[-1e9, 1e9, -1e9, 1e9], metavar=("X0", "X1", "Y0", "Y1"),
                    help="the region [m] (default: everywhere)")
    ap.add_argument("--re", type=float, default=2.1, help="neighbour radius [L0] (cpm.influence_radius)")
    ap.add_argument("--every", type=int, default=1, help="every N-th snapshot")
    a = ap.parse_args()
    for run in a.runs:
        d = os.path.join(run, "fields")
        files = sorted(f for f in os.listdir(d) if f.startswith("fields_") and f.endswith(".h5"))
        print(f"# {run}: time [s], particles, velocity noise [mm/s]")
        for fn in files[::a.every]:
            t, n, v = noise(os.path.join(d, fn), a.spacing, a.box, a.re)
            print(f"{t:.4f} {n} {1000 * v:.2f}")


if __name__ == "__main__":
    main()
