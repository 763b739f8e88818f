"""Recorded plumes against the field's own writers and readers (docs/recorded-plumes.md):
zarr-python (< 3), h5py and numpy write movies that `anfis-osl` reads back exactly at pixel
centres; `plume-stats --plume-movie` is the numpy mean of the same frames; pompy's
ConcentrationArrayGenerator makes a movie moth and infotaxis search in; plume_nav_sim's own
loader opens what `anfis-osl record` writes. Only the CLI is driven (ANFIS_OSL_CLI)."""

from __future__ import annotations

import csv
import io
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

import h5py  # the PLIF and DNS recordings' writer
import zarr  # zarr < 3: the contract's writer

from conftest import _cli  # noqa: E402

# pompy 0.1.1 converts one-element arrays to floats, which numpy 2.x deprecates (a warning
# per puff per step).
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

FPS = 10.0  # frames per second (Hz): one frame per 0.1 s control step


def run(*args: str, ok: bool = True) -> subprocess.CompletedProcess:
    done = subprocess.run([str(_cli()), *args], capture_output=True, text=True, check=False)
    if ok:
        assert done.returncode == 0, done.stderr
    return done


def movie_frames(t: int = 30, ny: int = 12, nx: int = 16) -> np.ndarray:
    rng = np.random.default_rng(5)
    c = rng.random((t, ny, nx), dtype=np.float32) * 3.0
    c[c < 1.0] = 0.0  # zeros must stay zeros
    return c


def preset(tmp: Path, *, x: tuple, y: tuple, extra: str = "") -> Path:
    """A search area inside the movie, a control step of one frame, no warm-up."""
    p = tmp / "p.ron"
    p.write_text(
        f"(area: (x_min: {x[0]}, x_max: {x[1]}, y_min: {y[0]}, y_max: {y[1]}),"
        f" source: (x: {x[0] + 1.0}, y: {(y[0] + y[1]) / 2}),"
        f" robot: (start: ({x[1] - 1.0}, {y[0] + 1.0})),"
        f" episode: (dt: 0.1, warmup_s: 0.0, time_limit_s: 60.0){extra})"
    )
    return p


def transect(preset_path: Path, movie: Path, x: float, y0: float, y1: float, dy: float, t0: float, t1: float):
    out = run(
        "plume-stats", "--preset", str(preset_path), "--plume-movie", str(movie),
        "--x", repr(x), "--y-min", repr(y0), "--y-max", repr(y1), "--dy", repr(dy),
        "--from", repr(t0), "--to", repr(t1),
    ).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    return np.array([float(r["y"]) for r in rows]), np.array([float(r["mean_concentration"]) for r in rows])


def write_zarr(path: Path, c: np.ndarray, pixel: float, origin: tuple, chunks: tuple = (), **kw) -> None:
    root = zarr.open_group(str(path), mode="w")
    chunks = chunks or (7, c.shape[1], c.shape[2])
    arr = root.create_dataset("concentration", data=c, chunks=chunks, dtype="f4", **kw)
    arr.attrs["_ARRAY_DIMENSIONS"] = ["t", "y", "x"]
    root.attrs.update(
        schema_version="1.0.0", fps=FPS, source_dtype="float32",
        pixel_to_grid=[pixel, pixel], origin=list(origin),
        extent=[c.shape[1] * pixel, c.shape[2] * pixel],
    )
    (path / "manifest.json").write_text(json.dumps({"source_dtype": "float32", "cli_args": ["test"]}))


def check_centres(tmp: Path, movie: Path, c: np.ndarray, pixel: float, origin: tuple) -> None:
    """Every pixel of column j, frame k + 1, read through a one-step window (its ends a
    hundredth of a step off the frames, so the window rounds to one step)."""
    ny, nx = c.shape[1:]
    x0, y0 = origin[1], origin[0]
    p = preset(tmp, x=(x0, x0 + nx * pixel), y=(y0, y0 + ny * pixel))
    for j in (0, 5, nx - 1):
        for k in (1, 11, 27):
            x = x0 + (j + 0.5) * pixel
            ys, means = transect(p, movie, x, y0 + 0.5 * pixel, y0 + (ny - 0.5) * pixel, pixel, k / FPS - 0.01, (k + 1) / FPS + 0.01)
            assert len(ys) == ny
            np.testing.assert_array_equal(means, c[k + 1, :, j].astype(np.float64))


def test_a_zarr_python_dataset_reads_back_exactly_at_pixel_centres(tmp_path):
    c = movie_frames()
    path = tmp_path / "zp.zarr"
    write_zarr(path, c, 0.5, (-3.0, 2.0))
    check_centres(tmp_path, path, c, 0.5, (-3.0, 2.0))


def test_a_zarr_python_dataset_in_plume_nav_sims_chunks_reads_back_exactly(tmp_path):
    """plume_nav_sim's chunk policy (zarr_chunking_compression.md: (8, 64, 64), Blosc/Zstd
    level 5) scaled to the small frame: tiles of 5 x 6 pixels that do not divide it, read a
    tile at a time."""
    from numcodecs import Blosc

    c = movie_frames()
    path = tmp_path / "tiles.zarr"
    write_zarr(path, c, 0.5, (-3.0, 2.0), chunks=(8, 5, 6),
               compressor=Blosc(cname="zstd", clevel=5, shuffle=Blosc.SHUFFLE))
    check_centres(tmp_path, path, c, 0.5, (-3.0, 2.0))


