"""Type stubs of the native module (PyO3)."""

from os import PathLike
from typing import Any, Dict, List, Literal, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

Engine = Literal["mesh", "visibility", "oracle"]
Status = Literal["ok", "unreachable", "blocked", "outside"]
Location = Literal["free", "boundary", "blocked", "outside"]

class TrackabilityError(Exception): ...

class DomainError(TrackabilityError):
    ring: Optional[str]
    polygon: Optional[int]
    hole: Optional[int]
    vertex: Optional[int]
    edge: Optional[int]
    near: Optional[Tuple[float, float]]

class FormatError(TrackabilityError): ...
class QueryError(TrackabilityError): ...
class GadgetError(TrackabilityError): ...

class Path:
    """A shortest path."""

    @property
    def length(self) -> float: ...
    @property
    def points(self) -> npt.NDArray[np.float64]:
        """The waypoints as an (n, 2) array, start and goal included."""
    @property
    def __geo_interface__(self) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

class Domain:
    """A validated polygonal domain with its shortest-path engines."""

    @staticmethod
    def from_file(
        path: Union[str, PathLike[str]],
        *,
        max_vertices: Optional[int] = None,
        unknown: Literal["blocked", "free"] = "blocked",
        radius: Optional[float] = None,
    ) -> Domain: ...
    @staticmethod
    def from_geojson_text(text: str) -> Domain: ...
    @staticmethod
    def from_wkt(text: str) -> Domain: ...
    def to_geojson(self) -> str: ...
    def inflate(self, radius: float) -> Domain: ...
    @property
    def num_vertices(self) -> int: ...
    @property
    def bounds(self) -> Tuple[Tuple[float, float], Tuple[float, float]]: ...
    def shortest_path(
        self, a: Tuple[float, float], b: Tuple[float, float], engine: Engine = "mesh"
    ) -> Optional[Path]: ...
    def distances(
        self, queries: npt.NDArray[np.float64], engine: Engine = "mesh"
    ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.str_]]:
        """(lengths, statuses): statuses a `<U11` array of Status words."""
    def _batch_seconds(
        self, queries: npt.NDArray[np.float64], rounds: int, engine: Engine = "mesh"
    ) -> List[float]:
        """Benchmark hook: seconds of each round of the Rust batch alone."""
    def locate(self, points: npt.NDArray[np.float64]) -> npt.NDArray[np.str_]:
        """A `<U11` array of Location words, one per row."""
    def nearest_free_point(self, p: Tuple[float, float]) -> Tuple[Tuple[float, float], float]: ...
    def write_index(
        self, path: Union[str, PathLike[str]], *, memory_budget: int = 1 << 30
    ) -> None:
        """Writes the distance oracle's index file (tables, or hub labels under a small budget)."""
    def with_index(
        self, path: Union[str, PathLike[str]], *, memory_budget: int = 1 << 30
    ) -> Domain:
        """This domain with `engine="oracle"` answering from the index file at `path`."""

GadgetKind = Literal[
    "channel", "intersection", "u-trap-chain", "phase-gadget", "gadget-tree", "decoy-comb"
]

class Gadget:
    """A built gadget: its domain, named points, measured paths and certificate."""

    @property
    def domain(self) -> Domain: ...
    @property
    def kind(self) -> GadgetKind: ...
    @property
    def name(self) -> Optional[str]:
        """The catalog's name, for a fixture."""
    @property
    def lambda_(self) -> Optional[float]: ...
    @property
    def tracker_start(self) -> Optional[Tuple[float, float]]: ...
    @property
    def points(self) -> Dict[str, Tuple[float, float]]: ...
    @property
    def paths(self) -> Dict[str, Path]: ...
    @property
    def certificate(self) -> Dict[str, Any]: ...
    def to_geojson(self) -> str:
        """The fixture file's text."""

def fixture(name: str) -> Gadget:
    """The catalog's fixture `name` (u-trap-lambda8, gadget-tree-k3-lambda4, ...), built."""

class Channel:
    """A corridor between ports `span` apart whose shortest path has length `length`."""

    def __init__(
        self, span: float, length: float, *, width: Optional[float] = None, teeth: Optional[int] = None
    ) -> None: ...
    def build(self) -> Gadget: ...

class Intersection:
    """Three ports at pairwise distance 2 delta."""

    def __init__(self, delta: float, *, arm: Optional[float] = None) -> None: ...
    def build(self) -> Gadget: ...

class UTrap:
    """The U-trap chain of the Euclidean-error lower bound."""

    def __init__(
        self,
        lambda_: float,
        *,
        d0: float = 1.0,
        traps: Optional[int] = None,
        growth: Optional[float] = None,
        width: Optional[float] = None,
    ) -> None: ...
    def build(self) -> Gadget: ...

class PhaseGadget:
    """The phase gadget of the Lemma (P1 to P4 certified)."""

    def __init__(
        self, lambda_: float, *, d: float = 1.0, rung: Optional[float] = None, delta: Optional[float] = None
    ) -> None: ...
    def build(self) -> Gadget: ...

class GadgetTree:
    """The gadget tree of Theorem 7: k phases of phase gadgets.

    Deeper trees run their first depths straight and, where that is not
    enough, narrow their ribbons (six phases fit at lambda 2, 4 and 8); the
    certificate's ``layout`` says which (``straight_depths``,
    ``sep_divisor``). A tree no layout holds raises GadgetError."""

    def __init__(
        self,
        lambda_: float,
        k: int,
        *,
        d0: float = 1.0,
        rung: Optional[float] = None,
        delta: Optional[float] = None,
    ) -> None: ...
    def build(self) -> Gadget: ...

class DecoyComb:
    """The decoy comb, on which ModifiedGreedy's upper bound is attained."""

    def __init__(self, lambda_: float, *, d0: float = 1.0, phases: Optional[int] = None) -> None: ...
    def build(self) -> Gadget: ...

def reproduce_json(quick: bool = True) -> str: ...
def play_json(
    tracker: str,
    target: str,
    sensor: str,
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
    wait: Optional[float] = None,
    max_steps: Optional[int] = None,
    max_samples: Optional[int] = None,
) -> Tuple[
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    str,
]: ...
def sweep_specs(grid: str) -> List[Tuple[str, str]]: ...
def play_obstacle_json(
    on: Union[Domain, Gadget],
    tracker: str,
    target: str,
    sensor: str,
    lambda_: Optional[float] = None,
    sigma: float = 1.0,
    dt: float = 0.01,
    time: Optional[float] = None,
    tracker_start: Optional[Tuple[float, float]] = None,
    script: Optional[npt.NDArray[np.float64]] = None,
    window: Optional[int] = None,
    beta: Optional[float] = None,
    wait: Optional[float] = None,
    max_steps: Optional[int] = None,
    max_samples: Optional[int] = None,
    plane_options: List[str] = ...,
) -> Tuple[
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    str,
]: ...
def sweep_run(
    params: str,
    window: Optional[int] = None,
    beta: Optional[float] = None,
    wait: Optional[float] = None,
    max_steps: Optional[int] = None,
) -> str: ...
def sweep_error_row(params: str, message: str) -> str: ...
def sweep_header() -> str: ...
def sweep_finished(path: str) -> List[Tuple[str, str]]: ...
def version() -> str: ...
