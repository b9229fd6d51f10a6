"""Reading cpm's HDF5 files in tests (h5py): fields and checkpoints, keyed by global id."""
import glob
import os

import h5py
import numpy as np


def by_id(path, names, prefix=""):
    """Returns {name: array sorted by global id} for datasets of a fields or checkpoint file."""
    with h5py.File(path, "r") as f:
        gid = f[prefix + "global_id"][...]
        order = np.argsort(gid)
        out = {"global_id": gid[order]}
        for n in names:
            out[n] = f[prefix + n][...][order]
        out["time"] = float(np.atleast_1d(f.attrs["time"])[0])
    return out


def last_fields(out, names):
    """by_id of the last field file (fields/fields_NNNNN.h5) of the run folder out."""
    return by_id(sorted(glob.glob(os.path.join(out, "fields", "fields_*.h5")))[-1], names)


def rel_diff(a, b):
    scale = max(np.abs(a).max(), np.abs(b).max(), 1e-300)
    return float(np.abs(a - b).max() / scale)
