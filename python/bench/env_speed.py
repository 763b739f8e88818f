"""Environment steps per second, side by side in one process: plume_nav_sim 0.1.0's default
environment (PyPI: a static Gaussian plume on a 128 x 128 grid), anfis_osl's PlumeSearch-v0
(a dynamic filament plume in a time-varying wind, preset paper-test2) through gymnasium.make,
and its native vector environment with 16 worlds on all cores.

Random actions, drawn before timing; resets (with the plume's warm-up) are counted in the
time. Every environment is warmed up, then timed in --rounds rounds taken in turn (each
environment's best round is reported), so a slow moment of the machine does not favour one.
Run: python python/bench/env_speed.py [--steps N] (docs/benchmarks.md).
"""

from __future__ import annotations

import argparse
import os
import time
import warnings

import gymnasium as gym
import numpy as np

import anfis_osl  # noqa: F401  (registers PlumeSearch-v0)


def single(env, actions) -> float:
    env.reset(seed=0)
    t0 = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    return len(actions) / (time.perf_counter() - t0)


def vector(envs, actions) -> float:
    envs.reset(seed=0)
    t0 = time.perf_counter()
    for a in actions:
        envs.step(a)  # next-step autoreset
    return len(actions) * envs.num_envs / (time.perf_counter() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=20000, help="steps per environment and round")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--preset", default="paper-test2")
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    n = 16
    contenders = []

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import plume_nav_sim
        from plume_nav_sim.registration import ENV_ID, ensure_registered

        ensure_registered()
        for name, env in [
            (f"plume_nav_sim {plume_nav_sim.PACKAGE_VERSION} gym.make({ENV_ID!r})", gym.make(ENV_ID)),
            (
                f"plume_nav_sim {plume_nav_sim.PACKAGE_VERSION} create_component_environment()",
                plume_nav_sim.create_component_environment(),
            ),
        ]:
            env.action_space.seed(0)
            acts = [env.action_space.sample() for _ in range(args.steps)]
            contenders.append((name, lambda env=env, acts=acts: single(env, acts)))

    env = gym.make("anfis_osl/PlumeSearch-v0", preset=args.preset)
    acts = list(rng.uniform(-np.pi, np.pi, size=(args.steps, 1)))
    contenders.append(
        (f"anfis_osl PlumeSearch-v0 ({args.preset}, gym.make)", lambda: single(env, acts))
    )
    envs = gym.make_vec(
        "anfis_osl/PlumeSearch-v0", num_envs=n, vectorization_mode="vector_entry_point",
        preset=args.preset,
    )
    vacts = list(rng.uniform(-np.pi, np.pi, size=(max(args.steps // n, 1), n, 1)))
    contenders.append(
        (f"anfis_osl vector env, {n} worlds, {os.cpu_count()} cores", lambda: vector(envs, vacts))
    )

    for _, run in contenders:  # warm-up: first touches of memory, lazy imports
        run()
    best = [0.0] * len(contenders)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for _ in range(args.rounds):
            for k, (_, run) in enumerate(contenders):
                best[k] = max(best[k], run())

    base = best[0]
    print(f"{'environment':<66} {'steps/s':>9} {'vs first':>9}")
    for (name, _), rate in zip(contenders, best):
        print(f"{name:<66} {rate:>9.0f} {rate / base:>8.2f}x")
    print(f"anfis_osl vector env / single env: {best[3] / best[2]:.2f}x")


if __name__ == "__main__":
    main()
