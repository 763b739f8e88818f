"""anfis-osl: odor source localization research from Python.

A robot with a chemical sensor, an anemometer, a position sensor and a compass searches for
an odor source in a turbulent, time-varying wind: a filament plume after Farrell et al. 2002,
simulated in Rust. This package gives Python

- ``run`` and ``evaluate``: episodes and batches of the built-in navigators (zigzag, moth,
  bayes, infotaxis, anfis), with the results of ``anfis-osl run --json`` and ``eval --json``;
- ``Preset``: scenarios, loaded from files or built-in names and edited by dotted path;
- the Gymnasium environment ``anfis_osl/PlumeSearch-v0`` and its native vector environment
  (``anfis_osl.gym``), with the navigators as baseline policies (``anfis_osl.navigators``);
- the ANFIS engine from numpy (``anfis_osl.anfis``).

docs/python.md in the repository is the guide.
"""

from __future__ import annotations

import json
import os
from typing import Any, Optional, Sequence, Union

from . import _native
from ._native import (
    Model,
    Preset,
    __version__,
    builtin_models,
    builtin_presets,
    navigator_names,
)

PresetLike = Union[Preset, str, "os.PathLike[str]"]
ModelLike = Union[Model, str, "os.PathLike[str]"]

__all__ = [
    "Model",
    "Preset",
    "__version__",
    "anfis",
    "builtin_models",
    "builtin_presets",
    "evaluate",
    "gym",
    "navigator_names",
    "navigators",
    "run",
]


def run(
    preset: PresetLike,
    navigator: str,
    seed: Optional[int] = None,
    model: Optional[ModelLike] = None,
    source: Optional[tuple[float, float]] = None,
    start: Optional[tuple[float, float]] = None,
    *,
    allow_long: bool = False,
) -> dict[str, Any]:
    """Runs one episode and returns what ``anfis-osl run --json`` prints.

    Args:
        preset: a ``Preset``, a preset file, or a built-in name (``"paper-test2"``).
        navigator: ``"zigzag"``, ``"moth"``, ``"bayes"``, ``"infotaxis"`` or ``"anfis"``.
        seed: seed of the wind and plume noise; the preset's ``episode.seed`` by default.
        model: the model driving ``"anfis"``: a ``Model``, a file or a built-in name.
        source: the source position (x, y) in m instead of the preset's.
        start: the robot's start (x, y) in m instead of the preset's.
        allow_long: run even when the cost model estimates more than an hour of CPU or
            8 GB (``run --allow-long``); otherwise such an episode raises ``ValueError``
            naming the estimate and the preset fields that drive it.

    Returns:
        ``navigator``, ``seed``, ``success``, ``outcome`` (``found``, ``time_limit``,
        ``wrong_declaration``), ``time_s``, ``first_detection_s`` (None without a detection),
        ``path_length_m``, ``final_x``, ``final_y`` (m) and ``steps``.
    """
    return json.loads(
        _native.run(preset, navigator, seed, model, source, start, allow_long)
    )


def evaluate(
    presets: Union[PresetLike, Sequence[PresetLike]],
    navigators: Union[str, Sequence[str]],
    seeds: Union[int, Sequence[int]] = 50,
    *,
    first_seed: int = 1,
    model: Optional[ModelLike] = None,
    starts: Optional[Sequence[tuple[float, float]]] = None,
    threads: Optional[int] = None,
    records: bool = False,
    allow_long: bool = False,
) -> Any:
    """Runs every (preset, navigator, start, seed) episode in parallel and summarises them as
    the paper's Table III: the rows of ``anfis-osl eval --json``.

    Args:
        presets: one preset or several (``Preset``, file or built-in name).
        navigators: one navigator name or several.
        seeds: a count (seeds ``first_seed`` .. ``first_seed + seeds - 1``, as ``eval --seeds``)
            or the seeds themselves.
        model: the model driving ``"anfis"``.
        starts: start positions (x, y) in m instead of the preset's (``eval --start``).
        threads: worker threads (default one per core); the results do not depend on it.
        records: also return one record per episode (``eval --csv``'s rows), as dicts that
            ``pandas.DataFrame`` takes as they are.
        allow_long: run even when the cost model estimates more than an hour of CPU or
            8 GB (``eval --allow-long``); otherwise the batch raises ``ValueError`` before
            any episode runs, naming the estimate and the counts that drive it.

    Returns:
        The summary rows (one dict per preset, navigator and start), or ``(rows, records)``.
    """
    if isinstance(presets, (str, Preset)) or hasattr(presets, "__fspath__"):
        presets = [presets]
    if isinstance(navigators, str):
        navigators = [navigators]
    if isinstance(seeds, int):
        if seeds < 1:
            raise ValueError(f"seeds: {seeds}: expected at least one episode")
        seeds = range(first_seed, first_seed + seeds)
    rows, recs = _native.evaluate(
        list(presets),
        list(navigators),
        [int(s) for s in seeds],
        model,
        None if starts is None else [tuple(s) for s in starts],
        threads,
        allow_long,
    )
    rows = json.loads(rows)
    return (rows, json.loads(recs)) if records else rows


from . import anfis, gym, navigators  # noqa: E402  (they use the names above)
