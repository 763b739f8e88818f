"""Gymnasium environments: ``anfis_osl/PlumeSearch-v0`` and its native vector environment.

The world is the simulator's filament plume in a time-varying wind (the preset's); the agent
is the robot. Importing ``anfis_osl`` registers the environment::

    import gymnasium as gym
    import anfis_osl

    env = gym.make("anfis_osl/PlumeSearch-v0", preset="paper-test2")
    envs = gym.make_vec("anfis_osl/PlumeSearch-v0", num_envs=16,
                        vectorization_mode="vector_entry_point")

Observation (``Box``, float64, 8 values; the robot's sensors, the paper's inputs):
    0 ``x_m``, 1 ``y_m``: position (m) (position sensor);
    2 ``psi_rad``: heading (rad, counter-clockwise from +x, in [-pi, pi]) (compass);
    3 ``rho``: concentration (sensor units, saturating at the sensor's maximum);
    4 ``u_x_m_s``, 5 ``u_y_m_s``: the wind at the robot (m/s, where the air moves) (anemometer);
    6 ``detected``: 1.0 when ``rho`` is above the detection threshold, else 0.0;
    7 ``t_s``: time since the search started (s).

Action (``action=``):
    ``"heading"`` (default): ``Box([-pi], [pi])``, the heading command psi_c (rad, positive
    turns clockwise), as the navigators give it; the robot turns toward it at its turn rate.
    ``"declare"``: ``Box`` of 4: psi_c, declare (>= 0.5 declares), and the declared source
    x, y (m). A declaration ends the episode: found within the success radius, else a wrong
    declaration. The navigators' policies act in this space.
    ``"discrete"``: ``Discrete(n_headings)``: action k heads toward 2 pi k / n_headings (rad,
    counter-clockwise from +x).

Reward: ``success_bonus`` (default 1.0) at the step that finds the source, minus
``time_penalty_per_s`` (default 0.01 per s) times the control step every step.

``terminated`` when the source is found or wrongly declared; ``truncated`` at the preset's
time limit. ``info`` has ``source`` (x, y) (m), ``time_s``, ``first_detection_s`` (None before
the first detection), ``success`` and ``seed``; at the final step, every key of
``anfis-osl run --json`` with its value.

Seeds: ``reset(seed=s)`` runs the episode of seed s (the CLI's ``--seed s``); a reset without
a seed takes the next seed of a fixed chain from the last, so N environments reset with seeds
s .. s+N-1 and the vector environment reset with seed s run the same episodes.
``reset(options={"source": (x, y), "start": (x, y)})`` moves the source and the start (m) for
that episode.
"""

from __future__ import annotations

from typing import Any, Optional, SupportsFloat

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from . import _native

ENV_ID = "anfis_osl/PlumeSearch-v0"

OBSERVATION = ("x_m", "y_m", "psi_rad", "rho", "u_x_m_s", "u_y_m_s", "detected", "t_s")

_OPTIONS = ("source", "start")


def observation_space(preset: _native.Preset) -> spaces.Box:
    """The observation space of ``preset``'s world (see the module's documentation)."""
    x0, x1, y0, y1 = preset.area
    inf = np.inf
    low = np.array([x0, y0, -np.pi, 0.0, -inf, -inf, 0.0, 0.0], dtype=np.float64)
    high = np.array([x1, y1, np.pi, inf, inf, inf, 1.0, inf], dtype=np.float64)
    return spaces.Box(low, high, dtype=np.float64)


def action_space(preset: _native.Preset, action: str, n_headings: int) -> spaces.Space:
    """The action space of ``action`` (``"heading"``, ``"declare"``, ``"discrete"``)."""
    if action == "heading":
        return spaces.Box(-np.pi, np.pi, shape=(1,), dtype=np.float64)
    if action == "declare":
        x0, x1, y0, y1 = preset.area
        low = np.array([-np.pi, 0.0, x0, y0], dtype=np.float64)
        high = np.array([np.pi, 1.0, x1, y1], dtype=np.float64)
        return spaces.Box(low, high, dtype=np.float64)
    if action == "discrete":
        return spaces.Discrete(n_headings)
    raise ValueError(f'action: {action!r}: expected "heading", "declare" or "discrete"')


def _placement(options: Optional[dict[str, Any]]) -> tuple[Any, Any]:
    if not options:
        return None, None
    unknown = sorted(set(options) - set(_OPTIONS))
    if unknown:
        raise ValueError(f"reset options: unknown {unknown}: expected {list(_OPTIONS)}")

    def point(key: str) -> Optional[tuple[float, float]]:
        v = options.get(key)
        if v is None:
            return None
        p = tuple(float(c) for c in v)
        if len(p) != 2 or not all(np.isfinite(p)):
            raise ValueError(f"reset options: {key}: {v!r}: expected finite (x, y) in m")
        return p  # type: ignore[return-value]

    return point("source"), point("start")


