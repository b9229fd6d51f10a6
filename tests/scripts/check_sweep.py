"""scripts/sweep.py with a stand-in for mpiexec and cpm whose answer is known: the stand-in cpm
reads the input it is given and writes summary.json with K_T = 1 - l and K_R = 10 l
(l = parts.viscosity.mixing_length), and fails (exit 3, status "failed: ...") for l = 0.03. The
sweep over l = 0.01, 0.02, 0.03 (l = 0.02: its record flagged too short for K_R) with a second, fixed --set and --restart must: write each run's
input as the base with exactly those two values changed (every other key as in the base, 1e-6
still a number), pass --restart to cpm, write sweep.csv with the stand-in's figures, draw
sweep.png, keep K_T but not K_R for l = 0.02, exit 1 naming l = 0.02 and 0.03; with --kt-only the short record is no failure (exit 0, status
"completed (K_T only)") but the failed run still is; a key that is not in the base stops it before any run, naming
the key; two swept keys are refused."""
import csv
import os
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from checks import SCRIPTS, check, finish  # noqa: E402

SCRIPT = os.path.join(SCRIPTS, "sweep.py")
sys.path.insert(0, SCRIPTS)
from sweep import Loader  # noqa: E402

BASE = """# a flume input, shortened
particles: {spacing: 0.005}
time: {end: 5.0, courant: 0.25, dt_max: 1.0e-3}
cpm: {max_speed: 5.0, ppe_diagonal_shift: 1e-6}
parts:
  viscosity: {nu: 1.0e-6, mixing_length: 0.01, kappa: 0.41, free_surface: mps}
  structures:
    blocks:
      - {name: breakwater, x: 0.0, width: 0.02, height: 0.10}
"""

FAKE_MPIEXEC = """import os, sys
a = sys.argv[1:]
i = a.index("-n")
os.execv(sys.executable, [sys.executable] + a[i + 2:])
"""

FAKE_CPM = """import json, os, sys, yaml
a = sys.argv[1:]
inp, out = a[0], a[a.index("--output") + 1]
restart = a[a.index("--restart") + 1] if "--restart" in a else None
l = yaml.safe_load(open(inp))["parts"]["viscosity"]["mixing_length"]
os.makedirs(out, exist_ok=True)
ok = abs(l - 0.03) > 1e-12
s = {"status": "completed" if ok else "failed: particle speed above cpm.max_speed in step 7",
     "steps": 100, "steps_this_run": 40, "wall_seconds": 2.0, "seconds_per_step": 0.05, "restart": restart,
     "results": {"gauges": {"K_T": 1 - l, "K_R": 10 * l, "transmission_incomplete": False,
                            "reflection_window_beyond_record": abs(l - 0.02) < 1e-12}}}
json.dump(s, open(os.path.join(out, "summary.json"), "w"))
sys.exit(0 if ok else 3)
"""

