"""Field output read back by independent readers: h5py (point count, field names, values equal
to the checkpoint the run wrote at the same moment) and meshio's XDMF time-series reader (the
file ParaView opens)."""
import glob
import os
import xml.etree.ElementTree as ET
import numpy as np
import cpmtest as t
import h5util

a = t.args()
out = os.path.join(a.work, "run")
t.run(a, t.case("restart_dambreak.yaml"), 2, out)
s = t.summary(out)
n = s["particles"]
files = sorted(glob.glob(os.path.join(out, "fields", "fields_*.h5")))
t.check(len(files) == s["results"]["field_output"]["outputs"], f"{len(files)} field files, as the summary says")
import h5py
names = {"position", "velocity", "pressure", "vorticity", "free_surface", "kind", "global_id", "rank"}
with h5py.File(files[-1], "r") as f:
    t.check(set(f.keys()) == names, f"datasets: {sorted(f.keys())}")
    t.check(f["position"].shape == (n, 3) and f["pressure"].shape == (n,), f"shapes {f['position'].shape}, {f['pressure'].shape} for {n} particles")
    gid = np.sort(f["global_id"][...])
    t.check((gid == np.arange(n)).all(), "every global id once")
    t.check(set(np.unique(f["rank"][...])) == {0, 1}, "owning ranks 0 and 1 present")
# Values: the checkpoint at t = 0.03 s and the field file written at the same step.
ck = sorted(glob.glob(os.path.join(out, "checkpoints", "checkpoint_*.h5")))[0]
with h5py.File(ck, "r") as f:
    tc = float(f.attrs["time"][0])
    order = np.argsort(f["particles_global_id"][...])
    cpos = f["particles_position"][...][order]
    cp = f["particles_pressure"][...][order]
match = None
for path in files:
    with h5py.File(path, "r") as f:
        if abs(float(f.attrs["time"][0]) - tc) < 1e-12:
            match = path
t.check(match is not None, f"a field file at the checkpoint time t = {tc:.6f} s")
if match:
    F = h5util.by_id(match, ["position", "pressure"])
    t.check(np.array_equal(F["position"][:, :2], cpos) and np.array_equal(F["pressure"], cp),
            "positions and pressures in the field file equal the checkpoint's")
# XDMF: well-formed, one grid per file, read by meshio.
root = ET.parse(os.path.join(out, "fields.xdmf")).getroot()
grids = root.findall(".//Grid[@GridType='Uniform']")
t.check(len(grids) == len(files), f"fields.xdmf lists {len(grids)} time steps")
try:
    import meshio
    with meshio.xdmf.TimeSeriesReader(os.path.join(out, "fields.xdmf")) as r:
        points, cells = r.read_points_cells()
        tt, point_data, _ = r.read_data(r.num_steps - 1)
    t.check(points.shape[0] == n, f"meshio: {points.shape[0]} points")
    t.check(set(point_data) == names - {"position"}, f"meshio: point data {sorted(point_data)}")
    with h5py.File(files[-1], "r") as f:
        t.check(np.array_equal(point_data["pressure"].ravel(), f["pressure"][...]), "meshio pressure equals the HDF5 dataset")
except ImportError:
    t.check(False, "meshio is installed (python3-meshio)")
t.done()
