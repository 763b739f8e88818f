"""Writes the HDF5 movies that src/sim/movie/tests_h5.rs reads, with h5py (the writer of the
PLIF and DNS recordings). Every value is t*36 + y*6 + x for frame t, row y, column x of a
7 x 5 x 6 movie, exact in every type. Rerun from this folder with h5py 3 and numpy:
    python make_h5.py
"""

import h5py
import numpy as np

T, NY, NX = 7, 5, 6
t, y, x = np.meshgrid(np.arange(T), np.arange(NY), np.arange(NX), indexing="ij")
VALUES = (t * 36 + y * 6 + x).astype(np.float64)
UNIFORM_U = np.arange(T, dtype=np.float32) * 0.25 + 1.0  # m/s, per frame
UNIFORM_V = -np.arange(T, dtype=np.float32) * 0.125
FIELD_U = (VALUES / 100.0).astype(np.float32)  # m/s, per pixel
FIELD_V = (-VALUES / 200.0).astype(np.float32)

# Chunked one frame a chunk, gzip with the shuffle filter, in a group as PLIF files are,
# a uniform wind beside it; the original file format (libver 'earliest').
with h5py.File("gzip_f32.h5", "w") as f:
    g = f.create_group("exchange")
    g.create_dataset("data", data=VALUES.astype(np.float32), chunks=(1, NY, NX),
                     compression="gzip", shuffle=True)
    g["wind_u"] = UNIFORM_U
    g["wind_v"] = UNIFORM_V

# The newest format (superblock 3, new-style groups, chunk indexes of libver 'latest'),
# uint8 in chunks of 3 frames (the last one partial) with checksums, a wind field beside it.
with h5py.File("latest_u8.h5", "w", libver="latest") as f:
    f.create_dataset("data", data=VALUES.astype(np.uint8), chunks=(3, NY, NX),
                     maxshape=(None, NY, NX), compression="gzip", fletcher32=True)
    f.create_dataset("wind_u", data=FIELD_U, chunks=(3, NY, NX))
    f.create_dataset("wind_v", data=FIELD_V, chunks=(3, NY, NX))

# Contiguous float64 and big-endian uint16, no wind.
with h5py.File("contig.h5", "w") as f:
    f["f64"] = VALUES
    f["u16be"] = VALUES.astype(">u2")

# Malformed datasets, one per fault.
with h5py.File("bad.h5", "w") as f:
    f["flat"] = VALUES[0]
    f["int32"] = VALUES.astype(np.int32)
    nan = VALUES.astype(np.float32)
    nan[3, 2, 1] = np.nan
    f["nan/data"] = nan
    f["thin"] = VALUES[:, :1, :].astype(np.float32)
    f["lonely/data"] = VALUES.astype(np.float32)
    f["lonely/wind_u"] = UNIFORM_U
    f["askew/data"] = VALUES.astype(np.float32)
    f["askew/wind_u"] = UNIFORM_U
    f["askew/wind_v"] = FIELD_V
    f["short/data"] = VALUES.astype(np.float32)
    f["short/wind_u"] = UNIFORM_U[:4]
    f["short/wind_v"] = UNIFORM_V[:4]
