"""ANFIS from numpy (`anfis_osl.anfis`): training equals `anfis-osl train` on the same data
(RMSE per epoch, step sizes, model files), predictions equal `anfis-osl predict`, .fis text
equals `anfis-osl export`, bad input raises the CLI's message, and `AnfisRegressor` passes
scikit-learn's `check_estimator`."""

from __future__ import annotations

import csv
import os
import pickle
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import anfis_osl.anfis as anfis

REPO = Path(os.environ.get("ANFIS_OSL_REPO", Path(__file__).resolve().parents[2]))
CLI = Path(os.environ.get("ANFIS_OSL_CLI", REPO / "target" / "release" / "anfis-osl"))


def cli_error(*args: str) -> str:
    """The message `anfis-osl ARGS` fails with: its stderr without `error: ` and without the
    `training on FILE: ` or `the initial model of FILE: ` context it gives errors met while
    making the initial model or training (there is no file here)."""
    done = subprocess.run([str(CLI), *args], capture_output=True, text=True, check=False)
    assert done.returncode != 0, done.stdout
    text = done.stderr.strip()
    assert text.startswith("error: "), text
    text = text[len("error: ") :]
    if "--data" in args:
        data = args[args.index("--data") + 1]
        for context in (f"training on {data}: ", f"the initial model of {data}: "):
            text = text[len(context) :] if text.startswith(context) else text
    return text


def write_csv(path: Path, X: np.ndarray, y: np.ndarray, names: list[str]) -> None:
    """Rows in Python's shortest round-trip form, so the CLI reads the same doubles."""
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for row, out in zip(X, y):
            w.writerow([repr(float(v)) for v in row] + [repr(float(out))])


# The columns of `anfis-osl train --log`, which `Model.history`'s dicts also carry.
LOG_KEYS = ("epoch", "rmse_train", "rmse_check", "step", "epochs")


def read_log(path: Path) -> list[dict[str, Any]]:
    with path.open() as f:
        return [
            {
                "epoch": int(r["epoch"]),
                "rmse_train": float(r["rmse_train"]),
                "rmse_check": float(r["rmse_check"]) if r["rmse_check"] else None,
                "step": float(r["step"]),
                "epochs": int(r["epochs"]),
            }
            for r in csv.DictReader(f)
        ]


