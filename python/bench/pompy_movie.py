"""Writes pompy's example plume (its demos' concentration_array_demo: region 0-100 m x
-25-25 m, a 21 x 11 wind grid, source at (5, 0), dt 0.01 s, seed 20180517, 10 s warm-up) as a
plume movie in plume_nav_sim's Zarr contract, 0.5 m pixels, 10 frames per second, with
zarr-python (< 3). With the defaults, the same movie as python/tests/test_movies.py's, any
length:

    python python/bench/pompy_movie.py SECONDS OUT.zarr [--warmup=S] [--wind]

`--warmup=S` runs pompy's model S seconds before the first frame instead of the demo's 10 s
(after 10 s the plume has only reached x = 15 m; it takes about 100 s at 1 m/s to cross the
region); `--wind` also writes pompy's wind at the pixel centres as `wind_u`, `wind_v`
(t, y, x), so the anemometer reads the wind that carried the puffs.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import zarr
from pompy import models, processors


def main(seconds: float, out: Path, warmup_s: float, with_wind: bool) -> None:
    rng = np.random.RandomState(20180517)
    region = models.Rectangle(x_min=0.0, x_max=100.0, y_min=-25.0, y_max=25.0)
    wind = models.WindModel(region, 21, 11, rng=rng)
    plume = models.PlumeModel(region, (5.0, 0.0, 0.0), wind, rng=rng)
    dt = 0.01
    for _ in range(int(round(warmup_s / dt))):
        wind.update(dt)
        plume.update(dt)
    gen = processors.ConcentrationArrayGenerator(region, 0.01, 200, 100, 1.0)
    # Pixel centres (0.5 m pixels): where the wind is sampled.
    xs, ys = np.arange(200) * 0.5 + 0.25, np.arange(100) * 0.5 - 25.0 + 0.25
    frames, us, vs = [], [], []
    for _ in range(int(round(seconds * 10))):
        for _ in range(10):
            wind.update(dt)
            plume.update(dt)
        frames.append(gen.generate_single_array(plume.puff_array).T.astype(np.float32))
        if with_wind:
            wind.velocity_at_pos(0.0, 0.0)  # builds the model's interpolators for this step
            us.append(wind._interp_u(xs, ys).T.astype(np.float32))
            vs.append(wind._interp_v(xs, ys).T.astype(np.float32))
    c = np.stack(frames)
    root = zarr.open_group(str(out), mode="w")
    arr = root.create_dataset("concentration", data=c, chunks=(10, 100, 200), dtype="f4")
    arr.attrs["_ARRAY_DIMENSIONS"] = ["t", "y", "x"]
    if with_wind:
        for name, v in (("wind_u", us), ("wind_v", vs)):
            w = root.create_dataset(name, data=np.stack(v), chunks=(10, 100, 200), dtype="f4")
            w.attrs["_ARRAY_DIMENSIONS"] = ["t", "y", "x"]
    root.attrs.update(
        schema_version="1.0.0", fps=10.0, source_dtype="float32", pixel_to_grid=[0.5, 0.5],
        origin=[-25.0, 0.0], extent=[50.0, 100.0],
    )
    (out / "manifest.json").write_text(
        json.dumps({"source_dtype": "float32", "cli_args": sys.argv})
    )


if __name__ == "__main__":
    flags = [a for a in sys.argv[1:] if a.startswith("--")]
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    warm = next((float(f.split("=", 1)[1]) for f in flags if f.startswith("--warmup=")), 10.0)
    main(float(args[0]), Path(args[1]), warm, "--wind" in flags)
