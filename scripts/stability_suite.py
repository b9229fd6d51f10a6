#!/usr/bin/env python3
"""Stability on stiff and extreme cases (issue 5): runs every case of input/stability/ to its end
time and records, from diagnostics.csv and summary.json,

  steps, outcome, pressure noise (max after start-up, / rho g h), volume drift (max |PND drift|
  of the interior), energy created beyond the work put in ((E(t) - E(0) - W(t)) / rho g h^3,
  max over the run), kinetic energy after start-up (/ rho g h^3), minimum neighbour distance
  [L0], particles through walls, WLS fallbacks, KSP failures, dt reductions,

and the case's own figures (probe peaks, K_T, the viscous-limit warning). Writes
OUT/stability.csv and OUT/stability.md (the table of docs/stability.md).

  scripts/stability_suite.py             # the full cases (about 20 min on 2 cores)
  scripts/stability_suite.py --short     # the ctest's short versions (a few minutes)
  scripts/stability_suite.py --cases still_water,splash

Standard library only (the ctest imports it).
"""
import argparse
import csv
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cpmio import read_csv, run_cpm, study_args  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RHO, G = 1000.0, 9.81




class Case:
    """One stability case: an input, edits for variants, the depth scale h and the start-up time."""

    def __init__(self, name, yaml, h, startup, edits=(), short_edits=(), ranks=2, checks=None, note=""):
        self.name, self.yaml, self.h, self.startup = name, yaml, h, startup
        self.edits, self.short_edits, self.ranks = list(edits), list(short_edits), ranks
        self.checks = checks or (lambda r: [])
        self.note = note

    def text(self, short):
        s = open(os.path.join(ROOT, self.yaml)).read()
        for pat, rep in self.edits + (self.short_edits if short else []):
            s, n = re.subn(pat, rep, s, count=1)
            if n != 1:
                raise RuntimeError(f"{self.name}: edit {pat!r} matched nothing in {self.yaml}")
        return s


def end_time(pat):
    return (r"end:\s*[0-9.]+", f"end: {pat}")


def short_flume(paddle, end):
    """The short version's flume for the steep solitary waves: the paddle moved to x = PADDLE and
    the end wall to x = END (m; the breakwater's seaward face at x = 0), so that the wave reaches
    the breakwater and breaks sooner with fewer particles. The full suite keeps the input's flume."""
    lo, hi = f"{paddle - 0.05:g}", f"{end + 0.05:g}"
    return [(r"lo:\s*\[-2\.55,", f"lo: [{lo},"), (r"hi:\s*\[1\.55,", f"hi: [{hi},"),
            (r"lo:\s*\[-2\.5,\s*0\.0\],\s*hi:\s*\[1\.5,", f"lo: [{paddle:g}, 0.0], hi: [{end:g},"),
            (r"point:\s*\[-2\.5,", f"point: [{paddle:g},"), (r"point:\s*\[1\.5,", f"point: [{end:g},")]


def family(stem, yaml, h, startup, key, values, short_end, note):
    """Cases of one input that differ in one key: STEM_VALUE with `key: VALUE`."""
    return [Case(f"{stem}_{v}", yaml, h, startup, edits=[(rf"{key}:\s*[0-9.]+", f"{key}: {v}")],
                 short_edits=[end_time(short_end)], note=note.format(v)) for v in values]


def still_checks(r):
    return [(r["ke_after_startup"] < 1e-6, f"kinetic energy after start-up {r['ke_after_startup']:.2e} rho g h^3 < 1e-6"),
            (r["volume_drift"] < 0.005, f"volume drift {100 * r['volume_drift']:.3f} % < 0.5 %")]


def completed(r):
    return [(r["status"] == "completed", f"ran to its end ({r['status']})"),
            (r["nan"] == 0, "no NaN in the diagnostics")]


# The steep waves' short versions: the paddle 1.2 m and the end wall 1.0 m from the breakwater
# (2.5 and 1.5 m in the input), to t = 1.8 s: the crest passes E1 at 0.83 s and E3 at 1.52 s and
# begins to break behind the breakwater (H/h = 0.7 at 5 mm: 12,320 particles, 2,078 steps, 213 s
# at 2 ranks; the full-flume short version to 2.2 s, which ended as the crest crossed the
# breakwater, took 22,400 particles and about 9 min). E1 then lies 3.9 h from the paddle, so its
# crest is lower (0.097 against 0.110 m at 0.7; 0.078 m at 0.6).
SHORT_STEEP = short_flume(-1.2, 1.0) + [end_time("1.8")]

