#!/usr/bin/env python3
"""Particle-scale roughness of the free surface, from a run's snapshots and gauges.

  scripts/surface_roughness.py RUN [RUN ...] [--bin 0.25] [--lo X] [--hi X] [--window 0.6 1.6]

For each snapshot_t*.csv of a run: the top of the water in every column one spacing L0 wide (the
highest free-surface fluid particle in it), minus its running mean over 11 columns (a high-pass:
of a sine 100 L0 long 2 % of the height is left, of one 28 L0 long 23 %, of a zig-zag one column
wide all of it), where all 11 columns hold water; printed is the RMS of that residue in bins of
--bin metres from --lo. A smooth surface reads near 0 (a lattice reads 0.00 mm); a zig-zag of particles
one spacing high reads about L0 / 2.

For gauges.csv: each gauge's series minus its 0.1 s running mean, RMS over the window from
crest + window[0] to crest + window[1] (the reflection window of the flume inputs is E1's crest
+ 0.6 ... 1.6 s), and the same over the mirror window before the crest (crest - window[1] to
crest - window[0]: the water ahead of the wave).

L0 is read from the run's used_config.yaml (particles.spacing). numpy and PyYAML."""
import argparse
import glob
import os

import numpy as np
import yaml


def spacing(run):
    with open(os.path.join(run, "used_config.yaml")) as f:
        return float(yaml.safe_load(f)["particles"]["spacing"])


def column_tops(x, y, lo, hi, L0):
    nb = int(round((hi - lo) / L0))
    top = np.full(nb, np.nan)
    c = np.floor((x - lo) / L0).astype(int)
    ok = (c >= 0) & (c < nb)
    for ci, yy in zip(c[ok], y[ok]):
        if not top[ci] >= yy:
            top[ci] = yy
    return top


def high_pass(top, width=11):
    """top minus its running mean over `width` columns, where all of them hold water (NaN
    elsewhere: a one-sided mean at the end of the water would read a slope as roughness)."""
    good = ~np.isnan(top)
    k = np.ones(width)
    n = np.convolve(good * 1.0, k, "same")
    mean = np.convolve(np.where(good, top, 0.0), k, "same") / np.maximum(n, 1)
    return np.where(good & (n == width), top - mean, np.nan)


def snapshot_roughness(path, L0, lo, hi, width):
    d = np.genfromtxt(path, delimiter=",", skip_header=2, ndmin=2)
    fl = d[(d[:, 7] == 0) & (d[:, 6] > 0)]  # fluid, on the free surface
    if len(fl) == 0:
        return None
    lo = fl[:, 0].min() if lo is None else lo
    hi = fl[:, 0].max() + L0 if hi is None else hi
    res = high_pass(column_tops(fl[:, 0], fl[:, 1], lo, hi, L0))
    xc = lo + (np.arange(len(res)) + 0.5) * L0
    edges = np.arange(lo, hi + 1e-9, width)
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (xc >= a) & (xc < b) & ~np.isnan(res)
        out.append(np.sqrt(np.mean(res[m] ** 2)) if m.sum() > 5 else np.nan)
    return edges[:-1], np.array(out)


def gauge_noise(run, window):
    path = os.path.join(run, "gauges.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        f.readline()
        names = f.readline().strip().split(",")[1:]
    d = np.genfromtxt(path, delimiter=",", skip_header=2, ndmin=2)
    t = d[:, 0]
    dt = np.median(np.diff(t)) if len(t) > 1 else 0
    rows = []
    for k, n in enumerate(names):
        e = d[:, k + 1]
        if dt <= 0 or np.all(np.isnan(e)):
            continue
        ic = np.nanargmax(e)
        w = max(1, int(round(0.1 / dt)))
        ok = ~np.isnan(e)
        ef = np.interp(t, t[ok], e[ok])  # a dry instant (NaN) takes its neighbours' value
        hp = ef - np.convolve(ef, np.ones(w) / w, "same")
        m = (t >= t[ic] + window[0]) & (t <= t[ic] + window[1])
        before = (t >= t[ic] - window[1]) & (t <= t[ic] - window[0]) & (t > t[0] + 0.1)
        rms = np.sqrt(np.mean(hp[m] ** 2)) if m.sum() > 2 * w else np.nan
        rms0 = np.sqrt(np.mean(hp[before] ** 2)) if before.sum() > 2 * w else np.nan
        end = min(t[-1], t[ic] + window[1])
        rows.append((n, e[ic], t[ic], rms, rms0, end))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--bin", type=float, default=0.25, help="bin width [m] (default 0.25)")
    ap.add_argument("--lo", type=float, default=None, help="left edge of the first bin [m] (default: the leftmost surface particle)")
    ap.add_argument("--hi", type=float, default=None, help="right edge [m]")
    ap.add_argument("--window", type=float, nargs=2, default=(0.6, 1.6), help="gauge window after its crest [s]")
    a = ap.parse_args()
    for run in a.runs:
        L0 = spacing(run)
        print(f"== {run} (L0 = {L0} m)")
        snaps = sorted(glob.glob(os.path.join(run, "snapshot_t*.csv")))
        for s in snaps:
            r = snapshot_roughness(s, L0, a.lo, a.hi, a.bin)
            if r is None:
                continue
            edges, rms = r
            if s == snaps[0]:
                print(f"surface roughness RMS [mm] in bins of {a.bin} m from x = {edges[0]:.3f} m")
            t = os.path.basename(s)[len("snapshot_t"):-len(".csv")]
            print(f"t = {t} s: " + " ".join(f"{1e3 * v:5.2f}" if v == v else "    -" for v in rms))
        for n, c, tc, rms, rms0, end in gauge_noise(run, a.window):
            print(f"gauge {n}: crest {1e3 * c:.1f} mm at t = {tc:.3f} s; high-passed RMS {1e3 * rms:.2f} mm in "
                  f"[{tc + a.window[0]:.2f}, {end:.2f}] s, {1e3 * rms0:.2f} mm in the same window before it")


if __name__ == "__main__":
    main()
