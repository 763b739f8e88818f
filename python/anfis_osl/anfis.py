"""The ANFIS engine from numpy: train a Sugeno ANFIS, predict, save and export.

``train(X, y, ...)`` runs the engine's own pipeline, the one ``anfis-osl train`` runs
(initial rules from a grid partition, subtractive clustering or fuzzy c-means, hybrid
learning in MATLAB's order, the same parameter checks and limits), so on the same data it
gives the same RMSE sequence and the same model file. The GIL is released while it trains; Ctrl-C stops it between epochs.

``Model`` is the native model: ``predict``, ``save`` / ``load`` (the RON files of
``anfis-osl train`` and the dashboard), ``to_fis`` (MATLAB .fis text, as ``anfis-osl
export`` writes it), and the training record (``training``, ``rmse_train``,
``rmse_check``, ``history``, ``best_check``).

``AnfisRegressor`` is the same training as a scikit-learn estimator (needs scikit-learn,
imported on first use of the name): ``fit``, ``predict``, ``score``, ``get_params``,
``set_params``.

Example::

    import numpy as np
    from anfis_osl import anfis

    rng = np.random.default_rng(0)
    X = rng.uniform(-1, 1, size=(400, 2))
    y = np.sin(X[:, 0]) * X[:, 1]
    model = anfis.train(X[:300], y[:300], mfs=3, epochs=50, step=0.05,
                        check=(X[300:], y[300:]))
    model.rmse_train, model.rmse_check      # per epoch, output units
    model.predict(X[300:])                  # shape (100,)
    model.save("model.ron")                 # anfis-osl predict --model model.ron ...
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import _native
from ._native import Model, fcm

# `AnfisRegressor` is public too, but made on first use (see `__getattr__`): listed here, a
# star import would import scikit-learn, or fail without it.
__all__ = ["Model", "expected_failed_checks", "fcm", "train"]

ArrayLike = npt.ArrayLike
MfsLike = Union[int, Sequence[int]]
RadiusLike = Union[float, Sequence[float], None]
CheckLike = Union[tuple[ArrayLike, ArrayLike], int, None]


def _column_names(X: Any) -> Optional[list[str]]:
    """A DataFrame's column names (as text), else None."""
    columns = getattr(X, "columns", None)
    if columns is None:
        return None
    return [str(c) for c in columns]