with tempfile.TemporaryDirectory() as d:
    base = os.path.join(d, "base.yaml")
    open(base, "w").write(BASE)
    mpiexec = os.path.join(d, "mpiexec")
    cpm = os.path.join(d, "cpm.py")
    open(cpm, "w").write(FAKE_CPM)
    open(mpiexec, "w").write("#!" + sys.executable + "\n" + FAKE_MPIEXEC)
    os.chmod(mpiexec, 0o755)
    out = os.path.join(d, "out")
    cmd = [sys.executable, SCRIPT, base, "--set", "parts.viscosity.mixing_length=0.01,0.02,0.03",
           "--set", "parts.structures.blocks.0.height=0.12", "--restart", "CK.h5",
           "--out", out, "--cpm", cpm, "--mpiexec", mpiexec]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout, r.stderr)
    check(r.returncode == 1 and "mixing_length = 0.02, 0.03" in r.stderr, f"a failed run and a short one: exit {r.returncode}, naming 0.02 and 0.03")
    rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
    check([rw["value"] for rw in rows] == ["0.01", "0.02", "0.03"], "sweep.csv: one row per value, in order")
    good = (abs(float(rows[0]["K_T"]) - 0.99) < 1e-12 and abs(float(rows[0]["K_R"]) - 0.1) < 1e-12
            and rows[0]["status"] == "completed")
    check(good, "the completed run's K_T and K_R as the stand-in wrote them")
    check(abs(float(rows[1]["K_T"]) - 0.98) < 1e-12 and rows[1]["K_R"] == "nan" and
          rows[1]["status"] == "record too short for K_R (raise time.end)",
          f"a record too short for K_R only: K_T kept, no K_R ({rows[1]['status']})")
    check(rows[2]["status"].startswith("failed: particle speed") and rows[2]["K_T"] == "nan",
          f"the failed run: its status, no K_T ({rows[2]['status']}, {rows[2]['K_T']})")
    want = yaml.load(BASE, Loader=Loader)
    for v in (0.01, 0.02):
        got = yaml.load(open(os.path.join(out, f"mixing_length_{v}.yaml")), Loader=Loader)
        want["parts"]["viscosity"]["mixing_length"] = v
        want["parts"]["structures"]["blocks"][0]["height"] = 0.12
        check(got == want, f"mixing_length = {v}: the input is the base with the two values put in")
        check(isinstance(got["cpm"]["ppe_diagonal_shift"], float), "1e-6 is still a number")
        import json
        s = json.load(open(os.path.join(out, f"mixing_length_{v}", "summary.json")))
        check(s["restart"] == "CK.h5", "--restart passed to cpm")
    check(os.path.getsize(os.path.join(out, "sweep.png")) > 1000, "sweep.png drawn")
    # --kt-only: an input that gives K_T only (the short flume); no K_R is then not a failure
    out2 = os.path.join(d, "ktonly")
    r = subprocess.run([sys.executable, SCRIPT, base, "--set", "parts.viscosity.mixing_length=0.01,0.02", "--kt-only",
                        "--out", out2, "--cpm", cpm, "--mpiexec", mpiexec], capture_output=True, text=True)
    rows2 = list(csv.DictReader(open(os.path.join(out2, "sweep.csv"))))
    check(r.returncode == 0 and [rw["status"] for rw in rows2] == ["completed", "completed (K_T only)"] and
          abs(float(rows2[1]["K_T"]) - 0.98) < 1e-12 and rows2[1]["K_R"] == "nan" and
          abs(float(rows2[0]["K_R"]) - 0.1) < 1e-12,
          f"--kt-only: exit {r.returncode}, statuses {[rw['status'] for rw in rows2]}, K_T kept, K_R where measured")
    r = subprocess.run([sys.executable, SCRIPT, base, "--set", "parts.viscosity.mixing_length=0.02,0.03", "--kt-only",
                        "--out", os.path.join(d, "ktonly2"), "--cpm", cpm, "--mpiexec", mpiexec], capture_output=True, text=True)
    check(r.returncode == 1 and "mixing_length = 0.03:" in r.stderr and "0.02, 0.03" not in r.stderr,
          f"--kt-only still fails a failed run, and only it: exit {r.returncode} ({r.stderr.strip()})")
    for bad, what in (("parts.viscosty.nu=1,2", "key 'parts.viscosty' not found"),
                      ("parts.structures.blocks.2.height=1,2", "no list item 2")):
        r = subprocess.run([sys.executable, SCRIPT, base, "--set", bad, "--out", os.path.join(d, "bad"),
                            "--cpm", cpm, "--mpiexec", mpiexec], capture_output=True, text=True)
        check(r.returncode != 0 and what in r.stderr and not os.path.exists(os.path.join(d, "bad", "sweep.csv")),
              f"--set {bad}: stops before any run, naming it ({r.stderr.strip()})")
    r = subprocess.run([sys.executable, SCRIPT, base, "--set", "time.end=1,2", "--set", "cpm.max_speed=3,4",
                        "--out", os.path.join(d, "two"), "--cpm", cpm, "--mpiexec", mpiexec], capture_output=True, text=True)
    check(r.returncode != 0 and "only one key" in r.stderr, "two swept keys refused")

finish()
