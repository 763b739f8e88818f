"""run, evaluate and Preset: the CLI's results and messages from Python."""

from __future__ import annotations

import os

import numpy as np
import pytest

import anfis_osl
from anfis_osl import Preset


def test_evaluate_gives_the_rows_of_eval_json_and_records_for_pandas(cli_json):
    rows, records = anfis_osl.evaluate(
        ["paper-test2", "paper-test3"], ["moth", "bayes"], 3, records=True, threads=2
    )
    cli = cli_json(
        "eval", "--preset", "presets/paper-test2.ron", "--preset", "presets/paper-test3.ron",
        "--navigator", "moth", "--navigator", "bayes", "--seeds", "3", "--json",
    )
    strip = lambda rs: [{k: v for k, v in r.items() if k != "preset"} for r in rs]  # noqa: E731
    assert strip(rows) == strip(cli)
    assert [r["preset"] for r in rows] == ["paper-test2"] * 2 + ["paper-test3"] * 2
    assert len(records) == 12
    pandas = pytest.importorskip("pandas")  # a test dependency: installed by .[test]
    frame = pandas.DataFrame(records)
    assert {"preset", "navigator", "seed", "success", "time_s"} <= set(frame.columns)
    one = anfis_osl.run("paper-test3", "bayes", seed=2)
    rec = frame[(frame.preset == "paper-test3") & (frame.navigator == "bayes") & (frame.seed == 2)]
    assert rec.time_s.item() == one["time_s"]
    assert anfis_osl.evaluate("paper-test2", "moth", [1, 2, 3], threads=1) == rows[:1]


def test_run_takes_the_presets_seed_by_default():
    p = Preset("paper-test2")
    assert anfis_osl.run(p, "zigzag") == anfis_osl.run(p, "zigzag", seed=p.seed)


def test_preset_get_set_save_and_load(tmp_path):
    p = Preset("paper-test2")
    assert p.get("noise.zeta") != 4.0
    p.set("noise.zeta", 4.0)
    assert p.get("noise.zeta") == 4.0
    p.set("wind.u0", (1.5, 0.0))
    assert p.get("wind.u0") == (1.5, 0.0)
    file = tmp_path / "p.ron"
    p.save(file)
    again = Preset(file)
    assert again == p and again.get("noise.zeta") == 4.0
    assert Preset(str(file)).name == str(file)
    assert "noise.zeta" in p.fields() and p.to_ron().startswith("(")
    assert Preset() == Preset("default")


def test_preset_changes_are_checked_and_a_refused_one_changes_nothing():
    p = Preset("paper-test2")
    before = p.to_ron()
    with pytest.raises(ValueError, match="wind.k_x"):
        p.set("wind.k_x", -1.0)
    with pytest.raises(ValueError, match="nosuch"):
        p.set("nosuch.field", 1.0)
    with pytest.raises(ValueError, match="finite"):
        p.set("noise.zeta", float("nan"))
    with pytest.raises(TypeError):
        p.set("noise.zeta", object())
    with pytest.raises(ValueError, match="no field"):
        p.get("noise.nope")
    assert p.to_ron() == before


def test_errors_name_the_file_and_what_is_wrong(tmp_path, cli):
    with pytest.raises(FileNotFoundError, match="nope.ron: cannot read the preset"):
        anfis_osl.run("nope.ron", "moth")
    with pytest.raises(FileNotFoundError, match="built in: default"):
        Preset("no-such-builtin")
    with pytest.raises(ValueError, match="unknown navigator `walk`"):
        anfis_osl.run("paper-test2", "walk")
    with pytest.raises(ValueError, match="model"):
        anfis_osl.run("paper-test2", "anfis")
    with pytest.raises(FileNotFoundError, match="missing.ron"):
        anfis_osl.run("paper-test2", "anfis", model="missing.ron")
    with pytest.raises(ValueError, match="source"):
        anfis_osl.run("paper-test2", "moth", source=(1e6, 0.0))
    with pytest.raises(IsADirectoryError, match="not a regular file"):
        Preset(str(tmp_path) + "/")
    fifo = tmp_path / "fifo.ron"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match=r"not a regular file \(a FIFO\)"):
        Preset(fifo)  # refused, not read: reading would block
    with pytest.raises(ValueError, match="a device"):
        anfis_osl.Model.load("/dev/zero")
    bad = tmp_path / "bad.ron"
    bad.write_text("(\n  wind: (k_x: -1.0),\n)\n")
    with pytest.raises(ValueError) as e:
        Preset(bad)
    assert str(e.value).startswith(f"{bad}:2:10: field `wind.k_x`")
    with pytest.raises(ValueError, match="seeds"):
        anfis_osl.evaluate("paper-test2", "moth", 0)
    with pytest.raises(ValueError, match="at least one"):
        anfis_osl.evaluate([], "moth", 1)
    with pytest.raises(ValueError, match="navigator `moth` is given twice"):
        anfis_osl.evaluate("paper-test2", ["moth", "moth"], 1)
    with pytest.raises(ValueError, match="threads"):
        anfis_osl.evaluate("paper-test2", "moth", 1, threads=100_000)


def test_built_in_names():
    assert "paper-test2" in anfis_osl.builtin_presets()
    assert "fu-anfis" in anfis_osl.builtin_models()
    assert anfis_osl.navigator_names() == ["zigzag", "moth", "bayes", "infotaxis", "anfis"]
    assert anfis_osl.navigators.NAMES == tuple(anfis_osl.navigator_names())


def test_costly_jobs_raise_naming_the_estimate_and_allow_long():
    """The cost model the commands consult (docs/reliability.md, "The cost model")."""
    from anfis_osl import _native

    hours = Preset.from_ron(
        "(bayes: (cell_m: 0.1, history_m: 1000.0, release_every_m: 0.1, update_every_s: 0.1))",
        "map.ron",
    )
    with pytest.raises(ValueError, match=r"estimated at .* h of CPU.*bayes\.cell_m.*allow_long=True"):
        anfis_osl.run(hours, "bayes")
    fine = Preset.from_ron("(bayes: (cell_m: 0.1))", "fine.ron")
    with pytest.raises(ValueError, match=r"1000 seeds \(seeds\).*allow_long=True"):
        anfis_osl.evaluate(fine, "bayes", 1000)
    with pytest.raises(ValueError, match=r"1000000000 epochs \(epochs\).*allow_long=True"):
        rng = np.random.default_rng(0)
        anfis_osl.anfis.train(rng.random((20, 2)), rng.random(20), epochs=1_000_000_000)
    long = Preset.from_ron(
        "(wind: (nodes: (3, 3)), plume: (max_puffs: 100), infotaxis: (cell_m: 10.0),"
        " episode: (dt: 0.01, time_limit_s: 999000.0, warmup_s: 0.0))",
        "long.ron",
    )
    with pytest.raises(ValueError, match=r"4096 worlds of long\.ron.*keep_trace"):
        _native.Worlds(long, 4096, keep_trace=True)
    # Ordinary jobs pass.
    assert anfis_osl.run("paper-test2", "moth", seed=1)["steps"] > 0