CASES = [
    Case("still_water", "input/stability/still_water.yaml", 0.4, 1.0,
         short_edits=[end_time("3.0")], checks=still_checks,
         note="lattice tank, 20,000 steps"),
    *family("perturbed", "input/stability/perturbed.yaml", 0.4, 1.0, "perturbation", ("0.2", "0.3"), "1.0",
            "still water from a lattice perturbed by {} L0"),
    Case("dambreak_wall", "input/stability/dambreak_wall.yaml", 0.1143, 0.0,
         short_edits=[end_time("0.25")], note="dam break striking the far wall, probes on it"),
    *family("courant", "input/stability/courant.yaml", 0.1143, 0.0, "courant", ("0.25", "0.5", "1.0"), "0.2",
            "dam break, Courant {}"),
    Case("stiff_viscous", "input/stability/stiff_viscous.yaml", 0.1143, 0.0,
         short_edits=[end_time("0.1")], note="nu = 0.02 m^2/s: the explicit viscous limit binds"),
    Case("stiff_viscous_implicit", "input/stability/stiff_viscous.yaml", 0.1143, 0.0,
         edits=[(r"viscosity:\s*\{nu:\s*0\.02\}", "viscosity: {nu: 0.02, implicit: true}")],
         short_edits=[end_time("0.1")], note="the same, the viscous term implicit: no limit, dt from the Courant number"),
    Case("splash", "input/stability/splash.yaml", 0.4, 0.0,
         short_edits=[end_time("0.5")], note="isolated droplets falling on still water"),
    Case("steep_solitary_0.6", "input/stability/steep_solitary.yaml", 0.14, 0.0,
         short_edits=SHORT_STEEP, note="H/h = 0.6 over the breakwater, L0 = 0.01 m"),
    # At the breaking limit (E1 crest 0.75-0.8 h) L0 = 0.01 m leaves 10 particles in the crest and the
    # scheme makes 0.19-0.24 rho g h^3 beyond the work (the check allows 0.095); at 0.005 m 0.064 /
    # 0.167 at 1 / 2 ranks (after the breaking); at 0.005 m with the mixing-length closure 0.061 /
    # 0.062, the same check (docs/stability.md). So this case runs at h/L0 = 28 with the closure.
    Case("steep_solitary_0.7", "input/stability/steep_solitary.yaml", 0.14, 0.0,
         edits=[(r"height:\s*0\.084", "height: 0.098"), (r"spacing:\s*0\.01\}", "spacing: 0.005}"),
                (r"\nparts:\n", "\nparts:\n  viscosity: {nu: 1.0e-6, mixing_length: 0.004}\n")],
         short_edits=SHORT_STEEP,
         note="H/h = 0.7 over the breakwater, L0 = 0.005 m"),
]
BY_NAME = {c.name: c for c in CASES}
# The cases the method passes today (the ctest case_stability); any others are open problems
# (docs/stability.md), run by hand with --cases.
OPEN = []
PASSING = [c.name for c in CASES if c.name not in OPEN]




def run_case(case, out_root, cpm, mpiexec, short, timeout):
    d = os.path.join(out_root, case.name)
    os.makedirs(d, exist_ok=True)
    inp = os.path.join(d, "input.yaml")
    open(inp, "w").write(case.text(short))
    code, log = run_cpm(mpiexec, case.ranks, cpm, inp, d, timeout)
    return d, code, log


