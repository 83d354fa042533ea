"""The Python package against the Rust crates' answers: domains from
files, GeoJSON, WKT and geo-interface objects; paths and batched distances;
errors as the package's exceptions with their places."""

import json
import math
import pathlib
import subprocess

import numpy as np
import pytest

import trackability as tr

ROOT = pathlib.Path(__file__).resolve().parents[2]
SQUARE = "POLYGON((0 0,10 0,10 10,0 10,0 0),(4 4,6 4,6 6,4 6,4 4))"


def test_a_path_around_the_hole_is_exact():
    d = tr.Domain.from_wkt(SQUARE)
    p = d.shortest_path((1, 5), (9, 5))
    assert abs(p.length - (2 * math.sqrt(10) + 2)) < 1e-12
    assert p.points.shape == (4, 2) and p.points.dtype == np.float64
    assert p.__geo_interface__["type"] == "LineString"
    v = d.shortest_path((1, 5), (9, 5), engine="visibility")
    assert abs(v.length - p.length) < 1e-9
    o = d.shortest_path((1, 5), (9, 5), engine="oracle")
    assert abs(o.length - p.length) < 1e-9 and o.points.shape == (4, 2)


def test_distances_are_batched_with_statuses_in_order():
    d = tr.Domain.from_wkt(SQUARE)
    q = np.array([[1, 1, 1, 4], [5, 5, 1, 1], [-3, 5, 1, 1], [1, 5, 9, 5]], dtype=np.float64)
    lengths, statuses = d.distances(q)
    assert statuses.dtype == np.dtype("<U11") and statuses.shape == (4,)
    assert statuses.tolist() == ["ok", "blocked", "outside", "ok"]
    # A string array: the usual numpy selection, no loop over rows.
    np.testing.assert_array_equal(lengths[statuses == "ok"], lengths[[0, 3]])
    assert lengths[0] == 3.0 and math.isnan(lengths[1]) and math.isnan(lengths[2])
    assert lengths[3] == d.shortest_path((1, 5), (9, 5)).length  # to the bit
    with pytest.raises(ValueError, match=r"expected an \(n, 4\) float64 array .* got 3 columns"):
        d.distances(np.zeros((2, 3)))


def test_distances_read_arrays_that_are_not_c_contiguous_as_the_same_rows():
    d = tr.Domain.from_wkt(SQUARE)
    q = np.array([[1, 1, 1, 4], [5, 5, 1, 1], [-3, 5, 1, 1], [1, 5, 9, 5]], dtype=np.float64)
    expected = d.distances(q)
    for view in [np.asfortranarray(q), np.repeat(q, 2, axis=0)[::2]]:
        assert not view.flags["C_CONTIGUOUS"]
        lengths, statuses = d.distances(view)
        np.testing.assert_array_equal(statuses, expected[1])
        np.testing.assert_array_equal(lengths, expected[0])
    seconds = d._batch_seconds(q, 3)
    assert len(seconds) == 3 and all(s > 0 for s in seconds)


def test_arrays_of_another_dtype_or_shape_are_value_errors_naming_the_shape():
    d = tr.Domain.from_wkt(SQUARE)
    for bad, given in [(np.zeros((2, 4), dtype=np.int64), "int64 array of shape (2, 4)"),
                       (np.zeros((2, 4), dtype=np.float32), "float32 array"),
                       (np.zeros(4), "of shape (4,)"),
                       ([[1.0, 1.0, 2.0, 2.0]], "a list")]:
        with pytest.raises(ValueError, match=r"\(n, 4\) float64") as e:
            d.distances(bad)
        assert given in str(e.value), str(e.value)
    with pytest.raises(ValueError, match=r"points: expected an \(n, 2\) float64 array"):
        d.locate(np.zeros((3, 2), dtype=np.int32))
    lengths, _ = d.distances(np.asarray([[1, 1, 1, 4]], dtype=np.float64))
    assert lengths[0] == 3.0


def test_locate_and_nearest_free_point():
    d = tr.Domain.from_wkt(SQUARE)
    pts = np.array([[1.0, 1.0], [5.0, 5.0], [4.0, 5.0], [20.0, 0.0]])
    where = d.locate(pts)
    assert where.dtype == np.dtype("<U11")
    assert where.tolist() == ["free", "blocked", "boundary", "outside"]
    (x, y), dist = d.nearest_free_point((4.5, 5.0))
    assert (x, y) == (4.0, 5.0) and dist == 0.5


