#!/usr/bin/python3
"""One input, one key, several values: a sensitivity study of a flume run (docs/validation.md,
Wave flume, session 43, the mixing length):

  scripts/sweep.py BASE.yaml --set parts.viscosity.mixing_length=0.0075,0.01,0.015,0.02
                   [--set time.end=3.55] [--restart CHECKPOINT.h5] [--ranks 2] [--out output/sweep]
                   [--windows 0 0.05 0.1] [--kt-only] [--plot-only]

--set KEY=V1,V2,...: KEY is a dotted path into the YAML (list items by index, e.g.
parts.structures.blocks.0.height). The first --set with several values is the one swept; every
other --set takes one value and applies to every run. Each run gets its own input,
OUT/NAME.yaml (NAME = the swept key's last part and the value), written from BASE.yaml with the
values put in (the key must already be in BASE.yaml, or its parent mapping must be: a typo is an
error here, not a default in cpm), and its own folder OUT/NAME.
--restart: every run continues from that checkpoint (cpm --restart), e.g. a state shortly before
the wave reaches the structure, so that each value is screened over the part of the run it
changes; the run's record then starts at the checkpoint's time.

Writes OUT/sweep.csv (value, status, steps, wall seconds, seconds per step, K_T and K_R as cpm
computed them, and with --windows W > 0 both again after a centred moving average over W as
scripts/gauge_crests.py does) and OUT/sweep.png (K_T and K_R against the value). A run that fails
or ends before K_T / K_R are measured does not stop the others; the script exits with 1 naming it
(a record long enough for K_T but not for the reflection window keeps its K_T, and so on).
--kt-only: the input gives K_T only, its reflection window lying beyond its record by design (the
short flume, input/ladder/breakwater_short.yaml): a completed run with K_T counts as completed
(status "completed (K_T only)" where K_R is missing) and does not make the script exit with 1.
--plot-only re-reads the run folders already in OUT.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cpmio import run_cpm  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KT_ONLY = "completed (K_T only)"  # the status of a run with --kt-only whose record has no K_R


class Loader(yaml.SafeLoader):
    """YAML 1.2 numbers (1e-6 is a float, as yaml-cpp reads it; PyYAML's 1.1 rules make it a string)."""


Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9]+\.[0-9]*|\.[0-9]+|[0-9]+)(?:[eE][-+]?[0-9]+)?$|^[-+]?\.(?:inf|Inf|INF)$|^\.(?:nan|NaN|NAN)$"),
    list("-+0123456789."))


def parse_value(text):
    return yaml.load(text, Loader=Loader)


def parse_set(arg):
    if "=" not in arg:
        raise SystemExit(f"sweep.py: --set {arg}: expected KEY=V1,V2,...")
    key, vals = arg.split("=", 1)
    values = [parse_value(v) for v in vals.split(",") if v.strip() != ""]
    if not key or not values:
        raise SystemExit(f"sweep.py: --set {arg}: expected KEY=V1,V2,...")
    return key.strip(), values, [v.strip() for v in vals.split(",") if v.strip() != ""]


