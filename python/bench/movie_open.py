"""What opening a plume movie costs, per value, in each container: the same movie (a
PLIF-like plume, mostly zeros, float32) written as plume_nav_sim's Zarr (zarr-python < 3,
Blosc), numpy .npy and HDF5 (h5py, gzip level 4 with shuffle, one frame a chunk), each
opened by `anfis-osl plume-stats` (which scans every frame once) with a one-point transect,
best of 3 (the process's start included). Prints seconds per value beside the estimate the
ceilings use (sim::cost::MOVIE_VALUE_S, 10 ns; MOVIE_HDF5_VALUE_S, 25 ns for HDF5):

    python python/bench/movie_open.py FRAMES [ANFIS_OSL]   # e.g. 600 target/release/anfis-osl

With `--tiles` after them, HDF5 files of the same frames in gzip chunks of one frame down to
4 x 4 pixels, against MOVIE_HDF5_VALUE_S + MOVIE_HDF5_CHUNK_S (25 us) / values a chunk; with
`--zarr-tiles`, Zarr datasets in chunks of 8 frames, whole down to 4 x 4 pixels, against
MOVIE_VALUE_S + MOVIE_ZARR_CHUNK_S / values a chunk.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import h5py
import numpy as np
import zarr

NY, NX, FPS = 256, 320, 10.0
MOVIE_VALUE_S = 10e-9
MOVIE_HDF5_VALUE_S = 25e-9
MOVIE_HDF5_CHUNK_S = 25e-6
MOVIE_ZARR_CHUNK_S = 15e-6


def frames(n: int) -> np.ndarray:
    rng = np.random.default_rng(7)
    y = np.arange(NY)[:, None]
    x = np.arange(NX)[None, :]
    c = np.zeros((n, NY, NX), dtype=np.float32)
    for t in range(n):
        centre = NY / 2 + 20 * np.sin(0.05 * t + x / 40.0)
        width = 4 + x / 20.0
        c[t] = np.exp(-0.5 * ((y - centre) / width) ** 2) * (1 + 0.3 * rng.random((NY, NX)))
    c[c < 0.05] = 0.0
    return c


def write_all(dir: Path, c: np.ndarray) -> dict[str, Path]:
    z = dir / "m.zarr"
    root = zarr.open_group(str(z), mode="w")
    arr = root.create_dataset("concentration", data=c, chunks=(8, NY, NX), dtype="f4")
    arr.attrs["_ARRAY_DIMENSIONS"] = ["t", "y", "x"]
    root.attrs.update(schema_version="1.0.0", fps=FPS, source_dtype="float32",
                      pixel_to_grid=[1.0, 1.0], origin=[0.0, 0.0], extent=[float(NY), float(NX)])
    (z / "manifest.json").write_text(json.dumps({"source_dtype": "float32", "cli_args": ["bench"]}))
    side = "version: 1\nfps: 10.0\nspatial_unit: pixel\n"
    n = dir / "m.npy"
    np.save(n, c)
    Path(f"{n}.plume-movie.yaml").write_text(side)
    h = dir / "m.h5"
    with h5py.File(h, "w") as f:
        f.create_dataset("exchange/data", data=c, chunks=(1, NY, NX), compression="gzip",
                         compression_opts=4, shuffle=True)
    Path(f"{h}.plume-movie.yaml").write_text(side + "h5_dataset: /exchange/data\n")
    return {"zarr (blosc)": (z, MOVIE_VALUE_S), "npy": (n, MOVIE_VALUE_S),
            "hdf5 (gzip 4, shuffle)": (h, MOVIE_HDF5_VALUE_S)}


def open_s(cli: str, dir: Path, movie: Path) -> float:
    preset = dir / "p.ron"
    preset.write_text(f"(area: (x_min: 0.0, x_max: {NX}.0, y_min: 0.0, y_max: {NY}.0),"
                      " source: (x: 10.0, y: 128.0), robot: (start: (300.0, 20.0)))")
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        subprocess.run([cli, "plume-stats", "--preset", str(preset), "--plume-movie", str(movie),
                        "--x", "100", "--y-min", "128", "--y-max", "128", "--dy", "1",
                        "--from", "0", "--to", "0.5", "--allow-long"],
                       check=True, capture_output=True)
        best = min(best, time.perf_counter() - t0)
    return best


def main(n: int, cli: str) -> None:
    c = frames(n)
    values = c.size
    with tempfile.TemporaryDirectory() as d:
        dir = Path(d)
        paths = write_all(dir, c)
        print(f"{n} frames of {NY} x {NX} float32 ({values} values, {c.nbytes / 1e6:.0f} MB raw)")
        print("| container | file (MB) | open (s) | per value (ns) | estimate / measured |")
        print("|---|---|---|---|---|")
        for name, (p, unit_s) in paths.items():
            size = sum(f.stat().st_size for f in p.rglob("*")) if p.is_dir() else p.stat().st_size
            s = open_s(cli, dir, p)
            print(f"| {name} | {size / 1e6:.0f} | {s:.2f} | {s / values * 1e9:.1f} |"
                  f" {unit_s * values / s:.1f}x |")


def tiles(n: int, cli: str) -> None:
    c = frames(n)
    with tempfile.TemporaryDirectory() as d:
        dir = Path(d)
        print(f"{n} frames of {NY} x {NX} float32, HDF5 gzip 4")
        print("| chunk (t, y, x) | open (s) | per value (ns) | per chunk (us) | estimate / measured |")
        print("|---|---|---|---|---|")
        for ch in [(1, NY, NX), (1, 64, 64), (1, 16, 16), (1, 4, 4)]:
            h = dir / f"t{ch[1]}x{ch[2]}.h5"
            with h5py.File(h, "w") as f:
                f.create_dataset("d", data=c, chunks=ch, compression="gzip", compression_opts=4)
            Path(f"{h}.plume-movie.yaml").write_text(
                "version: 1\nfps: 10.0\nspatial_unit: pixel\nh5_dataset: /d\n")
            s = open_s(cli, dir, h)
            per_chunk = int(np.prod(ch))
            est = c.size * (MOVIE_HDF5_VALUE_S + MOVIE_HDF5_CHUNK_S / per_chunk)
            print(f"| {ch} | {s:.2f} | {s / c.size * 1e9:.1f} | {s / (c.size / per_chunk) * 1e6:.1f} |"
                  f" {est / s:.1f}x |")


def zarr_tiles(n: int, cli: str) -> None:
    c = frames(n)
    with tempfile.TemporaryDirectory() as d:
        dir = Path(d)
        print(f"{n} frames of {NY} x {NX} float32, Zarr (zarr-python's default Blosc)")
        print("| chunk (t, y, x) | open (s) | per value (ns) | per chunk (us) | estimate / measured |")
        print("|---|---|---|---|---|")
        for ch in [(8, NY, NX), (8, 64, 64), (8, 16, 16), (8, 4, 4)]:
            z = dir / f"t{ch[1]}x{ch[2]}.zarr"
            root = zarr.open_group(str(z), mode="w")
            arr = root.create_dataset("concentration", data=c, chunks=ch, dtype="f4")
            arr.attrs["_ARRAY_DIMENSIONS"] = ["t", "y", "x"]
            root.attrs.update(schema_version="1.0.0", fps=FPS, source_dtype="float32",
                              pixel_to_grid=[1.0, 1.0], origin=[0.0, 0.0],
                              extent=[float(NY), float(NX)])
            (z / "manifest.json").write_text(json.dumps({"source_dtype": "float32", "cli_args": ["bench"]}))
            s = open_s(cli, dir, z)
            per_chunk = int(np.prod(ch))
            est = c.size * (MOVIE_VALUE_S + MOVIE_ZARR_CHUNK_S / per_chunk)
            print(f"| {ch} | {s:.2f} | {s / c.size * 1e9:.1f} | {s / (c.size / per_chunk) * 1e6:.1f} |"
                  f" {est / s:.1f}x |")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    run = tiles if "--tiles" in sys.argv else zarr_tiles if "--zarr-tiles" in sys.argv else main
    run(int(args[0]), args[1] if len(args) > 1 else "anfis-osl")
