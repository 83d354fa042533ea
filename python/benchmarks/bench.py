"""The Python package's performance beside the Rust side, in one run on
this machine (the issue's targets: `Domain.distances` on 10,000 queries
at most 1.1x `distances_batch`; a Ray sweep of 64 runs of at least 1 s each
on 2 CPUs within 1.5x of the command line's sweep, `ray.init` and worker
start excluded).

    python python/benchmarks/bench.py [--map examples/data/map.poly] [--queries 10000]
        [--rounds 21] [--alternations 9] [--skip-ray] [--runs 64] [--run-time T] [--instructions]

It builds the Rust sides with cargo (release). Timings are wall times:
for the queries, the median over `--alternations` turns of each side of
the median of its `--rounds` rounds, one sweep each for the
sweeps (each run of a sweep is itself a median-free single game). Beside
the Rust process, the queries' line gives the same batch timed inside the
Python process without the binding (`Domain._batch_seconds`): the ratio to
it is the binding's own cost, apart from any difference of the processes.

With `--instructions` (needs valgrind) the queries are also counted in
instructions, which do not move with the machine's load: each side runs
under callgrind on one thread (RAYON_NUM_THREADS=1) with one and with
eleven timed batches after its warm-up, and a batch costs a tenth of the
difference, so start-up (Python and numpy's import, parsing the CSV)
cancels.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import trackability as tr

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cargo(*args: str) -> str:
    out = subprocess.run(
        ["cargo", *args], cwd=ROOT, check=True, capture_output=True, text=True
    )
    return out.stdout


def seeded_queries(map_path: pathlib.Path, n: int):
    """The domain and n seeded queries across its bounding box (the same
    for every measurement of a map)."""
    d = tr.Domain.from_file(map_path)
    (x0, y0), (x1, y1) = d.bounds
    rng = np.random.default_rng(0)
    return d, rng.uniform([x0, y0, x0, y0], [x1, y1, x1, y1], (n, 4))


def write_queries_csv(q, csv: pathlib.Path) -> None:
    """The queries as the Rust side reads them (shortest round-trip reprs)."""
    with open(csv, "w") as f:
        f.write("sx,sy,tx,ty\n")
        for r in q:
            f.write(",".join(repr(float(v)) for v in r) + "\n")


def bench_distances(map_path: pathlib.Path, n: int, rounds: int, alternations: int) -> dict:
    d, q = seeded_queries(map_path, n)
    d.distances(q)  # warm-up: the engine is built on first use
    py_times, rust_times, py_min, rust_min, py_all, inproc = [], [], [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        csv = pathlib.Path(tmp) / "q.csv"
        write_queries_csv(q, csv)
        # The two sides alternate, `alternations` times each, so that a
        # change of the machine's load or clock falls on both.
        for _ in range(alternations):
            rust = json.loads(
                cargo("run", "-q", "--release", "--example", "batch_side", "--",
                      str(map_path), str(csv), str(rounds))
            )
            rust_times.append(rust["median_s"])
            rust_min.append(rust["min_s"])
            times = []
            for _ in range(rounds):
                t0 = time.perf_counter()
                d.distances(q)
                times.append(time.perf_counter() - t0)
                # The same batch timed inside this process without the
                # binding, round by round beside it: what the binding itself
                # adds, apart from any difference of the processes.
                inproc.extend(d._batch_seconds(q, 1))
            py_all.extend(times)
            py_times.append(statistics.median(times))
            py_min.append(min(times))
    py, rs = statistics.median(py_times), statistics.median(rust_times)
    # The fastest round of each side: the machine's noise only adds time.
    pm, rm = min(py_min), min(rust_min)
    ip = statistics.median(inproc)
    return {"map": str(map_path), "queries": n, "python_s": py, "rust_s": rs,
            "ratio": py / rs, "python_min_s": pm, "rust_min_s": rm, "min_ratio": pm / rm,
            "in_process_batch_s": ip, "in_process_ratio": statistics.median(py_all) / ip,
            "in_process_min_ratio": pm / min(inproc), "target": 1.1}


# The Python side of the instruction count: the domain, the same seeded
# queries as `seeded_queries` (repeated here: it runs as its own process),
# a warm-up batch, then `rounds` batches.
PYTHON_SIDE = """
import sys, numpy as np, trackability as tr
d = tr.Domain.from_file(sys.argv[1])
(x0, y0), (x1, y1) = d.bounds
rng = np.random.default_rng(0)
q = rng.uniform([x0, y0, x0, y0], [x1, y1, x1, y1], (int(sys.argv[2]), 4))
for _ in range(1 + int(sys.argv[3])):
    d.distances(q)
