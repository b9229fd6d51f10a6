"""The eddy viscosity of parts.viscosity (`mixing_length`, Prandtl: nu_t = l^2 |S|, |S| = sqrt(2 S:S))
on a velocity field known in closed form: the linear standing wave of input/ladder/standing_wave.yaml
at its zero crossing, u = -a w sin(kx) cosh(ky)/sinh(kh), v = a w cos(kx) sinh(ky)/sinh(kh), so
|S| = 2 a w k sqrt(cos^2(kx) cosh^2(ky) + sin^2(kx) sinh^2(ky)) / sinh(kh), largest in the wall
columns, x = L0/2 or L - L0/2, of the top row, y = h - L0/2. summary.json's nu_t_max (the largest
of the run) comes from the first step, in which the top row still gets the viscous term: the
free-surface flags the part reads are those of the previous step's evaluation, and there is none
before the first step. It must be l^2 |S| there within 0.5 % (the WLS gradient is second order;
the second row would be 2.8 % lower), the same at 1 and 2 ranks; and the other key,
`smagorinsky`, must scale with (C_s L0)^2 the same way. With `kappa` (Prandtl's wall law,
l_i = min(l, kappa d_i), d_i the distance to the nearest wall) and l = 0.05 m, the largest
l_i^2 |S_i| moves from the wall columns to the first column at least l / kappa = 0.122 m from the
side walls (x = 0.125 m), 1.35 % lower: nu_t_max must be that lattice maximum within 0.5 %.
The structure branch of `kappa` (d_i also to the nearest fixed particle's centre) is checked per
particle with the field output's `eddy_viscosity`: the tank with a block on the bed, one step of
1e-6 s (no shifting: the particles move 1e-7 m), with and without `kappa`. The velocity gradient is
the same in both, so the ratio of the two fields is min(l, kappa d_i)^2 / l^2 exactly, d_i computed
here from the written positions, walls and fixed particles: within 1e-4 at every fluid particle with
a nonzero eddy viscosity, hundreds of them limited by the block, at 1 and 2 ranks (the fixed
particles are gathered onto every rank).
`rate: vorticity` (nu_t = l^2 |w|, Mayer & Madsen's remedy for a closure that makes eddies in
irrotational strain): in the standing wave, irrotational, nu_t_max must be below 1 % of the strain
rate's l^2 |S|; in the box vortex of case_implicit_viscosity (psi = (U/k) sin kx sin ky, w = 2 U k
sin kx sin ky, largest at the centre particles, 2 U k cos^2(k L0 / 2)) it must be l^2 times that
within 1 % at 1 and 2 ranks. (The strain rate's largest |S| there, at the corners, is the same
number, so the standing wave is the case that tells the two rates apart.)"""
import math
import os
import cpmtest as t
import h5util
import numpy as np

a = t.args()
src = open(os.path.join(t.ROOT, "input", "ladder", "standing_wave.yaml")).read()
L0, h, amp, g, ell, cs = 0.01, 0.48, 0.015, 9.81, 0.01, 0.2
# wavelength 2.0 m: k = pi, mode 1 in the 1 m tank
k = 2 * math.pi / 2.0
w = math.sqrt(g * k * math.tanh(k * h))
def S_at(px, py):
    return 2 * amp * w * k * math.sqrt(math.cos(k * px) ** 2 * math.cosh(k * py) ** 2 +
                                       math.sin(k * px) ** 2 * math.sinh(k * py) ** 2) / math.sinh(k * h)


def case(name, viscosity, text=src):
    """The standing wave (or `text`) with `parts.viscosity: {viscosity}`; returns the YAML path."""
    path = os.path.join(a.work, f"{name}.yaml")
    open(path, "w").write(text.replace("parts:\n", f"parts:\n  viscosity: {{{viscosity}}}\n", 1))
    return path


def at_ranks(name, viscosity, steps):
    """Runs the case at 1 and 2 ranks; yields (ranks, summary)."""
    path = case(name, viscosity)
    for n in (1, 2):
        out = os.path.join(a.work, f"{name}_np{n}")
        t.run(a, path, n, out, ["--max-steps", str(steps)])
        yield n, t.summary(out)


