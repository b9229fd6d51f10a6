"""scripts/gauge_crests.py on a synthetic flume run whose answer is known: incident crest
H sech^2(w t), a reflected crest 0.2 H 1.1 s later, and a transmitted crest 0.95 H sech^2 with a
spike of 0.10 H and 8 ms on top. The unaveraged K_T must see the spike (1.05), K_T at a 0.1 s
window the broad crest (0.95, plus the spike's area over the window: 0.007), and K_R stay 0.20 at
every window. Then three such runs whose reflected crest is 0.18, 0.20 and 0.22 H: the ensemble
summary must give K_R mean 0.20, sample standard deviation 0.02 and range 0.18-0.22, and K_T's
standard deviation 0. A fourth gauge E4 onshore of E3 must not be taken for the transmitted one
(used_config.yaml names E3). Last, --part: a run whose E3 differs from the first's by
1e-3 m (t - 2.5 s) after t = 2.5 s and whose E1 is the same must part at E3 at 2.6 / 3.0 / 3.5 s
for 1e-4 / 5e-4 / 1e-3 m and never at E1. And --shape (still-water level 0.14 m): the incident
crest, sech^2 at w = 6 /s where a solitary wave of 0.065 m in 0.14 m has k c = 5.977 /s, rises and
falls in 0.996 of that wave's time; the transmitted one (0.95 H sech^2, its half-height times set by
0.95 H while its crest is 1.05 H) in 0.927 of a solitary wave's of 1.05 H; the energy K_T
(0.95^2 of the incident's integral, plus the spike's, times c_t / c_i) is 0.943; a run without a
still-water level gets no shape."""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402  (puts scripts/ on the path)
import gauge_crests  # noqa: E402

H, w, t0 = 0.065, 6.0, 2.0


def s2(x):
    return 1.0 / math.cosh(x) ** 2


def write_run(d, kr_true, drift=0.0):
    with open(os.path.join(d, "gauges.csv"), "w") as f:
        f.write("# synthetic\ntime,E1,E2,E3,E4\n")
        for i in range(int(4.0 / 0.0025)):
            t = i * 0.0025
            r = t - t0
            e1 = H * s2(w * r) + kr_true * H * s2(w * (r - 1.1))
            e3 = 0.95 * H * s2(w * (r - 0.7)) + 0.10 * H * math.exp(-((r - 0.7) / 0.004) ** 2)
            e3 += drift * max(0.0, t - 2.5)
            e4 = 0.5 * H * s2(w * (r - 0.9))  # onshore of the transmitted gauge: not the one K_T is of
            f.write(f"{t:.6f},{e1:.7f},nan,{e3:.7f},{e4:.7f}\n")
    crests = {"E1": {"x": -0.657}, "E2": {"x": 0.01}, "E3": {"x": 0.357}, "E4": {"x": 0.6}}
    json.dump({"results": {"gauges": {"crests": crests, "time_origin": t0, "K_T": 1.05}}},
              open(os.path.join(d, "summary.json"), "w"))
    open(os.path.join(d, "used_config.yaml"), "w").write(
        "parts:\n  gauges:\n    still_water_level: 0.14\n    transmission: {incident: E1, transmitted: E3, reflection_window: [0.6, 1.6]}\n")


with tempfile.TemporaryDirectory() as d:
    write_run(d, 0.2)
    res = {wnd: (kt, kr, cl) for wnd, kt, kr, cl in gauge_crests.analyse(d, [0.0, 0.05, 0.1])}
    pair = gauge_crests.transmission_gauges(d, {"E1": {"x": -0.657}, "E3": {"x": 0.357}, "E4": {"x": 0.6}})
    members = []
    for k, krt in enumerate((0.18, 0.20, 0.22)):
        m = os.path.join(d, f"m{k}")
        os.makedirs(m)
        write_run(m, krt)
        members.append(gauge_crests.analyse(m, [0.0, 0.05]))
    ens = gauge_crests.ensemble(members)
    pd = os.path.join(d, "parted")
    os.makedirs(pd)
    write_run(pd, 0.2, drift=1e-3)
    sh = gauge_crests.shape(d)
    os.remove(os.path.join(pd, "used_config.yaml"))
    no_level = gauge_crests.shape(pd)
    part = {g: (over, dmax, tmax) for g, over, dmax, tmax in gauge_crests.parting(d, pd, [1e-4, 5e-4, 1e-3])}

