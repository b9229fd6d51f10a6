"""The OpenFOAM reference scripts (scripts/reference/) without OpenFOAM: what they write and read
is checked on cases whose answer is known.

- openfoam_flume.goring, the paddle table of the full flume, against cpm's Goring law written
  another way: at rest at t = 0, never moving back, the stroke 2H/(kh) = 0.2286 m from the end of
  the motion, and its numerical derivative equal to the closed-form paddle velocity
  c H / (h cosh^2 theta + H) (src/scene/goring.cpp) to 1e-4 m/s; at rest from the time the run
  stops moving the mesh.
- openfoam_flume.Case for each flume: the cells' count, that none lies in the block, that their
  areas add up to the flume less the block, and that each patch's faces lie on its wall and
  cover it (left and right walls 0.30 m, the bed the flume less the block's width, the block
  its two sides and crest (0.10 + 0.02 + 0.10 m; gentle: 0.05 + 0.1 + 0.05 m), the top the
  flume's length).
- openfoam_gauges.py on a synthetic case: alpha sampled along E1-E3 every 0.0025 s for
  eta_E1 = H sech^2(w (t - t0)) + 0.2 H sech^2(w (t - t0 - 1.1)) and
  eta_E3 = 0.95 H sech^2(w (t - t0 - 0.7)). The eta it reads back must be the one written (to
  1e-9 m), K_T 0.95 and K_R 0.20 (to 2e-3); a record that ends 1.2 s after the E1 crest must give
  K_T and no K_R, saying the window lies beyond the record; one that ends 0.3 s after it, no K_T."""
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import SCRIPTS, check, finish  # noqa: E402

sys.path.insert(0, os.path.join(SCRIPTS, "reference"))
import openfoam_flume as F  # noqa: E402
import openfoam_gauges as G  # noqa: E402

# --- the paddle table ---------------------------------------------------------------------------
ts, X = F.goring(10.0)
H, h, g = F.H, F.h, F.g
k, c = math.sqrt(3 * H / (4 * h ** 3)), math.sqrt(g * (h + H))
lam = math.acosh(1 / math.sqrt(0.002)) / k
stroke = 2 * H / (k * h)
check(X[0] == 0.0 and all(X[i + 1] >= X[i] for i in range(len(X) - 1)),
      f"paddle: at rest at t = 0 and never moving back ({len(X)} entries to {ts[-1]:.3f} s)")
check(abs(X[-1] - stroke) < 1e-12 and abs(stroke - 0.2286) < 1e-4,
      f"paddle: the stroke {X[-1]:.6f} m = 2H/(kh) {stroke:.6f} m")
err = 0.0
for i in range(1, len(ts) - 1):
    if X[i + 1] >= stroke:  # the motion's end (a kink of size 0.002 U_max)
        break
    th = k * (c * ts[i] - X[i] - lam)
    u = c * H / (h * math.cosh(th) ** 2 + H)
    err = max(err, abs((X[i + 1] - X[i - 1]) / (ts[i + 1] - ts[i - 1]) - u))
check(err < 1e-4, f"paddle: dX/dt against c H / (h cosh^2 + H): largest difference {err:.2e} m/s")
rest = [x for t, x in zip(ts, X) if t >= F.STATIC_FROM - 1e-9]
check(F.paddle_duration() <= F.STATIC_FROM and rest and all(x == stroke for x in rest),
      f"paddle: at rest ({len(rest)} entries at the stroke) from {F.STATIC_FROM:g} s, where the mesh stops "
      f"moving (the motion ends at {F.paddle_duration():.4f} s)")

