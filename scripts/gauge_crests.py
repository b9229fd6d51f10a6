#!/usr/bin/python3
"""How narrow is each gauge's crest? K_T and K_R of a flume run again after a centred moving
average of the gauge series over a few windows, next to what the same average does to a clean
solitary wave as wide as the incident one (docs/validation.md, session 8):

  scripts/gauge_crests.py RUN_DIR [RUN_DIR ...] [--windows 0.02 0.05 0.1] [--ensemble] [--part]

For each run: the incident crest (incident gauge of summary.json's `results.gauges`), its width
(the time eta stays above half the crest, which for eta = H sech^2(w t) is 1.763 / w), and for
each window W [s]: K_T (largest averaged eta at the transmitted gauge after the time origin) and
K_R (largest averaged eta at the incident gauge inside the reflection window), both over the
averaged incident crest, and `clean`, the factor by which the average lowers a sech^2 crest of
the incident width (and so the incident crest itself). A transmitted crest as wide as the
incident one keeps its K_T at every W; a K_T that falls with W is a spike narrower than the
wave, and K_T at a W of a few spike widths is that of the broad crest under it (plus the spike's
area over W). Reads gauges.csv, summary.json and used_config.yaml's window; needs numpy.

--ensemble: the runs are members of one ensemble (the same input at other rank counts, or with
the lattice perturbed by round-off, `particles.perturbation: 1.0e-6` and other seeds): after the
runs, per window, the mean, the sample standard deviation and the range of K_T and K_R over
them. Where a breaking flow amplifies round-off, two single runs differ by that spread, and a
difference between two inputs smaller than it is not resolved (docs/validation.md, session 15).

--shape: is each crest a solitary wave? For the incident and the transmitted crest: the time
eta takes to rise from half the crest to the crest (front) and to fall back to half (rear), each
over that of a solitary wave of the same height, H sech^2(k (x - c t)) with k = sqrt(3 H / 4 h^3)
and c = sqrt(g (h + H)) (h: parts.gauges.still_water_level), and the energy the crest carries
past the gauge, rho g c * integral of eta^2 dt from the zero crossing before the crest to the one
after it, at most 0.5 s either side (so that E1's incident crest leaves out the reflected one). The
energy ratio to the power 2/3 is the K_T of a solitary wave with the transmitted crest's energy:
a transmitted crest that reads higher than that is a transient narrower than a solitary wave of
its height, not one that will travel on (docs/validation.md, Wave flume, session 51).

--part: where the runs part. Each run after the first is compared with the first, gauge by
gauge (its series interpolated linearly onto the first run's times, over the time both records
cover): the first time |eta - eta_first| exceeds each of 1e-4, 5e-4 and 1e-3 m (--part-thresholds),
or `never`, and the largest difference with its time (docs/validation.md, Wave flume, session 21).
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cpmio import read_csv  # noqa: E402


def moving_average(t, y, w):
    if w <= 0:
        return y.copy()
    ok = np.isfinite(y)
    c = np.concatenate([[0.0], np.cumsum(np.where(ok, y, 0.0))])
    n = np.concatenate([[0], np.cumsum(ok)])
    lo = np.searchsorted(t, t - w / 2, side="left")
    hi = np.searchsorted(t, t + w / 2, side="right")
    cnt = n[hi] - n[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(cnt > 0, (c[hi] - c[lo]) / np.maximum(cnt, 1), np.nan)


def peak(t, y, lo, hi):
    m = (t >= lo) & (t <= hi) & np.isfinite(y)
    if not m.any():
        return float("nan"), float("nan")
    i = np.flatnonzero(m)[np.argmax(y[m])]
    return float(y[i]), float(t[i])


def reflection_window(run):
    """parts.gauges.transmission.reflection_window of the run's used_config.yaml (default [0.6, 1.6])."""
    path = os.path.join(run, "used_config.yaml")
    if os.path.exists(path):
        for line in open(path):
            if "reflection_window" in line:
                inside = line.split("reflection_window")[1].split("[")[1].split("]")[0]
                a, b = (float(v) for v in inside.split(","))
                return a, b
    return 0.6, 1.6


def transmission_gauges(run, crests):
    """parts.gauges.transmission's incident and transmitted gauges from used_config.yaml (flow or
    block style); without it the seaward-most and onshore-most gauges."""
    path = os.path.join(run, "used_config.yaml")
    if os.path.exists(path):
        text = open(path).read()
        k = text.find("transmission")
        if k >= 0:
            part = text[k:k + 400]
            mi, mt = re.search(r"incident:\s*([\w.-]+)", part), re.search(r"transmitted:\s*([\w.-]+)", part)
            if mi and mt and mi.group(1) in crests and mt.group(1) in crests:
                return mi.group(1), mt.group(1)
    return min(crests, key=lambda n: crests[n]["x"]), max(crests, key=lambda n: crests[n]["x"])


