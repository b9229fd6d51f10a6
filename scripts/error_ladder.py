#!/usr/bin/env python3
"""Error against run time (issue 5): runs each case over a ladder of resolutions (each level
halves L0) and rank counts, and writes

  OUT/ladder.csv         case, L0, ranks, particles, steps, wall time, every error measure
  OUT/ladder_orders.csv  observed order of each measure between neighbouring levels
  OUT/ladder.png         log-log error against wall time, one panel per case (needs matplotlib)

Cases (inputs under input/ladder/ and input/): hydrostatic (lattice tank), dambreak (Martin &
Moyce), standing_wave (closed tank, linear theory), solitary (Grimshaw's wave in a flat flume),
breakwater (Ren et al. 2019, K_T and K_R), breakwater_gentle (a solitary wave that does not break
over a submerged block: K_T and K_R with an observed order), breakwater_short (the paper's block
in a short flume with Grimshaw's wave put in, K_T down to 1.25 mm; not in the default set). A run whose summary.json is already there with the
same input and the same cpm binary (sha256) is not run again (--force to redo), so a study can
be resumed or extended; the rows of the cases not run this time are kept from OUT/ladder.csv (so
`--cases breakwater` redoes that case and leaves the others' rows as they were).

  scripts/error_ladder.py                       # every case but breakwater_short, default ladders
  scripts/error_ladder.py --cases dambreak --levels 4 --ranks 1,2
  scripts/error_ladder.py --quick               # the small ladders of the ctest (minutes)
  scripts/error_ladder.py --cases breakwater_short --out OUT   # 5 / 2.5 / 1.25 mm, about 2 h

The run and measure code uses the Python standard library only (the ctest imports it);
matplotlib is needed for the PNG alone.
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
G = 9.81


# ---------------------------------------------------------------------------------------------
# Reading outputs



def extrema(t, y):
    """Local extrema (t, y) of a sampled series, the vertex of a parabola through each."""
    out = []
    for i in range(1, len(y) - 1):
        if (y[i] - y[i - 1]) * (y[i + 1] - y[i]) < 0:
            d = y[i - 1] - 2 * y[i] + y[i + 1]
            s = 0.5 * (y[i - 1] - y[i + 1]) / d if d != 0 else 0.0
            s = max(-0.5, min(0.5, s))
            out.append((t[i] + s * (t[i + 1] - t[i]), y[i] - 0.25 * (y[i - 1] - y[i + 1]) * s))
    return out


def zero_crossings(t, y):
    return [t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
            for i in range(len(y) - 1) if y[i] * y[i + 1] < 0]


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    w = (x - xs[lo]) / (xs[hi] - xs[lo])
    return ys[lo] * (1 - w) + ys[hi] * w


# ---------------------------------------------------------------------------------------------
# Reference solutions

def grimshaw(h, H):
    """(eta(X), celerity, decay) of Grimshaw's third-order solitary wave (numerics ref., Sec. 7)."""
    e = H / h
    alpha = math.sqrt(0.75 * e) * (1 - 5 * e / 8 + 71 * e * e / 128)
    c = math.sqrt(G * h) * math.sqrt(1 + e - e * e / 20 - 3 * e ** 3 / 70)

    def eta(X):
        a = alpha * X / h
        s2 = 1 / math.cosh(a) ** 2
        q2 = math.tanh(a) ** 2
        return h * (e * s2 - 0.75 * e * e * s2 * q2 + e ** 3 * (0.625 * s2 * q2 - 101 / 80 * s2 * s2 * q2))
    return eta, c, alpha / h


def standing_wave_period(L_wave, h):
    k = 2 * math.pi / L_wave
    return 2 * math.pi / math.sqrt(G * k * math.tanh(k * h))


# ---------------------------------------------------------------------------------------------
# Cases: an input, a ladder of spacings, and the measures of one run (and across runs).