# --- the meshes -----------------------------------------------------------------------------------
with tempfile.TemporaryDirectory() as d:
    for name, (xs, factors, _end, _paddle) in F.FLUMES.items():
        for D in (0.01, 0.005):
            x0, bw, bh = F.geometry(name)["BLOCK"]
            x1 = x0 + bw
            cs = F.Case(os.path.join(d, f"{name}{D}"), D, 0.30, xs, factors, (x0, bw, bh))
            cx, cy, cw = cs.cell_centres()
            n = sum(cs.nx[i] * cs.ny[j] for i, j in cs.blocks)
            inside = int(((cx > x0) & (cx < x1) & (cy < bh)).sum())
            area = float((cw * D).sum())
            want = (xs[-1] - xs[0]) * 0.30 - bw * bh
            check(len(cx) == n and inside == 0 and abs(area - want) < 1e-9,
                  f"{name} flume, {D} m: {len(cx)} cells ({n} in the blocks), {inside} in the block, "
                  f"area {area:.9f} m^2 (flume less block {want:.9f})")
            verts = [(x, y) for kk in (0, 1) for y in cs.ys for x in xs]
            lines = {"leftWall": lambda x, y: abs(x - xs[0]) < 1e-12,
                     "rightWall": lambda x, y: abs(x - xs[-1]) < 1e-12,
                     "lowerWall": lambda x, y: abs(y) < 1e-12,
                     "atmosphere": lambda x, y: abs(y - 0.30) < 1e-12,
                     "block": lambda x, y: ((abs(x - x0) < 1e-12 or abs(x - x1) < 1e-12) and y <= bh + 1e-12)
                     or (abs(y - bh) < 1e-12 and x0 - 1e-12 <= x <= x1 + 1e-12)}
            lengths = {"leftWall": 0.30, "rightWall": 0.30, "lowerWall": xs[-1] - xs[0] - bw,
                       "atmosphere": xs[-1] - xs[0], "block": 2 * bh + bw}
            for pname, (_kind, quads) in cs.patches().items():
                on = all(lines[pname](*verts[v]) for q in quads for v in q)
                # each quad spans one edge in the x-y plane (two vertices at z = 0 and two at z = D)
                length = sum(math.dist(*[verts[v] for v in q if v < 3 * len(xs)]) for q in quads)
                check(on and abs(length - lengths[pname]) < 1e-9 and all(len(set(q)) == 4 for q in quads),
                      f"{name} flume, {D} m: patch {pname} on its wall, {length:.4f} m long ({lengths[pname]:.4f})")


# --- the gauges -----------------------------------------------------------------------------------
def s2(x):
    return 1.0 / math.cosh(x) ** 2


Hi, w, t0, dt = 0.066, 6.0, 0.4, 0.0025


def eta(name, t):
    r = t - t0
    if name == "E1":
        return Hi * s2(w * r) + 0.2 * Hi * s2(w * (r - 1.1))
    if name == "E3":
        return 0.95 * Hi * s2(w * (r - 0.7))
    return 0.9 * Hi * s2(w * (r - 0.3))


def write_case(path, t_end):
    D, ytop = 0.0025, 0.30
    ys = [D / 8 + i * (ytop - D / 4) / 479 for i in range(480)]
    dy = ys[1] - ys[0]
    for i in range(int(round(t_end / dt)) + 1):
        t = i * dt
        tdir = os.path.join(path, "postProcessing", "gauges", f"{t:.6g}")
        os.makedirs(tdir)
        for name in G.GAUGES:
            top = G.H_STILL + eta(name, t)
            with open(os.path.join(tdir, f"{name}_alpha.water.xy"), "w") as f:
                for y in ys:
                    f.write(f"{y:.9g} {min(1.0, max(0.0, (top - (y - dy / 2)) / dy)):.12g}\n")


def convert(case, out):
    r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "reference", "openfoam_gauges.py"), case, out],
                       capture_output=True, text=True)
    summary = os.path.join(out, "summary.json")
    res = json.load(open(summary))["results"]["gauges"] if os.path.exists(summary) else {}
    return r, res


with tempfile.TemporaryDirectory() as d:
    write_case(os.path.join(d, "long"), t0 + 2.0)
    r, res = convert(os.path.join(d, "long"), os.path.join(d, "long_run"))
    A = G.series(os.path.join(d, "long"))
    back = max(abs(row[1 + j] - eta(n, row[0])) for row in A for j, n in enumerate(G.GAUGES))
    check(r.returncode == 0 and back < 1e-9, f"gauges: eta read back from alpha to {back:.1e} m")
    kt, kr = res.get("K_T"), res.get("K_R")
    check(kt is not None and abs(kt - 0.95) < 2e-3, f"gauges: K_T {kt} (0.95)")
    check(kr is not None and abs(kr - 0.20) < 2e-3 and abs(res.get("reflected_crest_time", 0) - 1.1) < dt,
          f"gauges: K_R {kr} (0.20) at +{res.get('reflected_crest_time')} s (1.1)")
    write_case(os.path.join(d, "short"), t0 + 1.2)
    r, res = convert(os.path.join(d, "short"), os.path.join(d, "short_run"))
    check(r.returncode == 0 and res.get("K_R") is None and res.get("reflection_window_beyond_record") is True
          and res.get("K_T") is not None and abs(res["K_T"] - 0.95) < 2e-3 and "no K_R" in r.stdout,
          f"gauges: a record to the E1 crest + 1.2 s gives K_T {res.get('K_T')} and no K_R: {r.stdout.strip()}")
    write_case(os.path.join(d, "cut"), t0 + 0.3)
    r, res = convert(os.path.join(d, "cut"), os.path.join(d, "cut_run"))
    check(r.returncode == 0 and res.get("K_T") is None and "no K_T" in r.stdout,
          f"gauges: a record to the E1 crest + 0.3 s gives no K_T: {r.stdout.strip()}")
finish()
