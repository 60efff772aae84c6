#!/usr/bin/env python3
# %% [markdown]
# # Convergence of the rationalize loop
#
# A notebook-style script (cells marked `# %%`, as Jupyter, VS Code and Spyder read them): run the
# loop on a built-in shape, watch its progress live, and plot the largest joint deviation and the
# number of panel types per iteration against ε. The plot needs matplotlib (Debian
# `python3-matplotlib`); without it the same figures are printed as a table.
#
#     python3 examples/python/convergence.py [MESH.obj] [PLOT.png]

# %%
import pathlib
import sys

import numpy as np

import tessella

source = sys.argv[1] if len(sys.argv) > 1 else None
plot_path = sys.argv[2] if len(sys.argv) > 2 else "convergence.png"
mesh = tessella.read_mesh(source) if source else tessella.example("membrane")
print(mesh)

# %% The run. KeyboardInterrupt (the notebook's stop button, Ctrl-C) ends it with the best iterate.
live = []


def watch(stats):
    live.append(stats.max_joint_dev)
    if stats.iteration % 20 == 1:
        print(f"iteration {stats.iteration:4d}  types {stats.types:3d}  max joint dev {stats.max_joint_dev * 1e3:7.2f} mm"
              + ("  (merging)" if stats.merging else ""))


result = tessella.rationalize(mesh, tolerance="3mm", on_iteration=watch)
print(result)

# %% The history as arrays.
iteration = np.array([s.iteration for s in result.history])
max_dev_mm = np.array([s.max_joint_dev for s in result.history]) * 1e3
types = np.array([s.types for s in result.history])
epsilon_mm = result.tolerance_absolute * 1e3
assert np.allclose(max_dev_mm, np.array(live) * 1e3)

# %% The plot (or a table without matplotlib).
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None

if plt is None:
    print("matplotlib is not installed (Debian: python3-matplotlib); the convergence as a table:")
    print(f"{'iteration':>9} {'types':>5} {'max joint dev (mm)':>19}")
    for i in range(0, len(iteration), max(1, len(iteration) // 20)):
        print(f"{iteration[i]:9d} {types[i]:5d} {max_dev_mm[i]:19.3f}")
    print(f"ε = {epsilon_mm:.3f} mm; returned iteration {result.result_iteration}")
else:
    figure, deviation = plt.subplots(figsize=(8, 4.5))
    deviation.semilogy(iteration, max_dev_mm, label="max joint deviation")
    deviation.axhline(epsilon_mm, color="k", linestyle="--", label=f"ε = {epsilon_mm:g} mm")
    deviation.axvline(result.result_iteration, color="g", linestyle=":", label="returned iterate")
    deviation.set_xlabel("iteration")
    deviation.set_ylabel("mm")
    count = deviation.twinx()
    count.step(iteration, types, where="post", color="tab:orange", label="panel types")
    count.set_ylabel("panel types")
    figure.legend(loc="upper right")
    figure.tight_layout()
    figure.savefig(plot_path, dpi=120)
    print(f"wrote {pathlib.Path(plot_path).resolve()}")
