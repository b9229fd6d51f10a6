#!/usr/bin/python3
"""eta(t) at the gauges of a case made by openfoam_short_flume.py, written as a cpm run folder
(gauges.csv, summary.json's results.gauges, used_config.yaml), so that scripts/gauge_crests.py
and the plots read it as they read a cpm run (docs/validation.md, Wave flume, session 54):

  scripts/reference/openfoam_gauges.py CASE RUN_DIR

eta at a gauge is the water column under it less the still-water depth: the sum of alpha over the
line's samples times their spacing, plus the height of the line's lowest wet point (the bed, or
the block's top at E2), minus h = 0.14 m. On a single-valued surface this is cpm's eta (the top
of the water); under an overturning jet it leaves out the air below the jet. Crests as cpm's
gauges part: the largest sample refined by a parabola through it and its neighbours; the
incident crest is E1's over the record, the transmitted one E3's after it; K_T = E3 / E1 (no K_R:
the record, like the cpm input's, ends before the reflection window)."""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from error_ladder import extrema  # noqa: E402

H_STILL = 0.14
GAUGES = {"E1": -0.657, "E2": 0.010, "E3": 0.357}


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
    A = series(case)
    t = A[:, 0]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "gauges.csv"), "w") as f:
        f.write(f"# free-surface elevation eta [m] above the still-water level {H_STILL:.6f} m (interFoam case {case})\n")
        f.write("time," + ",".join(GAUGES) + "\n")
        for r in A:
            f.write(f"{r[0]:.9f}," + ",".join(f"{v:.6e}" for v in r[1:]) + "\n")
    h1, t1 = crest(t, A[:, 1], -1.0)
    c = {"E1": (h1, t1), "E2": crest(t, A[:, 2], t1), "E3": crest(t, A[:, 3], t1)}
    res = {"crests": {n: {"crest_height": v[0], "crest_time": v[1], "x": GAUGES[n]} for n, v in c.items()},
           "incident": "E1", "transmitted": "E3", "time_origin": t1, "H_incident": h1,
           "H_transmitted": c["E3"][0], "K_T": c["E3"][0] / h1, "K_R": None, "H_reflected": None}
    res["transmission_incomplete"] = bool(not np.isfinite(res["K_T"]) or c["E3"][1] > t[-1] - 0.01)
    for n in res["crests"]:  # JSON has no NaN
        res["crests"][n] = {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in res["crests"][n].items()}
    if not np.isfinite(res["K_T"]):
        res["K_T"] = None
    json.dump({"status": "completed", "solver": "interFoam", "case": case, "results": {"gauges": res}},
              open(os.path.join(out, "summary.json"), "w"), indent=1)
    with open(os.path.join(out, "used_config.yaml"), "w") as f:
        f.write(f"parts:\n  gauges:\n    still_water_level: {H_STILL}\n"
                "    transmission: {incident: E1, transmitted: E3, reflection_window: [0.6, 1.6]}\n")
    if res["transmission_incomplete"]:
        print(f"{case}: the record (to {t[-1]:.3f} s) ends before the transmitted crest has passed E3: no K_T")
        return
    print(f"{case}: E1 {h1:.5f} m at {t1:.4f} s, E3 {c['E3'][0]:.5f} m at +{c['E3'][1] - t1:.3f} s: "
          f"K_T = {100 * res['K_T']:.2f} % (record to {t[-1]:.3f} s)")


if __name__ == "__main__":
    main()