def measure(case, d, code, log):
    s = json.load(open(os.path.join(d, "summary.json"))) if os.path.exists(os.path.join(d, "summary.json")) else {}
    c = read_csv(os.path.join(d, "diagnostics.csv"))
    h = case.h
    eref = RHO * G * h ** 3
    t = c["time"]
    E = [k + p for k, p in zip(c["kinetic_energy"], c["potential_energy"])]
    work_t, work_w = [], []
    wm = os.path.join(d, "wavemaker.csv")
    if os.path.exists(wm):
        w = read_csv(wm)
        work_t, work_w = w["time"], w["work"]
        if "push_work" in w:  # the paddle's push-back energy belongs to the work put in
            work_w = [a + b for a, b in zip(w["work"], w["push_work"])]

    def work_at(x):
        if not work_t or x <= work_t[0]:
            return 0.0
        for i in range(1, len(work_t)):
            if work_t[i] >= x:
                f = (x - work_t[i - 1]) / (work_t[i] - work_t[i - 1])
                return work_w[i - 1] + f * (work_w[i] - work_w[i - 1])
        return work_w[-1]
    after = [i for i, x in enumerate(t) if x >= case.startup and i > 0]
    nan = sum(1 for col in c.values() for v in col if isinstance(v, float) and math.isnan(v))
    r = {
        "case": case.name,
        "status": s.get("status", f"exit {code}"),
        "exit": code,
        "steps": s.get("steps", int(c["step"][-1]) if c["step"] else 0),
        "end_time": t[-1] if t else 0.0,
        "particles": s.get("particles", 0),
        "wall_seconds": s.get("wall_seconds", float("nan")),
        "pressure_noise": max((c["pressure_noise"][i] for i in after), default=0.0) / (RHO * G * h),
        # the Voronoi density drift of the interior (the PND drift of older outputs is biased by disorder)
        "volume_drift": max((abs(c["density_drift" if "density_drift" in c else "pnd_drift"][i]) for i in after),
                            default=0.0),
        "energy_created": max((E[i] - E[0] - work_at(t[i]) for i in range(len(t))), default=0.0) / eref,
        "ke_after_startup": max((c["kinetic_energy"][i] for i in after), default=0.0) / eref,
        "work_in": (work_w[-1] / eref) if work_w else 0.0,
        "min_distance": min((v for v in c["min_distance"][1:] if not math.isnan(v)), default=float("nan")),
        "wall_crossings": s.get("wall_crossings", int(sum(c["wall_crossings"]))),
        "wls_fallbacks": s.get("wls_fallbacks", int(sum(c["wls_fallbacks"]))),
        "ksp_failures": s.get("ksp_failures", int(c["ksp_failures"][-1]) if c["ksp_failures"] else 0),
        "ksp_fallbacks": s.get("ksp_fallbacks", 0),  # solves the fallback solver rescued (ppe_fallback_)
        "dt_reductions": s.get("dt_reductions", int(c["dt_reductions"][-1]) if c["dt_reductions"] else 0),
        "nan": nan,
        "viscous_warning": int("explicit viscous limit" in log),
        "diagnosis": "",
    }
    if r["status"] != "completed":
        m = re.search(r"cpm: (error|failure)[^\n]*", log) or re.search(r"[^\n]*(failed|did not converge)[^\n]*", log)
        r["diagnosis"] = m.group(0)[:200] if m else log.strip().splitlines()[-1][:200] if log.strip() else ""
    probes = s.get("results", {}).get("probes", {})
    if probes:
        best = max(probes.items(), key=lambda kv: kv[1]["peak_pressure"] if kv[1]["peak_pressure"] is not None else -1)
        r["probe_peak"] = f"{best[0]} {best[1]['peak_pressure']:.0f} Pa at {best[1]['peak_time']:.4f} s"
    g = s.get("results", {}).get("gauges", {})
    if "crests" in g:
        r["crests"] = " ".join(f"{n} {v['crest_height']:.4f}" for n, v in g["crests"].items())
    return r


def checks_for(case, r):
    out = completed(r)
    out.append((r["wall_crossings"] == 0, f"wall crossings {r['wall_crossings']}"))
    out.append((r["energy_created"] < 0.05 * max(1.0, r["work_in"]) + 1e-3,
                f"energy created beyond the work in {r['energy_created']:.2e} rho g h^3"))
    if case.name == "stiff_viscous":
        out.append((r["viscous_warning"] == 1, "the viscous-limit warning was given"))
    if case.name == "stiff_viscous_implicit":
        out.append((r["viscous_warning"] == 0, "no viscous-limit warning (the term is implicit)"))
    out += case.checks(r)
    return out


FIELDS = ["case", "status", "exit", "steps", "end_time", "particles", "wall_seconds", "pressure_noise", "volume_drift",
          "energy_created", "ke_after_startup", "work_in", "min_distance", "wall_crossings", "wls_fallbacks",
          "ksp_failures", "ksp_fallbacks", "dt_reductions", "viscous_warning", "nan", "probe_peak", "crests", "diagnosis", "checks"]


