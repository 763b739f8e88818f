"""Time per ANFIS training epoch: `anfis_osl.anfis.train` beside `anfis-osl train`, same data.

The data set is the CLI's synthetic fused-size one (`anfis-osl bench anfis --write-csv`,
16823 rows of the paper's six inputs by default), read into numpy; both train on the same
doubles with the same options. Each round runs the CLI (a subprocess, its `--json`
`seconds_per_epoch`: the training loop's wall time over the epochs) and then Python (the
wall time of the whole `train` call, numpy conversion and checks included, over the epochs);
the medians and minima over the rounds are compared (the minimum is the run least disturbed
by other work on the machine). Both runs' RMSE sequences are checked equal.

    python python/bench/anfis_train.py [--rows 16823] [--inputs 6] [--mfs 2] [--epochs 20]
        [--rounds 9] [--threads N]
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from anfis_osl import anfis

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--cli", default=os.environ.get("ANFIS_OSL_CLI", REPO / "target/release/anfis-osl")
    )
    ap.add_argument("--rows", type=int, default=16823)
    ap.add_argument("--inputs", type=int, default=6)
    ap.add_argument("--mfs", type=int, default=2)
    ap.add_argument("--epochs", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--threads", type=int, help="RAYON_NUM_THREADS for both (default: all cores)")
    a = ap.parse_args()
    if a.threads:
        # Before the first training call, which starts this process's thread pool; the CLI
        # inherits it.
        os.environ["RAYON_NUM_THREADS"] = str(a.threads)

    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "data.csv"
        subprocess.run(
            [str(a.cli), "bench", "anfis", "--rows", str(a.rows), "--inputs", str(a.inputs),
             "--epochs", "1", "--write-csv", str(data)],
            check=True, capture_output=True,
        )  # fmt: skip
        table = np.loadtxt(data, delimiter=",", skiprows=1)
        with data.open() as f:
            names = next(csv.reader(f))
        X, y = table[:, :-1], table[:, -1]
        out, log = Path(tmp) / "m.ron", Path(tmp) / "log.csv"
        cli_args = [
            str(a.cli), "train", "--data", str(data), "--mfs", str(a.mfs),
            "--epochs", str(a.epochs), "--out", str(out), "--log", str(log), "--json",
        ]  # fmt: skip

        cli_s: list[float] = []
        py_s: list[float] = []

        def run_cli() -> None:
            done = subprocess.run(cli_args, check=True, capture_output=True, text=True)
            cli_s.append(json.loads(done.stdout)["seconds_per_epoch"])

        def run_py() -> anfis.Model:
            t0 = time.perf_counter()
            m = anfis.train(
                X, y, mfs=a.mfs, epochs=a.epochs, input_names=names[:-1], output_name=names[-1]
            )
            py_s.append((time.perf_counter() - t0) / a.epochs)
            return m

        for k in range(a.rounds):
            # Alternate who goes first, so a drift in the machine's load favours neither.
            if k % 2 == 0:
                run_cli()
                model = run_py()
            else:
                model = run_py()
                run_cli()
        with log.open() as f:
            cli_rmse = [float(r["rmse_train"]) for r in csv.DictReader(f)]

    cli_med, py_med = statistics.median(cli_s), statistics.median(py_s)
    cli_min, py_min = min(cli_s), min(py_s)
    print(f"data: {a.rows} rows x {a.inputs} inputs, {a.mfs} MFs each ({model.n_rules} rules), "
          f"{a.epochs} hybrid epochs, {a.rounds} rounds")  # fmt: skip
    print("RMSE sequences identical:", model.rmse_train.tolist() == cli_rmse)
    print("CLI    s/epoch per round:", " ".join(f"{s:.4f}" for s in cli_s))
    print("Python s/epoch per round:", " ".join(f"{s:.4f}" for s in py_s))
    print(
        "Python epochs of the last round (s):",
        " ".join(f"{r['seconds']:.4f}" for r in model.history),
    )
    threads = os.environ.get("RAYON_NUM_THREADS", "all cores")
    print(f"threads: {threads}")
    print(f"median s/epoch: CLI {cli_med:.4f}, Python {py_med:.4f}; ratio {py_med / cli_med:.3f}")
    print(f"min    s/epoch: CLI {cli_min:.4f}, Python {py_min:.4f}; ratio {py_min / cli_min:.3f}")


if __name__ == "__main__":
    main()
