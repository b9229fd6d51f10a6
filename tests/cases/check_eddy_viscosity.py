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
side walls (x = 0.125 m), 1.35 % lower: nu_t_max must be that lattice maximum within 0.5 %."""
import math
import os
import cpmtest as t

a = t.args()
src = open(os.path.join(t.ROOT, "input", "ladder", "standing_wave.yaml")).read()
L0, h, amp, g, ell, cs = 0.01, 0.48, 0.015, 9.81, 0.01, 0.2
# wavelength 2.0 m: k = pi, mode 1 in the 1 m tank
k = 2 * math.pi / 2.0
w = math.sqrt(g * k * math.tanh(k * h))
x, y = L0 / 2, h - 0.5 * L0
S = 2 * amp * w * k * math.sqrt(math.cos(k * x) ** 2 * math.cosh(k * y) ** 2 +
                                math.sin(k * x) ** 2 * math.sinh(k * y) ** 2) / math.sinh(k * h)
res = {}
for key, val, l2 in (("mixing_length", ell, ell * ell), ("smagorinsky", cs, (cs * L0) ** 2)):
    text = src.replace("parts:\n", f"parts:\n  viscosity: {{nu: 0.0, {key}: {val}}}\n", 1)
    path = os.path.join(a.work, f"{key}.yaml")
    open(path, "w").write(text)
    for n in (1, 2):
        out = os.path.join(a.work, f"{key}_np{n}")
        t.run(a, path, n, out, ["--max-steps", "2"])
        v = t.summary(out)["results"]["viscosity"]
        res[(key, n)] = v["nu_t_max"]
        ref = l2 * S
        t.check(abs(v["nu_t_max"] - ref) / ref < 0.005,
                f"{key} = {val}, {n} rank(s): nu_t_max {v['nu_t_max']:.5e} m^2/s vs l^2 |S| = {ref:.5e} "
                f"({100 * (v['nu_t_max'] / ref - 1):+.3f} %)")
    r1, r2 = res[(key, 1)], res[(key, 2)]
    t.check(abs(r1 - r2) <= 1e-9 * r1, f"{key}: 1 and 2 ranks agree ({r1:.9e} / {r2:.9e})")
# kappa: the lattice maximum of min(l, kappa d)^2 |S| over the first step's particles (the
# initial lattice x = (i + 1/2) L0, y = (j + 1/2) L0; d = distance to the bed or a side wall).
def S_at(px, py):
    return 2 * amp * w * k * math.sqrt(math.cos(k * px) ** 2 * math.cosh(k * py) ** 2 +
                                       math.sin(k * px) ** 2 * math.sinh(k * py) ** 2) / math.sinh(k * h)
ell_k, kappa = 0.05, 0.41
want = max(min(ell_k, kappa * min(px, 1.0 - px, py)) ** 2 * S_at(px, py)
           for px in [(i + 0.5) * L0 for i in range(100)] for py in [(j + 0.5) * L0 for j in range(48)])
plain = ell_k ** 2 * S
text = src.replace("parts:\n", f"parts:\n  viscosity: {{nu: 0.0, mixing_length: {ell_k}, kappa: {kappa}}}\n", 1)
path = os.path.join(a.work, "kappa.yaml")
open(path, "w").write(text)
for n in (1, 2):
    out = os.path.join(a.work, f"kappa_np{n}")
    t.run(a, path, n, out, ["--max-steps", "2"])
    v = t.summary(out)["results"]["viscosity"]
    t.check(abs(v["nu_t_max"] - want) / want < 0.005 and v.get("kappa") == kappa,
            f"kappa {kappa}, l = {ell_k} m, {n} rank(s): nu_t_max {v['nu_t_max']:.5e} vs the lattice maximum of "
            f"min(l, kappa d)^2 |S| {want:.5e} ({100 * (v['nu_t_max'] / want - 1):+.3f} %; without the wall law "
            f"{plain:.5e}, {100 * (want / plain - 1):+.2f} %)")
    res[("kappa", n)] = v["nu_t_max"]
t.check(abs(res[("kappa", 1)] - res[("kappa", 2)]) <= 1e-9 * res[("kappa", 1)],
        f"kappa: 1 and 2 ranks agree ({res[('kappa', 1)]:.9e} / {res[('kappa', 2)]:.9e})")
# free_surface: mps gives the surface particles (flagged from the second step on) the MPS form
# with nu_t from the first-order gradient: the run goes on, the summary says so, and the largest
# nu_t stays that of the first step's second-order fit (the first-order value at the top row of
# this field is lower, not larger).
text = src.replace("parts:\n", f"parts:\n  viscosity: {{nu: 0.0, mixing_length: {ell}, free_surface: mps}}\n", 1)
path = os.path.join(a.work, "mps.yaml")
open(path, "w").write(text)
for n in (1, 2):
    out = os.path.join(a.work, f"mps_np{n}")
    t.run(a, path, n, out, ["--max-steps", "20"])
    s = t.summary(out)
    v = s["results"]["viscosity"]
    t.check(s["status"] == "completed" and v.get("free_surface") == "mps",
            f"free_surface mps, {n} rank(s): {s['status']}, summary free_surface = {v.get('free_surface')}")
    t.check(abs(v["nu_t_max"] / res[("mixing_length", n)] - 1) < 0.05,
            f"free_surface mps, {n} rank(s): nu_t_max {v['nu_t_max']:.5e} within 5 % of the skip run's {res[('mixing_length', n)]:.5e}")
bad = src.replace("parts:\n", "parts:\n  viscosity: {nu: 0.0, mixing_length: 0.01, smagorinsky: 0.1}\n", 1)
path = os.path.join(a.work, "both.yaml")
open(path, "w").write(bad)
r = t.run(a, path, 1, os.path.join(a.work, "both"), ["--max-steps", "1"], expect_code=None)
t.check(r.returncode != 0 and "mixing_length" in (r.stdout + r.stderr),
        f"both keys: exit {r.returncode}, message names mixing_length")
bad = src.replace("parts:\n", "parts:\n  viscosity: {nu: 0.0, kappa: 0.41}\n", 1)
path = os.path.join(a.work, "kappa_alone.yaml")
open(path, "w").write(bad)
r = t.run(a, path, 1, os.path.join(a.work, "kappa_alone"), ["--max-steps", "1"], expect_code=None)
t.check(r.returncode != 0 and "kappa" in (r.stdout + r.stderr),
        f"kappa without mixing_length: exit {r.returncode}, message names kappa")
t.done()
