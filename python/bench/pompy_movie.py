"""Writes pompy's example plume (its demos' concentration_array_demo: region 0-100 m x
-25-25 m, a 21 x 11 wind grid, source at (5, 0), dt 0.01 s, seed 20180517, 10 s warm-up) as a
plume movie in plume_nav_sim's Zarr contract, 0.5 m pixels, 10 frames per second, with
zarr-python (< 3). The same movie as python/tests/test_movies.py's, any length:

    python python/bench/pompy_movie.py SECONDS OUT.zarr
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import zarr
from pompy import models, processors


def main(seconds: float, out: Path) -> None:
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
    for _ in range(int(round(seconds * 10))):
        for _ in range(10):
            wind.update(dt)
            plume.update(dt)
        frames.append(gen.generate_single_array(plume.puff_array).T.astype(np.float32))
    c = np.stack(frames)
    root = zarr.open_group(str(out), mode="w")
    arr = root.create_dataset("concentration", data=c, chunks=(50, 100, 200), dtype="f4")
    arr.attrs["_ARRAY_DIMENSIONS"] = ["t", "y", "x"]
    root.attrs.update(
        schema_version="1.0.0", fps=10.0, source_dtype="float32", pixel_to_grid=[0.5, 0.5],
        origin=[-25.0, 0.0], extent=[50.0, 100.0],
    )
    (out / "manifest.json").write_text(
        json.dumps({"source_dtype": "float32", "cli_args": sys.argv})
    )


if __name__ == "__main__":
    main(float(sys.argv[1]), Path(sys.argv[2]))