def train(
    X: ArrayLike,
    y: ArrayLike,
    *,
    genfis: str = "grid",
    radius: RadiusLike = None,
    clusters: Optional[int] = None,
    cluster_seed: int = 1,
    mfs: MfsLike = 2,
    mf: str = "gauss",
    output: str = "linear",
    epochs: int = 10,
    step: float = 0.01,
    step_dec: float = 0.9,
    step_inc: float = 1.1,
    error_goal: float = 0.0,
    method: str = "hybrid",
    check: CheckLike = None,
    input_names: Optional[Sequence[str]] = None,
    output_name: Optional[str] = None,
    finder: Optional[str] = None,
    callback: Optional[Callable[[dict[str, Any]], Optional[bool]]] = None,
    allow_long: bool = False,
) -> Model:
    """Trains an ANFIS on rows ``X`` and outputs ``y``, as ``anfis-osl train`` does.

    The defaults are ``anfis-osl train``'s (MATLAB's ``anfisOptions`` but 2 gaussmf per
    input). Every argument is checked before training; a bad one raises ``ValueError`` with
    the message the command line prints (``invalid training parameter mfs: ...``).

    Args:
        X: inputs, shape (n, inputs), any array-like of numbers (input units). A
            DataFrame's column names become the input names.
        y: outputs, shape (n,) (output units). A Series' name becomes the output name.
        genfis: how the initial rules are made (``--genfis``, MATLAB genfis's option sets):
            ``"grid"``, every combination of ``mfs`` MFs per input; ``"subclust"``,
            subtractive clustering (genfis2) of the inputs and the output together, one
            rule per cluster found; ``"fcm"``, fuzzy c-means (genfis3), ``clusters`` rules.
            A clustered start has one gaussmf per input and rule.
        radius: subclust's cluster radius in (0, 1] of each column's range (``--radius``):
            one float for every input and the output, or a sequence of one per column
            (inputs then output). None: MATLAB's 0.5. Only with ``genfis="subclust"``.
        clusters: fcm's number of clusters, hence rules, at least 2 and at most the rows
            (``--clusters``). Required with ``genfis="fcm"``, refused otherwise.
        cluster_seed: seed of fcm's random initial partition (``--cluster-seed``): the
            same seed gives the same model.
        mfs: MFs per input of a grid: one count for every input, or one per input
            (``--mfs``). The grid has prod(mfs) rules; more than 65536 rules, or more than
            6000 consequent parameters (rules x (inputs + 1)), is refused before any work.
        mf: membership function type (``--mf``): a MATLAB name (``"gaussmf"``,
            ``"gbellmf"``, ``"trimf"``, ``"trapmf"``, ``"gauss2mf"``, ``"pimf"``,
            ``"dsigmf"``, ``"psigmf"``, ``"sigmf"``, ``"smf"``, ``"zmf"``) or the alias
            ``"gauss"`` or ``"gbell"``. Clustering makes gaussmf inputs: another type with
            ``genfis="subclust"`` or ``"fcm"`` is refused.
        output: rule outputs (``--output``, MATLAB's ``OutputMembershipFunctionType``):
            ``"linear"`` (first-order Sugeno) or ``"constant"`` (zero-order: the slopes in
            ``model.consequents`` stay 0).
        epochs: maximum number of epochs, at least 1 (``--epochs``).
        step: initial step size, > 0 (premise parameter units; ``--step``).
        step_dec: step-size decrease rate, in (0, 1) (``--step-dec``).
        step_inc: step-size increase rate, > 1 (``--step-inc``).
        error_goal: stop once the training RMSE is at or below this (output units, >= 0).
        method: ``"hybrid"`` (least squares + gradient) or ``"backprop"``.
        check: checking data ``(X_check, y_check)`` (``--checking``), or an int k to check
            on every k-th row of ``X`` and train on the rest; None for none.
        input_names: the inputs' names (default: a DataFrame's columns, else x1 .. xn).
        output_name: the output's name (default: a Series' name, else ``y``).
        finder: the plume finder the model's navigator runs before its first detection,
            recorded in the model (``--finder``): ``"zigzag"`` or ``"infotaxis"``.
        callback: called after every epoch with a dict of ``epoch``, ``rmse_train``,
            ``rmse_check``, ``step``, ``epochs`` (planned) and ``seconds``; returning False stops training (the
            model then says ``stop_reason == "cancelled"``). An exception it raises stops
            training and is raised from ``train``.
        allow_long: train even when the cost model (``anfis::cost``: rows x rules x
            consequents per epoch, times the epochs; for a clustered start, the clustering
            first, then the epochs of the rules it found) estimates more than an hour of
            CPU or 8 GB (``train --allow-long``); otherwise ``ValueError`` names the
            estimate.

    Returns:
        The model of the lowest training RMSE (``anfis-osl train --out``), with its
        training record; ``model.best_check`` is the model of the lowest checking RMSE.
    """
    if input_names is None:
        input_names = _column_names(X)
    if output_name is None:
        name = getattr(y, "name", None)
        output_name = str(name) if name is not None else None
    return _native.train(
        X,
        y,
        genfis=genfis,
        radius=radius,
        clusters=clusters,
        cluster_seed=cluster_seed,
        mfs=mfs,
        mf=mf,
        output=output,
        epochs=epochs,
        step=step,
        step_dec=step_dec,
        step_inc=step_inc,
        error_goal=error_goal,
        method=method,
        check=check,
        input_names=None if input_names is None else list(input_names),
        output_name=output_name,
        finder=finder,
        callback=callback,
        allow_long=allow_long,
    )


