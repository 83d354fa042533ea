# %% [markdown]
# # Gadgets and games among obstacles
#
# A notebook in the percent format: Jupyter (with jupytext), VS Code and
# PyCharm open it cell by cell; `python python/examples/gadgets_and_games.py`
# runs it whole. It builds the U-trap chain of the Euclidean-error lower
# bound, reads its certificate, plays two trackers against its target with
# every rule checked, and draws D(t) against the chain's guaranteed growth
# (matplotlib, when it is installed). Pictures go to `$TRACKABILITY_OUT`
# (default `out/python-example`).

# %%
import os
import pathlib

import numpy as np

import trackability as tr

out = pathlib.Path(os.environ.get("TRACKABILITY_OUT", "out/python-example"))
out.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## The environment, built and certified
#
# `UTrap(lambda_, traps=k)` builds k traps for sensors of precision lambda;
# the builder measures what it promises (the report offset, the trap
# margin, the growth rate it guarantees) and fails with `GadgetError` when a
# property does not hold.

# %%
chain = tr.UTrap(4.0, traps=3).build()
print(chain, "- the tracker starts at", chain.tracker_start)
measured = chain.certificate["measured"]
print(f"guaranteed growth rate {measured['guaranteed_rate']}, trap margin {measured['trap_margin']:.2e}")
print("named points:", ", ".join(list(chain.points)[:6]), "...")
first = chain.paths["g0.a"]
print(f"the first trap's path a: length {first.length:.4f}, {len(first)} waypoints")

# %% [markdown]
# ## Two trackers against the U-trap target
#
# Both play the relative (Euclidean-error) sensor the chain is built for;
# `summary` has the keys of the command line's summary.json.

# %%
games = {
    name: tr.play(name, "u-trap", "relative", fixture=chain, dt=0.005)
    for name in ["greedy", "modified-greedy"]
}
for name, g in games.items():
    s = g["summary"]
    print(f"{name:>16}: D {s['d0']:.3f} -> {s['d_end']:.3f} over t = {s['t_end']:.2f} "
          f"(rate {s['rate']:.3f}), {s['steps_checked']} steps checked")
    assert s["rate"] >= measured["guaranteed_rate"] - 1e-3, "the chain's guarantee holds"

# %% [markdown]
# ## D(t) against the guarantee

# %%
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
    print("matplotlib is not installed: no picture (pip install matplotlib)")

if plt is not None:
    # Okabe-Ito colours: told apart with any colour vision.
    colours = {"greedy": "#0072B2", "modified-greedy": "#D55E00"}
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, g in games.items():
        ax.plot(g["t"], g["d"], color=colours[name], label=f"{name} (measured)")
        ends = g["summary"]["phase_ends"]
        ax.plot([e["t"] for e in ends], [e["d"] for e in ends], "o", color=colours[name],
                label=f"{name}: phase ends")
    t = np.linspace(0.0, max(g["t"][-1] for g in games.values()), 50)
    d0 = games["greedy"]["summary"]["d0"]
    ax.plot(t, d0 + measured["guaranteed_rate"] * t, color="#000000", linestyle="--",
            label="D0 + t/2: the guarantee at every phase end")
    ax.set_xlabel("time t")
    ax.set_ylabel("geodesic distance D(t)")
    ax.set_title("U-trap chain, lambda 4: at each phase end D >= D0 + t/2")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(out / "u-trap-distance.png", dpi=120)
    print("wrote", out / "u-trap-distance.png")

# %% [markdown]
# ## A small sweep over the catalog's fixtures
#
# The same grid the command line's `trackability sweep --fixture ...` runs;
# a rerun resumes (finished rows are kept).

# %%
summary = tr.sweep.run(
    {"fixture": ["u-trap-lambda2", "u-trap-lambda8"], "tracker": ["greedy", "modified-greedy"],
     "target": ["u-trap"], "dt": 0.01},
    out / "sweep.csv",
)
print(summary)