def test_files_of_every_shipped_format_load():
    for name in ["demo.wkt", "map.poly", "map.mesh", "rooms.map", "lab.yaml", "buildings.geojson"]:
        d = tr.Domain.from_file(ROOT / "examples" / "data" / name)
        assert d.num_vertices > 0, name
    with pytest.raises(tr.FormatError, match="cannot read"):
        tr.Domain.from_file(ROOT / "examples" / "data" / "missing.wkt")
    with pytest.raises(tr.FormatError, match="more than 10 vertices"):
        tr.Domain.from_file(ROOT / "examples" / "data" / "map.poly", max_vertices=10)


def test_geojson_dicts_geo_interface_and_back():
    square = {"type": "Polygon", "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]]]}
    block = {"type": "Polygon", "coordinates": [[[4, 4], [6, 4], [6, 6], [4, 6], [4, 4]]]}

    class Shape:  # anything with __geo_interface__, as shapely geometries have
        def __init__(self, g):
            self.__geo_interface__ = g

    d = tr.from_shapely(Shape(square), obstacles=[Shape(block)])
    assert d.locate(np.array([[5.0, 5.0]])).tolist() == ["blocked"]
    again = tr.from_geojson(json.loads(d.to_geojson()))
    assert again.num_vertices == d.num_vertices
    with pytest.raises(TypeError, match="Polygon or MultiPolygon"):
        tr.from_shapely({"type": "Point", "coordinates": [0, 0]})


def test_errors_carry_their_place():
    bowtie = "POLYGON((0 0,2 2,2 0,0 2,0 0))"
    with pytest.raises(tr.DomainError) as e:
        tr.Domain.from_wkt(bowtie)
    assert e.value.ring == "exterior ring of polygon 0"
    assert e.value.polygon == 0 and e.value.hole is None
    assert e.value.near is not None
    assert isinstance(e.value, tr.TrackabilityError)
    with pytest.raises(tr.QueryError, match="not in free space"):
        tr.Domain.from_wkt(SQUARE).shortest_path((5, 5), (1, 1))
    with pytest.raises(tr.FormatError):
        tr.from_geojson("{ not json")


def test_a_robot_radius_keeps_clearance():
    d = tr.Domain.from_wkt(SQUARE)
    r = d.inflate(0.5)
    assert r.locate(np.array([[3.7, 5.0], [3.4, 5.0]])).tolist() == ["blocked", "free"]
    p = r.shortest_path((1, 5), (9, 5))
    assert p.length > d.shortest_path((1, 5), (9, 5)).length
    with pytest.raises(ValueError, match="finite number >= 0"):
        d.inflate(-1.0)
    with pytest.raises(tr.DomainError, match="fits nowhere"):
        d.inflate(6.0)


def test_the_package_docstring_examples_run():
    import doctest

    assert doctest.testmod(tr).failed == 0


def test_the_quickstart_example_runs():
    import runpy

    runpy.run_path(str(ROOT / "python" / "examples" / "quickstart.py"), run_name="__main__")


def test_reproduce_quick_returns_the_rows_of_the_command_line():
    rows = tr.reproduce(quick=True)
    assert len(rows) == 199
    assert {"id", "setting", "tracker", "target", "lambda", "sigma", "measured", "bound",
            "tolerance", "kind", "holds"} <= set(rows[0])
    assert all(r["holds"] for r in rows), [r["id"] for r in rows if not r["holds"]]
    assert any(r["id"] == "T7" and r["phases"] >= 1 for r in rows)


def test_play_returns_the_trajectory_and_the_summary_of_the_command_line(cli):
    import tempfile

    g = tr.play("greedy", "tangent", "relative", lambda_=3.0, time=5.0)
    n = len(g["t"])
    assert g["p"].shape == (n, 2) and g["q"].shape == (n, 2) and g["d"].shape == (n,)
    s = g["summary"]
    assert s["steps_checked"] == 500 and s["tracker"] == "greedy" and s["lambda"] == 3.0
    assert abs(s["d_end"] - g["d"][-1]) == 0.0
    # The command line's summary.json has the same keys and values.
    with tempfile.TemporaryDirectory() as out:
        subprocess.run(
            [str(cli), "play", "--tracker", "greedy", "--target", "tangent", "--sensor",
             "relative", "--lambda", "3", "--time", "5", "--out", out],
            check=True, capture_output=True,
        )
        on_disk = json.loads(pathlib.Path(out, "summary.json").read_text())
    assert set(on_disk) == set(s)
    assert on_disk["d_end"] == s["d_end"] and on_disk["rate"] == s["rate"]
    g3 = tr.play("greedy", "phase", "relative", dim=3, time=2.0)
    assert g3["p"].shape[1] == 3
    with pytest.raises(tr.TrackabilityError, match="unknown tracker"):
        tr.play("nobody")
    with pytest.raises(tr.TrackabilityError, match="geodesic needs obstacles"):
        tr.play(sensor="geodesic")


@pytest.mark.parametrize("name", ["demo.wkt", "map.poly", "map.mesh", "rooms.map",
                                  "lab.yaml", "buildings.geojson"])
def test_distances_and_paths_are_the_command_lines(cli, tmp_path, name):
    """Every shipped domain: `Domain.distances` gives the command line's
    `distances` rows (lengths to the bit, statuses word for word) for both
    engines, and `shortest_path` its `path --json` waypoints."""
    path = ROOT / "examples" / "data" / name
    d = tr.Domain.from_file(path)
    (x0, y0), (x1, y1) = d.bounds
    q = np.random.default_rng(7).uniform([x0, y0, x0, y0], [x1, y1, x1, y1], (60, 4))
    csv = tmp_path / "q.csv"
    csv.write_text("sx,sy,tx,ty\n" + "".join(",".join(map(repr, r.tolist())) + "\n" for r in q))
    for engine in ["mesh", "visibility", "oracle"]:
        out = subprocess.run([str(cli), "distances", "--domain", str(path), "--queries",
                              str(csv), "--engine", engine],
                             check=True, capture_output=True, text=True).stdout
        rows = [line.split(",") for line in out.splitlines()[1:]]
        lengths, statuses = d.distances(q, engine=engine)
        assert statuses.tolist() == [r[5] for r in rows], (name, engine)
        assert [float(r[4]) if r[4] else None for r in rows] == [
            float(l) if s == "ok" else None for l, s in zip(lengths, statuses)], (name, engine)
    found = [r.tolist() for r, s in zip(q, statuses) if s == "ok"][:5]
    assert found, name
    for sx, sy, tx, ty in found:
        out = subprocess.run([str(cli), "path", "--domain", str(path), "--from", f"{sx!r},{sy!r}",
                              "--to", f"{tx!r},{ty!r}", "--json"],
                             capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        p, j = d.shortest_path((sx, sy), (tx, ty)), json.loads(out.stdout)
        assert j["length"] == p.length and j["points"] == p.points.tolist(), name


def test_an_index_file_round_trips_and_reads_the_command_lines(cli, tmp_path):
    """`write_index` writes what `trackability index` reads and the other
    way round; `with_index` answers as the oracle built in memory; below
    the tables' size the index holds hub labels with the same answers; an
    index of another domain or over the budget is a QueryError."""
    holes = "".join(f",({x} {y},{x + 1} {y},{x + 1} {y + 1},{x} {y + 1},{x} {y})"
                    for x in range(1, 19, 3) for y in range(1, 19, 3))
    wkt = f"POLYGON((0 0,19 0,19 19,0 19,0 0){holes})"
    src = tmp_path / "grid.wkt"
    src.write_text(wkt)
    d = tr.Domain.from_wkt(wkt)
    q = np.random.default_rng(3).uniform(0.1, 18.9, (200, 4))
    expected, statuses = d.distances(q, engine="oracle")
    ok = statuses == "ok"
    for budget in [1 << 30, 100_000]:
        ours = tmp_path / f"ours-{budget}.idx"
        d.write_index(ours, memory_budget=budget)
        lengths, st = tr.Domain.from_wkt(wkt).with_index(ours, memory_budget=budget).distances(
            q, engine="oracle")
        assert (st == statuses).all()
        assert np.allclose(lengths[ok], expected[ok], rtol=1e-12, atol=0)
        theirs = tmp_path / f"theirs-{budget}.idx"
        subprocess.run([str(cli), "index", "--domain", str(src), "--out", str(theirs),
                        "--memory-budget", str(budget)], check=True, capture_output=True)
        assert theirs.read_bytes() == ours.read_bytes()
    with pytest.raises(tr.QueryError, match="another domain"):
        tr.Domain.from_wkt(SQUARE).with_index(tmp_path / "ours-100000.idx")
    with pytest.raises(tr.QueryError, match="memory budget"):
        d.with_index(tmp_path / f"ours-{1 << 30}.idx", memory_budget=100_000)
    with pytest.raises(tr.QueryError, match="memory budget"):
        tr.Domain.from_wkt(wkt).write_index(tmp_path / "x.idx", memory_budget=1000)
    assert not (tmp_path / "x.idx").exists()
    with pytest.raises(OSError):
        d.with_index(tmp_path / "missing.idx")