"""


def callgrind(command: list) -> int:
    """The instructions callgrind counts for one run of `command`."""
    out = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", *command],
        check=True, capture_output=True, text=True,
        env={**os.environ, "RAYON_NUM_THREADS": "1"},
    )
    # "==123== Collected : 123456789"
    return next(int(l.split("Collected :")[1]) for l in out.stderr.splitlines()
                if "Collected :" in l)


def count_distances(map_path: pathlib.Path, n: int) -> dict:
    _, q = seeded_queries(map_path, n)
    cargo("build", "-q", "--release", "--example", "batch_side")
    rust_bin = str(ROOT / "target" / "release" / "examples" / "batch_side")
    with tempfile.TemporaryDirectory() as tmp:
        csv = pathlib.Path(tmp) / "q.csv"
        write_queries_csv(q, csv)
        # batch_side's rounds are timed after its own warm-up batch.
        rust = [callgrind([rust_bin, str(map_path), str(csv), str(k)]) for k in (1, 11)]
        py = [callgrind([sys.executable, "-c", PYTHON_SIDE, str(map_path), str(n), str(k)])
              for k in (1, 11)]
    per_rust, per_py = (rust[1] - rust[0]) / 10, (py[1] - py[0]) / 10
    return {"map": str(map_path), "queries": n, "python_instructions": per_py,
            "rust_instructions": per_rust, "ratio": per_py / per_rust, "target": 1.1}


def bench_sweep(runs: int, run_time: float) -> dict:
    import ray

    seeds = list(range(runs))
    grid = {"tracker": ["predictive"], "target": ["random-walk"], "seed": seeds, "time": run_time}
    cli = ROOT / "target" / "release" / "trackability"
    cargo("build", "-q", "--release", "-p", "trackability-cli")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run(
            [str(cli), "sweep", "--tracker", "predictive", "--target", "random-walk",
             "--seed", ",".join(map(str, seeds)), "--time", repr(run_time),
             "--out", str(pathlib.Path(tmp, "cli"))],
            check=True, capture_output=True,
        )
        cli_s = time.perf_counter() - t0
        one = json.loads(pathlib.Path(tmp, "cli", "summary.json").read_text())
        os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
        ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False,
                 runtime_env=tr.sweep.RAY_RUNTIME_ENV)
        try:
            # Worker start excluded: both workers up, the package imported.
            @ray.remote
            def warm() -> str:
                import trackability

                return trackability.version()

            ray.get([warm.remote() for _ in range(4)])
            t0 = time.perf_counter()
            s = tr.sweep.run(grid, pathlib.Path(tmp, "ray.csv"), backend="ray")
            ray_s = time.perf_counter() - t0
        finally:
            ray.shutdown()
        t0 = time.perf_counter()
        tr.sweep.run(grid, pathlib.Path(tmp, "local.csv"), workers=2)
        local_s = time.perf_counter() - t0
    assert s["failed"] == 0 and one["failed"] == 0
    per_run = cli_s * 2 / runs
    return {"runs": runs, "run_time": run_time, "seconds_per_run_on_one_core": per_run,
            "cli_s": cli_s, "ray_s": ray_s, "local_s": local_s,
            "ray_ratio": ray_s / cli_s, "local_ratio": local_s / cli_s, "target": 1.5}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--map", action="append",
                   help="a domain file (repeatable; default examples/data/map.poly and, with "
                        "TRACKABILITY_DATA set, its poly/900.poly)")
    p.add_argument("--queries", type=int, default=10_000)
    p.add_argument("--rounds", type=int, default=21, help="timed batches per alternation")
    p.add_argument("--alternations", type=int, default=9,
                   help="how many times the Rust process and the Python side take turns")
    p.add_argument("--skip-ray", action="store_true")
    p.add_argument("--runs", type=int, default=64)
    p.add_argument("--run-time", type=float, default=None,
                   help="each run's horizon (default: about 1 s of work per run)")
    p.add_argument("--instructions", action="store_true",
                   help="also count the queries' instructions under callgrind (needs valgrind)")
    a = p.parse_args()
    maps = a.map or [str(ROOT / "examples" / "data" / "map.poly")]
    data = os.environ.get("TRACKABILITY_DATA")
    if not a.map and data:
        maps.append(str(pathlib.Path(data) / "poly" / "900.poly"))
    results = []
    for m in maps:
        d = bench_distances(pathlib.Path(m), a.queries, a.rounds, a.alternations)
        results.append(d)
        print(f"distances, {d['queries']} queries on {d['map']}: Python {d['python_s'] * 1e3:.2f} ms, "
              f"Rust distances_batch {d['rust_s'] * 1e3:.2f} ms (medians): ratio {d['ratio']:.3f}; "
              f"fastest rounds {d['python_min_s'] * 1e3:.2f} / {d['rust_min_s'] * 1e3:.2f} ms: "
              f"ratio {d['min_ratio']:.3f} (target <= 1.1); the batch alone in this process "
              f"{d['in_process_batch_s'] * 1e3:.2f} ms: ratio {d['in_process_ratio']:.3f}, "
              f"fastest rounds {d['in_process_min_ratio']:.3f}")
    counted = []
    for m in maps if a.instructions else []:
        c = count_distances(pathlib.Path(m), a.queries)
        counted.append(c)
        print(f"distances, {c['queries']} queries on {c['map']}, instructions per batch on one "
              f"thread: Python {c['python_instructions']:.4g}, Rust distances_batch "
              f"{c['rust_instructions']:.4g}: ratio {c['ratio']:.3f} (target <= 1.1)")
    if not a.skip_ray:
        s = bench_sweep(a.runs, a.run_time or 100_000.0)
        print(f"sweep, {s['runs']} runs of {s['seconds_per_run_on_one_core']:.2f} s: command line "
              f"{s['cli_s']:.1f} s, Ray {s['ray_s']:.1f} s (ratio {s['ray_ratio']:.3f}, target <= 1.5), "
              f"local threads {s['local_s']:.1f} s (ratio {s['local_ratio']:.3f})")
    json.dump({"distances": results, **({"instructions": counted} if counted else {}),
               **({} if a.skip_ray else {"sweep": s})}, sys.stdout)
    print()


if __name__ == "__main__":
    main()
