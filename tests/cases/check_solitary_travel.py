"""The solver's own crest loss (issue 3, flat flume): Grimshaw's solitary wave of H/h = 0.5 at
L0 = 10 mm (tests/cases/solitary_travel.yaml) travels from 10 h to 25 h. The crest at 25 h must
be within 2 % of the crest at 10 h, both within 8 % of H, and the celerity between the gauges
within 2 % of Grimshaw's third-order celerity sqrt(g h) sqrt(1 + e - e^2/20 - 3 e^3/70) at the
measured e = H/h (sqrt(g (h + H)) is 0.5 % above it at e = 0.47). Shifting that pushes the particles under the surface into
it (parts.shifting.surface_band: free, the default) loses 5.4 % here (0.929 -> 0.879 H) and fails; the case runs with `tangential`: -0.5 %."""
import math
import os
import cpmtest as t

a = t.args()
out = os.path.join(a.work, "run")
t.run(a, t.case("solitary_travel.yaml"), 2, out)
s = t.summary(out)
cr = s["results"]["gauges"]["crests"]
H, h, g = 0.07, 0.14, 9.81
c0, c1 = cr["G10h"], cr["G25h"]
for n, c in (("G10h", c0), ("G25h", c1)):
    t.check(abs(c["crest_height"] - H) / H < 0.08,
            f"{n}: crest {c['crest_height']:.5f} m = {c['crest_height'] / H:.3f} H at t = {c['crest_time']:.3f} s (within 8 % of H)")
loss = (c0["crest_height"] - c1["crest_height"]) / c0["crest_height"]
t.check(loss < 0.02, f"crest lost 10 h -> 25 h: {100 * loss:.2f} % (< 2 %)")
cel = (c1["x"] - c0["x"]) / (c1["crest_time"] - c0["crest_time"])
e = 0.5 * (c0["crest_height"] + c1["crest_height"]) / h
ref = math.sqrt(g * h) * math.sqrt(1 + e - e * e / 20 - 3 * e ** 3 / 70)
t.check(abs(cel - ref) / ref < 0.02, f"celerity {cel:.4f} m/s vs Grimshaw's {ref:.4f} m/s at H/h = {e:.3f} ({100 * (cel - ref) / ref:+.2f} %)")
t.check(s["wall_crossings"] == 0, f"wall crossings: {s['wall_crossings']}")
t.done()
