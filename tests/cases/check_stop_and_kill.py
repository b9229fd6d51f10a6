"""Long runs that lose nothing: SIGTERM (to the ranks) and SIGUSR1 (through mpirun) write a
checkpoint and exit with code 5, and the run restarts from it; SIGKILL at several moments
(during output and checkpointing) leaves every earlier output and checkpoint readable, and a
restart from the last checkpoint completes."""
import glob
import os
import shutil
import signal
import subprocess
import time
import h5py
import cpmtest as t

a = t.args()
# A longer run than the restart case, so that the signal always finds it running.
yaml = os.path.join(a.work, "long.yaml")
open(yaml, "w").write(open(t.case("restart_dambreak.yaml")).read().replace("end: 0.06", "end: 0.5"))


def start(out, extra=()):
    cmd = [a.mpiexec, "--oversubscribe", "-n", "2", a.cpm, yaml, "--output", out] + list(extra)
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=t.env())


def rank_pids(proc):
    r = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True, text=True)
    return [int(p) for p in r.stdout.split()]


def wait_for(pattern, timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        if glob.glob(pattern):
            return True
        time.sleep(0.05)
    return False


def all_readable(out):
    bad = []
    for path in glob.glob(os.path.join(out, "**", "*.h5"), recursive=True):
        try:
            with h5py.File(path, "r") as f:
                list(f.keys())
        except Exception as e:  # noqa: BLE001
            bad.append(f"{path}: {e}")
    return bad


# SIGTERM to the ranks (what a batch system sends), then SIGUSR1 through mpirun.
for sig, how in ((signal.SIGTERM, "ranks"), (signal.SIGUSR1, "mpirun")):
    out = os.path.join(a.work, f"stop_{sig.name}")
    shutil.rmtree(out, ignore_errors=True)
    p = start(out)
    wait_for(os.path.join(out, "fields", "fields_00001.h5"))
    if how == "ranks":
        for pid in rank_pids(p):
            os.kill(pid, sig)
    else:
        p.send_signal(sig)
    so, se = p.communicate(timeout=120)
    ck = sorted(glob.glob(os.path.join(out, "checkpoints", "*.h5")))
    t.check(p.returncode == 5 and ck, f"{sig.name} via {how}: exit {p.returncode} (5 = checkpointed), checkpoints {len(ck)}; {se.strip().splitlines()[-1] if se.strip() else ''}")
    if ck:
        r = t.run(a, yaml, 2, out, ["--restart", ck[-1], "--max-steps", str(int(ck[-1][-12:-3]) + 20)], expect_code=None)
        s = t.summary(out)
        t.check(r.returncode == 0 and s["status"] == "completed", f"{sig.name}: restart continues 20 steps (exit {r.returncode}, t = {s['time']:.4f} s)")

# A wall-clock limit: the run checkpoints and stops by itself before it.
out = os.path.join(a.work, "wall_limit")
shutil.rmtree(out, ignore_errors=True)
r = t.run(a, yaml, 2, out, ["--wall-limit", "4"], expect_code=None)
ck = sorted(glob.glob(os.path.join(out, "checkpoints", "*.h5")))
s = t.summary(out)
t.check(r.returncode == 5 and ck and s["wall_seconds"] < 4.0 and "wall-clock" in s["status"],
        f"--wall-limit 4: exit {r.returncode}, stopped after {s['wall_seconds']:.2f} s with {len(ck)} checkpoint(s): {s['status'][:60]!r}")

# A stale Open MPI shared-file-pointer semaphore, as a run killed inside MPI_File_open leaves it
# (/dev/shm/sem.OMPIO_<basename> at 0): the next run writing a file of that name must not wait
# on it (cpm leaves the sharedfp/sm component out; with it this run hung until the timeout).
import ctypes  # noqa: E402
libc = ctypes.CDLL(None, use_errno=True)
libc.sem_open.restype = ctypes.c_void_p
sem_name = b"OMPIO_fields_00000.h5.tmp"
sem = libc.sem_open(sem_name, os.O_CREAT, 0o644, 0)
if sem and sem != ctypes.c_void_p(-1).value:
    out = os.path.join(a.work, "stale_semaphore")
    shutil.rmtree(out, ignore_errors=True)
    try:  # a hang fails the test at the timeout (the harness says so); the semaphore goes anyway
        r = t.run(a, yaml, 2, out, ["--max-steps", "3"], expect_code=None, timeout=120)
    finally:
        libc.sem_unlink(sem_name)
    t.check(r.returncode == 0 and os.path.exists(os.path.join(out, "fields", "fields_00000.h5")),
            f"stale sharedfp semaphore /dev/shm/sem.{sem_name.decode()}: run writes its fields (exit {r.returncode})")
else:
    t.check(False, f"could not create the stale semaphore (errno {ctypes.get_errno()})")

# SIGKILL at several moments.
for k, delay in enumerate((0.0, 0.4, 0.9, 1.5, 2.2)):
    out = os.path.join(a.work, f"kill_{k}")
    shutil.rmtree(out, ignore_errors=True)
    p = start(out)
    wait_for(os.path.join(out, "fields", "fields_00000.h5"))
    time.sleep(delay)
    for pid in rank_pids(p):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    p.kill()
    p.communicate(timeout=60)
    bad = all_readable(out)
    n_h5 = len(glob.glob(os.path.join(out, "**", "*.h5"), recursive=True))
    t.check(not bad, f"SIGKILL after {delay:.1f} s: {n_h5} HDF5 files, all readable {bad[:2]}")
    ck = sorted(glob.glob(os.path.join(out, "checkpoints", "*.h5")))
    if ck:
        r = t.run(a, yaml, 2, out, ["--restart", ck[-1], "--max-steps", str(int(ck[-1][-12:-3]) + 20)], expect_code=None)
        t.check(r.returncode == 0, f"SIGKILL after {delay:.1f} s: restart from {os.path.basename(ck[-1])} exit {r.returncode}")
t.done()