# Checks of scikit-learn's `check_estimator` that cannot apply to a grid-partition ANFIS,
# and why (docs/python.md, "ANFIS from numpy").
_GRID = (
    "fits data of 10 features: a grid partition has mfs^10 rules, and 2 MFs on 10 inputs "
    "(1024 rules, 11264 consequents) exceed the engine's limit of 6000 consequents, so fit "
    "refuses it with a ValueError naming mfs"
)
_EXPECTED_FAILED_CHECKS = {
    "check_dtype_object": _GRID,
    "check_regressors_train": _GRID,
    "check_regressor_data_not_an_array": _GRID,
    "check_regressors_int": _GRID,
}


def expected_failed_checks(estimator: Any) -> dict[str, str]:
    """The ``check_estimator`` checks ``estimator`` cannot pass, with the reason of each.

    scikit-learn 1.6 and later take these through ``check_estimator(...,
    expected_failed_checks=...)`` and ``parametrize_with_checks(...,
    expected_failed_checks=expected_failed_checks)``. With 1 MF per input the grid has one
    rule (a linear model) and every check applies; with 2 or 3 the checks on 10 features
    cannot (docs/python.md, "ANFIS from numpy"). The list is for one MF count for every
    input: a per-input list fixes the number of features, which the checks vary.

    A clustered start (``genfis="subclust"`` or ``"fcm"``) has one rule per cluster
    whatever the number of features, and every check applies: the list is empty (fcm with
    2 or 3 clusters passes them all, python/tests/test_anfis.py). Only fcm with more
    clusters than a check's rows would fail, refused with a ValueError naming clusters.
    """
    if getattr(estimator, "genfis", "grid") in ("subclust", "fcm"):
        return {}
    mfs = getattr(estimator, "mfs", 2)
    if np.all(np.asarray(mfs) == 1):
        return {}
    return dict(_EXPECTED_FAILED_CHECKS)


if TYPE_CHECKING:
    # What type checkers see; the class itself is made by `_make_regressor`.
    from sklearn.base import BaseEstimator, RegressorMixin

    class AnfisRegressor(RegressorMixin, BaseEstimator):
        model_: Model
        rmse_train_: npt.NDArray[np.float64]
        best_epoch_: int
        n_features_in_: int

        def __init__(
            self,
            mfs: MfsLike = 2,
            mf: str = "gauss",
            epochs: int = 10,
            step: float = 0.01,
            step_dec: float = 0.9,
            step_inc: float = 1.1,
            error_goal: float = 0.0,
            method: str = "hybrid",
            genfis: str = "grid",
            radius: RadiusLike = None,
            clusters: Optional[int] = None,
            cluster_seed: int = 1,
            output: str = "linear",
        ) -> None: ...
        def fit(self, X: ArrayLike, y: ArrayLike) -> "AnfisRegressor": ...
        def predict(self, X: ArrayLike) -> npt.NDArray[np.float64]: ...


_regressor: Optional[type] = None


