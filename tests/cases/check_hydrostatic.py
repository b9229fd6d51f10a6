"""Hydrostatic tank at 1 and 2 ranks (and perturbed): pressure against rho g (y_top - y), still
water stays still, and the same answer at both rank counts."""
import os
import cpmtest as t

a = t.args()
res = {}
for ranks in (1, 2):
    out = os.path.join(a.work, f"np{ranks}")
    t.run(a, t.case("hydrostatic.yaml"), ranks, out)
    s = t.summary(out)
    h = s["results"]["hydrostatic_check"]
    res[ranks] = h
    t.check(h["pressure_l2_error"] < 0.01, f"{ranks} rank(s): interior pressure L2 error {h['pressure_l2_error']:.3e} rho g h < 1e-2")
    t.check(h["vmax_end"] < 0.005, f"{ranks} rank(s): max |v| after 2 s {h['vmax_end']:.3e} sqrt(gh) < 5e-3")
    t.check(s["steps"] == 2000 and s["status"] == "completed", f"{ranks} rank(s): completed {s['steps']} steps")
d = abs(res[1]["pressure_l2_error"] - res[2]["pressure_l2_error"])
t.check(d < 1e-4, f"1 vs 2 ranks: pressure error differs by {d:.2e} rho g h (< 1e-4)")
t.check(abs(res[1]["y_top"] - res[2]["y_top"]) < 1e-6, f"1 vs 2 ranks: same surface height {res[1]['y_top']:.6f} / {res[2]['y_top']:.6f} m")

out = os.path.join(a.work, "perturbed")
t.run(a, t.case("hydrostatic_perturbed.yaml"), 2, out)
h = t.summary(out)["results"]["hydrostatic_check"]
t.check(h["vmax_end"] < 0.01 and h["vmax_after_settle"] < 0.01,
        f"perturbed 0.02 L0: max |v| {h['vmax_end']:.3e} at end, {h['vmax_after_settle']:.3e} after 0.5 s (< 1e-2 sqrt(gh))")
t.check(h["pressure_l2_error"] < 0.01, f"perturbed 0.02 L0: pressure L2 error {h['pressure_l2_error']:.3e} rho g h < 1e-2")
t.done()
