"""Solitary wave from the Goring paddle in a flat flume (h = 0.14 m, H = 0.07 m, L0 = 0.005 m):
crest height within 6 % of H at every gauge, the height lost between 20 h and 40 h below 3 %
(the solver's own dissipation; long variant), celerity between gauges within 2 % of
sqrt(g (h + H_measured)). With the flume inputs' shifting of session 11 ({beta: 0.01,
surface_band: tangential}) the long variant gives 0.987 / 0.959 / 0.950 H at 10 / 20 / 40 h,
0.96 % lost and celerity -1.84 / -1.41 %; with the old {beta: 0.02} 0.928 / 0.876 / 0.826 H
(5.7 %) and -2.05 % failed. With `speed: local` (the flume inputs since session 25): long variant
(1 rank) 0.988 / 0.964 / 0.942 H, 2.27 % lost, -1.92 / -1.35 %; fast 0.978 / 0.946 H, -1.76 %.
With the mixing-length closure of the strain rate (l = 0.015 m, session 44) the fast variant failed
at 20 h (0.964 / 0.928 H, -1.65 %; long: 0.972 / 0.942 / 0.918 H, 2.58 % lost): the closure damped
a wave that does not break. Of the vorticity (`rate: vorticity`, the flume inputs since session
45): fast 0.977 / 0.945 H, -1.78 %, the same as without a closure; long (2 ranks, 537 s)
0.987 / 0.964 / 0.951 H, 1.31 % lost, -1.91 / -1.34 %."""
import math
import os
import sys
import cpmtest as t

a = t.args(["--variant"])
name = "flume_flat_long.yaml" if a.variant == "long" else "flume_flat.yaml"
out = os.path.join(a.work, "run")
# the long variant takes about 17 min at 2 ranks: past the default 900 s limit
t.run(a, t.case(name), 2, out, timeout=3600)
s = t.summary(out)
cr = s["results"]["gauges"]["crests"]
H, h, g = 0.07, 0.14, 9.81
names = sorted(cr, key=lambda n: cr[n]["x"])
for n in names:
    c = cr[n]
    t.check(abs(c["crest_height"] - H) / H < 0.06,
            f"{n} (x = {c['x']} m): crest {c['crest_height']:.5f} m = {c['crest_height']/H:.3f} H at t = {c['crest_time']:.3f} s (within 6 % of H)")
for n0, n1 in zip(names, names[1:]):
    c0, c1 = cr[n0], cr[n1]
    cel = (c1["x"] - c0["x"]) / (c1["crest_time"] - c0["crest_time"])
    Hm = 0.5 * (c0["crest_height"] + c1["crest_height"])
    ref = math.sqrt(g * (h + Hm))
    t.check(abs(cel - ref) / ref < 0.02, f"celerity {n0}->{n1}: {cel:.4f} m/s vs sqrt(g(h+H)) = {ref:.4f} m/s ({100*(cel-ref)/ref:+.2f} %)")
if "G40h" in cr:
    loss = (cr["G20h"]["crest_height"] - cr["G40h"]["crest_height"]) / cr["G20h"]["crest_height"]
    t.check(loss < 0.03, f"crest height lost 20 h -> 40 h: {100*loss:.2f} % (< 3 %)")
t.check(s["wall_crossings"] == 0, f"wall crossings: {s['wall_crossings']}")
t.done()