def rejected(name, viscosity, word, text=src):
    r = t.run(a, case(name, viscosity, text), 1, os.path.join(a.work, name), ["--max-steps", "1"], expect_code=None)
    t.check(r.returncode != 0 and word in (r.stdout + r.stderr), f"{name}: exit {r.returncode}, message names {word}")


S = S_at(L0 / 2, h - 0.5 * L0)
res = {}
# kappa: the lattice maximum of min(l, kappa d)^2 |S| over the first step's particles (the
# initial lattice x = (i + 1/2) L0, y = (j + 1/2) L0; d = distance to the bed or a side wall).
ell_k, kappa = 0.05, 0.41
want = max(min(ell_k, kappa * min(px, 1.0 - px, py)) ** 2 * S_at(px, py)
           for px in [(i + 0.5) * L0 for i in range(100)] for py in [(j + 0.5) * L0 for j in range(48)])
plain = ell_k ** 2 * S
for key, val, ref, label in (("mixing_length", ell, ell * ell * S, "l^2 |S|"),
                             ("smagorinsky", cs, (cs * L0) ** 2 * S, "l^2 |S|"),
                             ("kappa", kappa, want, "the lattice maximum of min(l, kappa d)^2 |S|")):
    visc = f"nu: 0.0, mixing_length: {ell_k}, kappa: {kappa}" if key == "kappa" else f"nu: 0.0, {key}: {val}"
    for n, s in at_ranks(key, visc, 2):
        v = s["results"]["viscosity"]
        res[(key, n)] = v["nu_t_max"]
        extra = f"; without the wall law {plain:.5e}, {100 * (want / plain - 1):+.2f} %" if key == "kappa" else ""
        t.check(abs(v["nu_t_max"] - ref) / ref < 0.005 and (key != "kappa" or v.get("kappa") == kappa),
                f"{key} = {val}, {n} rank(s): nu_t_max {v['nu_t_max']:.5e} m^2/s vs {label} = {ref:.5e} "
                f"({100 * (v['nu_t_max'] / ref - 1):+.3f} %{extra})")
    r1, r2 = res[(key, 1)], res[(key, 2)]
    t.check(abs(r1 - r2) <= 1e-9 * r1, f"{key}: 1 and 2 ranks agree ({r1:.9e} / {r2:.9e})")
# free_surface: mps gives the surface particles (flagged from the second step on) the MPS form
# with nu_t from the first-order gradient: the run goes on, the summary says so, and the largest
# nu_t stays that of the first step's second-order fit (the first-order value at the top row of
# this field is lower, not larger).
for n, s in at_ranks("mps", f"nu: 0.0, mixing_length: {ell}, free_surface: mps", 20):
    v = s["results"]["viscosity"]
    t.check(s["status"] == "completed" and v.get("free_surface") == "mps",
            f"free_surface mps, {n} rank(s): {s['status']}, summary free_surface = {v.get('free_surface')}")
    t.check(abs(v["nu_t_max"] / res[("mixing_length", n)] - 1) < 0.05,
            f"free_surface mps, {n} rank(s): nu_t_max {v['nu_t_max']:.5e} within 5 % of the skip run's {res[('mixing_length', n)]:.5e}")
# kappa at a structure: per-particle eddy viscosity with and without the wall law.
blk = (src.replace("  shifting: {beta: 0.02}\n", "").replace("dt: 1.0e-3}", "dt: 1.0e-6}")
       .replace("parts:\n", "parts:\n  structures: {blocks: [{name: block, x: 0.4, width: 0.06, height: 0.2}]}\n", 1)
       + "fields: {interval: 1.0e-7, names: [eddy_viscosity, kind, global_id]}\n")
