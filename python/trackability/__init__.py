"""trackability: exact geodesic geometry in polygonal domains and the
tracking game under imprecise localization.

A thin front on the Rust library: domains are validated exactly, shortest
paths are exact, batches of queries run in parallel on the Rust side with
the GIL released; the paper's gadgets are built and certified there, and
games are played there with every rule checked at every step.

>>> import numpy as np, trackability as tr
>>> d = tr.Domain.from_wkt("POLYGON((0 0,10 0,10 10,0 10,0 0),(4 4,6 4,6 6,4 6,4 4))")
>>> round(d.shortest_path((1, 5), (9, 5)).length, 6)
8.324555
>>> lengths, statuses = d.distances(np.array([[1.0, 1.0, 1.0, 4.0], [5.0, 5.0, 1.0, 1.0]]))
>>> float(lengths[0]), statuses.tolist()
(3.0, ['ok', 'blocked'])
>>> int((statuses == "ok").sum())
1
"""

from __future__ import annotations

import json
from typing import Any, Iterable, Mapping, Optional, Tuple, Union

from ._native import (
    Channel,
    DecoyComb,
    Domain,
    DomainError,
    FormatError,
    Gadget,
    GadgetError,
    GadgetTree,
    Intersection,
    Path,
    PhaseGadget,
    QueryError,
    TrackabilityError,
    UTrap,
    fixture,
    play_json,
    play_obstacle_json,
    reproduce_json,
    version,
)

__all__ = [
    "Channel",
    "DecoyComb",
    "Domain",
    "DomainError",
    "FormatError",
    "Gadget",
    "GadgetError",
    "GadgetTree",
    "Intersection",
    "Path",
    "PhaseGadget",
    "QueryError",
    "TrackabilityError",
    "UTrap",
    "fixture",
    "from_geojson",
    "from_shapely",
    "play",
    "reproduce",
    "sweep",
    "version",
]

from . import _native, sweep  # noqa: E402  (after the native names they use)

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
    lambda_: Optional[float] = None,
    eps: Optional[float] = None,
    sigma: float = 1.0,
    d0: Optional[float] = None,
    time: Optional[float] = None,
    dt: float = 0.01,
    seed: Optional[int] = None,
    dim: Optional[int] = None,
    alpha: Optional[float] = None,
    window: Optional[int] = None,
    beta: Optional[float] = None,
    wait: Optional[float] = None,
    domain: Optional[Domain] = None,
    fixture: Union[str, Gadget, None] = None,
    tracker_start: Optional[Tuple[float, float]] = None,
    script: Any = None,
    max_steps: Optional[int] = None,
    max_samples: Optional[int] = None,
) -> dict:
    """One game, with the names and defaults of `trackability play`; every
    rule is checked at every step.

    In the plane (or R^3, `dim=3`): trackers greedy, modified-greedy,
    predictive, averaging; targets phase, tangent, flee, random-walk;
    sensors exact, relative (`lambda_`, default 2), absolute (`eps`,
    default 1); P(0) = 0, Q(0) = (d0, 0), d0 default 1; horizon `time`
    default 100.

    Among obstacles, on `domain=` (a Domain) or `fixture=` (a catalog name
    such as "u-trap-lambda8", or a Gadget built here, whose kind the
    summary's "fixture" then names): targets u-trap and
    gadget (tree fixtures), decoy (the comb), scripted and flee (from
    `script`, an (n, 2) array of waypoints); sensors relative (Euclidean
    error) and geodesic; lambda, the tracker's start and the horizon
    default to the fixture's (a domain needs `tracker_start`). The plane's
    options (eps, d0, seed, dim, alpha) are refused there.

    Returns {"t", "p", "q", "o", "d": numpy arrays of the recorded steps
    (p, q, o of shape (n, dim)), "summary": summary.json's dict}."""
    if domain is not None or fixture is not None:
        if domain is not None and fixture is not None:
            raise ValueError("play: give domain= or fixture=, not both")
        plane = {"eps": eps, "d0": d0, "seed": seed, "dim": dim, "alpha": alpha}
        given = [name for name, value in plane.items() if value is not None]
        on = _native.fixture(fixture) if isinstance(fixture, str) else (fixture or domain)
        if script is not None:
            import numpy as np

            script = np.ascontiguousarray(script, dtype=np.float64)
        t, p, q, o, d, summary = play_obstacle_json(
            on, tracker, target, sensor, lambda_, sigma, dt, time, tracker_start, script,
            window, beta, wait, max_steps, max_samples, given,
        )
    else:
        if tracker_start is not None or script is not None:
            raise ValueError("tracker_start and script apply to games among obstacles")
        t, p, q, o, d, summary = play_json(
            tracker, target, sensor,
            2.0 if lambda_ is None else lambda_,
            1.0 if eps is None else eps,
            sigma,
            1.0 if d0 is None else d0,
            100.0 if time is None else time,
            dt,
            0 if seed is None else seed,
            2 if dim is None else dim,
            alpha, window, beta, wait, max_steps, max_samples,
        )
    return {"t": t, "p": p, "q": q, "o": o, "d": d, "summary": json.loads(summary)}