def data(rows: int, inputs: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    X = rng.uniform(-2.0, 2.0, size=(rows, inputs))
    y = np.sin(X[:, 0]) * np.cos(X[:, -1]) + 0.05 * rng.standard_normal(rows)
    return X, y


@pytest.mark.parametrize(
    "options",
    [
        dict(mfs=3, mf="gauss", method="hybrid", epochs=40, step=0.05),
        dict(mfs=[2, 3, 2], mf="gbell", method="hybrid", epochs=25, step=0.02),
        dict(mfs=2, mf="gauss", method="backprop", epochs=30, step=0.1),
    ],
)
def test_train_equals_the_cli(tmp_path: Path, options: dict[str, Any]) -> None:
    X, y = data(300, 3, seed=4)
    Xc, yc = data(90, 3, seed=5)
    names = ["ux", "uy", "rho", "out"]
    write_csv(tmp_path / "train.csv", X, y, names)
    write_csv(tmp_path / "check.csv", Xc, yc, names)
    mfs = options["mfs"]
    mfs_arg = ",".join(map(str, mfs)) if isinstance(mfs, list) else str(mfs)
    done = subprocess.run(
        [
            str(CLI), "train", "--data", str(tmp_path / "train.csv"),
            "--checking", str(tmp_path / "check.csv"), "--mfs", mfs_arg,
            "--mf", options["mf"], "--method", options["method"],
            "--epochs", str(options["epochs"]), "--step", str(options["step"]),
            "--out", str(tmp_path / "cli.ron"), "--out-check", str(tmp_path / "cli-check.ron"),
            "--log", str(tmp_path / "log.csv"),
        ],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr

    model = anfis.train(X, y, check=(Xc, yc), input_names=names[:3], output_name="out", **options)

    log = read_log(tmp_path / "log.csv")
    history = [{k: r[k] for k in LOG_KEYS} for r in model.history]
    assert len(log) == options["epochs"]
    assert history == log  # exact: the same doubles, epoch by epoch
    assert model.rmse_train.tolist() == [r["rmse_train"] for r in log]
    assert model.rmse_check.tolist() == [r["rmse_check"] for r in log]
    assert model.rmse_train.min() < model.rmse_train[0]  # it learned something
    # The same model files, byte for byte.
    model.save(tmp_path / "py.ron")
    model.best_check.save(tmp_path / "py-check.ron")
    assert (tmp_path / "py.ron").read_bytes() == (tmp_path / "cli.ron").read_bytes()
    assert (tmp_path / "py-check.ron").read_bytes() == (tmp_path / "cli-check.ron").read_bytes()


def test_predict_and_fis_equal_the_cli(tmp_path: Path, cli) -> None:
    X, y = data(200, 2, seed=1)
    model = anfis.train(X, y, mfs=[3, 2], epochs=15, step=0.05)
    path = tmp_path / "sinc.ron"
    model.save(path)
    rows = data(50, 2, seed=2)[0]
    write_csv(tmp_path / "rows.csv", rows, np.zeros(len(rows)), ["x1", "x2", "y"])
    out = cli("predict", "--model", str(path), "--data", str(tmp_path / "rows.csv"))
    assert model.predict(rows).tolist() == [float(v) for v in out.split()]

    cli("export", "--model", str(path), "--fis", str(tmp_path / "cli.fis"))
    loaded = anfis.Model.load(path)
    assert loaded == model
    assert loaded.to_fis(tmp_path / "py.fis") == (tmp_path / "cli.fis").read_text()
    assert (tmp_path / "py.fis").read_bytes() == (tmp_path / "cli.fis").read_bytes()
    # Not loaded from a file, the system keeps the model's own name.
    assert "Name='anfis'" in model.to_fis()


@pytest.mark.parametrize(
    "name", ["ba-anfis", "fu-anfis", "fu-anfis-bc", "fu-anfis-general", "mo-anfis"]
)
def test_builtin_models_export_as_the_cli(tmp_path: Path, repo: Path, cli, name: str) -> None:
    """The paper's six-input models get Table I's labels from `export`; so from `to_fis`."""
    path = repo / "models" / f"{name}.ron"
    cli("export", "--model", str(path), "--fis", str(tmp_path / "cli.fis"))
    text = (tmp_path / "cli.fis").read_text()
    assert anfis.Model.load(path).to_fis() == text
    assert anfis.Model.load(name).to_fis() == text


def test_model_record_round_trips(tmp_path: Path) -> None:
    X, y = data(150, 2, seed=3)
    model = anfis.train(X, y, mfs=2, epochs=12, check=3)  # every 3rd row checks
    assert (model.n_inputs, model.n_rules, model.mf_counts) == (2, 4, [2, 2])
    assert model.input_names == ["x1", "x2"] and model.output_name == "y"
    t = model.training
    assert t["epochs_run"] == 12 and t["stop_reason"] == "epochs" and t["method"] == "hybrid"
    assert len(t["rmse_check"]) == 12
    assert t["rmse_train"][t["best_epoch"] - 1] == min(t["rmse_train"])
    assert model.train_seconds > 0 and all(r["seconds"] > 0 for r in model.history)
    back = pickle.loads(pickle.dumps(model))
    assert back == model and back.predict(X).tolist() == model.predict(X).tolist()
    assert back.history is None  # the run's figures are not part of the model
    assert anfis.Model.from_ron(model.to_ron()) == model
    assert anfis.Model.load("fu-anfis").n_inputs == 6


def test_dataframe_names_and_list_input() -> None:
    pd = pytest.importorskip("pandas")
    X, y = data(100, 2, seed=6)
    df = pd.DataFrame(X, columns=["wind", "conc"])
    model = anfis.train(df, pd.Series(y, name="heading"), epochs=3)
    assert model.input_names == ["wind", "conc"] and model.output_name == "heading"
    same = anfis.train(
        X.tolist(), y.tolist(), epochs=3, input_names=["wind", "conc"], output_name="heading"
    )
    assert same == model
    # Non-contiguous views are read in row order.
    wide = np.hstack([X, X])[:, ::2]
    assert anfis.train(wide, y, epochs=3) == anfis.train(np.ascontiguousarray(wide), y, epochs=3)


def test_callback_stops_and_raises() -> None:
    X, y = data(100, 2, seed=7)
    seen: list[int] = []

    def stop_at_4(r: dict[str, Any]) -> bool:
        seen.append(r["epoch"])
        return r["epoch"] < 4

    model = anfis.train(X, y, epochs=50, callback=stop_at_4)
    assert seen == [1, 2, 3, 4]
    assert model.training["stop_reason"] == "cancelled" and model.training["epochs_run"] == 4

    def boom(r: dict[str, Any]) -> None:
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        anfis.train(X, y, epochs=5, callback=boom)


def test_bad_input_raises_the_cli_message(tmp_path: Path) -> None:
    X, y = data(60, 2, seed=8)
    write_csv(tmp_path / "d.csv", X, y, ["x1", "x2", "y"])
    d = str(tmp_path / "d.csv")
    out = str(tmp_path / "m.ron")
    for mfs_cli, mfs_py in [("0", 0), ("2,2,2", [2, 2, 2]), ("300", 300)]:
        with pytest.raises(ValueError) as e:
            anfis.train(X, y, mfs=mfs_py)
        assert str(e.value) == cli_error("train", "--data", d, "--mfs", mfs_cli, "--out", out)
    with pytest.raises(ValueError, match="^invalid training parameter mfs: need at least 1"):
        anfis.train(X, y, mfs=-2)
    with pytest.raises(ValueError, match="^invalid training parameter mfs: expected an int"):
        anfis.train(X, y, mfs="two")
    for key, value, cli_flag in [
        ("epochs", 0, "--epochs"),
        ("step", 0.0, "--step"),
        ("step_dec", 1.5, "--step-dec"),
    ]:
        with pytest.raises(ValueError) as e:
            anfis.train(X, y, **{key: value})
        assert str(e.value) == cli_error("train", "--data", d, cli_flag, str(value), "--out", out)
    with pytest.raises(
        ValueError,
        match=r"^invalid training parameter mf: 'tri' is not one of gaussmf \(gauss\), "
        r"gbellmf \(gbell\), trimf, trapmf, gauss2mf, pimf, dsigmf, psigmf, sigmf, smf, zmf$",
    ):
        anfis.train(X, y, mf="tri")

    # Too many rules or consequents: refused before any work, as the CLI refuses them.
    wide = np.random.default_rng(0).uniform(size=(40, 20))
    write_csv(tmp_path / "wide.csv", wide, wide[:, 0], [f"x{i}" for i in range(1, 21)] + ["y"])
    with pytest.raises(ValueError) as e:
        anfis.train(wide, wide[:, 0])
    assert str(e.value) == cli_error("train", "--data", str(tmp_path / "wide.csv"), "--out", out)
    assert "more than 65536 rules" in str(e.value)
    with pytest.raises(ValueError, match="11264 consequents; at most 6000"):
        anfis.train(wide[:, :10], wide[:, 0])

    # One row: every column is constant (the CLI adds its file as context).
    write_csv(tmp_path / "one.csv", X[:1], y[:1], ["x1", "x2", "y"])
    with pytest.raises(ValueError) as e:
        anfis.train(X[:1], y[:1])
    assert str(e.value) == cli_error("train", "--data", str(tmp_path / "one.csv"), "--out", out)
    assert "input column 1 ('x1') is constant" in str(e.value)
    with pytest.raises(ValueError, match="^invalid data: no training rows$"):
        anfis.train(X[:0], y[:0])

    # Non-finite values and shapes, located.
    bad = X.copy()
    bad[4, 1] = np.nan
    with pytest.raises(
        ValueError, match=r"^training data: invalid data: row 5, input 2 is not finite$"
    ):
        anfis.train(bad, y)
    yinf = y.copy()
    yinf[2] = np.inf
    with pytest.raises(
        ValueError, match=r"^training data: invalid data: row 3, output is not finite$"
    ):
        anfis.train(X, yinf)
    with pytest.raises(
        ValueError, match=r"^checking data: invalid data: row 5, input 2 is not finite$"
    ):
        anfis.train(X, y, check=(bad, y))
    with pytest.raises(ValueError, match=r"^checking data: 2 columns, the training data has 3$"):
        anfis.train(X, y, check=(X[:, :1], y))
    with pytest.raises(ValueError, match=r"^y: 59 values for the 60 rows of X$"):
        anfis.train(X, y[1:])
    with pytest.raises(
        ValueError, match=r"^X: expected a 2-D array \(rows, inputs\), got shape \(60,\)$"
    ):
        anfis.train(X[:, 0], y)
    with pytest.raises(ValueError, match=r"^y: expected a 1-D array, got shape \(60, 1\)$"):
        anfis.train(X, y[:, None])
    with pytest.raises(ValueError, match="^X: not an array of numbers"):
        anfis.train([["a", "b"]], [1.0])
    with pytest.raises(ValueError, match="^input_names: 3 names for the 2 columns of X$"):
        anfis.train(X, y, input_names=["a", "b", "c"])
    with pytest.raises(ValueError, match="^check: expected a tuple"):
        anfis.train(X, y, check="every other")
    with pytest.raises(ValueError, match="^finder: "):
        anfis.train(X, y, finder="telepathy")

    model = anfis.train(X, y, epochs=2)
    with pytest.raises(ValueError, match="^X: 3 columns; the model takes 2 inputs$"):
        model.predict(np.ones((4, 3)))
    with pytest.raises(ValueError, match="^X: invalid data: row 5, input 2 is not finite$"):
        model.predict(bad)

    missing = tmp_path / "nope.ron"
    write_csv(tmp_path / "rows.csv", X, y, ["x1", "x2", "y"])
    with pytest.raises(FileNotFoundError) as e:
        anfis.Model.load(missing)
    assert str(e.value) == cli_error(
        "predict", "--model", str(missing), "--data", str(tmp_path / "rows.csv")
    )
    with pytest.raises(ValueError, match="no-field"):
        anfis.Model.from_ron('(format: "anfis-osl-model", no-field: 1)', "x.ron")


def test_finder_is_recorded(tmp_path: Path) -> None:
    X, y = data(80, 2, seed=9)
    anfis.train(X, y, epochs=2, finder="infotaxis").save(tmp_path / "m.ron")
    assert 'finder: Some("infotaxis")' in (tmp_path / "m.ron").read_text()


# ---- the scikit-learn estimator


def test_regressor_fits_like_train() -> None:
    pytest.importorskip("sklearn")
    X, y = data(240, 2, seed=10)
    reg = anfis.AnfisRegressor(mfs=3, epochs=30, step=0.05)
    assert reg.get_params() == dict(
        mfs=3,
        mf="gauss",
        epochs=30,
        step=0.05,
        step_dec=0.9,
        step_inc=1.1,
        error_goal=0.0,
        method="hybrid",
        genfis="grid",
        radius=None,
        clusters=None,
        cluster_seed=1,
        output="linear",
    )
    assert reg.fit(X[:200], y[:200]) is reg
    same = anfis.train(X[:200], y[:200], mfs=3, epochs=30, step=0.05)
    assert reg.model_ == same and reg.n_features_in_ == 2
    assert reg.rmse_train_.tolist() == same.rmse_train.tolist()
    assert reg.predict(X[200:]).tolist() == same.predict(X[200:]).tolist()
    assert reg.score(X[200:], y[200:]) > 0.9
    reg.set_params(mf="bogus")  # stored as given; fit checks it
    with pytest.raises(ValueError, match="invalid training parameter mf"):
        reg.fit(X, y)
    with pytest.raises(ValueError, match="X has 3 features, but AnfisRegressor is expecting 2"):
        anfis.AnfisRegressor(epochs=2).fit(X, y).predict(np.ones((3, 3)))


def test_regressor_keeps_dataframe_feature_names() -> None:
    pd = pytest.importorskip("pandas")
    pytest.importorskip("sklearn")
    X, y = data(80, 2, seed=11)
    reg = anfis.AnfisRegressor(epochs=3).fit(pd.DataFrame(X, columns=["u", "v"]), y)
    assert list(reg.feature_names_in_) == ["u", "v"] and reg.model_.input_names == ["u", "v"]


@pytest.mark.parametrize(
    "params",
    [
        {},
        {"mfs": 1},
        {"mfs": 3, "mf": "gbell", "epochs": 4},
        # Clustered starts: a few rules on any number of features, so no grid limit.
        {"genfis": "fcm", "clusters": 2},
        {"genfis": "fcm", "clusters": 3, "output": "constant", "epochs": 4},
    ],
)
def test_check_estimator(params: dict[str, Any]) -> None:
    pytest.importorskip("sklearn")
    from sklearn.utils.estimator_checks import check_estimator

    est = anfis.AnfisRegressor(**params)
    expected = anfis.expected_failed_checks(est)
    results = check_estimator(est, expected_failed_checks=expected, on_fail=None, on_skip=None)
    failed = [(r["check_name"], repr(r["exception"])) for r in results if r["status"] == "failed"]
    assert failed == []
    # Each declared failure does fail, and for the reason given: the grid's size.
    xfailed = {r["check_name"]: r["exception"] for r in results if r["status"] == "xfail"}
    assert set(xfailed) == set(expected)
    for e in xfailed.values():
        assert isinstance(e, ValueError) and "consequents; at most 6000" in str(e)
    passed = sum(r["status"] == "passed" for r in results)
    assert passed >= 45
    if params.get("mfs") == 1 or "genfis" in params:
        assert expected == {}


def test_ctrl_c_stops_training() -> None:
    """Training runs without the GIL, yet Ctrl-C (SIGINT) stops it between epochs."""
    import signal
    import threading
    import time

    X, y = data(200, 2, seed=12)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        anfis.train(X, y, epochs=10**7)  # hours, if it were not stopped
    timer.cancel()
    assert time.perf_counter() - t0 < 10


def test_trains_in_a_thread_beside_python_work() -> None:
    """Trained in a thread (where it does not take the GIL back between epochs) while another
    thread runs Python code, the model is the one trained on the main thread."""
    import threading

    X, y = data(300, 2, seed=13)
    done: list[anfis.Model] = []
    worker = threading.Thread(target=lambda: done.append(anfis.train(X, y, mfs=3, epochs=30)))
    worker.start()
    while worker.is_alive():
        sum(range(1000))  # Python work holding the GIL most of the time
    worker.join()
    assert done[0] == anfis.train(X, y, mfs=3, epochs=30)