def test_an_npy_movie_with_its_sidecar_reads_back_exactly(tmp_path):
    c = movie_frames()
    path = tmp_path / "m.npy"
    np.save(path, c)
    (tmp_path / "m.npy.plume-movie.yaml").write_text(
        "version: 1\nfps: 10.0\nspatial_unit: mm\npixels_per_unit: [2.0, 2.0]\n"
    )
    # 2 pixels per mm: 0.5 mm pixels; the preset reads it at 1 m per mm.
    check_centres(tmp_path, path, c, 0.5, (0.0, 0.0))


def write_h5(path: Path, c: np.ndarray, **layout) -> None:
    with h5py.File(path, "w", libver=layout.pop("libver", "earliest")) as f:
        f.create_dataset("exchange/data", data=c, **layout)
    Path(f"{path}.plume-movie.yaml").write_text(
        "version: 1\nfps: 10.0\nspatial_unit: mm\npixels_per_unit: [2.0, 2.0]\n"
        "h5_dataset: /exchange/data\n"
    )


@pytest.mark.parametrize(
    "layout",
    [
        {},  # contiguous
        {"chunks": (4, 12, 16), "compression": "gzip", "shuffle": True},
        {"chunks": (1, 6, 8), "compression": "gzip", "fletcher32": True, "libver": "latest"},
    ],
    ids=["contiguous", "gzip-shuffle", "tiled-checksummed-latest"],
)
def test_an_hdf5_movie_h5py_writes_reads_back_exactly(tmp_path, layout):
    c = movie_frames()
    path = tmp_path / "plif.h5"
    write_h5(path, c, **layout)
    check_centres(tmp_path, path, c, 0.5, (0.0, 0.0))


def test_a_search_in_an_hdf5_movie_is_the_search_in_the_same_npy_movie(tmp_path):
    c = movie_frames()
    write_h5(tmp_path / "m.h5", c, chunks=(5, 12, 16), compression="gzip")
    np.save(tmp_path / "m.npy", c.astype(np.float64))
    (tmp_path / "m.npy.plume-movie.yaml").write_text(
        "version: 1\nfps: 10.0\nspatial_unit: mm\npixels_per_unit: [2.0, 2.0]\n"
    )
    p = preset(tmp_path, x=(0.0, 8.0), y=(0.0, 6.0))
    out = [
        run("run", "--preset", str(p), "--plume-movie", str(tmp_path / name), "--navigator", "moth",
            "--seed", "3", "--trace", str(tmp_path / f"{name}.csv")).stdout
        for name in ("m.h5", "m.npy")
    ]
    assert out[0] == out[1]
    assert (tmp_path / "m.h5.csv").read_bytes() == (tmp_path / "m.npy.csv").read_bytes()
    done = run("run", "--preset", str(p), "--plume-movie", str(tmp_path / "m.h5"), "--navigator", "moth",
               "--seed", "3", "--json").stdout
    assert json.loads(done)


def test_malformed_hdf5_movies_are_refused_with_the_dataset_and_the_fault(tmp_path):
    c = movie_frames()
    c[3, 2, 1] = np.nan
    path = tmp_path / "bad.h5"
    write_h5(path, c, chunks=(4, 12, 16), compression="gzip")
    p = preset(tmp_path, x=(0.0, 8.0), y=(0.0, 6.0))
    done = run("run", "--preset", str(p), "--plume-movie", str(path), ok=False)
    assert done.returncode != 0 and "concentration[t=3, y=2, x=1]: NaN in frame 3" in done.stderr, done.stderr
    Path(f"{path}.plume-movie.yaml").write_text("version: 1\nfps: 10.0\nspatial_unit: pixel\nh5_dataset: /exchange/movie\n")
    done = run("run", "--preset", str(p), "--plume-movie", str(path), ok=False)
    assert "bad.h5: /exchange/movie: cannot be opened as a dataset" in done.stderr, done.stderr
    assert "/exchange holds data" in done.stderr, done.stderr


def test_plume_stats_is_the_numpy_mean_of_the_same_frames(tmp_path):
    c = movie_frames()
    path = tmp_path / "zp.zarr"
    write_zarr(path, c, 0.5, (0.0, 0.0))
    p = preset(tmp_path, x=(0.0, 8.0), y=(0.0, 6.0))
    j = 9
    ys, means = transect(p, path, (j + 0.5) * 0.5, 0.25, 5.75, 0.5, 0.4, 2.5)
    want = c[5:26, :, j].astype(np.float64).mean(axis=0)  # frames 0.4 s + 1 step .. 2.5 s
    np.testing.assert_allclose(means, want, rtol=1e-5, atol=0)
    assert (want > 0).all()