def _make_regressor() -> type:
    """Defines ``AnfisRegressor`` (scikit-learn is imported only here)."""
    try:
        from sklearn.base import BaseEstimator, RegressorMixin
        from sklearn.utils.validation import check_is_fitted, validate_data
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "anfis_osl.anfis.AnfisRegressor needs scikit-learn >= 1.6: "
            "pip install 'anfis-osl[sklearn]'"
        ) from e

    class AnfisRegressor(RegressorMixin, BaseEstimator):
        """A Sugeno ANFIS (first-order, or zero-order with ``output="constant"``) as a
        scikit-learn regressor.

        ``fit`` trains with :func:`anfis_osl.anfis.train` (the engine of ``anfis-osl
        train``); the parameters are its own, stored as given and checked at ``fit``.

        Parameters:
            mfs: MFs per input of a grid, one count for all or one per input. The grid
                has prod(mfs) rules: mind the number of features (2 MFs on 10 features is
                refused; see ``expected_failed_checks``).
            mf: membership function type, a MATLAB name or ``"gauss"`` / ``"gbell"``
                (gaussmf only with clustering).
            epochs: maximum number of epochs.
            step: initial step size (premise parameter units).
            step_dec: step-size decrease rate, in (0, 1).
            step_inc: step-size increase rate, > 1.
            error_goal: stop once the training RMSE is at or below this.
            method: ``"hybrid"`` or ``"backprop"``.
            genfis: ``"grid"``, ``"subclust"`` (one rule per cluster found from
                ``radius``) or ``"fcm"`` (``clusters`` rules), as :func:`train`.
            radius: subclust's cluster radius in (0, 1], one or one per column.
            clusters: fcm's number of clusters (rules).
            cluster_seed: seed of fcm's initial partition.
            output: ``"linear"`` or ``"constant"`` rule outputs.

        Attributes:
            model_: the trained :class:`Model` (lowest training RMSE).
            rmse_train_: training RMSE per epoch, shape (epochs_run,).
            best_epoch_: the 1-based epoch whose parameters ``model_`` holds.
            n_features_in_: number of features seen by ``fit``.
            feature_names_in_: the features' names, when ``X`` had string column names.
        """

        def __init__(
            self,
            mfs: MfsLike = 2,
            mf: str = "gauss",
            epochs: int = 10,
            step: float = 0.01,
            step_dec: float = 0.9,
            step_inc: float = 1.1,
            error_goal: float = 0.0,
            method: str = "hybrid",
            genfis: str = "grid",
            radius: RadiusLike = None,
            clusters: Optional[int] = None,
            cluster_seed: int = 1,
            output: str = "linear",
        ) -> None:
            self.mfs = mfs
            self.mf = mf
            self.epochs = epochs
            self.step = step
            self.step_dec = step_dec
            self.step_inc = step_inc
            self.error_goal = error_goal
            self.method = method
            self.genfis = genfis
            self.radius = radius
            self.clusters = clusters
            self.cluster_seed = cluster_seed
            self.output = output

        def fit(self, X: ArrayLike, y: ArrayLike) -> "AnfisRegressor":
            """Trains on ``X`` (n_samples, n_features) and ``y`` (n_samples,)."""
            X, y = validate_data(self, X, y, y_numeric=True, ensure_min_samples=2)
            names = getattr(self, "feature_names_in_", None)
            self.model_ = train(
                X,
                y,
                mfs=self.mfs,
                mf=self.mf,
                epochs=self.epochs,
                step=self.step,
                step_dec=self.step_dec,
                step_inc=self.step_inc,
                error_goal=self.error_goal,
                method=self.method,
                genfis=self.genfis,
                radius=self.radius,
                clusters=self.clusters,
                cluster_seed=self.cluster_seed,
                output=self.output,
                input_names=None if names is None else [str(n) for n in names],
            )
            self.rmse_train_ = self.model_.rmse_train
            self.best_epoch_ = self.model_.training["best_epoch"]
            return self

        def predict(self, X: ArrayLike) -> npt.NDArray[np.float64]:
            """The model's output for each row of ``X``, shape (n_samples,)."""
            check_is_fitted(self)
            X = validate_data(self, X, reset=False)
            return self.model_.predict(X)

    # Pickle finds the class by its module-level name (through `__getattr__` below).
    AnfisRegressor.__module__ = __name__
    AnfisRegressor.__qualname__ = "AnfisRegressor"
    return AnfisRegressor


def __getattr__(name: str) -> Any:
    # `AnfisRegressor` is made on first use, so `import anfis_osl` does not import
    # scikit-learn (an optional dependency).
    global _regressor
    if name == "AnfisRegressor":
        if _regressor is None:
            _regressor = _make_regressor()
        return _regressor
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
