"""cpm.surface_neighbor_fraction end to end: two strips of water floating without gravity
(L0 = 0.01 m, 0.3 m long), one 3 rows thick and one 5 rows thick, two steps, at 1 and 2 ranks.
- The arc method flags the strips' top and bottom rows (surface_reason 1). In the 3-row strip each
  middle particle has 10 neighbours, 6 of them on those rows: with the fraction 0.5 the whole
  middle row is put on the surface too (surface_reason 5, p = 0); in the 5-row strip the most a
  particle sees is 4 of 11, so nothing there is touched. Without the key (default 0) no particle
  has reason 5. The summary's sheet_surface_particle_steps counts the reason-5 particles of both
  steps, and 1 and 2 ranks flag the same particles. A criterion that spread from row to row, one
  that missed the sheet, or a count that did not match, fails here.
"""
import csv
import os
import cpmtest as t

a = t.args()
L0 = 0.01


def scene(frac):
    cpm = f"cpm: {{surface_neighbor_fraction: {frac}}}\n" if frac else ""
    return f"""scene: floating strips 3 and 5 rows thick (fraction {frac})
domain: {{lo: [-0.1, -0.1], hi: [0.4, 0.4]}}
particles: {{spacing: {L0}}}
fluid:
  - {{lo: [0.0, 0.0], hi: [0.3, 0.03]}}
  - {{lo: [0.0, 0.2], hi: [0.3, 0.25]}}
physics: {{density: 1000.0, gravity: [0.0, 0.0]}}
time: {{end: 0.002, dt: 1.0e-3}}
{cpm}parts:
  snapshots: {{times: [0.002]}}
output: {{log_interval: 0, diagnostics_interval: 1}}
"""


def snapshot(out):
    with open(os.path.join(out, "snapshot_t0.002.csv")) as f:
        f.readline()
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def key(q):
    return (round(q["x"] / L0, 3), round(q["y"] / L0, 3))


runs = {}
for frac in (0, 0.5):
    path = os.path.join(a.work, f"strips_{frac}.yaml")
    open(path, "w").write(scene(frac))
    for ranks in (1, 2):
        out = os.path.join(a.work, f"f{frac}_r{ranks}")
        t.run(a, path, ranks, out)
        s = t.summary(out)
        t.check(s["status"] == "completed", f"fraction {frac}, {ranks} rank(s): status {s['status']}")
        runs[frac, ranks] = (s, snapshot(out))

for ranks in (1, 2):
    s, pts = runs[0, ranks]
    five = [q for q in pts if q["surface_reason"] == 5]
    t.check(not five and s["sheet_surface_particle_steps"] == 0,
            f"default, {ranks} rank(s): {len(five)} reason-5 particles, sheet count {s['sheet_surface_particle_steps']} (0, 0)")
    mid = [q for q in pts if abs(q["y"] - 0.015) < 0.2 * L0 and 0.03 < q["x"] < 0.27]
    t.check(len(mid) >= 20 and all(q["surface_reason"] == 0 for q in mid),
            f"default, {ranks} rank(s): the thin strip's middle row ({len(mid)}) interior")

    s, pts = runs[0.5, ranks]
    thin_mid = [q for q in pts if abs(q["y"] - 0.015) < 0.2 * L0 and 0.02 < q["x"] < 0.28]
    t.check(len(thin_mid) >= 22 and all(q["surface_reason"] == 5 and q["free_surface"] > 0 and q["p"] == 0 for q in thin_mid),
            f"0.5, {ranks} rank(s): thin strip's middle row: reasons {sorted(set(q['surface_reason'] for q in thin_mid))} "
            f"of {len(thin_mid)} (all 5, flagged, p = 0)")
    edges = [q for q in pts if (abs(q["y"] - 0.005) < 0.2 * L0 or abs(q["y"] - 0.025) < 0.2 * L0) and 0.02 < q["x"] < 0.28]
    t.check(len(edges) >= 44 and all(q["surface_reason"] == 1 for q in edges),
            f"0.5, {ranks} rank(s): thin strip's outer rows: reasons {sorted(set(q['surface_reason'] for q in edges))} (arc: 1)")
    thick = [q for q in pts if q["y"] > 0.1]
    thick_in = [q for q in thick if 0.21 < q["y"] < 0.24 and 0.03 < q["x"] < 0.27]
    t.check(not [q for q in thick if q["surface_reason"] == 5] and len(thick_in) >= 60 and
            all(q["surface_reason"] == 0 for q in thick_in),
            f"0.5, {ranks} rank(s): thick strip: {sum(q['surface_reason'] == 5 for q in thick)} reason-5 particles (0), "
            f"its 3 middle rows ({len(thick_in)}) interior")
    five = [q for q in pts if q["surface_reason"] == 5]
    t.check(s["sheet_surface_particle_steps"] == 2 * len(five),
            f"0.5, {ranks} rank(s): sheet count {s['sheet_surface_particle_steps']} = 2 steps x {len(five)}")

f1 = sorted(key(q) for q in runs[0.5, 1][1] if q["surface_reason"] == 5)
f2 = sorted(key(q) for q in runs[0.5, 2][1] if q["surface_reason"] == 5)
t.check(f1 == f2, f"0.5: 1 and 2 ranks flag the same particles ({len(f1)} and {len(f2)})")
t.done()