check(pair == ("E1", "E3"), f"the gauges of K_T: {pair} (used_config.yaml's E1 and E3, not the onshore-most E4)")
kt0 = res[0.0][0]
check(abs(kt0 - 1.05) < 0.005, f"K_T unaveraged {kt0:.4f} (1.05: broad crest and spike)")
kt, kr, cl = res[0.1]
check(abs(kt - 0.957) < 0.004, f"K_T at W = 0.1 s: {kt:.4f} (0.957: the broad crest and what is left of the spike)")
for wnd, (kt, kr, cl) in sorted(res.items()):
    check(abs(kr - 0.20) < 0.003, f"K_R at W = {wnd} s: {kr:.4f} (0.20)")
    check(0.9 < cl <= 1.0, f"clean factor at W = {wnd} s: {cl:.4f}")
for wnd, n, mt, st, lt, ht, mr, sr, lr, hr in ens:
    check(n == 3, f"ensemble at W = {wnd} s: {n} members (3)")
    check(abs(mr - 0.20) < 0.003 and abs(sr - 0.02) < 0.001, f"ensemble K_R at W = {wnd} s: mean {mr:.4f} (0.20), sd {sr:.4f} (0.02)")
    check(abs(lr - 0.18) < 0.003 and abs(hr - 0.22) < 0.003, f"ensemble K_R range at W = {wnd} s: {lr:.4f}-{hr:.4f} (0.18-0.22)")
    check(st < 1e-6 and abs(lt - ht) < 1e-6, f"ensemble K_T at W = {wnd} s: sd {st:.2e} (0: the members share the transmitted crest)")
check(set(part) == {"E1", "E3", "E4"}, f"--part compares the gauges with data: {sorted(part)} (E1, E3, E4; E2 is all nan)")
for gname in ("E1", "E4"):
    check(part[gname][0] == [None, None, None] and part[gname][1] == 0.0, f"--part {gname} never parts: {part[gname]}")
over = part["E3"][0]
check(all(x is not None for x in over) and all(abs(x - e) < 0.004 for x, e in zip(over, (2.6, 3.0, 3.5))),
      f"--part E3 parts at {over} (2.6, 3.0, 3.5 s)")
check(abs(part["E3"][1] - 1.5e-3) < 1e-5 and part["E3"][2] > 3.99, f"--part E3 largest {part['E3'][1]:.2e} m at {part['E3'][2]:.3f} s (1.5e-3 at 4.0)")
check(sh is not None, "--shape: a shape for a run with a still-water level")
if sh is not None:
    si, st, ke = sh
    check(abs(si[2] - 0.99) < 0.02 and abs(si[3] - 0.99) < 0.02,
          f"--shape incident front {si[2]:.3f}, rear {si[3]:.3f} (0.996, less up to one 2.5 ms sample)")
    check(abs(st[0] - 1.05 * H) < 2e-4 and abs(st[1] - 0.7) < 0.003, f"--shape transmitted crest {st[0]:.5f} m at {st[1]:.4f} s (1.05 H at 0.7 s)")
    check(abs(st[2] - 0.92) < 0.02 and abs(st[3] - 0.92) < 0.02,
          f"--shape transmitted front {st[2]:.3f}, rear {st[3]:.3f} (0.927, less up to one sample)")
    check(abs(ke - 0.943) < 0.005, f"--shape energy K_T {ke:.4f} (0.943)")
check(no_level is None, "--shape: no shape without parts.gauges.still_water_level")
finish()
