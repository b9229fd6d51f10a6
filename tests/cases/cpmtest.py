"""Helpers for cpm case tests: run the solver under mpiexec, read its outputs, assert figures.

Standard library only, so the tests need nothing beyond the build.
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def args(extra=None):
    p = argparse.ArgumentParser()
    p.add_argument("--cpm", required=True)
    p.add_argument("--mpiexec", required=True)
    p.add_argument("--work", required=True)
    for a in extra or []:
        p.add_argument(a, default=None)
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    return a


def env():
    e = dict(os.environ)
    e.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
             OMPI_MCA_rmaps_base_oversubscribe="1")
    return e


def run(a, yaml_path, ranks, out, extra=(), expect_code=0, timeout=900):
    """Runs cpm; returns (returncode, stdout, stderr). Fails the test on an unexpected code."""
    cmd = [a.mpiexec, "--oversubscribe", "-n", str(ranks), a.cpm, yaml_path, "--output", out] + list(extra)
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, env=env(), timeout=timeout)
    except subprocess.TimeoutExpired:
        fail(f"{' '.join(cmd)} did not finish within {timeout} s (a hang?)")
    if expect_code is not None and r.returncode != expect_code:
        print(r.stdout[-4000:])
        print(r.stderr[-4000:])
        fail(f"{' '.join(cmd)} exited {r.returncode}, expected {expect_code}")
    return r


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def case(name):
    return os.path.join(HERE, name)


_checks = {"passed": 0, "failed": 0}


def check(cond, what):
    """Records one check; prints PASS/FAIL with the figures."""
    _checks["passed" if cond else "failed"] += 1
    print(("PASS " if cond else "FAIL ") + what)
    sys.stdout.flush()


def fail(msg):
    print("FAIL " + msg)
    sys.exit(1)


def done():
    print(f"checks: {_checks['passed']} passed, {_checks['failed']} failed")
    sys.exit(1 if _checks["failed"] else 0)
