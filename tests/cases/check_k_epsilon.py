"""The k-epsilon closure of parts.viscosity (`k_epsilon: {k_init, nut_init}`) in still water: the
hydrostatic tank of case_hydrostatic, seeded with k0 = 1e-4 m^2/s^2 and nu_t0 = 1e-6 m^2/s
(eps0 = C_mu k0^2 / nu_t0, k0 / eps0 = 0.111 s), run 0.5 s. The water does not move, so there is
no production (P = nu_t |S| |w|), and a uniform field has no diffusion (the MPS Laplacian of a
constant is zero, walls and the free surface add no flux): every particle's k follows decaying
homogeneous turbulence, k(t) = k0 (1 + (C2 - 1) t eps0 / k0)^(-1 / (C2 - 1)). summary.json's
k_mean must be that within 1 % (the point-implicit sources are first order in dt; 1e-3 s here),
the same at 1 and 2 ranks to 1e-9; no particle-step's diffusion is limited, and the largest k is the
seed after one step's decay. A bad combination
(k_epsilon with mixing_length, or with `rate`) fails with a one-line error naming the key."""
import os
import cpmtest as t
import h5util
import numpy as np

a = t.args()
src = open(t.case("hydrostatic.yaml")).read().replace("time: {end: 2.0, dt: 0.001}", "time: {end: 0.5, dt: 0.001}")
t.check("end: 0.5" in src, "hydrostatic tank shortened to 0.5 s")
C_MU, C2 = 0.09, 1.92
k0, nut0, T = 1e-4, 1e-6, 0.5
e0 = C_MU * k0 * k0 / nut0
want = k0 * (1 + (C2 - 1) * T * e0 / k0) ** (-1 / (C2 - 1))


def case(name, visc):
    path = os.path.join(a.work, f"{name}.yaml")
    open(path, "w").write(src.replace("parts:\n", f"parts:\n  viscosity: {{{visc}}}\n", 1))
    return path


path = case("ke", f"nu: 1.0e-6, free_surface: mps, k_epsilon: {{k_init: {k0}, nut_init: {nut0}}}")
open(path, "a").write("fields: {interval: 0.25, names: [kind, global_id, tke, dissipation, eddy_viscosity]}\n")
res = {}
for n in (1, 2):
    out = os.path.join(a.work, f"ke_np{n}")
    t.run(a, path, n, out)
    s = t.summary(out)
    ke = s["results"]["viscosity"]["k_epsilon"]
    res[n] = ke["k_mean"]
    t.check(s["status"] == "completed" and abs(ke["k_mean"] / want - 1) < 0.01,
            f"{n} rank(s): k_mean {ke['k_mean']:.6e} vs decaying turbulence {want:.6e} "
            f"({100 * (ke['k_mean'] / want - 1):+.3f} %)")
    # The largest k of the run is that after the first step, k0 / (1 + dt eps0 / k0).
    k1 = k0 / (1 + 1e-3 * e0 / k0)
    t.check(ke["diffusion_limited"] == 0 and abs(ke["k_max"] / k1 - 1) < 1e-6,
            f"{n} rank(s): diffusion limited {ke['diffusion_limited']} times, k_max {ke['k_max']:.6e} "
            f"(after the first step: {k1:.6e})")
    # The field output: every fluid particle's k is the same decayed value (no production, no
    # diffusion), eps follows it, and nu_t = C_mu k^2 / eps (Durbin's bound does not act at rest).
    f = h5util.last_fields(out, ["kind", "tke", "dissipation", "eddy_viscosity"])
    fl = f["kind"] == 0
    kf, ef, nf = f["tke"][fl].ravel(), f["dissipation"][fl].ravel(), f["eddy_viscosity"][fl].ravel()
    spread = float(np.abs(kf / ke["k_mean"] - 1).max())
    nut_err = float(np.abs(nf / (C_MU * kf * kf / ef) - 1).max())
    t.check(len(kf) > 4000 and spread < 1e-3 and nut_err < 0.05,
            f"{n} rank(s): field output, k uniform within {spread:.1e} over {len(kf)} fluid particles; "
            f"nu_t = C_mu k^2 / eps within {nut_err:.1e} (the field's nu_t is of the step's start)")
t.check(abs(res[1] - res[2]) <= 1e-9 * res[1], f"1 and 2 ranks agree ({res[1]:.10e} / {res[2]:.10e})")
for name, visc, key in (("both", "nu: 1.0e-6, mixing_length: 0.01, k_epsilon: {}", "k_epsilon"),
                        ("rate", "nu: 1.0e-6, rate: vorticity, k_epsilon: {}", "rate"),
                        ("unknown", "nu: 1.0e-6, k_epsilon: {k_int: 1.0e-6}", "k_int"),
                        ("tke", "nu: 1.0e-6, mixing_length: 0.01}\nfields: {interval: 0.1, names: [tke]", "k_epsilon")):
    r = t.run(a, case(name, visc), 1, os.path.join(a.work, name), ["--max-steps", "1"], expect_code=None)
    msg = r.stdout + r.stderr
    t.check(r.returncode != 0 and key in msg, f"{name}: exit {r.returncode}, the message names {key}")
t.done()
