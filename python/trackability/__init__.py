"""trackability: exact geodesic geometry in polygonal domains (and, in the
Rust crates, the tracking game under imprecise localization).

A thin front on the Rust library: domains are validated exactly, shortest
paths are exact, batches of queries run in parallel on the Rust side with
the GIL released.

>>> import numpy as np, trackability as tr
>>> d = tr.Domain.from_wkt("POLYGON((0 0,10 0,10 10,0 10,0 0),(4 4,6 4,6 6,4 6,4 4))")
>>> round(d.shortest_path((1, 5), (9, 5)).length, 6)
8.324555
>>> lengths, statuses = d.distances(np.array([[1.0, 1.0, 1.0, 4.0], [5.0, 5.0, 1.0, 1.0]]))
>>> float(lengths[0]), statuses
(3.0, ['ok', 'blocked'])
"""

from __future__ import annotations

import json
from typing import Any, Iterable, Mapping, Optional, Union

from ._native import (
    Domain,
    DomainError,
    FormatError,
    Path,
    QueryError,
    TrackabilityError,
    play_json,
    reproduce_json,
    version,
)

__all__ = [
    "Domain",
    "DomainError",
    "FormatError",
    "Path",
    "QueryError",
    "TrackabilityError",
    "from_geojson",
    "from_shapely",
    "play",
    "reproduce",
    "sweep",
    "version",
]

from . import sweep  # noqa: E402  (after the native names it uses)

__version__ = version()


def from_geojson(doc: Union[str, Mapping[str, Any]]) -> Domain:
    """A domain from GeoJSON: text, or a dict as `json.load` gives it
    (a Polygon, MultiPolygon, Feature or FeatureCollection; features with
    `role: obstacle` are subtracted from the `role: domain` polygons)."""
    text = doc if isinstance(doc, str) else json.dumps(doc)
    return Domain.from_geojson_text(text)


def _geometry(obj: Any) -> Mapping[str, Any]:
    """The GeoJSON geometry of anything with `__geo_interface__` (shapely
    geometries, geopandas rows) or of a GeoJSON geometry dict."""
    gi = getattr(obj, "__geo_interface__", obj)
    if not isinstance(gi, Mapping) or "type" not in gi:
        raise TypeError(
            f"expected a Polygon or MultiPolygon (an object with __geo_interface__ or a GeoJSON "
            f"geometry dict), got {type(obj).__name__}"
        )
    if gi["type"] == "Feature":
        gi = gi["geometry"]
    if gi["type"] not in ("Polygon", "MultiPolygon"):
        raise TypeError(f"expected a Polygon or MultiPolygon, got a {gi['type']}")
    return gi


def from_shapely(polygon: Any, obstacles: Optional[Iterable[Any]] = None) -> Domain:
    """A domain from a shapely Polygon or MultiPolygon (or anything with
    `__geo_interface__`), minus `obstacles` (polygons that may overlap each
    other and cross the boundary: they are unioned and subtracted exactly).
    shapely itself is not needed."""
    features = [
        {"type": "Feature", "properties": {"role": "domain"}, "geometry": _geometry(polygon)}
    ]
    for o in obstacles or ():
        features.append(
            {"type": "Feature", "properties": {"role": "obstacle"}, "geometry": _geometry(o)}
        )
    return from_geojson({"type": "FeatureCollection", "features": features})


def reproduce(quick: bool = True) -> list:
    """The rows of `trackability reproduce` (`--quick` by default) as
    dicts with the keys of `reproduce --json`: id, setting, tracker,
    target, lambda, sigma, measured, bound, tolerance, kind, holds and, for
    phase statistics, phases."""
    return json.loads(reproduce_json(quick))


def play(
    tracker: str = "greedy",
    target: str = "phase",
    sensor: str = "relative",
    *,
    lambda_: float = 2.0,
    eps: float = 1.0,
    sigma: float = 1.0,
    d0: float = 1.0,
    time: float = 100.0,
    dt: float = 0.01,
    seed: int = 0,
    dim: int = 2,
    alpha: Optional[float] = None,
    window: Optional[int] = None,
    beta: Optional[float] = None,
) -> dict:
    """One game in the plane (or R^3), with the names and defaults of
    `trackability play`: trackers greedy, modified-greedy, predictive,
    averaging; targets phase, tangent, flee, random-walk; sensors exact,
    relative (lambda_), absolute (eps). Every rule is checked at every
    step. Returns {"t", "p", "q", "o", "d": numpy arrays of the recorded
    steps (p, q, o of shape (n, dim)), "summary": summary.json's dict}."""
    t, p, q, o, d, summary = play_json(
        tracker, target, sensor, lambda_, eps, sigma, d0, time, dt, seed, dim, alpha, window, beta
    )
    return {"t": t, "p": p, "q": q, "o": o, "d": d, "summary": json.loads(summary)}
