"""A 10 GB plume movie searched: peak memory and time per control step against the
simulator's on paper-test2 (docs/benchmarks.md, "A 10 GB movie").

The movie covers paper-test2's area (x 0..100 m, y -50..50 m) at 0.1 m pixels, 1000 x 1000
float32 pixels a frame (4 MB), 2500 frames at 10 fps (250 s, looped): 1.0e10 bytes of values.
It is written by zarr-python (< 3) in plume_nav_sim's chunk policy, (8, 64, 64) along
(t, y, x) (src/backend/contracts/zarr_chunking_compression.md), uncompressed by default so
the files hold the 10 GB (`--blosc` for the policy's Blosc/Zstd level 5). Its plume is
synthetic: a meandering, widening band from the preset's source (20, 0) downwind along +x, cut
into puffs carried at 1 m/s, so moth can find the source.

Searches: `anfis-osl run` of moth and zigzag on paper-test2 in the movie, and `eval` of moth
over N seeds (both cores), each under /usr/bin/time -v for its wall time and peak resident
memory; the movie's opening alone is timed by `plume-stats` over one point (it opens the movie
and scans every chunk). A control step's time is measured by criterion, side by side with the
simulator's: `ANFIS_OSL_MOVIE=DIR/big.zarr cargo bench --bench movie`.

    python python/bench/movie_big.py DIR [ANFIS_OSL] [--blosc] [--seeds N]
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import zarr

FRAMES, NY, NX, PIXEL, FPS = 2500, 1000, 1000, 0.1, 10.0
CHUNKS = (8, 64, 64)
PRESET = "presets/paper-test2.ron"


def plume(t0: int, n: int) -> np.ndarray:
    """Frames t0..t0+n: a band meandering about y = 0 downwind of x = 20 m, widening with
    distance, cut into puffs 3 m apart travelling at 1 m/s."""
    x = (np.arange(NX) + 0.5) * PIXEL
    y = -50.0 + (np.arange(NY) + 0.5) * PIXEL
    d = np.maximum(x - 20.0, 0.0)[None, :]
    out = np.empty((n, NY, NX), dtype=np.float32)
    for k in range(n):
        t = (t0 + k) / FPS
        centre = (0.5 + 0.08 * d) * np.sin(2 * np.pi * (0.02 * d - 0.03 * t))
        sigma = 0.4 + 0.06 * d
        band = np.exp(-0.5 * ((y[:, None] - centre) / sigma) ** 2) / (1.0 + 0.05 * d)
        puffs = np.maximum(np.sin(2 * np.pi * (d - t) / 3.0), 0.0) ** 2
        c = 5.0 * band * (0.2 + puffs)
        c[:, x < 20.0] = 0.0
        c[c < 1e-3] = 0.0
        out[k] = c
    return out


def write(path: Path, blosc: bool) -> None:
    if (path / "manifest.json").exists():
        return
    compressor = None
    if blosc:
        from numcodecs import Blosc

        compressor = Blosc(cname="zstd", clevel=5, shuffle=Blosc.SHUFFLE)
    root = zarr.open_group(str(path), mode="w")
    arr = root.create_dataset("concentration", shape=(FRAMES, NY, NX), chunks=CHUNKS,
                              dtype="f4", compressor=compressor)
    arr.attrs["_ARRAY_DIMENSIONS"] = ["t", "y", "x"]
    root.attrs.update(schema_version="1.0.0", fps=FPS, source_dtype="float32",
                      pixel_to_grid=[PIXEL, PIXEL], origin=[-50.0, 0.0],
                      extent=[NY * PIXEL, NX * PIXEL])
    for t0 in range(0, FRAMES, CHUNKS[0]):
        arr[t0:t0 + CHUNKS[0]] = plume(t0, min(CHUNKS[0], FRAMES - t0))
    (path / "manifest.json").write_text(json.dumps({"source_dtype": "float32", "cli_args": ["movie_big.py"]}))


def timed(cmd: list[str]) -> tuple[float, float, str]:
    """Wall time (s), peak resident memory (MB) and stdout of `cmd` under /usr/bin/time -v."""
    t = time.perf_counter()
    done = subprocess.run(["/usr/bin/time", "-v", *cmd], capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed: {done.stderr}")
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", done.stderr).group(1))
    return wall, rss / 1024.0, done.stdout


def main() -> None:
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    blosc = "--blosc" in sys.argv
    seeds = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else 20
    if "--seeds" in sys.argv:
        args.remove(str(seeds))
    folder = Path(args[0])
    cli = args[1] if len(args) > 1 else "target/release/anfis-osl"
    movie = folder / ("big-blosc.zarr" if blosc else "big.zarr")
    t = time.perf_counter()
    write(movie, blosc)
    disk = sum(f.stat().st_size for f in movie.rglob("*") if f.is_file())
    print(f"movie {movie}: {FRAMES} frames of {NY} x {NX} float32 = {FRAMES * NY * NX * 4 / 1e9:.2f} GB "
          f"of values, {disk / 1e9:.2f} GB on disk, chunks {CHUNKS} (ready after {time.perf_counter() - t:.0f} s)")
    # The movie's wind is the preset's: loop the 250 s movie through a 300 s search.
    preset = folder / "paper-test2-movie.ron"
    text = Path(PRESET).read_text()
    preset.write_text(text.replace("    episode: (", f"    plume_movie: Some((path: \"{movie.resolve()}\", end: loop)),\n    episode: (", 1))
    open_s, open_mb, _ = timed([cli, "plume-stats", "--preset", str(preset), "--x", "50", "--y-min", "0",
                                "--y-max", "0", "--dy", "1", "--from", "0", "--to", "0.1"])
    print(f"opening (plume-stats over one point): {open_s:.2f} s, peak {open_mb:.0f} MB")
    print("| command | outcome | wall s | peak MB |")
    print("|---|---|---|---|")
    runs = [[cli, "run", "--preset", str(preset), "--navigator", nav, "--seed", str(seed)]
            for nav in ("moth", "zigzag") for seed in range(1, 4)]
    runs.append([cli, "eval", "--preset", str(preset), "--navigator", "moth", "--seeds", str(seeds)])
    for cmd in runs:
        wall, mb, out = timed(cmd)
        lines = [line for line in out.strip().splitlines() if line.strip()]
        outcome = (lines[0].split(": ", 1)[-1] if cmd[1] == "run" else " / ".join(lines[-1:]))[:70]
        print(f"| `{' '.join(cmd[1:]).replace(str(folder), 'DIR')}` | {outcome} | {wall:.2f} | {mb:.0f} |",
              flush=True)


if __name__ == "__main__":
    main()
