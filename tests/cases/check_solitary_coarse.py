"""The coarse breakwater case (input/solitary_coarse.yaml) to 5 s at 1 and 2 ranks: it completes,
no particle passes a wall or enters the breakwater, and K_T and K_R at 2 ranks lie within 1 %
of 1 rank (slow test)."""
import os
import cpmtest as t

a = t.args()
res = {}
for ranks in (1, 2):
    out = os.path.join(a.work, f"np{ranks}")
    # about 55 min at 1 rank and 25 min at 2 on this machine: the default 900 s limit stopped it
    t.run(a, os.path.join(t.ROOT, "input", "solitary_coarse.yaml"), ranks, out, timeout=3 * 3600)
    s = t.summary(out)
    g = s["results"]["gauges"]
    res[ranks] = g
    t.check(s["status"] == "completed" and s["time"] >= 5.0 - 1e-9, f"{ranks} rank(s): reached t = {s['time']:.3f} s")
    t.check(s["wall_crossings"] == 0, f"{ranks} rank(s): wall crossings {s['wall_crossings']}")
    t.check(s["results"]["structures"]["particles_entered"] == 0,
            f"{ranks} rank(s): particles into the breakwater {s['results']['structures']['particles_entered']}")
    print(f"{ranks} rank(s): K_T = {g['K_T']:.4f}, K_R = {g['K_R']:.4f}, H_i = {g['H_incident']:.4f} m")
for k in ("K_T", "K_R"):
    d = abs(res[2][k] - res[1][k]) / res[1][k]
    t.check(d < 0.01, f"{k}: 1 rank {res[1][k]:.4f}, 2 ranks {res[2][k]:.4f}: {100*d:.2f} % (< 1 %)")
t.done()