# The breakwater inputs' keys that follow L0: parts.shifting.beta (beta / L0 fixed) and
# parts.collision.contact_time (L0 / (5 m/s)); docs/input.md.
FLUME_L0_KEYS = ("beta", "contact_time")


class Case:
    name = ""
    yaml = ""
    levels = []        # L0, coarsest first
    quick = []         # the ctest's small ladder
    ranks = [1]
    quick_ranks = None  # the rank counts of the small ladder (None: the same as ranks)
    dt_keys = ("dt", "dt_max")  # scaled with L0 (the step follows the spacing)
    l0_keys = ()       # further keys scaled with L0: FLUME_L0_KEYS for the breakwater inputs
    expect = {}        # measure -> the least observed order the method should give (ctest)
    timeout = None     # [s] per run, instead of the ladder's

    def text(self, L0):
        src = open(os.path.join(ROOT, self.yaml)).read()
        base = float(re.search(r"spacing:\s*([0-9.eE+-]+)", src).group(1))
        out = re.sub(r"spacing:\s*[0-9.eE+-]+", f"spacing: {L0!r}", src, count=1)
        for key in self.dt_keys + tuple(self.l0_keys):
            m = re.search(rf"\b{key}:\s*([0-9.eE+-]+)", out)
            if m:
                out = out[:m.start(1)] + repr(float(m.group(1)) * L0 / base) + out[m.end(1):]
        out = out.replace("reference: data/", "reference: " + os.path.join(ROOT, "input", "data") + "/")
        return out + "output: {log_interval: 0}\n" if "output:" not in out else \
            re.sub(r"output:\s*\{[^}]*\}", "output: {log_interval: 0}", out)

    def measure(self, out, summary, L0):
        return {}

    def cross(self, runs):
        """Measures against the finest run of the same rank count: {(L0, ranks): {name: value}}."""
        return {}


class Hydrostatic(Case):
    name = "hydrostatic"
    yaml = "input/ladder/hydrostatic.yaml"
    levels = [0.04, 0.02, 0.01, 0.005]
    quick = [0.04, 0.02, 0.01]
    ranks = [1, 2]
    quick_ranks = [2]  # 1 against 2 ranks is case_hydrostatic's check
    dt_keys = ()
    expect = {"pressure_l2_depth": 0.9}

    def measure(self, out, s, L0):
        r = s["results"]["hydrostatic_check"]
        return {"pressure_l2_depth": r["pressure_l2_error_depth"], "pressure_l2_top_row": r["pressure_l2_error"],
                "speed": r["vmax_after_settle"]}


class DamBreak(Case):
    name = "dambreak"
    yaml = "input/dambreak.yaml"
    a = 0.05715
    levels = [a / 10, a / 20, a / 40, a / 80]
    quick = [a / 10, a / 20, a / 40]
    ranks = [1, 2]
    quick_ranks = [2]  # 1 against 2 ranks is case_dambreak's check
    expect = {"front_vs_finest": 0.5}

    def measure(self, out, s, L0):
        r = s["results"]["surge_front"]
        return {"front_plain": r["error_plain"], "front_shifted": r["error_shifted"]}

    def cross(self, runs):
        res = {}
        for ranks in {k[1] for k in runs}:
            mine = sorted((k[0], d) for k, d in runs.items() if k[1] == ranks)
            if len(mine) < 2:
                continue
            fT, fZ = self.front(mine[0][1])
            for L0, d in mine[1:]:
                T, Z = self.front(d)
                errs = [abs(interp(T, Z, x) - z) / z for x, z in zip(fT, fZ) if x <= min(3.0, T[-1])]
                res[(L0, ranks)] = {"front_vs_finest": math.sqrt(sum(e * e for e in errs) / len(errs)) if errs else float("nan")}
        return res

    @staticmethod
    def front(d):
        c = read_csv(os.path.join(d, "front.csv"))
        return c["T"], c["Z"]


