"""Dam break against Martin & Moyce (1952), a = 2.25 in: the front of the connected water, with
the plain error, the best time shift and the error after it (T <= 3); convergence of Z(T = 2.5)
from a/20 to a/40; the 2-rank front within 1 % of the 1-rank front."""
import os
import cpmtest as t

a = t.args()
yaml = os.path.join(t.ROOT, "input", "dambreak.yaml")
L0_40 = 0.05715 / 40
runs = {}
for name, ranks, L0 in (("a20", 1, 2 * L0_40), ("a40", 1, L0_40), ("a40_np2", 2, L0_40)):
    out = os.path.join(a.work, name)
    # The same input at another spacing: a copy with the spacing replaced.
    text = open(yaml).read().replace("spacing: 0.00142875", f"spacing: {L0!r}")
    text = text.replace("reference: data/", "reference: " + os.path.join(t.ROOT, "input", "data") + "/")
    path = os.path.join(a.work, name + ".yaml")
    open(path, "w").write(text)
    t.run(a, path, ranks, out)
    runs[name] = t.summary(out)["results"]["surge_front"]
    f = runs[name]
    print(f"{name}: plain {100*f['error_plain']:.2f} %, shift {f['best_shift_T']:.3f}, after shift {100*f['error_shifted']:.2f} %, Z(2.5) {f['Z_at_T_probe']:.4f}")

f = runs["a40"]
t.check(0.10 < f["error_plain"] < 0.25, f"a/40: plain error {100*f['error_plain']:.2f} % (an incompressible model leads the experiment by 13-20 %)")
t.check(0.25 <= f["best_shift_T"] <= 0.35, f"a/40: best time shift dT = {f['best_shift_T']:.3f} in [0.25, 0.35]")
t.check(f["error_shifted"] <= 0.02, f"a/40: error after the shift {100*f['error_shifted']:.2f} % <= 2 %")
z20, z40 = runs["a20"]["Z_at_T_probe"], runs["a40"]["Z_at_T_probe"]
t.check(abs(z20 - z40) / z40 < 0.02, f"Z(T=2.5) a/20 {z20:.4f} -> a/40 {z40:.4f}: change {100*abs(z20-z40)/z40:.2f} % < 2 %")
z2 = runs["a40_np2"]["Z_at_T_probe"]
t.check(abs(z2 - z40) / z40 < 0.01, f"a/40 at 2 ranks Z(T=2.5) {z2:.4f} vs 1 rank {z40:.4f}: {100*abs(z2-z40)/z40:.2f} % < 1 %")
t.done()
