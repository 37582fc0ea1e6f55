"""Metrics on hand-made trial tables with known answers (no engine runs)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pandas as pd
import pytest

from suctionbench.harness.physics import (
    friction_coefficient,
    pinch_max_pullout,
    pinch_squeeze_limit,
)
from suctionbench.harness.scoring.metrics import (
    disagreement,
    edge_distance_cells,
    engine_spread,
    experiment_metrics,
    gain_pct,
    metric_key,
    ray_reach_m,
    reduce_series,
    region_area_m2,
    region_iou,
    suction_gain_pct,
)

STEP = 0.01  # 1 cm grid (Sec. IV-B)


def grid(
    region,
    n=6,
    step=STEP,
    engine="mujoco",
    condition="drag",
    mass=0.1,
    tilt=0.0,
    scale=1.0,
    two_finger=(),
):
    """An acquisition table on an n x n grid from x, y = 0; `region(x, y)` says success."""
    rows = []
    for i, j in itertools.product(range(n), range(n)):
        x, y = round(i * step, 9), round(j * step, 9)
        ok = bool(region(x, y))
        outcome = "power_grasp" if ok else "pushed_away"
        if (x, y) in two_finger:
            outcome, ok = "two_finger_grasp", True
        rows.append(
            {
                "engine": engine,
                "condition": condition,
                "x_m": x,
                "y_m": y,
                "object_mass_kg": mass,
                "tilt_deg": tilt,
                "pump_scale": scale,
                "success": ok,
                "outcome": outcome,
                "peak_drag_n": 0.01,
                "closing_time_s": 0.6 if ok else 0.95,
                "engine_version": f"{engine} 1.0",
                "solver_settings_json": "{}",
                "trial_key": f"{engine}-{condition}-{mass}-{tilt}-{scale}-{i}-{j}",
                "trial_order": len(rows),
            }
        )
    return pd.DataFrame(rows)


def block(nx, ny, step=STEP):
    """Success on the first nx columns and ny rows (x, y from 0)."""
    return lambda x, y: x < (nx - 0.5) * step and y < (ny - 0.5) * step


def first_cells(k, n=6, step=STEP):
    """Success on the first k cells in (x, y) order: a region of exactly k cells."""
    cells = set(list(itertools.product([round(i * step, 9) for i in range(n)], repeat=2))[:k])
    return lambda x, y: (x, y) in cells


# ----------------------------------------------------------------------------- areas and gains


def test_area_of_a_3x3_block_on_a_1cm_grid_mirrored():
    df = grid(block(3, 3))
    # x = 0 counts once, x = 1, 2 cm twice: (1 + 2 + 2) columns x 3 rows = 15 cells of 1 cm^2.
    assert region_area_m2(df, STEP, mirror_x=True) == pytest.approx(15e-4)
    assert region_area_m2(df, STEP, mirror_x=False) == pytest.approx(9e-4)
    assert region_area_m2(df, (STEP, 2 * STEP), mirror_x=False) == pytest.approx(18e-4)


def test_area_takes_the_majority_of_repeated_trials():
    df = pd.concat([grid(block(3, 3)), grid(block(3, 3)), grid(block(2, 3))])
    # The third column succeeded in 2 of 3 trials: still in the region.
    assert region_area_m2(df, STEP, mirror_x=False) == pytest.approx(9e-4)


def test_mirrored_table_with_negative_x_is_an_error():
    df = grid(block(3, 3))
    df["x_m"] -= 0.02
    with pytest.raises(ValueError, match="x < 0"):
        region_area_m2(df, STEP, mirror_x=True)


def test_gain_pct_edge_cases():
    assert gain_pct(2.0, 1.0) == pytest.approx(100.0)
    assert gain_pct(0.0, 0.0) == 0.0
    assert gain_pct(1.0, 0.0) == math.inf


def test_pvc_metrics_known_gains_and_rays():
    df = pd.concat(
        [
            grid(block(2, 3), condition="no_hydro"),  # (1 + 2) x 3 = 9 cells mirrored
            grid(block(3, 3), condition="drag"),  # 15 cells
            grid(block(3, 4), condition="drag_suction"),  # (1 + 2 + 2) x 4 = 20 cells
        ]
    )
    assert suction_gain_pct(df, STEP, True) == pytest.approx(100.0 * (20 - 15) / 15)
    m = experiment_metrics("pvc_tube_grid", df, {"grid_step_m": STEP, "mirror_x": True})["mujoco"]
    assert m["area_none_m2"] == pytest.approx(9e-4)
    assert m["area_drag_m2"] == pytest.approx(15e-4)
    assert m["area_drag_suction_m2"] == pytest.approx(20e-4)
    assert m["suction_gain_pct"] == pytest.approx(100.0 / 3.0)
    assert m["drag_gain_pct"] == pytest.approx(100.0 * 6 / 9)
    # 12 deg ray: (2 cm, 0) is 4.2 mm off the ray (on it), (2 cm, 1 cm) 5.6 mm (off it).
    assert m["ray_reach_drag_12deg_m"] == pytest.approx(0.02 * math.cos(math.radians(12)))
    # 30 deg ray: (2 cm, 1 cm) is on it in both; the extra row y = 3 cm lies off it.
    reach_30 = 0.02 * math.cos(math.radians(30)) + 0.01 * math.sin(math.radians(30))
    assert m["ray_reach_drag_30deg_m"] == pytest.approx(reach_30)
    assert m["ray_reach_drag_suction_30deg_m"] == pytest.approx(reach_30)
    assert m["closing_time_s"] == 0.95  # the hand closed empty where the tube was pushed away
    assert "max_fingertip_speed_ms" not in m  # no such column: not computed, not invented


def test_grid_step_coarser_than_the_table_is_rejected():
    df = pd.concat([grid(block(3, 3), condition=c) for c in ("drag", "drag_suction")])
    with pytest.raises(ValueError, match="grid step"):
        experiment_metrics("pvc_tube_grid", df, {"grid_step_m": 0.02, "mirror_x": True})
    with pytest.raises(KeyError):
        experiment_metrics("pvc_tube_grid", df, {"mirror_x": True})


def test_ray_reach_known_cells():
    cells = {(0.0, 0.0), (0.02, 0.0), (0.03, 0.0), (0.05, 0.01)}
    df = grid(lambda x, y: (x, y) in cells)
    c, s = math.cos(math.radians(12)), math.sin(math.radians(12))
    # (3 cm, 0) is 6.2 mm off the 12 deg ray (> half a cell); (5 cm, 1 cm) is 0.6 mm off it.
    assert ray_reach_m(df, 12.0, STEP) == pytest.approx(0.05 * c + 0.01 * s)
    diagonal = grid(lambda x, y: (x, y) in {(0.0, 0.0), (0.01, 0.01), (0.02, 0.02), (0.05, 0.0)})
    assert ray_reach_m(diagonal, 45.0, STEP) == pytest.approx(0.02 * math.sqrt(2))
    assert ray_reach_m(grid(lambda x, y: False), 30.0, STEP) == 0.0


def test_iou_of_two_known_regions():
    a = grid(block(3, 3))
    b = grid(lambda x, y: 0.005 < x < 0.035 and y < 0.025)  # the block shifted by one column
    assert region_iou(a, b) == pytest.approx(6 / 12)
    # Mirrored: shared columns x = 1, 2 cm weigh 2: 12 / (3 + 3 * 2 * 3) = 12 / 21.
    assert region_iou(a, b, mirror_x=True) == pytest.approx(12 / 21)
    assert region_iou(a, a) == 1.0
    assert region_iou(set(), set()) == 1.0
    assert region_iou({(0.0, 0.0)}, {(0.01, 0.0)}) == 0.0


def test_disagreement_iou_and_spread():
    df = pd.concat(
        [
            grid(block(3, 3), engine="mujoco", condition="drag"),
            grid(block(3, 4), engine="mujoco", condition="drag_suction"),
            grid(lambda x, y: 0.005 < x < 0.035 and y < 0.025, engine="dart", condition="drag"),
            grid(block(3, 4), engine="dart", condition="drag_suction"),
        ]
    )
    d = disagreement("pvc_tube_grid", df, {"grid_step_m": STEP, "mirror_x": False})
    by_label = {e["label"]: e for e in d["iou"]}
    assert by_label["drag"]["pairs"]["dart|mujoco"] == pytest.approx(0.5)
    assert by_label["drag"]["all"] == pytest.approx(0.5)
    assert by_label["drag_suction"]["pairs"]["dart|mujoco"] == 1.0
    assert d["spread"]["area_drag_m2"]["spread"] == pytest.approx(0.0)
    assert d["spread"]["area_drag_suction_m2"]["cv"] == pytest.approx(0.0)


def test_engine_spread_known_values():
    s = engine_spread({"mujoco": 1.0, "pybullet": 3.0, "dart": None, "x": math.nan})
    assert s["n"] == 2
    assert s["spread"] == pytest.approx(2.0)
    assert s["mean"] == pytest.approx(2.0)
    assert s["cv"] == pytest.approx(0.5)
    assert math.isnan(engine_spread({})["spread"])
    assert math.isnan(engine_spread({"a": 0.0, "b": 0.0})["cv"])


def test_reduce_series_follows_the_claims_convention():
    series = [(2.0, 5.0), (1.0, 7.0), (3.0, 4.0)]  # sorted: 7, 5, 4
    assert reduce_series(series, "non_increasing") == pytest.approx(-1.0)  # largest step
    assert reduce_series(series, "decreasing") == pytest.approx(-1.0)
    assert reduce_series(series, "increasing") == pytest.approx(-2.0)  # smallest step
    assert reduce_series([(1.0, 1.0)], "increasing") is None
    assert math.isnan(reduce_series([(1.0, 1.0), (2.0, math.inf)], "increasing"))


# ----------------------------------------------------------------------------- mass and pump


MASSES = (0.05, 0.1, 1.0, 2.0, 5.0, 10.0)


def test_mass_sweep_known_gains():
    drag = {0.05: 20, 0.1: 20, 1.0: 10, 2.0: 8, 5.0: 5, 10.0: 4}
    suction = {0.05: 30, 0.1: 30, 1.0: 15, 2.0: 9, 5.0: 5, 10.0: 4}
    # regions inside a 7 x 7 corner of an 8 x 8 grid: none touches the grid's outer edge
    df = pd.concat(
        [grid(first_cells(drag[m], n=7), n=8, condition="drag", mass=m) for m in MASSES]
        + [
            grid(first_cells(suction[m], n=7), n=8, condition="drag_suction", mass=m)
            for m in MASSES
        ]
    )
    m = experiment_metrics("mass_sweep", df, {"grid_step_m": STEP, "mirror_x": False})["mujoco"]
    assert [g for _, g in m["suction_gain_pct_vs_mass"]] == pytest.approx([50, 50, 50, 12.5, 0, 0])
    assert m["area_no_suction_m2_vs_mass"][0] == pytest.approx((0.05, 20e-4))
    assert m["suction_gain_pct_at_10kg"] == 0.0
    assert m["suction_gain_pct_at_1kg"] == pytest.approx(50.0)
    assert m["max_suction_gain_pct_above_2kg"] == 0.0
    assert m["min_suction_gain_pct_below_1kg"] == pytest.approx(50.0)
    assert m["area_ratio_50g_to_100g"] == pytest.approx(1.0)
    assert m["suction_gain_pct_diff_50g_to_100g"] == pytest.approx(0.0)
    assert m["mass_gain_below_threshold_kg"] == 5.0  # 12.5 % at 2 kg, then 0 %
    assert reduce_series(m["area_suction_m2_vs_mass"], "non_increasing") == pytest.approx(0.0)
    # what the sampling resolves: one mirrorless 1 cm cell; the gain one cell makes at 10 kg
    assert m["resolution"]["area_no_suction_m2_vs_mass"] == pytest.approx(STEP * STEP)
    a10 = dict(m["area_no_suction_m2_vs_mass"])[10.0]
    assert m["resolution"]["suction_gain_pct_at_10kg"] == pytest.approx(100 * STEP * STEP / a10)


def test_pump_sweep_known_sensitivities():
    n_drag = {0.1: 20, 1.0: 10, 10.0: 5}
    rate = {0.1: 10.0, 1.0: 40.0, 10.0: 0.0}  # gain % per unit pump scale
    # regions inside a 7 x 7 corner of an 8 x 8 grid: none touches the grid's outer edge
    parts = [grid(first_cells(n_drag[m], n=7), n=8, condition="drag", mass=m) for m in n_drag]
    for m, s in itertools.product(n_drag, (1.0, 2.0, 5.0)):
        cells = round(n_drag[m] * (1 + rate[m] * s / 100))
        parts.append(
            grid(first_cells(cells, n=7), n=8, condition="drag_suction", mass=m, scale=s)
        )
    df = pd.concat(parts)
    m = experiment_metrics("pump_sweep", df, {"grid_step_m": STEP, "mirror_x": False})["mujoco"]
    at_2x = m[metric_key("suction_gain_pct_vs_mass", {"pump_scale": 2.0})]
    assert [x for x, _ in at_2x] == [0.1, 1.0, 10.0]
    assert [g for _, g in at_2x] == pytest.approx([20.0, 80.0, 0.0])
    averaged = m["suction_gain_pct_vs_pump_scale"]
    assert [g for _, g in averaged] == pytest.approx([50 / 3, 100 / 3, 250 / 3])
    assert reduce_series(averaged, "increasing") == pytest.approx(50 / 3)
    assert m["most_sensitive_mass_kg"] == 1.0
    x, y = np.array([0.1, 1.0, 10.0]), np.array([10.0, 40.0, 0.0])
    fit = np.polyval(np.polyfit(x, y, 1), x)
    r2 = 1 - np.sum((y - fit) ** 2) / np.sum((y - y.mean()) ** 2)
    assert m["sensitivity_vs_mass_linear_r2"] == pytest.approx(r2)
    assert m["suction_gain_pct_at_10kg_max_scale"] == 0.0


# ----------------------------------------------------------------------------- tilt


def test_tilt_gains_two_finger_cells_and_edge_distance():
    tf = {(0.02, 0.02), (0.01, 0.01)}
    df = pd.concat(
        [
            grid(block(3, 3), n=5, condition="drag", tilt=0.0),
            grid(block(4, 4), n=5, condition="drag_suction", tilt=0.0),  # 16 / 9
            grid(block(3, 3), n=5, condition="drag", tilt=5.0, two_finger=tf),
            grid(block(3, 4), n=5, condition="drag_suction", tilt=5.0),  # 12 / 9
        ]
    )
    m = experiment_metrics("tilt_5deg", df, {"grid_step_m": STEP, "mirror_x": False})["mujoco"]
    assert m["suction_gain_pct_aligned"] == pytest.approx(100 * 7 / 9)
    assert m["suction_gain_pct_tilted"] == pytest.approx(100 * 3 / 9)
    assert m["two_finger_grasp_count_tilted"] == 2.0
    # (2, 2) cm is one cell from (3, 2) cm; (1, 1) cm two cells from (3, 1) cm and x = -1 cm.
    assert m["two_finger_grasp_mean_edge_distance_cells"] == pytest.approx(1.5)


def test_edge_distance_sees_through_the_mirror_line():
    df = grid(block(3, 3), n=5)
    # Unmirrored, x = -1 cm is outside (1 cell); mirrored, x = 0 is no edge: y = 3 cm is (2).
    assert edge_distance_cells(df, [(0.0, 0.01)], STEP, mirror_x=False) == [1.0]
    assert edge_distance_cells(df, [(0.0, 0.01)], STEP, mirror_x=True) == [2.0]


# ----------------------------------------------------------------------------- friction, pinch


def test_friction_metrics_per_condition():
    rows = []
    for engine, (medium, static, dynamic) in itertools.product(
        ("mujoco",), (("air", 0.51, 0.21), ("water", 0.34, 0.20), ("suction", 0.40, 0.23))
    ):
        for _ in range(2):
            rows.append(
                {
                    "engine": engine,
                    "material": "acrylic",
                    "medium": medium,
                    "breakaway_ratio": static,
                    "sliding_ratio": dynamic,
                    "outcome": "slid",
                }
            )
    m = experiment_metrics("friction_table", pd.DataFrame(rows), {})["mujoco"]
    assert m[metric_key("mu_static", {"material": "acrylic", "medium": "air"})] == 0.51
    inc = metric_key("suction_increase_pct", {"material": "acrylic", "state": "static"})
    assert m[inc] == pytest.approx(100 * (0.40 / 0.34 - 1))
    water = metric_key("water_change_pct", {"state": "dynamic", "material": "acrylic"})
    assert m[water] == pytest.approx(100 * (0.20 / 0.21 - 1))
    assert metric_key("mu_static", {"medium": "air", "material": "acrylic"}) == (
        "mu_static{material=acrylic,medium=air}"
    )


def pinch_rows(engine="mujoco", state="dynamic", offset_n=0.1):
    """Held below the limit angles, ejected `offset_n` above the eq. (7) limit beyond them."""
    mu = friction_coefficient("acrylic", "suction", state)
    rows = []
    for alpha in (8.0, 12.0, 16.0, 20.0, 30.0, 50.0):
        rows.append(
            {
                "engine": engine,
                "vertex_angle_deg": alpha,
                "condition": "no_suction",
                "friction_state": state,
                "max_squeeze_n": 5.5 if alpha <= 10 else 1.0,
                "outcome": "held" if alpha <= 10 else "ejected_initial",
            }
        )
        limit = float(pinch_squeeze_limit(math.radians(alpha), mu, 1.2))
        held = alpha <= 16
        rows.append(
            {
                "engine": engine,
                "vertex_angle_deg": alpha,
                "condition": "suction",
                "friction_state": state,
                "max_squeeze_n": 5.5 if held else min(limit + offset_n, 5.5),
                "outcome": "held" if held else "ejected",
            }
        )
    return rows


def test_triangle_pinch_limit_angles_and_rmse():
    df = pd.DataFrame(pinch_rows() + pinch_rows(state="static", offset_n=-1.0))
    m = experiment_metrics("triangle_pinch", df, {"max_force_n": 1.2})["mujoco"]
    assert m["limit_angle_no_suction_deg"] == 8.0
    assert m["limit_angle_suction_deg"] == 16.0
    assert m["limit_angle_increase_deg"] == 8.0
    assert m["initial_limit_angle_no_suction_deg"] == 8.0  # ejected_initial above 10 deg
    assert m["initial_limit_angle_suction_deg"] == 50.0  # only ejected during the ramp
    assert m["squeeze_limit_rmse_dynamic_n"] == pytest.approx(0.1)  # the dynamic-mu trials
    assert m["frac_limits_at_or_above_dynamic_prediction"] == 1.0
    assert m["max_pinch_force_n"] == 5.5
    static = experiment_metrics("triangle_pinch", df, {"measured_friction_state": "static"})
    assert static["mujoco"]["frac_limits_at_or_above_dynamic_prediction"] < 1.0


def test_pinch_map_critical_angle_from_the_grid():
    rows = []
    for alpha, mu in itertools.product(range(1, 90, 2), (0.2, 0.34, 1.0)):
        a = math.radians(alpha)
        rows.append(
            {
                "engine": "analytic",
                "vertex_angle_deg": float(alpha),
                "mu": mu,
                "pullout_no_suction_n": float(pinch_max_pullout(a, mu, 0.0, 5.5)),
                "pullout_suction_n": float(pinch_max_pullout(a, mu, 1.2, 5.5)),
                "outcome": "analytic",
            }
        )
    df = pd.DataFrame(rows)
    conditions = [
        ("critical_angle_deg", {"mu": 0.34, "state": "static"}),
        ("critical_angle_deg", {"mu": 0.5}),
        (
            "min_pullout_with_suction_outside_slippery_corner_n",
            {"corner_mu_below": 0.1, "corner_alpha_below_deg": 10.0},
        ),
    ]
    m = experiment_metrics("pinch_map", df, {}, conditions)["analytic"]
    key = metric_key("critical_angle_deg", {"mu": 0.34, "state": "static"})
    assert m[key] == pytest.approx(math.degrees(math.atan(0.34)), abs=0.05)
    assert metric_key("critical_angle_deg", {"mu": 0.5}) not in m  # 0.5 is not on the grid
    assert m["max_pullout_above_critical_no_suction_n"] == 0.0
    assert m["pullout_mu_spread_large_angle_n"] == pytest.approx(0.0, abs=1e-12)
    corner = metric_key(*conditions[2])
    assert m[corner] > 0.0
    default = experiment_metrics("pinch_map", df, {})["analytic"]
    assert default[metric_key("critical_angle_deg", {"mu": 1.0})] == pytest.approx(45.0, abs=0.05)


def test_suction_curve_model_and_engine_error():
    gaps = np.linspace(0.0, 0.01, 5)
    df = pd.DataFrame(
        {
            "engine": "mujoco",
            "gap_m": gaps,
            "model_force_n": np.linspace(1.2, 0.0, 5),
            "applied_force_n": np.linspace(1.2, 0.0, 5) + [0, 0, 0.012, 0, 0],
            "outcome": "ok",
        }
    )
    m = experiment_metrics("suction_force_curve", df, {})["mujoco"]
    assert m["blocked_force_n"] == pytest.approx(1.2)
    assert m["max_flow_lpm"] == pytest.approx(2.6)
    assert m["orifice_area_mm2"] == pytest.approx(21.0)
    assert m["transition_distance_m"] == pytest.approx(6.4958e-4, rel=1e-3)
    assert m["force_at_transition_n"] == pytest.approx(0.4)
    assert m["tangent_slope_rel_error"] < 1e-9
    assert m["engine_force_rel_error"] == pytest.approx(0.01)
    # With the harness's intended force recorded, the engine is held to that (vector) force.
    df["intended_force_n"] = df["applied_force_n"] + 0.0012
    df["rel_error"] = 0.0012 / df["intended_force_n"].where(df["intended_force_n"] > 0, 1.0)
    m = experiment_metrics("suction_force_curve", df, {})["mujoco"]
    assert m["engine_force_rel_error"] == pytest.approx(0.001)


def test_empty_or_unknown_tables_give_nothing():
    assert experiment_metrics("mass_sweep", pd.DataFrame(), {"grid_step_m": STEP}) == {}
    assert experiment_metrics("no_such_experiment", pd.DataFrame({"engine": ["a"]}), {}) == {}
    new = pd.concat([grid(block(3, 3), condition=c) for c in ("drag", "drag_suction")])
    m = experiment_metrics("my_sphere_grid", new, {"grid_step_m": STEP})["mujoco"]
    assert m["suction_gain_pct"] == 0.0


def test_engine_agreement_counts_grid_cells_only_not_the_ray_samples():
    from check_runs import PARAMS, two_engine_table

    from suctionbench.harness.scoring.metrics import disagreement

    table = two_engine_table(suction_rows=4)  # grid cells plus bisection samples on two rays
    out = disagreement("pvc_tube_grid", table, PARAMS)
    assert {entry["label"] for entry in out["iou"]} == {"no_hydro", "drag", "drag_suction"}
    assert all(entry["all"] == 1.0 for entry in out["iou"])  # both engines share every cell
