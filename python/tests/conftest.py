"""Shared fixtures: the `anfis-osl` binary the package is compared with, and the repository."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(os.environ.get("ANFIS_OSL_REPO", Path(__file__).resolve().parents[2]))


def _cli() -> Path:
    given = os.environ.get("ANFIS_OSL_CLI")
    path = Path(given) if given else REPO / "target" / "release" / "anfis-osl"
    if not path.is_file():
        raise RuntimeError(
            f"{path}: no anfis-osl binary to compare with: build it (cargo build --release) "
            "or set ANFIS_OSL_CLI"
        )
    return path


@pytest.fixture(scope="session")
def cli():
    """Runs `anfis-osl ARGS` and returns its standard output (fails on a non-zero exit)."""
    exe = _cli()

    def call(*args: str) -> str:
        done = subprocess.run(
            [str(exe), *args], capture_output=True, text=True, cwd=REPO, check=False
        )
        assert done.returncode == 0, done.stderr
        return done.stdout

    return call


@pytest.fixture(scope="session")
def cli_json(cli):
    return lambda *args: json.loads(cli(*args))


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO
