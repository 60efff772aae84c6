"""No leak over 1,000 small calls: the resident set size (/proc/self/statm) grows by less than a
stated bound across 1,000 rounds of the calls a script makes in a loop."""
import gc

import numpy as np
import pytest

import tessella
from conftest import grid_roof, rss_bytes

ROUNDS = 1000
# Measured: 0 KiB of growth. Keeping just one of each round's 8-triangle results alive (what a
# leaked holder would do) measured 2.9 MiB over the rounds: above the bound, which leaves room for
# the allocator's caches settling.
BOUND_BYTES = 2 * 1024 * 1024


def one_round(V, F):
    mesh = tessella.Mesh(V, F)
    result = tessella.rationalize(mesh, tolerance="1mm", max_iterations=2, threads=1)
    corners = result.panel_corners  # a view that keeps the result alive until dropped
    result.to_dict()
    stats = [s.to_dict() for s in result.history]
    try:
        tessella.Mesh(V, np.where(F == 1, 99, F))  # the error path
    except ValueError:
        pass

    def interrupt(stats):
        raise KeyboardInterrupt

    tessella.rationalize(V, F, tolerance="0.01mm", max_iterations=5, threads=1, on_iteration=interrupt)
    return corners.sum() + len(stats)


def test_no_leak_over_1000_small_calls():
    V, F = grid_roof(n=2)  # 8 triangles
    for _ in range(50):  # warm-up: first-use allocations (TBB arena, NumPy caches)
        one_round(V, F)
    gc.collect()
    before = rss_bytes()
    for _ in range(ROUNDS):
        one_round(V, F)
    gc.collect()
    growth = rss_bytes() - before
    print(f"RSS growth over {ROUNDS} rounds: {growth / 1024:.0f} KiB (bound {BOUND_BYTES / 1024:.0f} KiB)")
    assert growth < BOUND_BYTES
