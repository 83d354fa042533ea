"""Quick start, notebook style: load a map, ask for paths one by one and in
a batch, and look at where points lie. Run it from the repository's root:

    python python/examples/quickstart.py
"""

import pathlib

import numpy as np

import trackability as tr

root = pathlib.Path(__file__).resolve().parents[2]

# A building layer as GIS tools export it would come through tr.from_geojson
# or tr.from_shapely; here a shipped .poly map.
domain = tr.Domain.from_file(root / "examples" / "data" / "map.poly")
print(domain)

# One path: its length and waypoints (an (n, 2) numpy array).
path = domain.shortest_path((1, 1), (29, 19))
print(f"length {path.length:.6f} through {len(path)} waypoints")

# Many queries at once: the Rust side answers them in parallel.
rng = np.random.default_rng(0)
(x0, y0), (x1, y1) = domain.bounds
queries = np.column_stack(
    [rng.uniform(x0, x1, 1000), rng.uniform(y0, y1, 1000), rng.uniform(x0, x1, 1000), rng.uniform(y0, y1, 1000)]
)
lengths, statuses = domain.distances(queries)
ok = statuses == "ok"
print(f"{ok.sum()} of {len(statuses)} random queries have a path; mean length {lengths[ok].mean():.3f}")

# A robot of radius 0.5 sees a smaller free space.
robot = domain.inflate(0.5)
print("free for a point:", domain.locate(queries[:5, :2]))
print("free for the robot:", robot.locate(queries[:5, :2]))
