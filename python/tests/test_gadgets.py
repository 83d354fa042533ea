"""The gadget builders: the same environments as the command line's
fixture files, byte for byte, with their named points, measured paths and
certificates; bad parameters as GadgetError."""

import json
import math
import pathlib

import numpy as np
import pytest

import trackability as tr

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "fixtures"


@pytest.mark.parametrize(
    "name",
    ["channel-span10-length14", "intersection-delta0.05", "u-trap-lambda2",
     "phase-gadget-lambda4", "gadget-tree-k3-lambda2", "decoy-comb-lambda4"],
)
def test_a_named_fixture_is_the_file_trackability_fixtures_writes(name):
    g = tr.fixture(name)
    assert g.name == name
    assert g.to_geojson() == (FIXTURES / f"{name}.geojson").read_text()


def test_the_builders_build_the_fixtures_of_the_same_parameters():
    same = [
        (tr.Channel(10, 14, width=0.2, teeth=6), "channel-span10-length14"),
        (tr.Intersection(0.05), "intersection-delta0.05"),
        (tr.UTrap(8.0, traps=3), "u-trap-lambda8"),
        (tr.PhaseGadget(2.0), "phase-gadget-lambda2"),
        (tr.GadgetTree(4.0, 3), "gadget-tree-k3-lambda4"),
        (tr.DecoyComb(4.0), "decoy-comb-lambda4"),
    ]
    for builder, name in same:
        assert builder.build().to_geojson() == (FIXTURES / f"{name}.geojson").read_text(), name


def test_a_deeper_tree_names_its_layout_as_the_command_line_does():
    # Five phases at lambda 2 run their first depth straight (the drawing
    # of a binary tree does not fit); the certificate says so, and the
    # GeoJSON is the command line's for the same name.
    g = tr.GadgetTree(2.0, 5).build()
    assert g.certificate["layout"] == {"straight_depths": 1, "sep_divisor": 12.0}
    assert tr.GadgetTree(2.0, 2).build().certificate["layout"]["straight_depths"] == 0
    assert g.to_geojson() == tr.fixture("gadget-tree-k5-lambda2").to_geojson()


def test_a_gadget_names_its_points_paths_and_certificate():
    g = tr.GadgetTree(2.0, 2).build()
    assert g.kind == "gadget-tree" and g.name is None and g.lambda_ == 2.0
    assert g.points["start"] == g.tracker_start
    assert {"g0.root", "g0.q_a", "g0.q_b", "g0.q_c"} <= set(g.points)
    cert = g.certificate
    assert cert["gadget"] == "gadget-tree" and cert["parameters"]["k"] == 2
    # Each gadget's measured paths: a (shortest) path ends at its named end,
    # of the length the certificate measured, in free space.
    for i, per in enumerate(cert["measured"]):
        for end, measured in zip("abc", per["lengths_mesh"]):
            p = g.paths[f"g{i}.{end}"]
            assert math.isclose(p.length, measured, rel_tol=1e-9)
            assert tuple(p.points[-1]) == g.points[f"g{i}.q_{end}"]
            assert set(g.domain.locate(p.points)) <= {"free", "boundary"}
    # The path from the domain's own engine is no longer than the certified one.
    a, b = g.points["g0.root"], g.points["g0.q_a"]
    assert g.domain.shortest_path(a, b).length <= g.paths["g0.a"].length + 1e-9
    geo = json.loads(g.to_geojson())
    assert geo["type"] == "FeatureCollection"
    assert sum(f["properties"]["role"] == "path" for f in geo["features"]) == len(g.paths)


def test_a_channel_is_as_long_as_asked():
    g = tr.Channel(10.0, 17.0, teeth=5).build()
    assert abs(g.paths["a-b"].length - 17.0) <= 17.0 * 1e-9
    assert g.certificate["parameters"] == {"span": 10.0, "length": 17.0, "width": 0.2, "teeth": 5}
    assert isinstance(g.paths["a-b"].points, np.ndarray)


def test_bad_parameters_and_names_are_gadget_errors():
    with pytest.raises(tr.GadgetError, match="lambda = 0.5"):
        tr.UTrap(0.5).build()
    with pytest.raises(tr.GadgetError, match="width"):
        tr.Channel(10, 14, width=5.0).build()
    with pytest.raises(tr.GadgetError, match="unknown fixture \"nope\""):
        tr.fixture("nope")
    assert issubclass(tr.GadgetError, tr.TrackabilityError)
    with pytest.raises(TypeError):
        tr.GadgetTree(2.0)  # k is required


def test_the_notebook_example_runs_and_draws(tmp_path, monkeypatch):
    import os
    import runpy

    monkeypatch.setenv("TRACKABILITY_OUT", str(tmp_path))
    runpy.run_path(str(ROOT / "python" / "examples" / "gadgets_and_games.py"), run_name="__main__")
    assert (tmp_path / "sweep.csv").exists()
    try:
        import matplotlib  # noqa: F401  (the test extra installs it)
    except ImportError:
        if os.environ.get("CI") == "true":
            raise
        pytest.skip("matplotlib not installed: the example draws nothing")
    assert (tmp_path / "u-trap-distance.png").stat().st_size > 10_000