t.check("shifting" not in blk and "dt: 1.0e-6" in blk, "block case: no shifting, dt 1e-6 s")
for n in (1, 2):
    f = {}
    for name, visc in (("plain", f"nu: 0.0, mixing_length: {ell_k}"), ("wall", f"nu: 0.0, mixing_length: {ell_k}, kappa: {kappa}")):
        out = os.path.join(a.work, f"block_{name}_np{n}")
        t.run(a, case(f"block_{name}", visc, blk), n, out, ["--max-steps", "1"])
        f[name] = h5util.last_fields(out, ["position", "eddy_viscosity", "kind"])
    p, w = f["plain"], f["wall"]
    fluid = p["kind"] == 0
    xf = p["position"][p["kind"] == 1][:, :2]
    x = p["position"][fluid][:, :2]
    d_wall = np.minimum.reduce([x[:, 1], x[:, 0], 1.0 - x[:, 0]])
    d_block = np.sqrt(((x[:, None, :] - xf[None, :, :]) ** 2).sum(-1)).min(axis=1)
    want_r = np.minimum(ell_k, kappa * np.minimum(d_wall, d_block)) ** 2 / ell_k ** 2
    nz = p["eddy_viscosity"][fluid] > 0
    ratio = w["eddy_viscosity"][fluid][nz] / p["eddy_viscosity"][fluid][nz]
    err = float(np.abs(ratio / want_r[nz] - 1).max()) if nz.any() else 1.0
    by_block = int(((d_block < d_wall) & (kappa * d_block < ell_k))[nz].sum())
    t.check(len(xf) == 120 and nz.sum() > 0.9 * fluid.sum() and by_block > 300 and err < 1e-4,
            f"kappa at a block, {n} rank(s): {len(xf)} fixed particles; nu_t ratio vs min(l, kappa d)^2 / l^2 "
            f"within {err:.2e} at {int(nz.sum())} of {int(fluid.sum())} fluid particles, {by_block} limited by the block")
# rate: vorticity. Irrotational standing wave: (almost) no eddy viscosity.
for n, s in at_ranks("vorticity_irrotational", f"nu: 0.0, mixing_length: {ell}, rate: vorticity", 2):
    v = s["results"]["viscosity"]
    ref = res[("mixing_length", n)]
    t.check(v.get("rate") == "vorticity" and v["nu_t_max"] < 0.01 * ref,
            f"rate vorticity, standing wave, {n} rank(s): nu_t_max {v['nu_t_max']:.3e} m^2/s, "
            f"{100 * v['nu_t_max'] / ref:.3f} % of the strain rate's {ref:.5e} (< 1 %)")
# The box vortex: nu_t_max = l^2 |w|max.
box = open(os.path.join(t.ROOT, "tests", "cases", "box_vortex.yaml")).read()
U, kb, Lb, lv = 0.05, math.pi / 0.2, 0.005, 0.01
wmax = 2 * U * kb * math.cos(kb * Lb / 2) ** 2
t.check("viscosity: {nu: 1.0e-3}" in box, "box vortex input has viscosity: {nu: 1.0e-3}")
box = box.replace("viscosity: {nu: 1.0e-3}", f"viscosity: {{nu: 1.0e-3, mixing_length: {lv}, rate: vorticity}}")
path = os.path.join(a.work, "box_vorticity.yaml")
open(path, "w").write(box)
for n in (1, 2):
    out = os.path.join(a.work, f"box_vorticity_np{n}")
    t.run(a, path, n, out, ["--max-steps", "2"])
    nut = t.summary(out)["results"]["viscosity"]["nu_t_max"]
    ref = lv * lv * wmax
    t.check(abs(nut / ref - 1) < 0.01, f"rate vorticity, box vortex, {n} rank(s): nu_t_max {nut:.5e} m^2/s vs "
            f"l^2 |w|max = {ref:.5e} ({100 * (nut / ref - 1):+.3f} %)")
rejected("rate_alone", "nu: 1.0e-6, rate: vorticity", "rate")
# the field without a closure: a one-line input error naming the key
rejected("field_no_closure", "nu: 1.0e-6", "eddy_viscosity", src + "fields: {interval: 0.1, names: [eddy_viscosity]}\n")
rejected("both", "nu: 0.0, mixing_length: 0.01, smagorinsky: 0.1", "mixing_length")
rejected("kappa_alone", "nu: 0.0, kappa: 0.41", "kappa")
t.done()
