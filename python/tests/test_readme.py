"""The README's Python examples run as written (from a scratch folder that
sees the repository's examples/, so their outputs land there)."""

import os
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BLOCKS = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)


def test_the_readme_has_python_examples():
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_a_readme_python_block_runs(index, tmp_path, monkeypatch):
    for needed in ("matplotlib", "shapely", "ray"):
        if needed in BLOCKS[index]:
            try:
                __import__(needed)
            except ImportError:
                if os.environ.get("CI") == "true":
                    raise
                pytest.skip(f"{needed} not installed")
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("RAY_USAGE_STATS_ENABLED", "0")
    if "matplotlib" in BLOCKS[index]:
        import matplotlib

        matplotlib.use("Agg")
    try:
        exec(compile(BLOCKS[index], f"README.md python block {index + 1}", "exec"), {})
    finally:
        if "ray" in BLOCKS[index]:
            import ray

            ray.shutdown()