def test_malformed_datasets_are_refused_with_the_file_and_the_fault(tmp_path):
    c = movie_frames()
    path = tmp_path / "bad.zarr"
    write_zarr(path, c, 0.5, (0.0, 0.0))
    zarr.open_group(str(path), mode="a").attrs["fps"] = -2
    p = preset(tmp_path, x=(0.0, 8.0), y=(0.0, 6.0))
    done = run("run", "--preset", str(p), "--plume-movie", str(path), ok=False)
    assert done.returncode != 0 and "bad.zarr: attrs.fps: must be positive, got -2" in done.stderr, done.stderr
    c[3, 2, 1] = np.nan
    write_zarr(path, c, 0.5, (0.0, 0.0))
    done = run("run", "--preset", str(p), "--plume-movie", str(path), ok=False)
    assert "concentration[t=3, y=2, x=1]: NaN in frame 3" in done.stderr, done.stderr


def test_plume_nav_sims_loader_opens_our_recording_with_the_same_frames(tmp_path):
    from plume_nav_sim.plume.video import VideoConfig, VideoPlume
    import xarray as xr

    p = tmp_path / "sim.ron"
    p.write_text(
        "(area: (x_min: 0.0, x_max: 30.0, y_min: -8.0, y_max: 8.0), source: (x: 4.0, y: 0.0),"
        " wind: (u0: (1.0, 0.0), nodes: (7, 5)), robot: (start: (25.0, -5.0)),"
        " episode: (warmup_s: 30.0))"
    )
    out = tmp_path / "rec.zarr"
    run("record", "--preset", str(p), "--seconds", "6", "--fps", "5", "--cell", "0.5", "--out", str(out))
    plume = VideoPlume(VideoConfig(path=str(out)))
    assert plume.num_frames == 30 and (plume.grid_size.width, plume.grid_size.height) == (60, 32)
    ds = xr.open_zarr(str(out))
    theirs = ds["concentration"].values
    assert not np.isnan(theirs).any(), "zeros stay zeros: the fill value is not 0"
    assert (theirs == 0).any() and (theirs > 0).any()
    plume.advance_to_step(7)
    np.testing.assert_array_equal(plume.field_array, theirs[7])
    raw = zarr.open_group(str(out), mode="r")
    np.testing.assert_array_equal(raw["concentration"][:], theirs)
    assert ds["wind_u"].dims == ("t", "y", "x")


def pompy_movie(path: Path, seconds: float = 10.0) -> None:
    """pompy's own example (its demos' concentration_array_demo: region, wind, plume, dt,
    seed, 10 s warm-up) at 0.5 m pixels, one frame per 0.1 s, written with zarr-python."""
    from pompy import models, processors

    rng = np.random.RandomState(20180517)
    region = models.Rectangle(x_min=0.0, x_max=100.0, y_min=-25.0, y_max=25.0)
    wind = models.WindModel(region, 21, 11, rng=rng)
    plume = models.PlumeModel(region, (5.0, 0.0, 0.0), wind, rng=rng)
    dt = 0.01
    for _ in np.arange(0, 10, dt):
        wind.update(dt)
        plume.update(dt)
    gen = processors.ConcentrationArrayGenerator(region, 0.01, 200, 100, 1.0)
    frames = []
    for _ in range(int(seconds * FPS)):
        for _ in range(10):
            wind.update(dt)
            plume.update(dt)
        frames.append(gen.generate_single_array(plume.puff_array).T.astype(np.float32))
    # Rows along +y from y = -25 m, columns along +x from x = 0.
    write_zarr(path, np.stack(frames), 0.5, (-25.0, 0.0))


POMPY_PRESET = (
    "(area: (x_min: 0.0, x_max: 100.0, y_min: -25.0, y_max: 25.0), source: (x: 5.0, y: 0.0),"
    " wind: (u0: (1.0, 0.0)), robot: (start: (80.0, 20.0)),"
    " episode: (warmup_s: 0.0, time_limit_s: 300.0))"
)


def test_a_pompy_movie_is_searched_by_moth_and_infotaxis(tmp_path):
    movie = tmp_path / "pompy.zarr"
    pompy_movie(movie)
    p = tmp_path / "pompy.ron"
    p.write_text(POMPY_PRESET)
    out = run(
        "eval", "--preset", str(p), "--plume-movie", str(movie), "--navigator", "moth",
        "--navigator", "infotaxis", "--seeds", "10", "--csv", str(tmp_path / "e.csv"),
    ).stdout
    rows = list(csv.DictReader(open(tmp_path / "e.csv")))
    rate = {n: np.mean([r["success"] == "true" for r in rows if r["navigator"] == n]) for n in ("moth", "infotaxis")}
    assert rate["moth"] >= 0.8, out
    # With the defaults, infotaxis's likelihood is calibrated on the simulator's denser plume:
    # in this short movie of pompy's demo it finds the source far less often. Calibrated on a
    # developed pompy movie (python/bench/pompy-movie.ron, 300 s of movie: too long to make
    # here) it finds it in 86% of 50 searches (docs/recorded-plumes.md). Here it must run in
    # the movie and find the source at least once.
    assert rate["infotaxis"] > 0.0, out