def load(run):
    """summary.json's gauge results, gauges.csv's columns, the incident and transmitted gauges and
    the time from the origin (the incident crest) of a flume run."""
    g = json.load(open(os.path.join(run, "summary.json")))["results"]["gauges"]
    if "K_T" not in g:
        sys.exit(f"gauge_crests.py: {run}/summary.json has no K_T (a run with parts.gauges.transmission)")
    cols = read_csv(os.path.join(run, "gauges.csv"))
    inc, tra = transmission_gauges(run, g["crests"])
    return g, cols, inc, tra, np.array(cols["time"]) - g["time_origin"]


def analyse(run, windows):
    g, cols, inc, tra, t = load(run)
    ei, et = np.array(cols[inc]), np.array(cols[tra])
    Hi, _ = peak(t, ei, -0.5, 0.5)
    above = np.flatnonzero((np.abs(t) < 1.0) & (ei > Hi / 2))
    width = float(t[above[-1]] - t[above[0]]) if len(above) > 1 else float("nan")
    wr = 1.763 / width  # eta = H sech^2(wr t) has this half-height duration
    ra, rb = reflection_window(run)
    print(f"{run}: incident {inc} crest {Hi:.4f} m, half-height duration {width:.3f} s; "
          f"transmitted {tra}; reflection window [{ra}, {rb}] s")
    print(f"  {'window [s]':>10s} {'K_T':>8s} {'K_R':>8s} {'clean':>7s}  transmitted crest at")
    out = []
    for w in windows:
        ai = moving_average(t, ei, w)
        at = moving_average(t, et, w)
        hi, _ = peak(t, ai, -0.5, 0.5)
        ht, tt = peak(t, at, 0.0, t[-1])
        hr, _ = peak(t, ai, ra, rb)
        tau = np.linspace(-w / 2, w / 2, 201) if w > 0 else np.zeros(1)
        clean = float(np.mean(1.0 / np.cosh(wr * tau) ** 2))
        print(f"  {w:10.3f} {100 * ht / hi:7.1f}% {100 * hr / hi:7.1f}% {clean:7.4f}  {tt:.3f} s")
        out.append((w, ht / hi, hr / hi, clean))
    return out


def still_water_level(run):
    """parts.gauges.still_water_level of the run's used_config.yaml, or None."""
    path = os.path.join(run, "used_config.yaml")
    if os.path.exists(path):
        m = re.search(r"still_water_level:\s*([0-9.eE+-]+)", open(path).read())
        if m:
            return float(m.group(1))
    return None


def crest_shape(t, e, lo, hi, h, g=9.81, rho=1000.0, reach=0.5):
    """The crest of e in [lo, hi]: (height, time, front ratio, rear ratio, energy [J/m]). The ratios
    are the half-height rise and fall times over a solitary wave's of that height in depth h;
    the energy is rho g c * integral of e^2 dt between the zero crossings around the crest (at
    most `reach` s away)."""
    H, tc = peak(t, e, lo, hi)
    if not math.isfinite(H) or H <= 0:
        return None
    i = int(np.flatnonzero(t == tc)[0])

    def walk(step, level, limit):
        j = i
        while 0 <= j + step < len(e) and abs(t[j + step] - tc) <= limit and np.isfinite(e[j + step]) \
                and e[j + step] > level:
            j += step
        return j

    jf, jr = walk(-1, H / 2, 10.0), walk(+1, H / 2, 10.0)
    k, c = math.sqrt(3 * H / (4 * h ** 3)), math.sqrt(g * (h + H))
    half = math.acosh(math.sqrt(2.0)) / (k * c)  # H sech^2(k c t) = H / 2
    a, b = walk(-1, 0.0, reach), walk(+1, 0.0, reach)
    seg = np.where(np.isfinite(e[a:b + 1]), e[a:b + 1], 0.0)
    energy = rho * g * c * float(np.trapz(seg ** 2, t[a:b + 1]))
    return H, tc, (tc - t[jf]) / half, (t[jr] - tc) / half, energy


def shape(run):
    """Incident and transmitted crest_shape of a flume run, and the energy K_T
    ((E_transmitted / E_incident)^(2/3)); None without a still-water level or a positive crest."""
    h = still_water_level(run)
    if h is None:
        return None
    g, cols, inc, tra, t = load(run)
    si = crest_shape(t, np.array(cols[inc]), -0.5, 0.5, h)
    st = crest_shape(t, np.array(cols[tra]), 0.0, t[-1], h)
    if si is None or st is None:
        return None
    return si, st, (st[4] / si[4]) ** (2.0 / 3.0)


