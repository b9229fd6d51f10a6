#!/usr/bin/python3
"""eta(t) at the gauges of a case made by openfoam_flume.py, written as a cpm run folder
(gauges.csv, summary.json's results.gauges, used_config.yaml), so that scripts/gauge_crests.py
and the plots read it as they read a cpm run (docs/validation.md, Wave flume, sessions 54-55):

  scripts/reference/openfoam_gauges.py CASE RUN_DIR

eta at a gauge is the water column under it less the still-water depth: the sum of alpha over the
line's samples times their spacing, plus the height of the line's lowest wet point (the bed, or
the block's top at E2), minus h = 0.14 m (the depth, gauges and reflection window of the case's
flume.json where openfoam_flume.py wrote one: `--flume gentle`, `--gauges`). On a single-valued surface this is cpm's eta (the top
of the water); under an overturning jet it leaves out the air below the jet. Crests as cpm's
gauges part (src/scene/gauges.cpp): the largest sample refined by a parabola through it and its
neighbours; the incident crest is E1's over the record, the transmitted one E3's after it,
K_T = E3 / E1 (null where the record ends before the transmitted crest has passed E3); the
reflected crest is E1's largest value 0.6 to 1.6 s after its incident crest, K_R = reflected /
incident, given only where the record reaches the window's end (the long and full flumes; the
short flume's record ends before it) and the largest value is not on the window's edge."""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from error_ladder import extrema  # noqa: E402

H_STILL = 0.14
GAUGES = {"E1": -0.657, "E2": 0.010, "E3": 0.357}
REFLECTION_WINDOW = (0.6, 1.6)  # [s] after the E1 crest, as the cpm inputs


def read_flume(case):
    """The still-water depth, gauges and reflection window of a case that openfoam_flume.py wrote
    with its flume.json (session 58, --flume gentle); the paper's for the older cases without."""
    global H_STILL, GAUGES, REFLECTION_WINDOW
    path = os.path.join(case, "flume.json")
    if os.path.exists(path):
        f = json.load(open(path))
        H_STILL, GAUGES, REFLECTION_WINDOW = f["h"], f["gauges"], tuple(f["reflection_window"])


def series(case):
    root = os.path.join(case, "postProcessing", "gauges")
    if not os.path.isdir(root):
        sys.exit(f"openfoam_gauges.py: {root} not found (has interFoam run?)")
    times = sorted(os.listdir(root), key=float)
    rows = []
    for t in times:
        row = [float(t)]
        for name in GAUGES:
            d = np.loadtxt(os.path.join(root, t, f"{name}_alpha.water.xy"))
            dy = d[1, 0] - d[0, 0]
            row.append(d[0, 0] - dy / 2 + np.sum(d[:, 1]) * dy - H_STILL)
        rows.append(row)
    return np.array(rows)



def largest(t, e, lo, hi):
    """The largest sample in [lo, hi], refined by the parabola through it and its neighbours (as
    cpm's gauges part), and whether it lies on the window's edge (within 1.5 samples)."""
    m = np.flatnonzero((t >= lo) & (t <= hi))
    if not len(m):
        return float("nan"), float("nan"), True
    i = int(m[np.argmax(e[m])])
    y, x = float(e[i]), float(t[i])
    j = max(i - 1, 0)  # a local maximum there: the vertex of the parabola (extrema)
    top = [(u, v) for u, v in extrema(t[j:i + 2], e[j:i + 2]) if v >= e[i]]
    if top:
        x, y = float(top[0][0]), float(top[0][1])
    tol = 1.5 * (t[1] - t[0])
    return y, x, bool(x - lo < tol or hi - x < tol)


def crest(t, e, after):
    """The highest local maximum after `after` (parabola vertex), or the largest sample."""
    peaks = [(y, x) for x, y in extrema(t, e) if x > after and y > 0]
    if peaks:
        y, x = max(peaks)
        return float(y), float(x)
    m = t > after
    if not m.any():
        return float("nan"), float("nan")  # the record ends before it
    i = int(np.flatnonzero(m)[np.argmax(e[m])])
    return float(e[i]), float(t[i])


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    case, out = sys.argv[1], sys.argv[2]
    read_flume(case)
    A = series(case)
    t = A[:, 0]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "gauges.csv"), "w") as f:
        f.write(f"# free-surface elevation eta [m] above the still-water level {H_STILL:.6f} m (interFoam case {case})\n")
        f.write("time," + ",".join(GAUGES) + "\n")
        for r in A:
            f.write(f"{r[0]:.9f}," + ",".join(f"{v:.6e}" for v in r[1:]) + "\n")
    h1, t1 = crest(t, A[:, 1], -1.0)
    c = {"E1": (h1, t1)}
    for k, name in enumerate(GAUGES):
        if name != "E1":
            c[name] = crest(t, A[:, 1 + k], t1)
    res = {"crests": {n: {"crest_height": v[0], "crest_time": v[1], "x": GAUGES[n]} for n, v in c.items()},
           "incident": "E1", "transmitted": "E3", "time_origin": t1, "H_incident": h1,
           "H_transmitted": c["E3"][0], "K_T": c["E3"][0] / h1, "K_R": None, "H_reflected": None}
    lo, hi = t1 + REFLECTION_WINDOW[0], t1 + REFLECTION_WINDOW[1]
    hr, tr, edge = largest(t, A[:, 1], lo, hi)
    res["reflection_window_beyond_record"] = bool(hi > t[-1] + 1.5 * (t[1] - t[0]))
    res["reflected_crest_at_window_edge"] = edge
    if not res["reflection_window_beyond_record"] and not edge:
        res.update(K_R=hr / h1, H_reflected=hr, reflected_crest_time=tr - t1)
    res["transmission_incomplete"] = bool(not np.isfinite(res["K_T"]) or c["E3"][1] > t[-1] - 0.01)
    for n in res["crests"]:  # JSON has no NaN
        res["crests"][n] = {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in res["crests"][n].items()}
    if res["transmission_incomplete"]:  # a ratio of two ramps is no K_T (cpm flags it; here it is left out)
        res["K_T"] = None
    json.dump({"status": "completed", "solver": "interFoam", "case": case, "results": {"gauges": res}},
              open(os.path.join(out, "summary.json"), "w"), indent=1)
    with open(os.path.join(out, "used_config.yaml"), "w") as f:
        f.write(f"parts:\n  gauges:\n    still_water_level: {H_STILL}\n"
                f"    transmission: {{incident: E1, transmitted: E3, reflection_window: [{REFLECTION_WINDOW[0]}, {REFLECTION_WINDOW[1]}]}}\n")
    if res["transmission_incomplete"]:
        print(f"{case}: the record (to {t[-1]:.3f} s) ends before the transmitted crest has passed E3: no K_T")
        return
    kr = (f", reflected {hr:.5f} m at +{tr - t1:.3f} s: K_R = {100 * res['K_R']:.2f} %" if res["K_R"] is not None
          else f", no K_R (the record ends at {t[-1]:.3f} s, before the window's end {hi:.3f} s)"
          if res["reflection_window_beyond_record"] else ", no K_R (the largest value in the window is on its edge)")
    print(f"{case}: E1 {h1:.5f} m at {t1:.4f} s, E3 {c['E3'][0]:.5f} m at +{c['E3'][1] - t1:.3f} s: "
          f"K_T = {100 * res['K_T']:.2f} %{kr} (record to {t[-1]:.3f} s)")


if __name__ == "__main__":
    main()
