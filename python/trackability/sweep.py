"""Parameter sweeps of the game (in the plane, or among obstacles on the
catalog's fixtures), on this machine's cores or on Ray.

`run(grid)` expands the grid exactly as `trackability sweep` does (the
same run ids, derived from the parameters), plays every run not already
finished in the output, and writes the same `sweep.csv` schema: a run that
fails keeps its row (`status` = `error`, the message in `error`) and the
others are kept; a rerun skips the finished runs and retries the failed
ones. With `backend="ray"` each run is one Ray task (`ray.init()` starts a
local instance unless one is running; `address` joins a cluster).

>>> import tempfile, pathlib
>>> out = pathlib.Path(tempfile.mkdtemp()) / "sweep.csv"
>>> s = run({"tracker": ["greedy"], "target": ["tangent", "phase"], "time": 1.0}, out)
>>> (s["runs"], s["ran"], s["failed"])
(2, 2, 0)
>>> run({"tracker": ["greedy"], "target": ["tangent", "phase"], "time": 1.0}, out)["ran"]
0
"""

from __future__ import annotations

import csv
import json
import os
import pathlib
import tempfile
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Dict, List, Mapping, Optional, Tuple, Union

from . import _native

def _play_local(todo: List[Tuple[str, str]], options: Mapping[str, Any], workers: Optional[int]) -> List[str]:
    # The native call releases the GIL: threads run games in parallel.
    with ThreadPoolExecutor(max_workers=workers or os.cpu_count() or 1) as pool:
        return list(pool.map(lambda t: _native.sweep_run(t[1], **options), todo))


# One Rust thread per task: the tasks, not rayon, fill the cores. Used when
# `run` starts Ray itself; pass it to your own `ray.init(runtime_env=...)`.
RAY_RUNTIME_ENV = {"env_vars": {"RAYON_NUM_THREADS": "1"}}


def _play_ray(todo: List[Tuple[str, str]], options: Mapping[str, Any], address: Optional[str]) -> List[str]:
    import ray  # optional dependency: pip install "ray[default]"

    if not ray.is_initialized():
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 runtime_env=RAY_RUNTIME_ENV)

    @ray.remote
    def one(params: str) -> str:
        from trackability import _native as native

        return native.sweep_run(params, **options)

    futures = [one.remote(params) for _, params in todo]
    lines = []
    for (_, params), future in zip(todo, futures):
        try:
            lines.append(ray.get(future))
        except Exception as e:  # a task lost (a worker died): the row says why
            lines.append(_native.sweep_error_row(params, f"ray task failed: {type(e).__name__}: {e}"))
    return lines


def run(
    grid: Mapping[str, Any],
    out: Union[str, os.PathLike] = "out/sweep/sweep.csv",
    *,
    backend: str = "local",
    address: Optional[str] = None,
    workers: Optional[int] = None,
    window: Optional[int] = None,
    beta: Optional[float] = None,
    wait: Optional[float] = None,
    max_steps: Optional[int] = None,
) -> Dict[str, Any]:
    """Runs the sweep `grid` (lists under the names of `trackability
    sweep`'s options: fixture, tracker, target, sensor, lambda, eps, sigma,
    d0, seed, dim; numbers time and dt) into `out` (a sweep.csv, written
    atomically), resuming what is already there. With `fixture` (catalog
    names, e.g. ["u-trap-lambda2", "u-trap-lambda8"]) the runs are games
    among obstacles, each fixture built once per process; lambda and time
    then default to each fixture's own, and eps, d0, seed, dim are
    refused. Returns {"runs", "kept", "ran", "failed", "csv"}."""
    if backend not in ("local", "ray"):
        raise ValueError(f"backend {backend!r}: expected 'local' or 'ray'")
    path = pathlib.Path(out)
    specs = _native.sweep_specs(json.dumps(dict(grid)))
    # The command line's resume rule: finished rows kept as written.
    kept = dict(_native.sweep_finished(str(path)))
    todo = [(i, p) for i, p in specs if i not in kept]
    options = {"window": window, "beta": beta, "wait": wait, "max_steps": max_steps}
    lines = _play_ray(todo, options, address) if backend == "ray" else _play_local(todo, options, workers)
    new = dict(zip((i for i, _ in todo), lines))
    body = [(kept[i] if i in kept else new[i]) + "\n" for i, _ in specs]
    # Finished rows of other sweeps in the same file stay.
    ids = {i for i, _ in specs}
    body += [line + "\n" for i, line in kept.items() if i not in ids]
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".sweep-", suffix=".csv")
    with os.fdopen(fd, "w", newline="") as f:
        f.write(_native.sweep_header() + "\n")
        f.writelines(body)
    os.replace(tmp, path)
    status = _native.sweep_header().split(",").index("status")
    failed = sum(1 for line in new.values() if next(csv.reader([line]))[status] == "error")
    return {"runs": len(body), "kept": len(kept), "ran": len(todo), "failed": failed, "csv": str(path)}
