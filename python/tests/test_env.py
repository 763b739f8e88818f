"""PlumeSearch-v0: Gymnasium's checker, the navigators as policies reproducing `run` and the
CLI exactly, rendering, and bad actions."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import anfis_osl
from anfis_osl import navigators
from anfis_osl.gym import PlumeSearchEnv

ENV = "anfis_osl/PlumeSearch-v0"
PRESET = "paper-test2"
RESULT_KEYS = ("success", "time_s", "first_detection_s", "path_length_m", "final_x", "final_y")


@pytest.mark.parametrize("action", ["heading", "declare", "discrete"])
def test_check_env_passes(action):
    env = gym.make(ENV, preset=PRESET, action=action)
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


@pytest.mark.parametrize("mode", ["rgb_array", "ansi"])
def test_check_env_passes_with_rendering(mode):
    env = gym.make(ENV, preset=PRESET, render_mode=mode)
    check_env(env.unwrapped)
    env.close()


def drive(policy, seed, source=None, start=None, preset=PRESET):
    """One episode of `policy` in PlumeSearch-v0; the final info."""
    env = gym.make(ENV, preset=preset, action="declare" if policy.declare else "heading")
    options = {k: v for k, v in (("source", source), ("start", start)) if v is not None}
    obs, info = env.reset(seed=seed, options=options or None)
    policy.reset()
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy.act(obs))
        steps += 1
        if terminated or truncated:
            break
    env.close()
    info["steps_taken"] = steps
    return info, terminated, truncated


CASES = [
    ("zigzag", None),
    ("moth", None),
    ("bayes", None),
    ("infotaxis", None),
    ("anfis", "fu-anfis"),
]


@pytest.mark.parametrize("name,model", CASES)
def test_every_navigator_as_a_policy_is_its_run_and_the_cli(name, model, cli_json, tmp_path):
    policy = navigators.make(name, preset=PRESET, model=model)
    model_args = ["--model", "models/fu-anfis.ron"] if model else []
    for seed, source in [(1, None), (2, None), (3, (30.0, 45.0))]:
        info, terminated, truncated = drive(policy, seed, source=source)
        run = anfis_osl.run(PRESET, name, seed=seed, model=model, source=source)
        where = ["--source", f"{source[0]},{source[1]}"] if source else []
        cli = cli_json(
            "run", "--preset", "presets/paper-test2.ron", "--navigator", name,
            "--seed", str(seed), "--json", *model_args, *where,
        )
        assert run == cli, (name, seed)
        for key in RESULT_KEYS:
            assert info[key] == run[key], (name, seed, key, info[key], run[key])
        assert info["steps"] == run["steps"] == info["steps_taken"]
        assert info["outcome"] == run["outcome"]
        assert terminated == (run["outcome"] != "time_limit")
        assert truncated == (run["outcome"] == "time_limit")
        assert info["source"] == (source or anfis_osl.Preset(PRESET).source)


def test_a_moved_start_is_the_clis_preset_with_that_start(cli_json, tmp_path):
    preset = anfis_osl.Preset(PRESET)
    preset.set("robot.start", (70.0, 40.0))
    file = tmp_path / "start.ron"
    preset.save(file)
    policy = navigators.make("moth", preset=PRESET)
    info, _, _ = drive(policy, 4, start=(70.0, 40.0))
    cli = cli_json("run", "--preset", str(file), "--navigator", "moth", "--seed", "4", "--json")
    assert anfis_osl.run(PRESET, "moth", seed=4, start=(70.0, 40.0)) == cli
    for key in RESULT_KEYS:
        assert info[key] == cli[key], key


def test_reset_options_and_info():
    env = gym.make(ENV, preset=PRESET)
    obs, info = env.reset(seed=5, options={"source": (20.0, 40.0), "start": (60.0, 42.0)})
    assert obs.dtype == np.float64 and obs.shape == (8,)
    assert (obs[0], obs[1], obs[7]) == (60.0, 42.0, 0.0)
    assert info["source"] == (20.0, 40.0) and info["time_s"] == 0.0
    assert info["first_detection_s"] is None and info["success"] is False
    obs, reward, terminated, truncated, info = env.step(np.array([0.0]))
    dt = anfis_osl.Preset(PRESET).dt_s
    assert math.isclose(obs[7], dt) and math.isclose(info["time_s"], dt)
    assert math.isclose(reward, -0.01 * dt)
    with pytest.raises(ValueError, match="unknown"):
        env.reset(options={"sauce": (1, 2)})
    with pytest.raises(ValueError, match="source"):
        env.reset(options={"source": (1000.0, 0.0)})


def test_the_same_seed_gives_the_same_episode_and_unseeded_resets_continue():
    def episode(env, **kw):
        obs, _ = env.reset(**kw)
        rows = [obs]
        for _ in range(50):
            obs, *_ = env.step(np.array([0.3]))
            rows.append(obs)
        return np.array(rows)

    a, b = gym.make(ENV, preset=PRESET), gym.make(ENV, preset=PRESET)
    first = episode(a, seed=11)
    assert np.array_equal(first, episode(b, seed=11))
    assert np.array_equal(episode(a), episode(b)), "the next seed is the seed's successor"
    assert not np.array_equal(first, episode(a, seed=12))


def test_discrete_headings_turn_the_robot_toward_them():
    env = gym.make(ENV, preset=PRESET, action="discrete", n_headings=4)
    obs, _ = env.reset(seed=1)
    for _ in range(200):
        obs, *_ = env.step(1)  # north: 2 pi / 4
    assert abs(obs[2] - math.pi / 2) < 1e-6
    with pytest.raises(ValueError, match="integer"):
        env.step(np.array([1.5]))
    with pytest.raises(ValueError, match="integer"):
        env.step(4)


def test_bad_actions_raise_and_leave_the_episode_as_it_was():
    env = gym.make(ENV, preset=PRESET)
    obs, _ = env.reset(seed=2)
    for bad, match in [
        (np.array([np.nan]), "NaN"),
        (np.array([np.inf]), "NaN or infinite"),
        (np.array([0.1, 0.2]), "shape"),
        (np.zeros((1, 1)), "shape"),
        ("north", "not numbers"),
    ]:
        with pytest.raises(ValueError, match=match):
            env.step(bad)
    after, *_ = env.step(np.array([0.0]))
    assert after[7] > obs[7]


def test_stepping_an_ended_episode_raises():
    env = gym.make(ENV, preset=PRESET, action="declare")
    env.reset(seed=1)
    _, _, terminated, _, info = env.step(np.array([0.0, 1.0, 0.0, 0.0]))
    assert terminated and info["outcome"] == "wrong_declaration" and info["success"] is False
    with pytest.raises(ValueError, match="reset"):
        env.step(np.array([0.0, 0.0, 0.0, 0.0]))


def test_rendering():
    env = gym.make(ENV, preset=PRESET, render_mode="rgb_array")
    env.reset(seed=1)
    for _ in range(20):
        env.step(np.array([0.0]))
    image = env.render()
    assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
    assert image.shape[0] > 200 and image.shape[1] > 200
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 10, "a picture, not a blank"
    text_env = gym.make(ENV, preset=PRESET, render_mode="ansi", text_size=(80, 24))
    text_env.reset(seed=1)
    text = text_env.render()
    lines = text.splitlines()
    assert len(lines) == 24 and max(len(line) for line in lines) <= 80
    assert "◎" in text and "●" in text, "the source and the robot"


def test_bad_presets_raise_clear_exceptions(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.ron"):
        gym.make(ENV, preset="nope.ron")
    with pytest.raises(FileNotFoundError, match="paper-test9"):
        gym.make(ENV, preset="paper-test9")
    bad = tmp_path / "bad.ron"
    bad.write_text("(\n  wind: (k_x: -1.0),\n)\n")
    with pytest.raises(ValueError, match=r"bad.ron:2:10: field `wind.k_x`"):
        gym.make(ENV, preset=str(bad))
    broken = tmp_path / "broken.ron"
    broken.write_text("(wind: (u0: (1.0, ]\n")
    with pytest.raises(ValueError, match="broken.ron:1"):
        gym.make(ENV, preset=str(broken))
    with pytest.raises(ValueError, match="action"):
        gym.make(ENV, preset=PRESET, action="jump")
    with pytest.raises(ValueError, match="render_mode"):
        PlumeSearchEnv(PRESET, render_mode="video")
