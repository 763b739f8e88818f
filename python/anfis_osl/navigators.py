"""The built-in navigators as baseline policies for ``PlumeSearch-v0``.

``make(name, preset=...)`` gives a policy whose ``act(obs)`` maps the environment's
observation to its action, for ``zigzag``, ``moth``, ``bayes``, ``infotaxis`` and ``anfis``
(which takes a ``model``). A policy remembers what it has sensed (as the navigators do); it
starts afresh on ``reset()`` or on an observation earlier than the last one (a new episode).

Driving ``PlumeSearch-v0`` made with the same preset and ``action="declare"`` (a navigator's
declaration of the source then ends the episode) gives, for a seed, exactly the episode of
``anfis_osl.run`` and of ``anfis-osl run --json`` for that navigator and seed::

    env = gym.make("anfis_osl/PlumeSearch-v0", preset="paper-test2", action="declare")
    moth = anfis_osl.navigators.make("moth", preset="paper-test2")
    obs, info = env.reset(seed=3)
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(moth.act(obs))
        done = terminated or truncated
    assert info["time_s"] == anfis_osl.run("paper-test2", "moth", seed=3)["time_s"]

With ``declare=False`` the policy acts in the ``"heading"`` space; a declaration then only
turns the robot toward the estimate and the search goes on.
"""

from __future__ import annotations

from typing import Any, Optional

from ._native import Policy, navigator_names

__all__ = ["NAMES", "Policy", "make"]

NAMES: tuple[str, ...] = tuple(navigator_names())


def make(
    name: str, preset: Any = "paper-test2", model: Any = None, declare: bool = True
) -> Policy:
    """The navigator ``name`` as a policy, with ``preset``'s parameters (a ``Preset``, a file
    or a built-in name); ``model`` (a ``Model``, a file or a built-in name such as
    ``"fu-anfis"``) drives ``anfis``."""
    return Policy(name, preset, model, declare)
