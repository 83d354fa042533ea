"""Games among obstacles from Python: on fixtures (by name or built here)
and on domains, with the command line's summary.json and trajectory."""

import csv
import json
import pathlib
import subprocess

import numpy as np
import pytest

import trackability as tr

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cli_play(cli, tmp_path, *args):
    out = tmp_path / "cli"
    subprocess.run([str(cli), "play", *args, "--out", str(out)], check=True, capture_output=True)
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return summary, rows


def test_a_fixture_game_is_the_command_lines(cli, tmp_path):
    g = tr.play("modified-greedy", "u-trap", "relative", fixture="u-trap-lambda8", dt=0.01)
    summary, rows = cli_play(
        cli, tmp_path, "--fixture", "u-trap-lambda8", "--tracker", "modified-greedy",
        "--target", "u-trap", "--sensor", "relative", "--dt", "0.01",
    )
    assert g["summary"] == summary
    assert len(rows) == len(g["t"])
    assert [float(r["d"]) for r in rows] == g["d"].tolist()
    assert g["p"].shape == (len(rows), 2)
    assert summary["fixture"] == "u-trap-lambda8" and summary["lambda"] == 8.0


def test_a_built_gadget_plays_like_its_fixture():
    by_name = tr.play("greedy", "gadget", fixture="phase-gadget-lambda2", dt=0.01)
    built = tr.play("greedy", "gadget", fixture=tr.PhaseGadget(2.0).build(), dt=0.01)
    assert built["d"].tolist() == by_name["d"].tolist()
    assert built["summary"]["fixture"] == "phase-gadget"


def test_a_domain_game_with_a_script_is_the_command_lines(cli, tmp_path):
    path = ROOT / "examples" / "data" / "demo.wkt"
    d = tr.Domain.from_file(path)
    script = np.array([[19.0, 11.0], [6.0, 1.0], [11.0, 11.0]])
    g = tr.play("greedy", "scripted", domain=d, script=script, tracker_start=(1.0, 1.0),
                lambda_=3.0, time=20.0)
    waypoints = tmp_path / "w.csv"
    waypoints.write_text("x,y\n19,11\n6,1\n11,11\n")
    summary, _ = cli_play(
        cli, tmp_path, "--domain", str(path), "--tracker", "greedy", "--target", "scripted",
        "--script", str(waypoints), "--tracker-start", "1,1", "--lambda", "3", "--time", "20",
        "--sensor", "relative",
    )
    assert g["summary"] == summary
    assert g["summary"]["domain"] == str(path)


def test_bad_obstacle_games_are_refused_by_name():
    d = tr.Domain.from_file(ROOT / "examples" / "data" / "demo.wkt")
    with pytest.raises(ValueError, match="seed does not apply"):
        tr.play("greedy", "u-trap", fixture="u-trap-lambda2", seed=3)
    with pytest.raises(ValueError, match="not both"):
        tr.play("greedy", "u-trap", fixture="u-trap-lambda2", domain=d)
    with pytest.raises(tr.TrackabilityError, match="--tracker-start"):
        tr.play("greedy", "scripted", domain=d, script=[[19.0, 11.0]])
    with pytest.raises(tr.TrackabilityError, match="needs a tree fixture"):
        tr.play("greedy", "u-trap", domain=d, tracker_start=(1.0, 1.0))
    with pytest.raises(tr.TrackabilityError, match="waypoint 1 .* is not in free space"):
        tr.play("greedy", "scripted", domain=d, script=[[50.0, 50.0]], tracker_start=(1.0, 1.0))
    with pytest.raises(ValueError, match=r"\(n, 2\)"):
        tr.play("greedy", "scripted", domain=d, script=np.zeros((3, 3)), tracker_start=(1.0, 1.0))
    with pytest.raises(tr.TrackabilityError, match="use --sensor relative"):
        tr.play("greedy", "u-trap", "geodesic", fixture="u-trap-lambda2")
    with pytest.raises(tr.TrackabilityError, match="sensors are relative"):
        tr.play("greedy", "u-trap", "absolute", fixture="u-trap-lambda2")
    with pytest.raises(ValueError, match="apply to games among obstacles"):
        tr.play("greedy", "tangent", tracker_start=(0.0, 0.0))
    with pytest.raises(TypeError, match="Domain or a Gadget"):
        tr.play("greedy", "u-trap", domain="u-trap-lambda2")
