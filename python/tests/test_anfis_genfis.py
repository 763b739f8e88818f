"""Clustered rule bases from Python (`genfis="subclust"|"fcm"`, `output="constant"`): the
same training as `anfis-osl train --genfis ... --output ...`, one rule per cluster on data
whose clusters are known, constant outputs with zero slopes, every bad option refused naming
its parameter, and `AnfisRegressor` taking the same parameters."""

from __future__ import annotations

import pickle
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import anfis_osl.anfis as anfis

from test_anfis import CLI, LOG_KEYS, read_log, write_csv

# Three well separated blobs in the (x1, x2) plane, each with its own linear output.
CENTRES = np.array([[-1.5, -1.5], [0.0, 1.5], [1.5, -1.0]])


def blobs(per: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    X = np.concatenate([c + 0.15 * rng.standard_normal((per, 2)) for c in CENTRES])
    label = np.repeat(np.arange(len(CENTRES)), per)
    # Output levels 0, 2, 4 with a slope on x1 inside each blob.
    y = 2.0 * label + 0.5 * (X[:, 0] - CENTRES[label, 0])
    return X, y


def fis_gaussmf_centres(text: str) -> list[float]:
    """The centres c of every `'gaussmf',[sigma c]` in .fis text."""
    out = []
    for line in text.splitlines():
        if "'gaussmf'" in line:
            params = line.split("[", 1)[1].split("]", 1)[0].split()
            out.append(float(params[1]))
    return out


@pytest.mark.parametrize(
    "options",
    [
        dict(genfis="fcm", clusters=3, cluster_seed=7, output="linear", epochs=12, step=0.05),
        dict(genfis="subclust", radius=0.5, output="constant", epochs=12, step=0.05),
        dict(genfis="subclust", radius=[0.4, 0.6, 0.5], output="linear", epochs=8),
    ],
)
def test_clustered_training_equals_the_cli(tmp_path: Path, options: dict[str, Any]) -> None:
    X, y = blobs(60, seed=3)
    names = ["a", "b", "out"]
    write_csv(tmp_path / "train.csv", X, y, names)
    args = [
        str(CLI), "train", "--data", str(tmp_path / "train.csv"), "--genfis", options["genfis"],
        "--output", options["output"], "--epochs", str(options["epochs"]),
        "--step", str(options.get("step", 0.01)), "--out", str(tmp_path / "cli.ron"),
        "--log", str(tmp_path / "log.csv"),
    ]  # fmt: skip
    if "clusters" in options:
        args += ["--clusters", str(options["clusters"])]
        args += ["--cluster-seed", str(options["cluster_seed"])]
    if "radius" in options:
        r = options["radius"]
        args += ["--radius", ",".join(map(str, r)) if isinstance(r, list) else str(r)]
    done = subprocess.run(args, capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr

    model = anfis.train(X, y, input_names=names[:2], output_name="out", **options)

    log = read_log(tmp_path / "log.csv")
    history = [{k: r[k] for k in LOG_KEYS} for r in model.history]
    assert history == log  # exact: the same clustering, the same epochs
    model.save(tmp_path / "py.ron")
    assert (tmp_path / "py.ron").read_bytes() == (tmp_path / "cli.ron").read_bytes()


@pytest.mark.parametrize(
    "options", [dict(genfis="fcm", clusters=3), dict(genfis="subclust", radius=0.5)]
)
def test_one_rule_per_known_cluster(options: dict[str, Any]) -> None:
    X, y = blobs(80, seed=1)
    model = anfis.train(X, y, epochs=20, step=0.05, **options)
    # One rule per blob, one gaussmf per input and rule.
    assert model.n_rules == 3
    assert model.mf_counts == [3, 3]
    assert model.consequents.shape == (3, 3)
    # The MFs sit on the blobs: each input's centres are the blobs' coordinates (any order).
    centres = np.array(fis_gaussmf_centres(model.to_fis())).reshape(2, 3)
    for i in range(2):
        assert np.allclose(np.sort(centres[i]), np.sort(CENTRES[:, i]), atol=0.2), centres
    # It predicts unseen rows of the same blobs.
    Xt, yt = blobs(30, seed=2)
    rmse = float(np.sqrt(np.mean((model.predict(Xt) - yt) ** 2)))
    assert rmse < 0.1 * float(np.std(yt)), rmse
    assert model.rmse_train[-1] <= model.rmse_train[0]


def test_constant_outputs_have_zero_slopes() -> None:
    X, y = blobs(60, seed=4)
    const = anfis.train(X, y, genfis="fcm", clusters=3, output="constant", epochs=10)
    assert const.output == "constant"
    assert np.all(const.consequents[:, :2] == 0.0)
    assert np.any(const.consequents[:, 2] != 0.0)
    linear = anfis.train(X, y, genfis="fcm", clusters=3, epochs=10)
    assert linear.output == "linear"
    assert np.any(linear.consequents[:, :2] != 0.0)
    # A constant grid too: output is independent of genfis.
    grid = anfis.train(X, y, mfs=2, output="constant", epochs=3)
    assert grid.n_rules == 4 and np.all(grid.consequents[:, :2] == 0.0)
    # The type survives the model file.
    assert anfis.Model.from_ron(const.to_ron()).output == "constant"


def test_fcm_seed_decides_the_model() -> None:
    X, y = blobs(40, seed=5)
    a = anfis.train(X, y, genfis="fcm", clusters=4, cluster_seed=3, epochs=2)
    b = anfis.train(X, y, genfis="fcm", clusters=4, cluster_seed=3, epochs=2)
    assert a.to_ron() == b.to_ron()


@pytest.mark.parametrize(
    "options, message",
    [
        (dict(genfis="subclust", radius=1.5), "radius[0]: 1.5 is outside (0, 1]"),
        (dict(genfis="subclust", radius=0.0), "radius[0]: 0 is outside (0, 1]"),
        (dict(genfis="subclust", radius=float("nan")), "radius[0]: NaN is outside (0, 1]"),
        (dict(genfis="subclust", radius=[0.5, 0.5]), "radius: 2 radii for 3 columns"),
        (dict(genfis="subclust", radius="wide"), "radius: expected a float or a sequence"),
        (dict(clusters=3), "parameter clusters: needs genfis='fcm'"),
        (dict(radius=0.5), "parameter radius: needs genfis='subclust'"),
        (dict(genfis="fcm"), "parameter clusters: genfis='fcm' needs clusters"),
        (dict(genfis="fcm", clusters=3, radius=0.5), "parameter radius: is subclust's"),
        (dict(genfis="subclust", clusters=3), "parameter clusters: is fcm's"),
        (dict(genfis="fcm", clusters=1), "parameter clusters: need at least 2"),
        (dict(genfis="fcm", clusters=-2), "parameter clusters: need at least 2"),
        (dict(genfis="fcm", clusters=500), "clusters: 500 clusters for 120 rows"),
        (dict(genfis="fcm", clusters=3, cluster_seed=-1), "parameter cluster_seed"),
        (dict(genfis="subclust", mf="trimf"), "parameter mf: subclust: clustering makes gaussmf"),
        (dict(genfis="fcm", clusters=2, mf="gbell"), "parameter mf: fcm: clustering makes gaussmf"),
        (dict(genfis="kmeans"), "genfis: 'kmeans' is not one of grid, subclust, fcm"),
        (dict(output="quadratic"), "output: 'quadratic' is not one of linear, constant"),
    ],
)
def test_bad_options_name_their_parameter(options: dict[str, Any], message: str) -> None:
    X, y = blobs(40, seed=6)
    with pytest.raises(ValueError) as e:
        anfis.train(X, y, **options)
    assert "invalid training parameter" in str(e.value) and message in str(e.value)


def test_constant_column_is_refused_by_subclust() -> None:
    X, y = blobs(40, seed=6)
    X[:, 1] = 1.0
    with pytest.raises(ValueError, match="column 2 is constant"):
        anfis.train(X, y, genfis="subclust")


def test_every_matlab_mf_name_is_taken() -> None:
    X, y = blobs(30, seed=8)
    for name in ["gaussmf", "gbellmf", "trimf", "trapmf", "gauss2mf", "pimf", "dsigmf", "psigmf"]:
        model = anfis.train(X, y, mfs=2, mf=name, epochs=2)
        assert f"'{name}'" in model.to_fis()


def test_regressor_takes_the_clustering_parameters() -> None:
    pytest.importorskip("sklearn")
    from sklearn.base import clone

    X, y = blobs(50, seed=9)
    reg = anfis.AnfisRegressor(genfis="fcm", clusters=3, cluster_seed=2, output="constant")
    params = reg.get_params()
    assert params["genfis"] == "fcm" and params["clusters"] == 3
    assert params["cluster_seed"] == 2 and params["output"] == "constant"
    assert params["radius"] is None
    reg.fit(X, y)
    assert reg.model_.n_rules == 3 and reg.model_.output == "constant"
    # The same training as train() with the same parameters.
    direct = anfis.train(X, y, genfis="fcm", clusters=3, cluster_seed=2, output="constant")
    assert np.array_equal(reg.predict(X), direct.predict(X))
    assert reg.score(X, y) > 0.9
    # Stored as given (a list stays a list), checked only at fit.
    sub = clone(reg).set_params(genfis="subclust", clusters=None, radius=[0.5, 0.5, 0.5])
    assert sub.get_params()["radius"] == [0.5, 0.5, 0.5]
    assert sub.fit(X, y).model_.n_rules == 3
    bad = clone(reg).set_params(genfis="subclust", radius=2.0, clusters=None)
    with pytest.raises(ValueError, match=r"radius\[0\]: 2 is outside"):
        bad.fit(X, y)
    again = pickle.loads(pickle.dumps(reg))
    assert np.array_equal(again.predict(X), reg.predict(X))
