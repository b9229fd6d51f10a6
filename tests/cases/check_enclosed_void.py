"""cpm.enclosed_voids end to end: still water in a tank (0.4 m x 0.2 m, L0 = 0.01 m) with a
particle-free hole of 6 x 3 spacings inside it, 7 cm under the surface, 2 ranks, to 0.3 s.
- `report` finds the hole from the first step (void cells, and at least the 14 rim particles that
  the arc method flags around a 6 x 3 hole), and changes nothing else: every diagnostics row but
  the two new columns is the same as with `surface` (the default), whose finder is not built and
  counts nothing. A finder that missed the hole, or a report mode that touched the pressure,
  fails here.
- The snapshot (report mode, t = 0.02 s) says why each particle is on the surface: the rim
  (free_surface 2) and the top row by the arc method (surface_reason 1), the water between bed and
  hole not at all (0, with no refused fit and at least 8 neighbours); a flag with no reason, a
  reason with no flag, or a refused fit without p = 0 fails.
(The hole's collapse itself is a stiff case that neither mode passes: docs/stability.md.)"""
import csv
import os
import cpmtest as t

a = t.args()
RHO, G, L0 = 1000.0, 9.81, 0.01
FLUID = """  - {lo: [0.0, 0.0], hi: [0.4, 0.10]}
  - {lo: [0.0, 0.13], hi: [0.4, 0.20]}
  - {lo: [0.0, 0.10], hi: [0.17, 0.13]}
  - {lo: [0.23, 0.10], hi: [0.4, 0.13]}"""
END = 0.3


def scene(mode):
    return f"""scene: tank with a hole inside the water ({mode})
domain: {{lo: [-0.05, -0.05], hi: [0.45, 0.4]}}
particles: {{spacing: {L0}}}
fluid:
{FLUID}
walls:
  - {{name: bed, point: [0.0, 0.0], normal: [0.0, 1.0]}}
  - {{name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}}
  - {{name: right, point: [0.4, 0.0], normal: [-1.0, 0.0]}}
physics: {{density: {RHO}, gravity: [0.0, -{G}]}}
time: {{end: {END}, dt: 1.0e-3}}
cpm: {{enclosed_voids: {mode}}}
parts:
  snapshots: {{times: [0.02]}}
output: {{log_interval: 0, diagnostics_interval: 5}}
"""


def rows(out):
    return list(csv.DictReader(l for l in open(os.path.join(out, "diagnostics.csv")) if not l.startswith("#")))


runs = {}
for mode in ("surface", "report"):
    path = os.path.join(a.work, mode + ".yaml")
    open(path, "w").write(scene(mode))
    out = os.path.join(a.work, mode)
    t.run(a, path, 2, out)
    s = t.summary(out)
    t.check(s["status"] == "completed", f"{mode}: run status {s['status']}")
    runs[mode] = (s, rows(out)[1:])  # the step-0 row has no stencils
s, r = runs["surface"]
t.check(s["enclosed_surface_particle_steps"] == 0 and all(int(x["void_cells"]) == 0 for x in r),
        f"surface: enclosed rim particle-steps {s['enclosed_surface_particle_steps']}, void cells "
        f"{max(int(x['void_cells']) for x in r)} (0: the finder is not built)")
s, r = runs["report"]
first = r[0]
t.check(int(first["void_cells"]) > 0 and int(first["enclosed_surface"]) >= 14,
        f"report: first step: {first['void_cells']} void cells, {first['enclosed_surface']} rim particles (> 0, >= 14)")
t.check(s["enclosed_surface_particle_steps"] >= 14, f"report: rim particle-steps {s['enclosed_surface_particle_steps']} (>= 14)")
new = {"enclosed_surface", "void_cells"}
same = all({k: v for k, v in x.items() if k not in new} == {k: v for k, v in y.items() if k not in new}
           for x, y in zip(runs["surface"][1], r)) and len(r) == len(runs["surface"][1])
snap = os.path.join(a.work, "report", "snapshot_t0.020.csv")
cols = ["x", "y", "u", "v", "p", "vorticity", "free_surface", "kind", "surface_reason", "refused_fit", "neighbours", "pnd_ratio"]
with open(snap) as f:
    f.readline()
    rd = csv.DictReader(f)
    t.check(rd.fieldnames == cols, f"snapshot columns {rd.fieldnames}")
    pts = [{k: float(v) for k, v in row.items()} for row in rd]
flag_reason = [q for q in pts if (q["free_surface"] > 0) != (q["surface_reason"] > 0)]
t.check(not flag_reason, f"snapshot: {len(flag_reason)} particles flagged without a reason or with a reason and no flag")
refused_open = [q for q in pts if q["refused_fit"] and (q["free_surface"] == 0 or q["p"] != 0)]
t.check(not refused_open, f"snapshot: {len(refused_open)} refused fits that are not held at p = 0")
rim = [q for q in pts if q["free_surface"] == 2]
t.check(len(rim) >= 14 and all(q["surface_reason"] == 1 for q in rim),
        f"snapshot: {len(rim)} rim particles (>= 14), reasons {sorted(set(q['surface_reason'] for q in rim))} (arc: 1)")
top = [q for q in pts if q["y"] > 0.2 - L0 and 0.05 < q["x"] < 0.35]
t.check(len(top) >= 25 and all(q["surface_reason"] == 1 for q in top),
        f"snapshot: top row {len(top)} particles (>= 25), reasons {sorted(set(q['surface_reason'] for q in top))} (arc: 1)")
deep = [q for q in pts if 0.02 < q["y"] < 0.07 and 0.05 < q["x"] < 0.35]
bad = [q for q in deep if q["surface_reason"] or q["refused_fit"] or q["neighbours"] < 8]
t.check(len(deep) > 100 and not bad, f"snapshot: {len(bad)} of {len(deep)} particles under the hole flagged, refused or with < 8 neighbours")
# pnd_ratio: about 1 in the water under the hole (a lattice a few steps old), about 0.6 on the top row.
dn = [q["pnd_ratio"] for q in deep]
tn = [q["pnd_ratio"] for q in top]
t.check(dn and 0.95 < min(dn) and max(dn) < 1.05, f"snapshot: pnd_ratio under the hole {min(dn):.3f}-{max(dn):.3f} (within 5 % of 1)")
t.check(tn and max(tn) < 0.8, f"snapshot: pnd_ratio on the top row at most {max(tn):.3f} (below 0.8)")
t.check(same, f"report: diagnostics identical to surface's in all {len(r)} rows but the two new columns")
t.done()
