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


# Two fixtures, two trackers; the comb has no tree for the u-trap target:
# its two runs fail and keep their rows.
FIXTURE_GRID = {
    "fixture": ["u-trap-lambda2", "decoy-comb-lambda4"],
    "tracker": ["greedy", "modified-greedy"],
    "target": ["u-trap"],
    "sensor": ["relative"],
    "dt": 0.01,
}


def rows(path):
    with open(path, newline="") as f:
        return sorted(tuple(r) for r in list(csv.reader(f))[1:])


def cli_sweep(cli, tmp_path):
    out = tmp_path / "cli"
    subprocess.run(
        [str(cli), "sweep", "--tracker", "greedy,modified-greedy", "--target", "tangent",
         "--lambda", "2,4", "--d0", "1,-2", "--time", "2", "--out", str(out)],
        capture_output=True,
    )
    return rows(out / "sweep.csv")


def test_a_local_sweep_writes_the_command_lines_rows(cli, tmp_path):
    out = tmp_path / "py" / "sweep.csv"
    s = tr.sweep.run(GRID, out)
    assert (s["runs"], s["ran"], s["failed"]) == (8, 8, 4)  # d0 -2 fails, its rows kept
    assert rows(out) == cli_sweep(cli, tmp_path)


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
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False,
             runtime_env=tr.sweep.RAY_RUNTIME_ENV)
    try:
        out = tmp_path / "ray.csv"
        s = tr.sweep.run(GRID, out, backend="ray")
        assert (s["runs"], s["failed"]) == (8, 4)
        local = tmp_path / "local.csv"
        tr.sweep.run(GRID, local)
        assert rows(out) == rows(local)
        # Obstacle games on Ray: each worker builds the fixture once.
        s = tr.sweep.run(FIXTURE_GRID, tmp_path / "ray-fixtures.csv", backend="ray")
        assert (s["runs"], s["failed"]) == (4, 2), s
        tr.sweep.run(FIXTURE_GRID, tmp_path / "local-fixtures.csv")
        assert rows(tmp_path / "ray-fixtures.csv") == rows(tmp_path / "local-fixtures.csv")
    finally:
        ray.shutdown()


def test_a_fixture_sweep_writes_the_command_lines_rows(cli, tmp_path):
    grid = FIXTURE_GRID
    out = tmp_path / "py.csv"
    s = tr.sweep.run(grid, out)
    assert (s["runs"], s["ran"], s["failed"]) == (4, 4, 2), s
    cli_out = tmp_path / "cli"
    subprocess.run(
        [str(cli), "sweep", "--fixture", "u-trap-lambda2,decoy-comb-lambda4", "--tracker",
         "greedy,modified-greedy", "--target", "u-trap", "--sensor", "relative", "--dt", "0.01",
         "--out", str(cli_out)],
        capture_output=True,
    )
    assert rows(out) == rows(cli_out / "sweep.csv")
    # The plane's options are refused on fixtures, as on the command line.
    with pytest.raises(ValueError, match="--seed does not apply to an obstacle game"):
        tr.sweep.run(dict(grid, seed=[1]), tmp_path / "bad.csv")
    with pytest.raises(ValueError, match="not an option of a sweep"):
        tr.sweep.run(dict(grid, lamda=[2]), tmp_path / "bad.csv")
    with pytest.raises(ValueError, match="empty list"):
        tr.sweep.run(dict(grid, tracker=[]), tmp_path / "bad.csv")


def test_the_sweep_modules_docstring_examples_run():
    import doctest

    assert doctest.testmod(tr.sweep).failed == 0
