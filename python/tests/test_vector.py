"""The native vector environment: Gymnasium's make_vec, next-step autoreset, and the same
per-world results at any thread count and as N single environments."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

import anfis_osl  # noqa: F401  (registers the environment)
from anfis_osl import navigators

ENV = "anfis_osl/PlumeSearch-v0"
PRESET = "paper-test2"
N = 4
STEPS = 700  # past the first episode's end in some worlds: autoreset is exercised


def make_vec(threads, n=N, **kw):
    return gym.make_vec(
        ENV, num_envs=n, vectorization_mode="vector_entry_point", preset=PRESET,
        threads=threads, **kw,
    )


def rollout_vec(envs, seed, steps=STEPS):
    """Obs, rewards, terminated, truncated of every step, and the final infos, driven by
    one moth policy per world."""
    pols = [navigators.make("moth", preset=PRESET, declare=False) for _ in range(envs.num_envs)]
    obs, _ = envs.reset(seed=seed)
    out, finals = [obs], []
    for _ in range(steps):
        actions = np.stack([p.act(o) for p, o in zip(pols, obs)])
        obs, rew, term, trunc, info = envs.step(actions)
        out += [obs, rew, term, trunc]
        if "outcome" in info:
            finals.append({k: v.tolist() for k, v in info.items()})
    return out, finals


def test_make_vec_gives_the_native_vector_env():
    envs = make_vec(None)
    assert type(envs.unwrapped).__name__ == "PlumeSearchVectorEnv"
    assert envs.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert envs.observation_space.shape == (N, 8)
    assert envs.action_space.shape == (N, 1)
    obs, info = envs.reset(seed=1)
    assert obs.shape == (N, 8) and obs.dtype == np.float64
    assert info["seed"].tolist() == [1, 2, 3, 4] and info["_seed"].all()
    obs, rew, term, trunc, info = envs.step(envs.action_space.sample())
    assert rew.shape == term.shape == trunc.shape == (N,)


def test_results_do_not_depend_on_the_thread_count():
    one, finals_one = rollout_vec(make_vec(1), seed=7)
    two, finals_two = rollout_vec(make_vec(2), seed=7)
    assert len(one) == len(two)
    for a, b in zip(one, two):
        assert np.array_equal(a, b)
    # repr: a world without a detection has first_detection_s NaN, which equals nothing.
    assert repr(finals_one) == repr(finals_two) and finals_one, "some world ended and was reset"


def test_the_vector_env_is_n_single_envs_with_autoreset():
    vec, _ = rollout_vec(make_vec(2), seed=20)
    vec_obs = np.array([vec[0]] + vec[1::4])  # (steps + 1, N, 8)
    for i in range(N):
        env = gym.make(ENV, preset=PRESET)
        pol = navigators.make("moth", preset=PRESET, declare=False)
        obs, _ = env.reset(seed=20 + i)
        rows, pending = [obs], False
        for _ in range(STEPS):
            if pending:  # Gymnasium's next-step autoreset: this step resets
                obs, _ = env.reset()
                pending = False
            else:
                obs, _, term, trunc, _ = env.step(pol.act(obs))
                pending = term or trunc
            rows.append(obs)
        assert np.array_equal(np.array(rows), vec_obs[:, i]), f"world {i}"


def test_the_autoreset_step_ignores_the_action_and_gives_no_reward():
    envs = make_vec(1, n=2, action="declare")
    envs.reset(seed=3)
    declare = np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]])
    _, rew, term, _, info = envs.step(declare)
    assert term.tolist() == [True, False]
    assert info["_outcome"].tolist() == [True, False]
    assert info["outcome"][0] == "wrong_declaration"
    obs, rew, term, trunc, info = envs.step(declare[::-1])
    assert obs[0, 7] == 0.0 and rew[0] == 0.0 and not term[0] and not trunc[0]
    assert term[1] and info["_outcome"].tolist() == [False, True]


def test_bad_vector_actions_raise_before_any_world_moves():
    envs = make_vec(2)
    obs, _ = envs.reset(seed=1)
    bad = np.zeros((N, 1))
    bad[2, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        envs.step(bad)
    with pytest.raises(ValueError, match="shape"):
        envs.step(np.zeros((N + 1, 1)))
    after, *_ = envs.step(np.zeros((N, 1)))
    assert np.all(after[:, 7] > obs[:, 7])
    with pytest.raises(ValueError, match="num_envs"):
        make_vec(1, n=0)


def test_stepping_worlds_that_cannot_step_raises_before_any_moves():
    from anfis_osl import _native

    w = _native.Worlds(PRESET, 2)
    with pytest.raises(ValueError, match="world 0 has not been reset"):
        w.step(np.zeros((2, 1)), True)
    declare = _native.Worlds(PRESET, 2, action="declare")
    declare.reset(0, 1)
    declare.reset(1, 2)
    declare.step(np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]]), False)
    stepped = declare.observe()
    with pytest.raises(ValueError, match="world 0: the episode has ended"):
        declare.step(np.zeros((2, 4)), False)
    assert np.array_equal(declare.observe(), stepped), "world 1 did not move either"
