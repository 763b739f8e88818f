# Type stubs of the native module (python/src/). The public API is re-exported and documented
# by anfis_osl/__init__.py, anfis_osl/gym.py, anfis_osl/navigators.py and anfis_osl/anfis.py.
from os import PathLike
from typing import Any, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

PresetLike = Union["Preset", str, "PathLike[str]"]
ModelLike = Union["Model", str, "PathLike[str]"]

class Preset:
    def __init__(self, source: Optional[PresetLike] = None) -> None: ...
    @staticmethod
    def from_ron(text: str, name: str = "<string>") -> "Preset": ...
    @property
    def name(self) -> str: ...
    def get(self, field: str) -> Any: ...
    def set(self, field: str, value: Any) -> None: ...
    def fields(self) -> dict[str, Any]: ...
    def to_ron(self) -> str: ...
    def save(self, path: Union[str, "PathLike[str]"]) -> None: ...
    @property
    def source(self) -> tuple[float, float]: ...
    @property
    def start(self) -> tuple[float, float]: ...
    @property
    def area(self) -> tuple[float, float, float, float]: ...
    @property
    def dt_s(self) -> float: ...
    @property
    def time_limit_s(self) -> float: ...
    @property
    def seed(self) -> int: ...

class Policy:
    def __init__(
        self, name: str, preset: PresetLike, model: Optional[ModelLike] = None, declare: bool = True
    ) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def declare(self) -> bool: ...
    @property
    def phases(self) -> list[str]: ...
    def reset(self) -> None: ...
    def act(self, obs: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...

class Worlds:
    def __init__(
        self,
        preset: PresetLike,
        n: int,
        *,
        action: str = "heading",
        n_headings: int = 8,
        success_bonus: float = 1.0,
        time_penalty_per_s: float = 0.01,
        threads: Optional[int] = None,
        keep_trace: bool = False,
        allow_long: bool = False,
    ) -> None: ...
    @property
    def n(self) -> int: ...
    @property
    def action_width(self) -> int: ...
    @property
    def preset(self) -> Preset: ...
    def reset(
        self,
        i: int,
        seed: Optional[int] = None,
        source: Optional[tuple[float, float]] = None,
        start: Optional[tuple[float, float]] = None,
    ) -> npt.NDArray[np.float64]: ...
    def step_one(
        self, action: npt.NDArray[np.float64]
    ) -> tuple[npt.NDArray[np.float64], float, bool, bool, dict[str, Any]]: ...
    def info(self, i: int) -> dict[str, Any]: ...
    def step(
        self, actions: npt.NDArray[np.float64], autoreset: bool = True
    ) -> tuple[
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.bool_],
        npt.NDArray[np.bool_],
        list[tuple[int, str]],
    ]: ...
    def observe(self) -> npt.NDArray[np.float64]: ...
    def statuses(
        self,
    ) -> tuple[
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.float64],
        npt.NDArray[np.bool_],
        npt.NDArray[np.uint64],
    ]: ...
    def render_rgb(self, i: int) -> npt.NDArray[np.uint8]: ...
    def render_text(self, i: int, width: int = 80, height: int = 24) -> str: ...

def run(
    preset: PresetLike,
    navigator: str,
    seed: Optional[int] = None,
    model: Optional[ModelLike] = None,
    source: Optional[tuple[float, float]] = None,
    start: Optional[tuple[float, float]] = None,
    allow_long: bool = False,
) -> str: ...
def evaluate(
    presets: Sequence[PresetLike],
    navigators: Sequence[str],
    seeds: Sequence[int],
    model: Optional[ModelLike] = None,
    starts: Optional[Sequence[tuple[float, float]]] = None,
    threads: Optional[int] = None,
    allow_long: bool = False,
) -> tuple[str, str]: ...
def builtin_presets() -> list[str]: ...
def builtin_models() -> list[str]: ...
def navigator_names() -> list[str]: ...

# --- ANFIS (python/src/train.rs, python/src/model.rs)
from typing import Callable
class Model:
    """A trained ANFIS model (a Sugeno fuzzy inference system, linear or constant outputs)."""

    @staticmethod
    def load(source: ModelLike) -> "Model": ...
    @staticmethod
    def from_ron(text: str, name: str = "<string>") -> "Model": ...
    def save(self, path: Union[str, "PathLike[str]"]) -> None: ...
    def to_ron(self) -> str: ...
    def to_fis(self, path: Optional[Union[str, "PathLike[str]"]] = None) -> str: ...
    def predict(self, x: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    @property
    def name(self) -> str: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def n_rules(self) -> int: ...
    @property
    def output(self) -> str: ...
    @property
    def consequents(self) -> npt.NDArray[np.float64]: ...
    @property
    def mf_counts(self) -> list[int]: ...
    @property
    def input_names(self) -> list[str]: ...
    @property
    def output_name(self) -> str: ...
    @property
    def training(self) -> Optional[dict[str, Any]]: ...
    @property
    def rmse_train(self) -> npt.NDArray[np.float64]: ...
    @property
    def rmse_check(self) -> npt.NDArray[np.float64]: ...
    @property
    def history(self) -> Optional[list[dict[str, Any]]]: ...
    @property
    def train_seconds(self) -> Optional[float]: ...
    @property
    def best_check(self) -> Optional["Model"]: ...
    def __eq__(self, other: object) -> bool: ...

def train(
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    *,
    genfis: str = "grid",
    radius: Union[float, Sequence[float], None] = None,
    clusters: Optional[int] = None,
    cluster_seed: Optional[int] = None,
    mfs: Union[int, Sequence[int], None] = None,
    mf: str = "gauss",
    output: str = "linear",
    epochs: int = 10,
    step: float = 0.01,
    step_dec: float = 0.9,
    step_inc: float = 1.1,
    error_goal: float = 0.0,
    method: str = "hybrid",
    check: Union[tuple[npt.ArrayLike, npt.ArrayLike], int, None] = None,
    input_names: Optional[Sequence[str]] = None,
    output_name: Optional[str] = None,
    finder: Optional[str] = None,
    callback: Optional[Callable[[dict[str, Any]], Optional[bool]]] = None,
    allow_long: bool = False,
) -> Model: ...

def fcm(
    data: npt.ArrayLike,
    clusters: int,
    exponent: float = 2.0,
    max_iterations: int = 100,
    min_improvement: float = 1e-5,
    seed: int = 1,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