def parting(first, other, thresholds):
    """Per gauge common to both runs: (gauge, [first time |d| > thr or None per threshold],
    largest |d|, its time), d = other's eta interpolated onto first's times minus first's eta."""
    a = read_csv(os.path.join(first, "gauges.csv"))
    b = read_csv(os.path.join(other, "gauges.csv"))
    ta, tb = np.array(a["time"]), np.array(b["time"])
    m = (ta >= tb[0]) & (ta <= tb[-1])
    rows = []
    for g in (n for n in a if n != "time" and n in b):
        ya, yb = np.array(a[g]), np.array(b[g])
        ok = np.isfinite(yb)
        if ok.sum() < 2:
            continue
        d = np.abs(np.interp(ta[m], tb[ok], yb[ok]) - ya[m])
        d = np.where(np.isfinite(d), d, 0.0)
        t = ta[m]
        first_over = [float(t[np.argmax(d > thr)]) if (d > thr).any() else None for thr in thresholds]
        k = int(np.argmax(d))
        rows.append((g, first_over, float(d[k]), float(t[k])))
    return rows


def ensemble(results):
    """Per window: (window, n, mean K_T, std K_T, min, max, mean K_R, std K_R, min, max) over runs.
    results: one list of (w, K_T, K_R, clean) per run, all with the same windows."""
    def sd(a):
        return float(np.std(a, ddof=1)) if len(a) > 1 else float("nan")

    rows = []
    for k, w in enumerate(r[0] for r in results[0]):
        kt = np.array([r[k][1] for r in results])
        kr = np.array([r[k][2] for r in results])
        rows.append((w, len(kt), float(kt.mean()), sd(kt), float(kt.min()), float(kt.max()),
                     float(kr.mean()), sd(kr), float(kr.min()), float(kr.max())))
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", help="flume run folders (summary.json, gauges.csv)")
    p.add_argument("--windows", type=float, nargs="+", default=[0.0, 0.02, 0.05, 0.1],
                   help="moving-average windows [s] (0 = the series as written)")
    p.add_argument("--ensemble", action="store_true",
                   help="also print the mean, standard deviation and range of K_T and K_R over the runs")
    p.add_argument("--shape", action="store_true",
                   help="also print each crest's front and rear over a solitary wave's, and the energy K_T")
    p.add_argument("--part", action="store_true",
                   help="also print, per gauge, when each run parts from the first one")
    p.add_argument("--part-thresholds", type=float, nargs="+", default=[1e-4, 5e-4, 1e-3],
                   help="differences [m] for --part")
    a = p.parse_args()
    results = [analyse(r, a.windows) for r in a.runs]
    if a.shape:
        print("crest shapes: half-height rise (front) and fall (rear) times over a solitary wave's of the "
              "crest's height; energy rho g c int eta^2 dt; energy K_T = (E_t / E_i)^(2/3)")
        for r in a.runs:
            sh = shape(r)
            if sh is None:
                why = ("no parts.gauges.still_water_level in used_config.yaml" if still_water_level(r) is None
                       else "no positive incident or transmitted crest in gauges.csv")
                print(f"  {r}: {why}")
                continue
            si, st, ke = sh
            print(f"  {r}: incident {si[0]:.4f} m, front {si[2]:.3f}, rear {si[3]:.3f}, {si[4]:.2f} J/m; "
                  f"transmitted {st[0]:.4f} m at {st[1]:.3f} s, front {st[2]:.3f}, rear {st[3]:.3f}, "
                  f"{st[4]:.2f} J/m; K_T {100 * st[0] / si[0]:.1f} %, energy K_T {100 * ke:.1f} %")
    if a.part:
        if len(a.runs) < 2:
            sys.exit("gauge_crests.py: --part needs at least two runs")
        for other in a.runs[1:]:
            print(f"{other} against {a.runs[0]}: first time [s] the gauges differ by more than "
                  + ", ".join(f"{thr:g}" for thr in a.part_thresholds) + " m; largest difference")
            for g, over, dmax, tmax in parting(a.runs[0], other, a.part_thresholds):
                cells = "  ".join(f"{thr:g}: " + ("never" if t is None else f"{t:.3f}")
                                  for thr, t in zip(a.part_thresholds, over))
                print(f"  {g:>6s}  {cells}  largest {dmax:.2e} m at {tmax:.3f} s")
    if a.ensemble:
        print(f"ensemble of {len(results)} runs: mean, standard deviation (sample) and range, in %")
        print(f"  {'window [s]':>10s}  {'K_T mean':>8s} {'sd':>5s} {'range':>13s}   {'K_R mean':>8s} {'sd':>5s} {'range':>13s}")
        for w, n, mt, st, lt, ht, mr, sr, lr, hr in ensemble(results):
            print(f"  {w:10.3f}  {100 * mt:8.2f} {100 * st:5.2f} {100 * lt:6.2f}-{100 * ht:6.2f}   "
                  f"{100 * mr:8.2f} {100 * sr:5.2f} {100 * lr:6.2f}-{100 * hr:6.2f}")


if __name__ == "__main__":
    main()
