"""The viscous term, explicit and implicit (parts.viscosity.implicit), on an exact Navier-Stokes
solution: the box vortex of tests/cases/box_vortex.yaml, whose kinetic energy decays as
exp(-2 nu lambda t), lambda = pi^2 (1/W^2 + 1/H^2) = 493.5 /m^2. The explicit limit is
L0^2 / (4 nu) = 6.25e-3 s at nu = 1e-3 and 6.25e-4 s at nu = 1e-2.

1. nu = 0: the energy holds (within 0.5 % over 1 s): what decays below is the viscosity.
2. nu = 1e-3, explicit, dt = 2e-3 s (inside the limit): E(t)/E(0) within 0.5 % of the exact decay
   at t = 0.5 and 1 s (session 14: 0.6108 / 0.3732 against 0.6105 / 0.3727).
3. nu = 1e-3, implicit, dt = 2.5e-2 s (4 times the limit), 1 and 2 ranks: within 0.5 % of exact,
   the two rank counts within 1e-6, no viscous-limit warning, summary `explicit_limit_min`
   6.25e-3 s.
4. nu = 1e-2, implicit, dt = 2.5e-2 s (40 times the limit, 20 steps to 0.5 s): each step multiplies
   the mode by the backward-Euler factor 1 / (1 + nu lambda dt), so E after n steps is
   (1 + nu lambda dt)^(-2n), within 1.5 % at steps 10 and 20 (session 14: 0.3 / 0.6 %); the exact
   exp(-2 nu lambda t) is 14 / 25 % lower there, so the check sees the scheme, not the answer.
5. nu = 1e-2, explicit, dt = 2.5e-2 s: the limit binds, cpm says so and steps at 6.25e-4 s, and the
   decay is the exact one within 1 %.
"""
import csv
import math
import os
import cpmtest as t

a = t.args()
base = open(t.case("box_vortex.yaml")).read()
LAM = math.pi ** 2 * (1 / 0.2 ** 2 + 1 / 0.2 ** 2)


def variant(name, nu, dt, implicit, end):
    text = base.replace("viscosity: {nu: 1.0e-3}", f"viscosity: {{nu: {nu}, implicit: {'true' if implicit else 'false'}}}")
    text = text.replace("time: {end: 1.0, dt: 2.0e-3}", f"time: {{end: {end}, dt: {dt}}}")
    assert text.count(f"nu: {nu}") == 1 and text.count(f"dt: {dt}") == 1, "box_vortex.yaml no longer has the keys this test edits"
    path = os.path.join(a.work, name + ".yaml")
    open(path, "w").write(text)
    return path


def energies(out):
    with open(os.path.join(out, "diagnostics.csv")) as f:
        rows = list(csv.DictReader(f))
    e0 = float(rows[0]["kinetic_energy"])
    return {int(r["step"]): (float(r["time"]), float(r["kinetic_energy"]) / e0) for r in rows}


def at_time(e, tt):
    return min(e.values(), key=lambda v: abs(v[0] - tt))


def run(name, nu, dt, implicit, end, ranks=1):
    out = os.path.join(a.work, name)
    r = t.run(a, variant(name, nu, dt, implicit, end), ranks, out)
    s = t.summary(out)
    t.check(s["status"] == "completed", f"{name}: {s['status']} at t = {s['time']:.3f} s")
    return energies(out), s, r.stdout + r.stderr


e, _, _ = run("inviscid", 0.0, 2.0e-3, False, 1.0)
tt, r = at_time(e, 1.0)
t.check(abs(r - 1) < 0.005, f"nu = 0: E(1 s)/E(0) = {r:.5f} (within 0.5 % of 1)")

e, _, _ = run("explicit", 1.0e-3, 2.0e-3, False, 1.0)
for want in (0.5, 1.0):
    tt, r = at_time(e, want)
    ex = math.exp(-2 * 1.0e-3 * LAM * tt)
    t.check(abs(r / ex - 1) < 0.005, f"explicit, dt 2e-3: E/E0 at t = {tt:.3f} s {r:.5f}, exact {ex:.5f} ({100 * (r / ex - 1):+.2f} %)")

res = {}
for ranks in (1, 2):
    e, s, log = run(f"implicit_np{ranks}", 1.0e-3, 2.5e-2, True, 1.0, ranks)
    res[ranks] = e
    v = s["results"]["viscosity"]
    t.check("viscous limit" not in log, f"implicit, {ranks} rank(s): no viscous-limit warning")
    t.check(v["implicit"] is True and abs(v["explicit_limit_min"] - 6.25e-3) < 1e-9,
            f"implicit, {ranks} rank(s): summary implicit {v['implicit']}, explicit_limit_min {v['explicit_limit_min']:.3e} s")
    t.check(s["steps"] == 40, f"implicit, {ranks} rank(s): {s['steps']} steps of 2.5e-2 s (40)")
    for want in (0.5, 1.0):
        tt, r = at_time(e, want)
        ex = math.exp(-2 * 1.0e-3 * LAM * tt)
        t.check(abs(r / ex - 1) < 0.005,
                f"implicit, dt 2.5e-2, {ranks} rank(s): E/E0 at t = {tt:.3f} s {r:.5f}, exact {ex:.5f} ({100 * (r / ex - 1):+.2f} %)")
d = max(abs(res[1][k][1] - res[2][k][1]) for k in res[1])
t.check(d < 1e-6, f"implicit: 1 and 2 ranks differ by {d:.2e} in E/E0 (< 1e-6)")

nu, dt = 1.0e-2, 2.5e-2
e, s, _ = run("implicit_stiff", nu, dt, True, 0.5)
for n in (10, 20):
    tt, r = e[n]
    be = (1 + nu * LAM * dt) ** (-2 * n)
    ex = math.exp(-2 * nu * LAM * tt)
    t.check(abs(r / be - 1) < 0.015,
            f"implicit, 40 x the limit: E/E0 after {n} steps {r:.5f}, backward Euler {be:.5f} ({100 * (r / be - 1):+.2f} %), exact {ex:.5f}")

e, s, log = run("explicit_stiff", nu, dt, False, 0.5)
t.check("explicit viscous limit" in log and "binds" in log, "explicit, 40 x the limit: the viscous-limit warning is given")
t.check(s["steps"] == 800, f"explicit, 40 x the limit: {s['steps']} steps (800 of 6.25e-4 s)")
tt, r = at_time(e, 0.25)
ex = math.exp(-2 * nu * LAM * tt)
t.check(abs(r / ex - 1) < 0.01, f"explicit at the limit: E/E0 at t = {tt:.3f} s {r:.5f}, exact {ex:.5f} ({100 * (r / ex - 1):+.2f} %)")
t.done()
