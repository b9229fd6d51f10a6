"""parts.shifting.strain_length: with `speed: local` the speed scale of the shift is
U_i = max(|v_i|, strain_length * gamma_i), gamma_i the largest deviatoric strain rate of the WLS
velocity gradient. Checked on the box vortex of tests/cases/box_vortex.yaml (lattice perturbed by
0.1 L0, one step), whose field u = U sin(kx) cos(ky), v = -U cos(kx) sin(ky) has a pure rotation
at the centre (gamma = 0, |v| = 0) and stagnation points in the corners (|v| = 0, gamma = U k):
gamma = U k |cos(kx) cos(ky)|.

Shifting runs last in the step, so a run's positions minus those of the same run without
shifting are its shifts exactly, and the shift is linear in U:
1. where strain_length * gamma < 0.7 |v| the shift is the one of `speed: local` alone, to
   round-off (the strain term must not act there, the centre's rotation included);
2. where strain_length * gamma > 2 |v| (the corners) and the shift is not capped, the shift is
   the plain local one times strain_length * gamma / |v|, gamma the exact field's: within 10 %
   for each particle and within 2 % in the median;
3. with correct_velocity: false (no other reason for a velocity halo update) the shifts at 2
   ranks equal those at 1 rank (the gradient needs the neighbours' velocities of this step: a
   dam break from rest);
4. strain_length with `speed: global` is an input error (exit 2) naming the key.
"""
import math
import os
import numpy as np
import cpmtest as t
import h5util

a = t.args()
base = open(t.case("box_vortex.yaml")).read()
L0, U, K, LEN = 0.005, 0.05, math.pi / 0.2, 0.05


def with_shifting(text, shifting):
    """The input with its `shifting: {beta: 0.02}` line replaced (None: removed)."""
    assert "  shifting: {beta: 0.02}\n" in text, "the input no longer has the shifting line this test edits"
    return text.replace("  shifting: {beta: 0.02}\n", f"  shifting: {shifting}\n" if shifting else "")


def variant(name, shifting):
    text = base.replace("particles: {spacing: 0.005}", "particles: {spacing: 0.005, perturbation: 0.1}")
    text = text.replace("time: {end: 1.0, dt: 2.0e-3}", "time: {end: 2.0e-3, dt: 2.0e-3}")
    text = text.replace("viscosity: {nu: 1.0e-3}", "viscosity: {nu: 0.0}")
    text = with_shifting(text, shifting)
    text = text.replace("output: {", "fields: {interval: 1.0e-3, names: [position, velocity, global_id]}\noutput: {")
    assert "perturbation: 0.1" in text and "end: 2.0e-3" in text and "fields:" in text, "box_vortex.yaml changed"
    path = os.path.join(a.work, name + ".yaml")
    open(path, "w").write(text)
    return path


def last_fields(name, path, ranks, steps, names):
    """Runs the input at path; checks it completed in `steps` steps; its last field file by id."""
    out = os.path.join(a.work, name)
    t.run(a, path, ranks, out)
    s = t.summary(out)
    t.check(s["status"] == "completed" and s["steps"] == steps, f"{name}: {s['status']}, {s['steps']} step(s)")
    return h5util.last_fields(out, names)


def final(name, shifting, ranks=1):
    return last_fields(name, variant(name, shifting), ranks, 1, ["position", "velocity"])


none = final("none", None)
loc = final("local", "{beta: 0.02, speed: local}")
strain = final("strain", f"{{beta: 0.02, speed: local, strain_length: {LEN}}}")
x = none["position"][:, :2]
s_loc = np.linalg.norm(loc["position"][:, :2] - x, axis=1)
s_str = np.linalg.norm(strain["position"][:, :2] - x, axis=1)
speed = np.linalg.norm(none["velocity"][:, :2], axis=1)  # the velocity the shift saw
gamma = U * K * np.abs(np.cos(K * x[:, 0]) * np.cos(K * x[:, 1]))
ratio_want = LEN * gamma / np.maximum(speed, 1e-30)
moved = s_loc > 1e-12 * L0

plain = moved & (ratio_want < 0.7)
dev = np.abs(s_str[plain] / s_loc[plain] - 1)
t.check(plain.sum() > 500 and dev.max() < 1e-9,
        f"{plain.sum()} particles with strain_length gamma < 0.7 |v|: shift as with `local` alone (largest relative difference {dev.max():.1e})")
centre = plain & (np.hypot(x[:, 0] - 0.1, x[:, 1] - 0.1) < 0.03)
t.check(centre.sum() > 50, f"{centre.sum()} of them in the rotating centre (gamma -> 0)")

strong = moved & (ratio_want > 2) & (s_str < 0.19 * L0)
r = (s_str[strong] / s_loc[strong]) / ratio_want[strong]
t.check(strong.sum() > 20, f"{strong.sum()} particles with strain_length gamma > 2 |v| and an uncapped shift (corners)")
if strong.sum():
    t.check(np.abs(r - 1).max() < 0.10 and abs(np.median(r) - 1) < 0.02,
            f"their shift / local shift against strain_length gamma / |v|: median {np.median(r):.4f}, range {r.min():.4f}-{r.max():.4f} (within 2 % / 10 %)")

# Shifts (positions minus the unshifted run's at the same rank count, so that the solver's
# round-off between rank counts cancels) at 1 and 2 ranks, on the dam break of
# restart_dambreak.yaml (perturbed, two steps of 1 ms): the water starts from rest, so ghost
# velocities left from the start of the step (zero) would give a wrong gradient at the ranks'
# boundary.
dam = open(t.case("restart_dambreak.yaml")).read()
dam = dam.replace("particles: {spacing: 0.0028575}", "particles: {spacing: 0.0028575, perturbation: 0.1}")
dam = dam.replace("time: {end: 0.06, courant: 0.25, dt_max: 2.0e-4}", "time: {end: 2.0e-3, dt: 1.0e-3}")
dam = dam.replace("fields: {interval: 0.01}", "fields: {interval: 5.0e-4, names: [position, global_id]}")
assert "perturbation: 0.1" in dam and "end: 2.0e-3" in dam and "interval: 5.0e-4" in dam, "restart_dambreak.yaml changed"


def dam_shift_run(name, shifting, ranks):
    path = os.path.join(a.work, name + ".yaml")
    open(path, "w").write(with_shifting(dam, shifting))
    return last_fields(name, path, ranks, 2, ["position"])["position"][:, :2]


shifts = {}
for ranks in (1, 2):
    ref = dam_shift_run(f"dam_none_np{ranks}", None, ranks)
    shifts[ranks] = dam_shift_run(f"dam_strain_np{ranks}", "{beta: 0.02, speed: local, strain_length: 0.5, correct_velocity: false}", ranks) - ref
big = np.abs(shifts[1]).max()
d = np.abs(shifts[1] - shifts[2]).max()
t.check(big > 0 and d < 1e-9 * big, f"dam break, correct_velocity: false: shifts at 1 and 2 ranks within {d:.1e} m (largest shift {big:.2e} m)")

bad = variant("bad_global", f"{{beta: 0.02, strain_length: {LEN}}}")
r = t.run(a, bad, 1, os.path.join(a.work, "bad_global"), expect_code=2)
t.check("strain_length" in r.stderr and "speed: local" in r.stderr and "bad_global.yaml" in r.stderr,
        "strain_length with the global speed: " + next((l for l in r.stderr.splitlines() if "cpm: error" in l), "(no cpm: error line)"))
t.done()
