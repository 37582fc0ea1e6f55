"""A grasp region cut by the grid's edge is flagged, and its area and gain claims not run."""

from __future__ import annotations

import itertools

import pandas as pd
import pytest

from suctionbench.harness.scoring.claims import load_published
from suctionbench.harness.scoring.metrics import experiment_metrics
from suctionbench.harness.scoring.rows import score_claim
from suctionbench.harness.scoring.truncation import truncated_slices

STEP = 0.02


def _table(region, condition, xs=range(0, 5), ys=range(0, 4)):
    rows = []
    for i, j in itertools.product(xs, ys):
        x, y = round(i * STEP, 9), round(j * STEP, 9)
        ok = bool(region(x, y))
        rows.append(
            {
                "engine": "mujoco",
                "condition": condition,
                "x_m": x,
                "y_m": y,
                "success": ok,
                "outcome": "power_grasp" if ok else "pushed_away",
            }
        )
    return pd.DataFrame(rows)


def test_a_region_touching_the_grid_edge_is_flagged_and_not_scored():
    inside = _table(lambda x, y: x <= 0.04 and y <= 0.02, "drag")
    wide = _table(lambda x, y: y <= 0.02, "drag_suction")  # reaches x = 0.08, the last column
    df = pd.concat([inside, wide, _table(lambda x, y: x <= 0.02 and y <= 0.02, "no_hydro")])
    params = {"grid_step_m": STEP, "mirror_x": True}
    m = experiment_metrics("pvc_tube_grid", df, params)["mujoco"]
    assert m["region_truncated"] == 1.0
    assert m["region_truncated{condition=drag_suction}"] == 1.0
    assert "area_drag_suction_m2" not in m and "suction_gain_pct" not in m
    assert m["area_drag_m2"] == pytest.approx(5 * 2 * STEP**2)  # x = 0 once, 2 and 4 cm twice
    assert "drag_gain_pct" in m
    claims = {c.id: c for c in load_published().claims}
    row = score_claim(claims["pvc_tube_grid.suction_gain_pct"], "mujoco", m)
    assert row.verdict == "not_run"
    assert "region truncated by the grid's edge (condition drag_suction)" in row.note
    order = score_claim(claims["pvc_tube_grid.area_drag_suction_ge_drag"], "mujoco", m)
    assert order.verdict == "not_run" and "truncated" in order.note


def test_the_palm_and_the_centre_line_are_not_edges_but_y_max_and_negative_x_are():
    at_palm = _table(lambda x, y: y == 0.0 and x <= 0.04, "drag")
    assert not truncated_slices(at_palm)[0]["truncated"]
    high = _table(lambda x, y: x == 0.0, "drag")
    assert truncated_slices(high)[0]["edge"] == "y = 0.06 m"
    full = _table(lambda x, y: x <= 0.0, "drag", xs=range(-4, 5))
    assert truncated_slices(full)[0]["edge"] == "x = -0.08 m, y = 0.06 m"
