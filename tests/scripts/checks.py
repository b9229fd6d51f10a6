"""Shared by the tests of the post-processing scripts (tests/scripts/check_*.py): puts scripts/ on
the import path, `check(ok, msg)` prints "ok" or "FAIL" with the message and records failures,
`finish()` prints the verdict and exits with 1 if any check failed."""
import os
import sys

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
fails = []


def check(ok, msg):
    print(("ok    " if ok else "FAIL  ") + msg)
    if not ok:
        fails.append(msg)


def finish():
    print(f"FAILED ({len(fails)} check(s))" if fails else "PASSED")
    sys.exit(1 if fails else 0)
