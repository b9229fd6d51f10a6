"""scripts/disorder_map.py on synthetic checkpoints whose answer is known (L0 = 10 mm, r_e = 2.1 L0).
- A square lattice 0 <= x < 2 m, 0 < y < 0.2 m, top row flagged free surface: every kept particle
  must read n = n0 (|dev| below 1e-9), and the particles at and next to the surface row, near the
  bed and near the ends must be left out.
- The same with 1 <= x < 2 m squeezed to 0.7 L0 across and 1/0.7 L0 up (constant area): the band
  there must read +13.46 % (the sheared lattice's number density, computed here by its own sum),
  the square half 0.
- A lattice with every particle moved at random by up to 0.2 L0: the mean deviation must be
  positive (close pairs dominate the kernel r_e/r - 1).
- The script run as a command on a checkpoint file with its used_config.yaml beside checkpoints/
  prints the bands."""
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from checks import check, finish  # noqa: E402  (puts scripts/ on the path)
import disorder_map as dm  # noqa: E402

L0, RE = 0.01, 0.021


def block(x0, x1, ax, ay, top):
    xs = np.arange(x0 + 0.5 * ax * L0, x1, ax * L0)
    ys = np.arange(0.5 * ay * L0, top, ay * L0)
    X, Y = np.meshgrid(xs, ys)
    pos = np.column_stack([X.ravel(), Y.ravel()])
    surf = np.isclose(pos[:, 1], ys[-1]).astype(np.int8)
    return pos, surf


def sheared_n(ax, ay):
    s = 0.0
    for i in range(-6, 7):
        for j in range(-6, 7):
            r = math.hypot(i * ax * L0, j * ay * L0)
            if 0 < r < RE:
                s += RE / r - 1
    return s


pos, surf = block(0.0, 2.0, 1.0, 1.0, 0.2)
kind = np.zeros(len(pos), np.int32)
n0, mean_dev, kept, rows = dm.disorder(pos, kind, surf, L0, RE, 0.5)
check(abs(n0 - sheared_n(1, 1)) < 1e-12, f"n0 of the square lattice {n0:.6f}")
check(mean_dev < 1e-9, f"square lattice: mean |dev| {mean_dev:.2e} < 1e-9")
# 200 columns x 20 rows (y = 5, 15, ..., 195 mm); kept: y > r_e (from the third row) and not
# within r_e of the surface row (rows 17-19 out): 15 rows; x more than r_e inside the first and
# last particle (x = 35 ... 1965 mm): 194 columns
check(kept == 15 * 194, f"square lattice: {kept} kept of {len(pos)} (expected {15 * 194})")

a, b = 0.7, 1 / 0.7
p1, s1 = block(0.0, 1.0, 1.0, 1.0, 0.2)
p2, s2 = block(1.0, 2.0, a, b, 0.2)
pos = np.vstack([p1, p2])
surf = np.concatenate([s1, s2])
kind = np.zeros(len(pos), np.int32)
n0, mean_dev, kept, rows = dm.disorder(pos, kind, surf, L0, RE, 0.5)
want = sheared_n(a, b) / n0 - 1
by_lo = {round(r[0], 2): r for r in rows}
check(abs(want - 0.1346) < 5e-4, f"the sheared lattice's own sum: {100 * want:.2f} % (13.46 %)")
check(abs(by_lo[1.5][4] - want) < 1e-9, f"sheared band 1.5-2.0 m: {100 * by_lo[1.5][4]:.3f} % (want {100 * want:.3f} %)")
check(abs(by_lo[0.0][4]) < 1e-9, f"square band 0-0.5 m: {by_lo[0.0][4]:.2e}")
check(abs(by_lo[1.5][3] - by_lo[1.5][4]) < 1e-12, "sheared band: |dev| equals dev (all positive)")

rng = np.random.default_rng(3)
pos, surf = block(0.0, 2.0, 1.0, 1.0, 0.2)
pos = pos + rng.uniform(-0.2 * L0, 0.2 * L0, pos.shape)
n0, mean_dev, kept, rows = dm.disorder(pos, np.zeros(len(pos), np.int32), surf, L0, RE, 0.5)
signed = np.mean([r[4] for r in rows])
check(signed > 0.01, f"0.2 L0 perturbation: mean signed dev {100 * signed:.2f} % > 1 %")

with tempfile.TemporaryDirectory() as d:
    os.makedirs(os.path.join(d, "checkpoints"))
    open(os.path.join(d, "used_config.yaml"), "w").write("particles: {spacing: 0.01}\ncpm: {influence_radius: 2.1}\n")
    pos = np.vstack([p1, p2])
    surf = np.concatenate([s1, s2])
    ck = os.path.join(d, "checkpoints", "checkpoint_000000010.h5")
    with h5py.File(ck, "w") as f:
        f["particles_position"] = pos
        f["particles_kind"] = np.zeros(len(pos), np.int32)
        f["particles_free_surface"] = surf
    out = subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "scripts", "disorder_map.py"), ck],
                         capture_output=True, text=True)
    print(out.stdout, out.stderr)
    lines = [ln.split() for ln in out.stdout.splitlines()[2:]]
    got = {round(float(ln[0]), 2): float(ln[4]) for ln in lines if len(ln) == 5}
    check(out.returncode == 0 and abs(got.get(1.5, 0) - want) < 1e-4 and abs(got.get(0.0, 1)) < 1e-4,
          "the command prints the same bands")
    bad = subprocess.run([sys.executable, os.path.join(HERE, "..", "..", "scripts", "disorder_map.py"),
                          os.path.join(d, "missing.h5")], capture_output=True, text=True)
    check(bad.returncode != 0 and "used_config.yaml" in bad.stderr, "no used_config.yaml: a one-line error, non-zero exit")

finish()