class StandingWave(Case):
    name = "standing_wave"
    yaml = "input/ladder/standing_wave.yaml"
    levels = [0.02, 0.01, 0.005]
    quick = [0.04, 0.02, 0.01]
    ranks = [2]
    amplitude, wavelength, depth = 0.015, 2.0, 0.48
    # On the mode-1 amplitude the period, the amplitude and its decay fall at first order (orders
    # 0.95-1.28 over 0.04 ... 0.005 m; the finite-amplitude shift of the period at k a = 0.047 is
    # below the 0.08 % left at 5 mm); 0.9 leaves room for the last digit, as for the hydrostatic
    # pressure.
    expect = {"amplitude": 0.9, "decay_per_period": 0.9, "period": 0.9}

    def mode_amplitude(self, c):
        """The surface projected on mode 1: a_1(t) = (2/N) sum_i eta(x_i) cos(pi x_i / L) over the
        midpoint gauges S00.. (exact for the discrete cosines below N); the wall gauge W where an
        older input has no midpoint gauges. A gauge that is dry at a sample is left out of it."""
        names = sorted(k for k in c if re.fullmatch(r"S\d\d", k))
        if not names:
            return c["W"]
        n, L = len(names), self.wavelength / 2  # the tank holds half a wave length
        xs = [(i + 0.5) * L / n for i in range(n)]
        return [(2.0 / n) * sum(c[g][j] * math.cos(math.pi * x / L) for g, x in zip(names, xs)
                                if not math.isnan(c[g][j])) for j in range(len(c["time"]))]

    def measure(self, out, s, L0):
        c = read_csv(os.path.join(out, "gauges.csv"))
        t, y = c["time"], self.mode_amplitude(c)
        T_lin = standing_wave_period(self.wavelength, self.depth)
        zc = zero_crossings(t, y)
        period = 2 * (zc[-1] - zc[0]) / (len(zc) - 1) if len(zc) >= 2 else float("nan")
        ext = [(te, abs(ye)) for te, ye in extrema(t, y) if te > 0.1 * T_lin]
        a1 = ext[0][1] if ext else float("nan")
        # decay per period from a least-squares line through log |extremum| against time
        decay = float("nan")
        if len(ext) >= 3:
            xs = [e[0] for e in ext]
            ys = [math.log(e[1]) for e in ext]
            mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
            slope = sum((x - mx) * (yv - my) for x, yv in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
            decay = 1 - math.exp(slope * T_lin)
        return {"period": abs(period - T_lin) / T_lin, "amplitude": abs(a1 - self.amplitude) / self.amplitude,
                "decay_per_period": abs(decay)}


class Solitary(Case):
    name = "solitary"
    yaml = "input/ladder/solitary_flat.yaml"
    levels = [0.02, 0.01, 0.005]       # --levels 4 adds 0.0025 m (48,000 particles)
    quick = [0.02, 0.01, 0.005]
    ranks = [2]
    h, H = 0.1, 0.02
    l0_keys = ("beta",)  # beta / L0 fixed, as the flume inputs (session 57)
    # observed 0.75 (crest) and 1.04 (shape) between 10 and 5 mm (session 57: the columns of the
    # start hold the wave's water, and the flume inputs' shifting); with the PND density term both
    # diverged (docs/validation.md)
    expect = {"crest": 0.5, "shape": 0.5}

    def measure(self, out, s, L0):
        cr = s["results"]["gauges"]["crests"]
        eta_g, c, kk = grimshaw(self.h, self.H)
        first, last = cr["G25"], cr["G100"]
        cel = (last["x"] - first["x"]) / (last["crest_time"] - first["crest_time"])
        g = read_csv(os.path.join(out, "gauges.csv"))
        t, y = g["time"], g["G100"]
        tc = last["crest_time"]
        errs = [(yv - eta_g(-c * (tv - tc))) / self.H for tv, yv in zip(t, y) if abs(c * (tv - tc)) <= 3 / kk]
        return {"crest": abs(last["crest_height"] - self.H) / self.H, "celerity": abs(cel - c) / c,
                "shape": math.sqrt(sum(e * e for e in errs) / len(errs)) if errs else float("nan")}


def gauge_crests(r, names=("E1", "E3")):
    """The crest heights of the incident and transmitted gauges from summary.json's gauges."""
    cr = r.get("crests", {})
    return {f"{n}_crest": cr.get(n, {}).get("crest_height", float("nan")) for n in names}


class Breakwater(Case):
    name = "breakwater"
    yaml = "input/solitary_coarse.yaml"
    # 0.0025 m (--levels 3) is the paper's resolution: 146,000 particles, hours on 2 cores.
    levels = [0.01, 0.005]
    quick = [0.01]
    ranks = [2]
    dt_keys = ()  # adaptive (Courant 0.25, dt_max 1e-3)
    l0_keys = FLUME_L0_KEYS
    KT, KR = 0.926, 0.177
    cross_keys = ("K_T", "K_R")  # measures compared with the next finer level

    def measure(self, out, s, L0):
        r = s["results"]["gauges"]
        return {"K_T": r.get("K_T", float("nan")), "K_R": r.get("K_R", float("nan")),
                "K_T_vs_paper": abs(r.get("K_T", float("nan")) - self.KT) / self.KT,
                "K_R_vs_paper": abs(r.get("K_R", float("nan")) - self.KR)}

    def cross(self, runs):
        res = {}
        for ranks in {k[1] for k in runs}:
            mine = sorted((k[0], d) for k, d in runs.items() if k[1] == ranks)
            for (L_f, d_f), (L_c, d_c) in zip(mine, mine[1:]):
                f = json.load(open(os.path.join(d_f, "summary.json")))["results"]["gauges"]
                c = json.load(open(os.path.join(d_c, "summary.json")))["results"]["gauges"]
                res[(L_c, ranks)] = {f"{k}_vs_finer": abs(c[k] - f[k]) / f[k] for k in self.cross_keys}
        return res


class BreakwaterShort(Breakwater):
    """The paper's breakwater in a 2.7 m flume with Grimshaw's wave put in at x = -1.2 m
    (input/ladder/breakwater_short.yaml, session 48): K_T down to 1.25 mm in 1.5 h of 2 cores.
    K_T and the crests only: the run ends before K_R's window does."""
    name = "breakwater_short"
    yaml = "input/ladder/breakwater_short.yaml"
    levels = [0.005, 0.0025, 0.00125]
    quick = [0.005]
    ranks = [2]
    dt_keys = ("dt",)  # fixed 1e-3 s at 5 mm, following L0 (the paper's 5e-4 s at 2.5 mm)
    l0_keys = FLUME_L0_KEYS
    timeout = 6 * 3600

    def measure(self, out, s, L0):
        r = s["results"]["gauges"]
        return {"K_T": r.get("K_T", float("nan")),
                "K_T_vs_paper": abs(r.get("K_T", float("nan")) - self.KT) / self.KT, **gauge_crests(r)}

    cross_keys = ("K_T",)


class BreakwaterGentle(Breakwater):
    """A solitary wave that does not break (H/h = 0.2) over a submerged block half the depth high
    (input/ladder/breakwater_gentle.yaml, session 56): the breakwater case's parts and measures
    on a flow that can have an observed order at small sizes. The paper's case has none down to
    2.5 mm in cpm or in OpenFOAM's interFoam (K_T +1.7-1.9 % per halving, docs/validation.md,
    Wave flume, sessions 54-55). Since session 57 (a start whose columns hold the wave's water)
    K_T changes by 7.1 / 3.9 / 2.2 % per halving from 20 to 2.5 mm, three-level orders 0.88 and
    0.84; K_R by 48 / 5.3 / 4.3 %, orders 3.2 and 0.31 (docs/validation.md, Error against run
    time)."""
    name = "breakwater_gentle"
    yaml = "input/ladder/breakwater_gentle.yaml"
    levels = [0.01, 0.005, 0.0025]
    quick = [0.02, 0.01, 0.005]
    ranks = [2]
    dt_keys = ("dt",)  # 1 ms at 5 mm, following L0 (Courant 0.22)
    l0_keys = FLUME_L0_KEYS
    # The change of K_T and K_R to the next finer level (a three-level order) at 20 / 10 / 5 mm:
    # observed 0.88 and 3.2 (session 57); K_T's is 0.84 at 10 / 5 / 2.5 mm too, a steady first
    # order (the hydrostatic and standing-wave cases' too). Session 56 asked for 1.0 of K_T where
    # it measured 2.4, which was the old start's missing water (12 / 7 / 4 % of the wave's at
    # 20 / 10 / 5 mm) being made good, not the block's flow: 0.68 followed at 10 / 5 / 2.5 mm.
    expect = {"K_T_vs_finer": 0.7, "K_R_vs_finer": 1.0}

    def measure(self, out, s, L0):
        r = s["results"]["gauges"]
        return {"K_T": r.get("K_T", float("nan")), "K_R": r.get("K_R", float("nan")), **gauge_crests(r)}


CASES = {c.name: c for c in (Hydrostatic(), DamBreak(), StandingWave(), Solitary(), Breakwater(), BreakwaterGentle(),
                             BreakwaterShort())}


# ---------------------------------------------------------------------------------------------
# Running



_stamps = {}


def binary_stamp(cpm):
    """sha256 of the cpm executable: a cached run counts only if made by the same binary."""
    if cpm not in _stamps:
        import hashlib
        h = hashlib.sha256()
        with open(cpm, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        _stamps[cpm] = h.hexdigest()
    return _stamps[cpm]


def run_one(case, L0, ranks, out_root, cpm, mpiexec, force, timeout):
    d = os.path.join(out_root, case.name, f"L0_{L0:.6g}_np{ranks}")
    os.makedirs(d, exist_ok=True)
    text = case.text(L0)
    inp = os.path.join(d, "input.yaml")
    summ = os.path.join(d, "summary.json")
    stamp = os.path.join(d, "cpm.sha256")
    same = (os.path.exists(summ) and os.path.exists(inp) and open(inp).read() == text and
            os.path.exists(stamp) and open(stamp).read().strip() == binary_stamp(cpm))
    if not force and same:
        s = json.load(open(summ))
        if s.get("status") == "completed":
            return d, s, True
    open(inp, "w").write(text)
    if os.path.exists(summ):
        os.remove(summ)
    open(stamp, "w").write(binary_stamp(cpm) + "\n")
    code, log = run_cpm(mpiexec, ranks, cpm, inp, d, timeout)
    if not os.path.exists(summ):
        # No summary (an internal error, a timeout): a failed rung with what is known.
        return d, {"status": f"exit {code}: {log.strip().splitlines()[-1][:200] if log.strip() else ''}",
                   "particles": 0, "steps": 0, "wall_seconds": float("nan")}, False
    return d, json.load(open(summ)), False


def orders(rows, case_name, measures):
    """Observed order between neighbouring spacings (same ranks): log(e_c / e_f) / log(L_c / L_f)."""
    out = []
    for ranks in sorted({r["ranks"] for r in rows if r["case"] == case_name}):
        mine = sorted((r for r in rows if r["case"] == case_name and r["ranks"] == ranks), key=lambda r: -r["L0"])
        for m in measures:
            for c, f in zip(mine, mine[1:]):
                ec, ef = c.get(m), f.get(m)
                if ec is None or ef is None or not (ec > 0 and ef > 0) or math.isnan(ec) or math.isnan(ef):
                    continue
                out.append({"case": case_name, "measure": m, "ranks": ranks, "L0_coarse": c["L0"], "L0_fine": f["L0"],
                            "order": math.log(ec / ef) / math.log(c["L0"] / f["L0"])})
    return out


def ladder(case_names, out_root, cpm, mpiexec, quick=False, levels=None, ranks=None, force=False,
           timeout=7200, log=print):
    rows = []
    for name in case_names:
        case = CASES[name]
        spacings = case.quick if quick else case.levels
        if levels:
            spacings = spacings[:levels] if levels <= len(spacings) else \
                spacings + [spacings[-1] / 2 ** k for k in range(1, levels - len(spacings) + 1)]
        dirs = {}
        for L0 in spacings:
            for nr in (ranks or (case.quick_ranks if quick and case.quick_ranks else case.ranks)):
                d, s, cached = run_one(case, L0, nr, out_root, cpm, mpiexec, force, case.timeout or timeout)
                row = {"case": name, "L0": L0, "ranks": nr, "particles": s["particles"], "steps": s["steps"],
                       "wall_seconds": s["wall_seconds"], "status": s["status"]}
                if s["status"] == "completed":
                    row.update(case.measure(d, s, L0))
                    dirs[(L0, nr)] = d
                else:
                    row["status"] = "failed"
                    row["diagnosis"] = s["status"][:300]
                rows.append(row)
                log(f"{name:14s} L0 {L0:.5g} np {nr}: {s['particles']} particles, {s['steps']} steps, "
                    f"{s['wall_seconds']:.1f} s{' (cached)' if cached else ''}  " +
                    "  ".join(f"{k} {v:.4g}" for k, v in row.items() if k not in
                              ("case", "L0", "ranks", "particles", "steps", "wall_seconds", "status", "diagnosis")))
        for key, extra in case.cross(dirs).items():
            for r in rows:
                if r["case"] == name and (r["L0"], r["ranks"]) == key:
                    r.update(extra)
    return rows


def merge_previous(rows, out_root):
    """Rows of the cases not run this time, from the ladder.csv already in out_root (so that
    --cases can redo one case of a study and keep the others); in the order of CASES."""
    path = os.path.join(out_root, "ladder.csv")
    if not os.path.exists(path):
        return rows
    done = {r["case"] for r in rows}
    old = []
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["case"] in done or r["case"] not in CASES:
                continue
            row = {}
            for k, v in r.items():
                if v == "" and k not in ("status", "diagnosis"):
                    continue  # a measure this case does not have
                try:
                    row[k] = int(v) if k in ("ranks", "particles", "steps") else float(v)
                except ValueError:
                    row[k] = v
            old.append(row)
    allrows = rows + old
    return [r for name in CASES for r in allrows if r["case"] == name]


def write_outputs(rows, out_root, plot=True):
    os.makedirs(out_root, exist_ok=True)
    fixed = ["case", "L0", "ranks", "particles", "steps", "wall_seconds", "status", "diagnosis"]
    measures = []
    for r in rows:
        for k in r:
            if k not in fixed and k not in measures:
                measures.append(k)
    with open(os.path.join(out_root, "ladder.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fixed + measures)
        w.writeheader()
        for r in rows:
            w.writerow(r)
    ords = []
    for name in dict.fromkeys(r["case"] for r in rows):
        ords += orders(rows, name, [m for m in measures if any(m in r for r in rows if r["case"] == name)])
    with open(os.path.join(out_root, "ladder_orders.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["case", "measure", "ranks", "L0_coarse", "L0_fine", "order"])
        w.writeheader()
        for o in ords:
            w.writerow(o)
    write_markdown(rows, ords, os.path.join(out_root, "ladder.md"))
    if plot:
        plot_ladder(rows, ords, os.path.join(out_root, "ladder.png"))
    return ords


def write_markdown(rows, ords, path):
    """One table per case (the tables of docs/validation.md) and the observed orders."""
    fixed = ("case", "L0", "ranks", "particles", "steps", "wall_seconds", "status", "diagnosis")
    with open(path, "w") as f:
        for name in dict.fromkeys(r["case"] for r in rows):
            mine = [r for r in rows if r["case"] == name]
            ms = [m for m in dict.fromkeys(k for r in mine for k in r) if m not in fixed]
            f.write(f"**{name}**\n\n| L0 [m] | ranks | particles | steps | wall [s] | " + " | ".join(ms) + " |\n")
            f.write("|" + "---|" * (5 + len(ms)) + "\n")
            for r in mine:
                vals = [f"{r[m]:.4g}" if isinstance(r.get(m), float) else (str(r[m]) if m in r else "–") for m in ms]
                if r["status"] != "completed":
                    vals = [f"failed: {r.get('diagnosis', '')[:80]}"] + [""] * (len(ms) - 1)
                f.write(f"| {r['L0']:.5g} | {r['ranks']} | {r['particles']} | {r['steps']} | {r['wall_seconds']:.1f} | " +
                        " | ".join(vals) + " |\n")
            mo = [o for o in ords if o["case"] == name]
            if mo:
                f.write("\nobserved order: " + "; ".join(
                    f"{o['measure']} {o['L0_coarse']:.4g}→{o['L0_fine']:.4g} m (np {o['ranks']}): {o['order']:+.2f}" for o in mo) + "\n")
            f.write("\n")


def plot_ladder(rows, ords, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no ladder.png (pip install matplotlib or apt install python3-matplotlib)")
        return
    skip = {"K_T", "K_R", "E1_crest", "E3_crest"}  # values, not errors
    names = list(dict.fromkeys(r["case"] for r in rows))
    fig, axes = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.8), squeeze=False)
    for ax, name in zip(axes[0], names):
        mine = [r for r in rows if r["case"] == name]
        ms = [m for m in dict.fromkeys(k for r in mine for k in r)
              if m not in ("case", "L0", "ranks", "particles", "steps", "wall_seconds", "status", "diagnosis") and m not in skip]
        for m in ms:
            for nr in sorted({r["ranks"] for r in mine}):
                pts = sorted((r["wall_seconds"], r[m], r["L0"]) for r in mine if r["ranks"] == nr and m in r
                             and r[m] is not None and r[m] > 0 and not math.isnan(r[m]))
                if not pts:
                    continue
                o = [x["order"] for x in ords if x["case"] == name and x["measure"] == m and x["ranks"] == nr]
                lab = f"{m} np{nr}" + (f" (order {o[-1]:.2f})" if o else "")
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-" if nr == 1 else "s--", label=lab)
        ax.set_title(name)
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("error")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parse = study_args(p, list(CASES), ROOT, "ladder", [n for n in CASES if n != "breakwater_short"])
    p.add_argument("--quick", action="store_true", help="the small ladders of the ctest")
    p.add_argument("--levels", type=int, default=None, help="number of spacings (more halve further)")
    p.add_argument("--ranks", default=None, help="comma-separated rank counts (default: per case)")
    p.add_argument("--force", action="store_true", help="rerun runs already done")
    p.add_argument("--no-plot", action="store_true")
    a, names = parse()
    ranks = [int(x) for x in a.ranks.split(",")] if a.ranks else None
    rows = ladder(names, a.out, a.cpm, a.mpiexec, a.quick, a.levels, ranks, a.force)
    if not a.quick:
        rows = merge_previous(rows, a.out)
    ords = write_outputs(rows, a.out, not a.no_plot)
    for o in ords:
        print(f"order {o['case']:14s} {o['measure']:18s} np {o['ranks']}  L0 {o['L0_coarse']:.4g} -> {o['L0_fine']:.4g}: {o['order']:+.2f}")
    print(f"wrote {os.path.join(a.out, 'ladder.csv')} and ladder_orders.csv")


if __name__ == "__main__":
    main()