def _actions(action: Any, width: int, discrete: bool, n: Optional[int]) -> np.ndarray:
    """``action`` as the float64 array the native worlds take, or a ValueError."""
    try:
        a = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"action {action!r}: not numbers ({e})") from None
    want = (width,) if n is None else (n, width)
    if discrete and n is None and a.shape in ((), (1,)):
        a = a.reshape(1)
    elif discrete and n is not None and a.shape == (n,):
        a = a.reshape(n, 1)
    elif a.shape != want:
        raise ValueError(f"action of shape {a.shape}: expected {want}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"action {action!r}: NaN or infinite components")
    return np.ascontiguousarray(a)


class PlumeSearchEnv(gymnasium.Env):
    """One robot searching for the odor source (see the module's documentation).

    Args:
        preset: a ``Preset``, a preset file or a built-in name (default ``"paper-test2"``).
        action: ``"heading"``, ``"declare"`` or ``"discrete"``.
        n_headings: headings of the ``"discrete"`` action.
        success_bonus: reward for finding the source.
        time_penalty_per_s: reward taken per second of search (1/s).
        render_mode: ``"rgb_array"`` (the figure of the plume, path and source) or
            ``"ansi"`` (the dashboard's character picture as text).
        text_size: (columns, rows) of the ``"ansi"`` picture.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 10}

    def __init__(
        self,
        preset: Any = "paper-test2",
        *,
        action: str = "heading",
        n_headings: int = 8,
        success_bonus: float = 1.0,
        time_penalty_per_s: float = 0.01,
        render_mode: Optional[str] = None,
        text_size: tuple[int, int] = (80, 24),
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode: {render_mode!r}: expected one of {self.metadata['render_modes']}"
            )
        self._worlds = _native.Worlds(
            preset,
            1,
            action=action,
            n_headings=n_headings,
            success_bonus=success_bonus,
            time_penalty_per_s=time_penalty_per_s,
            keep_trace=render_mode is not None,
        )
        self.preset = self._worlds.preset
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.preset.dt_s)}
        self.observation_space = observation_space(self.preset)
        self.action_space = action_space(self.preset, action, n_headings)
        self._width = self._worlds.action_width
        self._discrete = action == "discrete"
        self._text_size = text_size
        self._seeded = False

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        source, start = _placement(options)
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, 2**63))
        obs = self._worlds.reset(0, seed, source, start)
        self._seeded = True
        return obs, self._worlds.info(0)

    def step(
        self, action: Any
    ) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        a = _actions(action, self._width, self._discrete, None)
        return self._worlds.step_one(a)

    def render(self) -> Any:
        if self.render_mode == "rgb_array":
            return self._worlds.render_rgb(0)
        if self.render_mode == "ansi":
            cols, rows = self._text_size
            return self._worlds.render_text(0, cols, rows)
        return None


class PlumeSearchVectorEnv(VectorEnv):
    """``num_envs`` robots, each in its own world, stepped in one native call across threads
    with the GIL released; Gymnasium 1.x's next-step autoreset. Results are the same for any
    ``threads`` and equal those of ``num_envs`` single environments reset with seeds
    s .. s + num_envs - 1.

    Takes ``PlumeSearchEnv``'s arguments (but ``render_mode``), and ``threads`` (default one
    per core).
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int,
        preset: Any = "paper-test2",
        *,
        action: str = "heading",
        n_headings: int = 8,
        success_bonus: float = 1.0,
        time_penalty_per_s: float = 0.01,
        threads: Optional[int] = None,
        render_mode: Optional[str] = None,
    ) -> None:
        if render_mode is not None:
            raise ValueError("the vector environment does not render: use PlumeSearch-v0")
        self._worlds = _native.Worlds(
            preset,
            num_envs,
            action=action,
            n_headings=n_headings,
            success_bonus=success_bonus,
            time_penalty_per_s=time_penalty_per_s,
            threads=threads,
        )
        self.num_envs = num_envs
        self.preset = self._worlds.preset
        self.render_mode = None
        self.single_observation_space = observation_space(self.preset)
        self.single_action_space = action_space(self.preset, action, n_headings)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._width = self._worlds.action_width
        self._discrete = action == "discrete"
        self._seeded = False

    def reset(
        self,
        *,
        seed: Optional[int | list[Optional[int]]] = None,
        options: Optional[dict[str, Any]] = None,
    ) -> tuple[np.ndarray, dict[str, Any]]:
        if isinstance(seed, int):
            seeds: list[Optional[int]] = [seed + i for i in range(self.num_envs)]
            super().reset(seed=seed)
        elif seed is None:
            super().reset(seed=None)
            if self._seeded:
                seeds = [None] * self.num_envs
            else:
                first = int(self.np_random.integers(0, 2**63 - self.num_envs))
                seeds = [first + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"reset: {len(seeds)} seeds for {self.num_envs} environments")
            super().reset(seed=None)
        source, start = _placement(options)
        for i, s in enumerate(seeds):
            self._worlds.reset(i, s, source, start)
        self._seeded = True
        return self._worlds.observe(), self._infos([])

    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        a = _actions(actions, self._width, self._discrete, self.num_envs)
        obs, rewards, terminated, truncated, finals = self._worlds.step(a, True)
        return obs, rewards, terminated, truncated, self._infos(finals)

    def _infos(self, finals: list[tuple[int, str]]) -> dict[str, Any]:
        source, time_s, first, success, seeds = self._worlds.statuses()
        every = np.ones(self.num_envs, dtype=bool)
        info: dict[str, Any] = {
            "source": source,
            "_source": every,
            "time_s": time_s,
            "_time_s": every,
            "first_detection_s": first,
            "_first_detection_s": every,
            "success": success,
            "_success": every,
            "seed": seeds,
            "_seed": every,
        }
        if finals:
            import json

            ended = np.zeros(self.num_envs, dtype=bool)
            results = {}
            for i, text in finals:
                ended[i] = True
                results[i] = json.loads(text)
            for key in ("navigator", "outcome", "path_length_m", "final_x", "final_y", "steps"):
                kind = object if key in ("navigator", "outcome") else np.float64
                if key == "steps":
                    kind = np.int64
                values = np.zeros(self.num_envs, dtype=kind)
                for i, r in results.items():
                    values[i] = r[key]
                info[key] = values
                info["_" + key] = ended.copy()
        return info


def _register() -> None:
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(
            id=ENV_ID,
            entry_point="anfis_osl.gym:PlumeSearchEnv",
            vector_entry_point="anfis_osl.gym:PlumeSearchVectorEnv",
            disable_env_checker=False,
        )


_register()
