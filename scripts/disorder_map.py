#!/usr/bin/env python3
"""Where the water is disordered: the particle number density of a checkpoint, by x band.

    scripts/disorder_map.py RUN/checkpoints/checkpoint_N.h5 [--band 0.5] [--config RUN/used_config.yaml]

For each fluid particle of the checkpoint it computes n_i = sum_j (r_e / r_ij - 1) over the fluid
and fixed particles within r_e (the kernel of cpm's `volume_error`, include/cpm/operators/
particle_ops.hpp) and compares it with n0 of the square lattice at the run's L0 and r_e. It keeps
the particles that see a full neighbourhood: not free surface, no free-surface particle within
r_e, more than r_e above the bed (y = 0) and more than r_e inside the fluid's x extent (the
mirror particles of the walls are not in the checkpoint). It prints, per x band, the number of
such particles, the mean |n - n0| / n0 (what diagnostics.csv's `volume_error` averages over all
interior particles, mirrors included) and the mean signed (n - n0) / n0 (positive: particles
closer than the lattice, as in a disordered arrangement where close pairs dominate the kernel).
"""
import argparse
import os
import sys

import h5py
import numpy as np
import yaml
from scipy.spatial import cKDTree


def lattice_n0(L0, re):
    k = int(np.ceil(re / L0)) + 1
    g = np.array([[i * L0, j * L0] for i in range(-k, k + 1) for j in range(-k, k + 1)])
    d = np.hypot(g[:, 0], g[:, 1])
    d = d[(d > 0) & (d < re)]
    return float(np.sum(re / d - 1))


def disorder(pos, kind, surf, L0, re, band):
    """(n0, mean |dev| over all kept particles, kept count, rows): rows are
    (x_lo, x_hi, count, mean |n - n0| / n0, mean (n - n0) / n0) per x band."""
    fluid = kind == 0
    surf = surf.astype(bool)
    tree = cKDTree(pos)
    pairs = tree.query_pairs(re, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    w = re / np.hypot(*(pos[i] - pos[j]).T) - 1
    n = np.bincount(i, w, len(pos)) + np.bincount(j, w, len(pos))
    near_surf = np.zeros(len(pos), bool)
    near_surf[j[surf[i] & fluid[i]]] = True
    near_surf[i[surf[j] & fluid[j]]] = True
    x, y = pos[:, 0], pos[:, 1]
    xlo, xhi = x[fluid].min(), x[fluid].max()
    keep = fluid & ~surf & ~near_surf & (y > re) & (x > xlo + re) & (x < xhi - re)
    n0 = lattice_n0(L0, re)
    dev = (n - n0) / n0
    rows = []
    for lo in np.arange(np.floor(xlo / band) * band, xhi, band):
        s = keep & (x >= lo) & (x < lo + band)
        if s.sum():
            rows.append((lo, lo + band, int(s.sum()), float(np.abs(dev[s]).mean()), float(dev[s].mean())))
    return n0, float(np.abs(dev[keep]).mean()), int(keep.sum()), rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("checkpoint")
    ap.add_argument("--config", default=None, help="used_config.yaml of the run (default: beside checkpoints/)")
    ap.add_argument("--band", type=float, default=0.5, help="width of the x bands [m]")
    a = ap.parse_args()
    cfg_path = a.config or os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(a.checkpoint))),
                                        "used_config.yaml")
    if not os.path.exists(cfg_path):
        sys.exit(f"disorder_map.py: no {cfg_path}: give --config RUN/used_config.yaml")
    cfg = yaml.safe_load(open(cfg_path))
    L0 = float(cfg["particles"]["spacing"])
    re = float(cfg.get("cpm", {}).get("influence_radius", 2.1)) * L0
    with h5py.File(a.checkpoint, "r") as f:
        pos = f["particles_position"][:]
        kind = f["particles_kind"][:]
        surf = f["particles_free_surface"][:]
    n0, mean_dev, kept, rows = disorder(pos, kind, surf, L0, re, a.band)
    print(f"{a.checkpoint}: L0 = {L0} m, r_e = {re:.5g} m, n0 = {n0:.4f}; {kept} of {(kind == 0).sum()} fluid "
          f"particles see a full neighbourhood; mean |n - n0| / n0 = {mean_dev:.4f}")
    print(f"{'x from':>8} {'x to':>8} {'particles':>10} {'mean |dev|':>11} {'mean dev':>9}")
    for lo, hi, cnt, ad, sd in rows:
        print(f"{lo:8.2f} {hi:8.2f} {cnt:10d} {ad:11.4f} {sd:+9.4f}")


if __name__ == "__main__":
    main()