def put(doc, key, value, base):
    """Sets the dotted KEY in DOC; the parent must exist and, for a mapping, so must the key or
    be new at the last level only."""
    parts = key.split(".")
    node = doc
    for i, p in enumerate(parts[:-1]):
        where = ".".join(parts[:i + 1])
        if isinstance(node, list):
            if not p.isdigit() or int(p) >= len(node):
                raise SystemExit(f"sweep.py: {base}: key '{where}': no list item {p} (the list has {len(node)})")
            node = node[int(p)]
        elif isinstance(node, dict) and p in node:
            node = node[p]
        else:
            have = ", ".join(sorted(node)) if isinstance(node, dict) else "not a mapping"
            raise SystemExit(f"sweep.py: {base}: key '{where}' not found (there: {have})")
    last = parts[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            raise SystemExit(f"sweep.py: {base}: key '{key}': no list item {last}")
        node[int(last)] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise SystemExit(f"sweep.py: {base}: key '{key}': its parent is not a mapping")


def windowed(run, windows):
    """K_T and K_R after the moving averages (W > 0) of scripts/gauge_crests.py, {W: (K_T, K_R)}."""
    if not windows:
        return {}
    from gauge_crests import analyse  # needs numpy; only loaded when asked for
    return {w: (kt, kr) for w, kt, kr, _ in analyse(run, windows)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("base", help="the input every run starts from")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=V1,V2,...", required=True)
    ap.add_argument("--restart", default=None, help="checkpoint every run continues from")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "sweep"))
    ap.add_argument("--cpm", default=os.path.join(ROOT, "build", "cpm"))
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--timeout", type=float, default=86400.0, help="seconds per run before it counts as hung")
    ap.add_argument("--windows", type=float, nargs="+", default=[0.0],
                    help="moving-average windows [s] for K_T / K_R besides cpm's own (W = 0)")
    ap.add_argument("--kt-only", action="store_true",
                    help="K_T is all the input can give (no reflection window in its record): no K_R is not a failure")
    ap.add_argument("--plot-only", action="store_true")
    a = ap.parse_args()
    if not os.path.exists(a.base):
        raise SystemExit(f"sweep.py: {a.base}: no such input")
    sets = [parse_set(s) for s in a.set]
    swept = [s for s in sets if len(s[1]) > 1]
    if len(swept) > 1:
        raise SystemExit("sweep.py: --set: only one key may take several values (" +
                         ", ".join(s[0] for s in swept) + ")")
    key, values, texts = swept[0] if swept else sets[0]
    fixed = [s for s in sets if s[0] != key]
    base_doc = yaml.load(open(a.base), Loader=Loader)
    docs = []  # every run's input, made (and every key checked) before the first run
    for value in values:
        doc = json.loads(json.dumps(base_doc))  # a deep copy
        put(doc, key, value, a.base)
        for k, vs, _ in fixed:
            put(doc, k, vs[0], a.base)
        docs.append(doc)
    os.makedirs(a.out, exist_ok=True)
    short = key.split(".")[-1]
    ws = [w for w in a.windows if w > 0]
    rows = []
    for doc, text in zip(docs, texts):
        name = f"{short}_{text}"
        run = os.path.join(a.out, name)
        if not a.plot_only:
            inp = os.path.join(a.out, name + ".yaml")
            with open(inp, "w") as f:
                f.write(f"# {a.base} with {key} = {text}" +
                        "".join(f", {k} = {t[0]}" for k, _, t in fixed) + " (scripts/sweep.py)\n")
                yaml.safe_dump(doc, f, default_flow_style=None, sort_keys=False)
            os.makedirs(run, exist_ok=True)
            print(f"{key} = {text}: running {inp}" + (f" from {a.restart}" if a.restart else ""), flush=True)
            extra = ["--restart", a.restart] if a.restart else []
            code, _ = run_cpm(a.mpiexec, a.ranks, a.cpm, inp, run, a.timeout, extra)
            if code != 0:
                print(f"{key} = {text}: cpm exited with code {code} (see {run}/run.log)", flush=True)
        summ = os.path.join(run, "summary.json")
        row = {"key": key, "value": text, "status": "no summary.json", "steps": math.nan, "wall_seconds": math.nan,
               "seconds_per_step": math.nan, "K_T": math.nan, "K_R": math.nan}
        row.update({f"K_T_W{w:g}": math.nan for w in ws})
        row.update({f"K_R_W{w:g}": math.nan for w in ws})
        if os.path.exists(summ):
            d = json.load(open(summ))
            g = d.get("results", {}).get("gauges", {})
            status = str(d.get("status", "unknown")).split(";")[0]
            # a record too short for one of the two keeps the other (cpm flags each in summary.json)
            kt_ok = status == "completed" and g.get("K_T") is not None and not g.get("transmission_incomplete")
            kr_ok = status == "completed" and g.get("K_R") is not None and not g.get("reflection_window_beyond_record")
            if status == "completed" and g.get("K_T") is None and g.get("K_R") is None:
                status = "no K_T / K_R (parts.gauges.transmission)"
            elif status == "completed" and kt_ok and not kr_ok and a.kt_only:
                status = KT_ONLY
            elif status == "completed" and not (kt_ok and kr_ok):
                status = "record too short for " + " and ".join(
                    n for n, ok in (("K_T", kt_ok), ("K_R", kr_ok)) if not ok) + " (raise time.end)"
            row.update(status=status, steps=d.get("steps_this_run", d.get("steps", math.nan)),
                       wall_seconds=d.get("wall_seconds", math.nan), seconds_per_step=d.get("seconds_per_step", math.nan))
            if kt_ok or kr_ok:
                row.update(K_T=g["K_T"] if kt_ok else math.nan, K_R=g["K_R"] if kr_ok else math.nan)
                for w, (kt, kr) in windowed(run, ws).items():
                    row[f"K_T_W{w:g}"] = kt if kt_ok else math.nan
                    row[f"K_R_W{w:g}"] = kr if kr_ok else math.nan
        rows.append(row)
    with open(os.path.join(a.out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    draw(rows, key, ws, os.path.join(a.out, "sweep.png"))
    for r in rows:
        if not (math.isnan(r["K_T"]) and math.isnan(r["K_R"])):
            print(f"{key} = {r['value']}: K_T = {100 * r['K_T']:.1f} %, K_R = {100 * r['K_R']:.1f} %" +
                  "".join(f" (W = {w:g} s: {100 * r[f'K_T_W{w:g}']:.1f} / {100 * r[f'K_R_W{w:g}']:.1f} %)" for w in ws) +
                  f"; {r['steps']} steps, {r['seconds_per_step']:.3f} s per step" +
                  ("" if r["status"] == "completed" else f" ({r['status']})"))
        else:
            print(f"{key} = {r['value']}: {r['status']} (no K_T, K_R)")
    print("wrote", os.path.join(a.out, "sweep.csv"), "and sweep.png")
    bad = [r["value"] for r in rows if r["status"] not in ("completed", KT_ONLY)]
    if bad:
        raise SystemExit(f"sweep.py: {key} = {', '.join(bad)}: did not complete, or ended too early for K_T / K_R (see sweep.csv)")


def draw(rows, key, ws, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if not (math.isnan(r["K_T"]) and math.isnan(r["K_R"]))]
    try:
        xs, numeric = [float(r["value"]) for r in ok], True
    except ValueError:  # a non-numeric key: the values side by side
        xs, numeric = list(range(len(ok))), False
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
    for w, style in [(0.0, "o-")] + [(w, "s--") for w in ws]:
        sfx = "" if w == 0 else f"_W{w:g}"
        lab = "as written" if w == 0 else f"W = {w:g} s"
        for ax, name in ((axes[0], "K_T"), (axes[1], "K_R")):  # each series through its measured points
            pts = [(x, 100 * r[name + sfx]) for x, r in zip(xs, ok) if not math.isnan(r[name + sfx])]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=lab)
    axes[0].set_ylabel("K_T [%]")
    axes[1].set_ylabel("K_R [%]")
    for ax in axes:
        ax.set_xlabel(key)
        if not numeric:
            ax.set_xticks(xs, [r["value"] for r in ok])
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main()
