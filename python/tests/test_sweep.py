"""Sweeps from Python: the command line's rows (same ids, same schema,
same values), failed runs kept and retried, resume, and Ray."""

import csv
import os
import pathlib
import subprocess

import pytest

import trackability as tr

ROOT = pathlib.Path(__file__).resolve().parents[2]
GRID = {"tracker": ["greedy", "modified-greedy"], "target": ["tangent"], "lambda": [2, 4], "d0": [1, -2], "time": 2.0}


def rows(path):
    with open(path, newline="") as f:
        return sorted(tuple(r) for r in list(csv.reader(f))[1:])


def cli_sweep(tmp_path):
    cli = ROOT / "target" / "debug" / "trackability"
    if not cli.exists():
        pytest.skip(f"{cli} not built (cargo build -p trackability-cli)")
    out = tmp_path / "cli"
    subprocess.run(
        [str(cli), "sweep", "--tracker", "greedy,modified-greedy", "--target", "tangent",
         "--lambda", "2,4", "--d0", "1,-2", "--time", "2", "--out", str(out)],
        capture_output=True,
    )
    return rows(out / "sweep.csv")


def test_a_local_sweep_writes_the_command_lines_rows(tmp_path):
    out = tmp_path / "py" / "sweep.csv"
    s = tr.sweep.run(GRID, out)
    assert (s["runs"], s["ran"], s["failed"]) == (8, 8, 4)  # d0 -2 fails, its rows kept
    assert rows(out) == cli_sweep(tmp_path)


def test_resume_skips_finished_runs_and_retries_failed_ones(tmp_path):
    out = tmp_path / "sweep.csv"
    tr.sweep.run(GRID, out)
    lines = out.read_text().splitlines()
    del lines[next(k for k, line in enumerate(lines) if ",ok," in line)]
    out.write_text("\n".join(lines) + "\n")
    s = tr.sweep.run(GRID, out)
    assert (s["kept"], s["ran"]) == (3, 5)  # 4 finished less the deleted one; 4 failed + 1 missing
    assert len(rows(out)) == 8
    with pytest.raises(ValueError, match="not a sweep.csv"):
        (tmp_path / "bad.csv").write_text("a,b\n")
        tr.sweep.run(GRID, tmp_path / "bad.csv")


def test_a_ray_sweep_writes_the_same_rows(tmp_path):
    try:
        import ray
    except ImportError:
        if os.environ.get("CI") == "true":
            raise
        msg = "SKIPPED the Ray sweep test: ray not installed (pip install 'ray[default]')"
        print(msg)
        pytest.skip(msg)
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        out = tmp_path / "ray.csv"
        s = tr.sweep.run(GRID, out, backend="ray")
        assert (s["runs"], s["failed"]) == (8, 4)
        local = tmp_path / "local.csv"
        tr.sweep.run(GRID, local)
        assert rows(out) == rows(local)
    finally:
        ray.shutdown()


def test_the_sweep_modules_docstring_examples_run():
    import doctest

    assert doctest.testmod(tr.sweep).failed == 0
