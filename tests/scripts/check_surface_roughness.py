"""scripts/surface_roughness.py on synthetic outputs whose answer is known (L0 = 5 mm).
- A snapshot whose surface row is a lattice on a long wave (0.02 m high, 2 m long) except over
  1.0-1.25 m, where every other column stands a up: the roughness there must be a/2 within 10 %
  (the 11-column running mean takes a/2 as the mean of the zig-zag), and below 0.02 a elsewhere
  (the long wave and interior particles do not count; a particle flagged interior above the
  surface row is left out).
- A gauge series: a crest, then 1 mm of noise at 40 Hz after it (sine, RMS 0.707 mm): the
  window's RMS must be 0.707 mm within 10 % and the same span before the crest below 0.05 mm; a
  NaN in the record is bridged."""
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402  (puts scripts/ on the path)
import surface_roughness as sr  # noqa: E402

L0, a = 0.005, 0.002


with tempfile.TemporaryDirectory() as d:
    open(os.path.join(d, "used_config.yaml"), "w").write("particles: {spacing: 0.005}\n")
    rows = []
    for i in range(400):  # 2 m of flume
        x = (i + 0.5) * L0
        top = 0.14 + 0.02 * math.sin(2 * math.pi * x / 2.0)
        if 1.0 <= x < 1.25 and i % 2 == 0:
            top += a
        rows.append((x, top, 1))
        for k in range(1, 4):
            rows.append((x, top - k * L0, 0))
        if i == 100:
            rows.append((x, top + 3 * L0, 0))  # an interior-flagged particle above the row: ignored
    with open(os.path.join(d, "snapshot_t1.000.csv"), "w") as f:
        f.write("# synthetic\nx,y,u,v,p,vorticity,free_surface,kind,surface_reason,refused_fit,neighbours\n")
        for x, y, s in rows:
            f.write(f"{x},{y},0,0,0,0,{s},0,{s},0,12\n")
    edges, rms = sr.snapshot_roughness(os.path.join(d, "snapshot_t1.000.csv"), L0, 0.0, 2.0, 0.25)
    k = int(round(1.0 / 0.25))
    check(abs(rms[k] - a / 2) < 0.1 * a / 2, f"zig-zag bin 1.0-1.25 m: {1e3 * rms[k]:.3f} mm (a/2 = {1e3 * a / 2:.3f} mm)")
    others = [r for j, r in enumerate(rms) if abs(j - k) > 1]
    check(max(others) < 0.02 * a, f"smooth bins: largest {1e3 * max(others):.4f} mm (< {1e3 * 0.02 * a:.3f} mm)")

    with open(os.path.join(d, "gauges.csv"), "w") as f:
        f.write("# synthetic\ntime,E1\n")
        for i in range(int(4.0 / 0.0025)):
            t = i * 0.0025
            e = 0.07 / math.cosh(6 * (t - 1.5)) ** 2
            if t > 1.9:
                e += 1e-3 * math.sin(2 * math.pi * 40 * t)
            f.write(f"{t:.4f},{'nan' if i == 1000 else e}\n")
    (name, crest, tc, rms_w, rms_0, end), = sr.gauge_noise(d, (0.6, 1.6))
    check(abs(tc - 1.5) < 0.003 and abs(crest - 0.07) < 1e-4, f"crest {crest:.5f} m at {tc:.4f} s (0.07 at 1.5)")
    check(abs(rms_w - 1e-3 / math.sqrt(2)) < 0.1e-3 / math.sqrt(2), f"window RMS {1e3 * rms_w:.3f} mm (0.707)")
    check(rms_0 < 5e-5, f"before the crest {1e3 * rms_0:.4f} mm (< 0.05)")

finish()
