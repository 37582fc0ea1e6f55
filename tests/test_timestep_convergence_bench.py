"""`bench/timestep_convergence.py`'s split of the grid from the rays: grid outcome flips, and
each ray's reach moved in brackets of its bisection."""

from __future__ import annotations

import math

import pandas as pd
import pytest
from bench_scripts import load_bench

from suctionbench.harness.paths import REPO_DIR


@pytest.fixture
def bench(monkeypatch):
    monkeypatch.syspath_prepend(str(REPO_DIR / "bench"))  # the bench imports variant_runs
    return load_bench("timestep_convergence")


def _trials(grid_outcomes, ray_successes):
    """A table of one engine and condition: grid cells at x = 0, 1, ...; one 12° ray's samples
    (radius [m] -> success)."""
    rows = [
        {"engine": "mujoco", "condition": "drag", "x_m": float(i), "y_m": 0.0, "outcome": o,
         "success": o == "power_grasp", "ray_angle_deg": math.nan, "ray_radius_m": math.nan}
        for i, o in enumerate(grid_outcomes)
    ] + [
        {"engine": "mujoco", "condition": "drag", "x_m": math.nan, "y_m": math.nan,
         "outcome": "power_grasp" if ok else "missed", "success": ok, "ray_angle_deg": 12.0,
         "ray_radius_m": r}
        for r, ok in ray_successes.items()
    ]  # fmt: skip
    return pd.DataFrame(rows)


def test_grid_flips_count_only_the_grid_and_ray_moves_count_brackets(bench):
    ray = {0.08: True, 0.09: True, 0.095: True, 0.09625: False, 0.1: False}
    ray_half = {0.08: True, 0.09: True, 0.095: False, 0.1: False}
    a = _trials(["power_grasp", "missed", "pushed_away"], ray)
    b = _trials(["power_grasp", "pushed_away", "pushed_away"], ray_half)
    assert bench.grid_flips(a, b) == (3, 1)
    (moved,) = bench.ray_reach_moves(a, b)
    assert moved["condition"] == "drag" and moved["angle_deg"] == 12.0
    assert moved["reach_m"] == 0.095 and moved["reach_half_step_m"] == 0.09
    assert moved["bracket_m"] == pytest.approx(0.00125)
    assert moved["brackets_moved"] == pytest.approx(-4.0)