def suite(names, out_root, cpm, mpiexec, short=False, timeout=3600, log=print):
    rows = []
    for n in names:
        case = BY_NAME[n]
        d, code, text = run_case(case, out_root, cpm, mpiexec, short, timeout)
        r = measure(case, d, code, text)
        ch = checks_for(case, r)
        r["checks"] = "pass" if all(ok for ok, _ in ch) else "FAIL: " + "; ".join(w for ok, w in ch if not ok)
        r["_checks"] = ch
        rows.append(r)
        log(f"{n:20s} {r['status']:10s} {r['steps']:6d} steps  noise {r['pressure_noise']:.2e}  drift {r['volume_drift']:.2e}  "
            f"E+ {r['energy_created']:+.2e}  dmin {r['min_distance']:.3f}  crossings {r['wall_crossings']}  "
            f"fallbacks {r['wls_fallbacks']}  ksp fail {r['ksp_failures']} (rescued {r['ksp_fallbacks']})  dt red. {r['dt_reductions']}  {r['checks']}")
    return rows


def merge_previous(rows, out_root):
    """Rows of cases not run this time, from the stability.csv already in out_root (so that
    --cases can redo some cases of a table); in the suite's case order."""
    path = os.path.join(out_root, "stability.csv")
    if not os.path.exists(path):
        return rows
    done = {r["case"] for r in rows}
    old = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["case"] in done or r["case"] not in BY_NAME:
                continue
            for k in FIELDS:
                v = r.get(k, "")
                try:
                    r[k] = int(v) if k in ("exit", "steps", "particles", "wall_crossings", "wls_fallbacks", "ksp_failures",
                                           "ksp_fallbacks", "dt_reductions", "viscous_warning", "nan") else float(v)
                except ValueError:
                    r[k] = v
            old[r["case"]] = r
    allrows = {r["case"]: r for r in rows}
    allrows.update(old)
    return [allrows[c.name] for c in CASES if c.name in allrows]


def write(rows, out_root):
    os.makedirs(out_root, exist_ok=True)
    rows = merge_previous(rows, out_root)
    with open(os.path.join(out_root, "stability.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    with open(os.path.join(out_root, "stability.md"), "w") as f:
        f.write("| case | outcome | checks | steps | p noise [ρgh] | vol. drift | E created [ρgh³] | E_k after start [ρgh³] | "
                "d_min [L0] | through walls | WLS fallbacks | KSP failures | Δt reductions | case figures |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            extra = "; ".join(x for x in (r.get("probe_peak", ""), r.get("crests", ""),
                                          "viscous-limit warning" if r["viscous_warning"] else "") if x)
            outcome = r["status"]
            if outcome.startswith("failed"):
                outcome = f"failed near t = {float(r['end_time']):.2f} s: " + outcome.split(":", 1)[-1].split(" in step")[0].strip()
            fb = r.get("ksp_fallbacks", 0)
            rescued = f" (+{fb} rescued by the fallback solver)" if isinstance(fb, int) and fb > 0 else ""
            checks = r["checks"] if r["checks"] == "pass" else \
                ("FAIL: stopped before its end" if r["status"] != "completed" else r["checks"])
            f.write(f"| {r['case']} | {outcome} | {checks} | {r['steps']} | "
                    f"{r['pressure_noise']:.2e} | {100 * r['volume_drift']:.2f} % | {r['energy_created']:+.2e} | "
                    f"{r['ke_after_startup']:.1e} | {r['min_distance']:.3f} | {r['wall_crossings']} | {r['wls_fallbacks']} | "
                    f"{r['ksp_failures']}{rescued} | {r['dt_reductions']} | {extra} |\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parse = study_args(p, list(BY_NAME), ROOT, "stability")
    p.add_argument("--short", action="store_true", help="the short versions of the ctest")
    p.add_argument("--table-only", action="store_true", help="rewrite stability.md from OUT/stability.csv, run nothing")
    a, names = parse()
    if a.table_only:
        write([], a.out)
        print(f"wrote {os.path.join(a.out, 'stability.md')}")
        return
    rows = suite(names, a.out, a.cpm, a.mpiexec, a.short)
    write(rows, a.out)
    print(f"wrote {os.path.join(a.out, 'stability.csv')} and stability.md")
    sys.exit(0 if all(r["checks"] == "pass" for r in rows) else 1)


if __name__ == "__main__":
    main()
