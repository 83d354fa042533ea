"""Shared test helpers: the command line to compare against."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def cli() -> pathlib.Path:
    """The debug build of the command line (`cargo test --workspace` builds
    it): the tests compare the package's answers with its output. Missing,
    the comparison is skipped, and fails under CI=true."""
    path = ROOT / "target" / "debug" / "trackability"
    if not path.exists():
        message = f"{path} not built (cargo build -p trackability-cli)"
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    return path
