"""Metrics of the grasp-acquisition experiments, one engine at a time (Sec. IV).

pvc_tube_grid (Sec. IV-A, Figs. 6-7: areas, gains, rays, closing time, Reynolds number),
mass_sweep (Sec. IV-B, Figs. 8-9), pump_sweep (Sec. IV-C, Fig. 10, `pump_gain_table`) and
tilt_5deg (Sec. IV-D, Fig. 11); the grid metrics also measure any new grid experiment.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from suctionbench.harness.physics import CYLINDER_DRAG_COEFFICIENT, WATER_DENSITY_KGM3
from suctionbench.harness.scoring.metrics.common import (
    RESOLUTION_KEY,
    Metrics,
    Series,
    _acq_setup,
    _finite,
    _fmt,
    _peak,
    _put,
    _put_resolution,
    _unique_floats,
    cell_pair_area_m2,
    gain_resolution_pct,
    metric_key,
    slice_rows,
)
from suctionbench.harness.scoring.metrics.regions import (
    bisection_reach_m,
    bisection_step_m,
    edge_distance_cells,
    gain_pct,
    ray_reach_m,
    ray_rows,
    region_area_m2,
    region_table,
    two_finger_cells,
)

ACQUISITION_EXPERIMENTS = ("pvc_tube_grid", "mass_sweep", "pump_sweep", "tilt_5deg")
"""Experiments whose tables hold grasp-acquisition trials (Sec. IV)."""

WATER_VISCOSITY_PAS = 1.0e-3
"""Dynamic viscosity of water at about 20 °C [Pa s], for the Reynolds number (Sec. III-A)."""

_RAY_ANGLES_DEG = (12.0, 30.0)  # Sec. IV-A, Fig. 7
_CONDITION_NAMES = {"no_hydro": "none", "drag": "drag", "drag_suction": "drag_suction"}
_DEFAULT_GAIN_THRESHOLD_PCT = 10.0  # "no notable effect" (stuart2019.yaml, mass_sweep)


def _area(df: pd.DataFrame, steps, mirror: bool, **equal: Any) -> float | None:
    rows = slice_rows(df, **equal)
    return None if rows.empty else region_area_m2(rows, steps, mirror)


def _gain(with_: float | None, without: float | None) -> float | None:
    return None if with_ is None or without is None else gain_pct(with_, without)


def _at(series: Series, x: float) -> float | None:
    for sx, v in series:
        if math.isclose(sx, x, rel_tol=1e-9, abs_tol=1e-12):
            return v
    return None


def _closing_time_s(df: pd.DataFrame) -> float | None:
    """Median tendon closing time of the trials where the hand closed empty (Sec. IV-A).

    Those are the trials that ended without the object in the hand (``missed`` or
    ``pushed_away``): no object stopped the tendons, so `harness.trials.acquisition`'s closing time
    (every
    tendon at 95 % of its final excursion) is the empty hand's.
    """
    if "closing_time_s" not in df.columns:
        return None
    empty = _finite(df.loc[df["outcome"].isin(["missed", "pushed_away"]), "closing_time_s"])
    return float(np.median(empty)) if empty else None


def _empty_hand_peak_speed_ms(df: pd.DataFrame) -> float | None:
    """Peak fingertip speed of the trials where no finger touched the object (Sec. III-A).

    "The fingertips move at a maximum speed of approximately 0.4 m/s relative to the palm"
    describes the hand's actuation, so, like `_closing_time_s`, it is read where nothing
    stops the fingers (``missed``). The grid's own statistics, contacts included, are
    ``fingertip_speed_p95_ms`` and ``fingertip_speed_max_ms``.
    """
    if "peak_fingertip_speed_ms" not in df.columns:
        return _peak(df, "max_fingertip_speed_ms")
    return _peak(df[df["outcome"] == "missed"], "peak_fingertip_speed_ms")


def _object_diameter_m(df: pd.DataFrame, params: Mapping[str, Any]) -> float | None:
    if params.get("object_diameter_m") is not None:
        return float(params["object_diameter_m"])
    radius = _peak(df, "object_radius_m")
    return None if radius is None else 2.0 * radius


def _max_reynolds(df: pd.DataFrame, params: Mapping[str, Any]) -> float | None:
    """Peak object Reynolds number ρ v D / μ (Sec. III-A).

    The speed is the table's ``peak_object_speed_ms`` if it has one; otherwise it is the
    speed at which eq. (1) gives the table's peak drag for broadside, in-plane motion of a
    cylinder (A = D L), the motion of the planar acquisition trials.
    """
    rho = float(params.get("density_kgm3", WATER_DENSITY_KGM3))
    diameter = _object_diameter_m(df, params)
    if diameter is None:
        return None
    speed = _peak(df, "peak_object_speed_ms", "max_object_speed_ms")
    if speed is None:
        drag = _peak(df, "peak_drag_n")
        length = params.get("object_length_m")
        if length is None:
            length = _peak(df, "object_length_m")
        if drag is None or length is None:
            return None
        cd = float(params.get("drag_coefficient", CYLINDER_DRAG_COEFFICIENT))
        speed = math.sqrt(2.0 * drag / (rho * cd * diameter * float(length)))
    return rho * speed * diameter / WATER_VISCOSITY_PAS


def _merge(out: Metrics, more: Metrics) -> None:
    """Adds ``more`` to ``out``, resolutions included."""
    out.update({k: v for k, v in more.items() if k != RESOLUTION_KEY})
    for name, value in more.get(RESOLUTION_KEY, {}).items():
        _put_resolution(out, name, value)


def _ray_metrics(rays: pd.DataFrame, suffix: str = "") -> Metrics:
    """``ray_reach_<condition>_<angle>deg<suffix>_m`` of every ray the samples hold."""
    out: Metrics = {}
    if rays.empty:
        return out
    for condition, name in _CONDITION_NAMES.items():
        rows = slice_rows(rays, condition=condition)
        for angle in _unique_floats(rows, "ray_angle_deg"):
            metric = f"ray_reach_{name}_{angle:g}deg{suffix}_m"
            _put(out, metric, bisection_reach_m(rows, angle))
            _put_resolution(out, metric, bisection_step_m(rows, angle))
    return out


def _grid_metrics(df: pd.DataFrame, params: Mapping[str, Any], rays: bool) -> Metrics:
    """pvc_tube_grid (Sec. IV-A, Figs. 6-7) metrics of one engine; also any new grid.

    The ray reaches come from the table's ray samples (bisection, `sweep.rays`) when it has
    them, else from the region cells on each ray (drag and drag + suction).
    """
    samples = ray_rows(df)
    df = region_table(df, params)
    steps, mirror = _acq_setup(df, params)
    out: Metrics = {}
    areas = {c: _area(df, steps, mirror, condition=c) for c in ("no_hydro", "drag", "drag_suction")}
    _put(out, "area_none_m2", areas["no_hydro"])
    _put(out, "area_drag_m2", areas["drag"])
    _put(out, "area_drag_suction_m2", areas["drag_suction"])
    _put(out, "suction_gain_pct", _gain(areas["drag_suction"], areas["drag"]))
    _put(out, "drag_gain_pct", _gain(areas["drag"], areas["no_hydro"]))
    cell = cell_pair_area_m2(steps, mirror)
    for name, area in (("none", "no_hydro"), ("drag", "drag"), ("drag_suction", "drag_suction")):
        _put_resolution(out, f"area_{name}_m2", cell if areas[area] is not None else None)
    if areas["drag_suction"] is not None:
        _put_resolution(out, "suction_gain_pct", gain_resolution_pct(cell, areas["drag"]))
    if areas["drag"] is not None:
        _put_resolution(out, "drag_gain_pct", gain_resolution_pct(cell, areas["no_hydro"]))
    _put(out, "closing_time_s", _closing_time_s(df))
    _put(out, "max_fingertip_speed_ms", _empty_hand_peak_speed_ms(df))
    speeds = _finite(df["peak_fingertip_speed_ms"]) if "peak_fingertip_speed_ms" in df else []
    if speeds:  # over every trial of the grid: contacts included (reported, not claimed)
        _put(out, "fingertip_speed_p95_ms", float(np.percentile(speeds, 95)))
        _put(out, "fingertip_speed_max_ms", float(max(speeds)))
    _put(out, "max_object_reynolds", _max_reynolds(df, params))
    if rays and not samples.empty:
        _merge(out, _ray_metrics(samples))
    elif rays:
        for condition in ("drag", "drag_suction"):
            rows = slice_rows(df, condition=condition)
            if rows.empty:
                continue
            for angle in _RAY_ANGLES_DEG:
                name = f"ray_reach_{condition}_{angle:.0f}deg_m"
                _put(out, name, ray_reach_m(rows, angle, steps))
                _put_resolution(out, name, min(steps))
    return out


def _mass_series(df, steps, mirror, **equal) -> tuple[Series, Series, Series]:
    """(no-suction area, suction area, gain) vs mass, over masses with both conditions."""
    area_d: Series = []
    area_s: Series = []
    gain: Series = []
    for mass in _unique_floats(df, "object_mass_kg"):
        a_d = _area(df, steps, mirror, condition="drag", object_mass_kg=mass, **equal)
        a_s = _area(df, steps, mirror, condition="drag_suction", object_mass_kg=mass, **equal)
        if a_d is not None:
            area_d.append((mass, a_d))
        if a_s is not None:
            area_s.append((mass, a_s))
        if a_d is not None and a_s is not None:
            gain.append((mass, gain_pct(a_s, a_d)))
    return area_d, area_s, gain


def _fade_mass_kg(gain: Series, threshold_pct: float) -> float | None:
    """The smallest swept mass from which on every gain stays below the threshold (Fig. 9)."""
    if not gain or gain[-1][1] >= threshold_pct:
        return None
    fade = gain[-1][0]
    for mass, g in reversed(gain):
        if g >= threshold_pct:
            break
        fade = mass
    return fade


def _mass_sweep_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """mass_sweep (Sec. IV-B, Figs. 8-9) metrics of one engine.

    Rays (`sweep.rays`) give ``ray_reach_<condition>_<angle>deg_at_<mass>kg_m`` per mass
    (``0.1`` written ``0p1``) and ``ray_reach_suction_change_<angle>deg_at_<mass>kg_m``,
    ``|reach with suction - reach without|``.
    """
    samples = ray_rows(df)
    df = region_table(df, params)
    steps, mirror = _acq_setup(df, params)
    area_d, area_s, gain = _mass_series(df, steps, mirror)
    out: Metrics = {}
    _put(out, "area_no_suction_m2_vs_mass", area_d)
    _put(out, "area_suction_m2_vs_mass", area_s)
    _put(out, "suction_gain_pct_vs_mass", gain)
    _put(out, "suction_gain_pct_at_10kg", _at(gain, 10.0))
    _put(out, "suction_gain_pct_at_1kg", _at(gain, 1.0))
    above = [(g, m) for m, g in gain if m > 2.0 * (1.0 + 1e-9)]
    below = [(g, m) for m, g in gain if m < 1.0 * (1.0 - 1e-9)]
    _put(out, "max_suction_gain_pct_above_2kg", max(above)[0] if above else None)
    _put(out, "min_suction_gain_pct_below_1kg", min(below)[0] if below else None)
    cell = cell_pair_area_m2(steps, mirror)

    def gain_res(mass: float) -> float | None:
        return gain_resolution_pct(cell, _at(area_d, mass))

    if area_d:
        _put_resolution(out, "area_no_suction_m2_vs_mass", cell)
    if area_s:
        _put_resolution(out, "area_suction_m2_vs_mass", cell)
    if gain:  # a step of the series is resolved no finer than its coarsest point
        _put_resolution(out, "suction_gain_pct_vs_mass", max(gain_res(m) or 0.0 for m, _ in gain))
    for metric, mass in (("suction_gain_pct_at_10kg", 10.0), ("suction_gain_pct_at_1kg", 1.0)):
        if metric in out:
            _put_resolution(out, metric, gain_res(mass))
    if above:  # the resolution at the mass that sets the value
        _put_resolution(out, "max_suction_gain_pct_above_2kg", gain_res(max(above)[1]))
    if below:
        _put_resolution(out, "min_suction_gain_pct_below_1kg", gain_res(min(below)[1]))
    a50, a100 = _at(area_d, 0.05), _at(area_d, 0.1)
    if a50 is not None and a100 is not None:
        _put(out, "area_ratio_50g_to_100g", 1.0 + gain_pct(a50, a100) / 100.0)
    g50, g100 = _at(gain, 0.05), _at(gain, 0.1)
    if g50 is not None and g100 is not None and math.isfinite(g50) and math.isfinite(g100):
        _put(out, "suction_gain_pct_diff_50g_to_100g", g50 - g100)
        _put_resolution(
            out, "suction_gain_pct_diff_50g_to_100g", max(gain_res(0.05) or 0, gain_res(0.1) or 0)
        )
    threshold = float(params.get("gain_threshold_pct", _DEFAULT_GAIN_THRESHOLD_PCT))
    _put(out, "mass_gain_below_threshold_kg", _fade_mass_kg(gain, threshold))
    for mass in _unique_floats(samples, "object_mass_kg"):
        suffix = "_at_" + f"{mass:g}".replace(".", "p") + "kg"
        reach = _ray_metrics(slice_rows(samples, object_mass_kg=mass), suffix)
        _merge(out, reach)
        for angle in _unique_floats(samples, "ray_angle_deg"):
            with_ = reach.get(f"ray_reach_drag_suction_{angle:g}deg{suffix}_m")
            without = reach.get(f"ray_reach_drag_{angle:g}deg{suffix}_m")
            if with_ is not None and without is not None:
                name = f"ray_reach_suction_change_{angle:g}deg{suffix}_m"
                _put(out, name, abs(float(with_) - float(without)))
                steps_m = [
                    reach.get(RESOLUTION_KEY, {}).get(f"ray_reach_{c}_{angle:g}deg{suffix}_m")
                    for c in ("drag_suction", "drag")
                ]
                known = [v for v in steps_m if v is not None]
                _put_resolution(out, name, max(known) if known else None)
    return out


def _slope(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    x, y = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    if len(x) < 2:
        return None
    var = float(np.sum((x - x.mean()) ** 2))
    return None if var == 0.0 else float(np.sum((x - x.mean()) * (y - y.mean())) / var)


def _slope_resolution(xs: Sequence[float], step: float | None) -> float | None:
    """The largest change of a least-squares slope over `xs` when one of its points moves by
    `step` (one cell pair of a gain): ``step |x_i - mean| / sum (x - mean)^2``."""
    if step is None or len(xs) < 2:
        return None
    mean = float(np.mean(xs))
    spread = sum((x - mean) ** 2 for x in xs)
    if spread <= 0.0:
        return None
    return step * max(abs(x - mean) for x in xs) / spread


def _r2_line(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    x, y = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    slope = _slope(x, y)
    if slope is None or len(x) < 3:
        return None
    fit = y.mean() + slope * (x - x.mean())
    ss_tot = float(np.sum((y - y.mean()) ** 2))
    ss_res = float(np.sum((y - fit) ** 2))
    return 1.0 if ss_tot == 0.0 else 1.0 - ss_res / ss_tot


def pump_gain_table(
    df: pd.DataFrame, grid_step_m: float | Sequence[float], mirror_x: bool
) -> dict[float, Series]:
    """Suction gain vs mass per pump scale, Fig. 10.

    The baseline of every scale is the ``drag`` region at the same mass (the pump sweep runs
    drag at pump scale 1 only: without suction the pump is irrelevant).

    Args:
        df: pump_sweep trials of one engine.
        grid_step_m: The grid step [m].
        mirror_x: Whether the region is mirrored.

    Returns:
        Pump scale -> ``[(mass_kg, gain_pct), ...]`` sorted by mass.
    """
    drag = {
        m: _area(df, grid_step_m, mirror_x, condition="drag", object_mass_kg=m)
        for m in _unique_floats(df, "object_mass_kg")
    }
    suction = slice_rows(df, condition="drag_suction")
    table: dict[float, Series] = {}
    for scale in _unique_floats(suction, "pump_scale"):
        rows = slice_rows(suction, pump_scale=scale)
        series: Series = []
        for mass, baseline in drag.items():
            area = _area(rows, grid_step_m, mirror_x, object_mass_kg=mass)
            if area is not None and baseline is not None:
                series.append((mass, gain_pct(area, baseline)))
        if series:
            table[scale] = sorted(series)
    return table


def _pump_sweep_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """pump_sweep (Sec. IV-C, Fig. 10) metrics of one engine.

    Masses whose drag-only region is empty have an infinite gain at every scale; they are
    left out of the mass average and of the sensitivity fit. The sensitivity of a mass is the
    least-squares slope of its gain over the pump scales; ``sensitivity_vs_mass_linear_r2``
    and ``most_sensitive_mass_kg`` need three masses or more.
    """
    df = region_table(df, params)
    steps, mirror = _acq_setup(df, params)
    table = pump_gain_table(df, steps, mirror)
    out: Metrics = {}
    if not table:
        return out
    cell = cell_pair_area_m2(steps, mirror)
    masses = sorted({m for s in table.values() for m, g in s if math.isfinite(g)})
    drag_areas = {m: _area(df, steps, mirror, condition="drag", object_mass_kg=m) for m in masses}
    gain_res = {m: gain_resolution_pct(cell, a) for m, a in drag_areas.items()}
    for scale, series in table.items():
        key = metric_key("suction_gain_pct_vs_mass", {"pump_scale": scale})
        _put(out, key, series)
        for mass, _ in series:  # each point is one mass's region: one cell pair of it
            _put_resolution(out, f"{key}@{_fmt(mass)}", gain_res.get(mass))
    scales = sorted(table)
    averaged: Series = []
    for scale in scales:
        gains = [g for _, g in table[scale] if math.isfinite(g)]
        if gains:
            averaged.append((scale, float(np.mean(gains))))
    _put(out, "suction_gain_pct_vs_pump_scale", averaged)
    if averaged:  # a mass-averaged gain moves by at least one cell pair of one mass's region
        known = [r for r in gain_res.values() if r is not None]
        _put_resolution(
            out,
            "suction_gain_pct_vs_pump_scale",
            min(known) / max(1, len(known)) if known else None,
        )
    sensitivity: Series = []
    for mass in masses:
        pts = [(s, _at(table[s], mass)) for s in scales]
        pts = [(s, g) for s, g in pts if g is not None and math.isfinite(g)]
        slope = _slope([s for s, _ in pts], [g for _, g in pts])
        if slope is not None:
            sensitivity.append((mass, slope))
            _put_resolution(
                out,
                f"sensitivity_pct_per_scale_vs_mass@{_fmt(mass)}",
                _slope_resolution([s for s, _ in pts], gain_res.get(mass)),
            )
    _put(out, "sensitivity_pct_per_scale_vs_mass", sensitivity)
    if len(sensitivity) >= 3:  # a line through two points, or a maximum of one, says nothing
        _put(out, "sensitivity_vs_mass_linear_r2", _r2_line(*zip(*sensitivity, strict=True)))
        best = max(sensitivity, key=lambda p: p[1])
        _put(out, "most_sensitive_mass_kg", best[0])
    _put(out, "suction_gain_pct_at_10kg_max_scale", _at(table[scales[-1]], 10.0))
    if "suction_gain_pct_at_10kg_max_scale" in out:
        a10 = _area(df, steps, mirror, condition="drag", object_mass_kg=10.0)
        _put_resolution(out, "suction_gain_pct_at_10kg_max_scale", gain_resolution_pct(cell, a10))
    return out


def _tilt_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """tilt_5deg (Sec. IV-D, Fig. 11) metrics of one engine.

    The tilted slice is the largest |tilt| of the table; two-finger cells are counted once per
    simulated cell and condition (both conditions, not mirrored).
    """
    df = region_table(df, params)
    steps, mirror = _acq_setup(df, params)
    out: Metrics = {}
    tilts = _unique_floats(df, "tilt_deg")
    aligned = [t for t in tilts if abs(t) < 1e-9]
    tilted = [t for t in tilts if abs(t) >= 1e-9]
    if aligned:
        rows = slice_rows(df, tilt_deg=0.0)
        a_s, a_d = (_area(rows, steps, mirror, condition=c) for c in ("drag_suction", "drag"))
        _put(out, "suction_gain_pct_aligned", _gain(a_s, a_d))
        if a_s is not None:
            _put_resolution(
                out,
                "suction_gain_pct_aligned",
                gain_resolution_pct(cell_pair_area_m2(steps, mirror), a_d),
            )
    if tilted:
        tilt = max(tilted, key=abs)
        rows = slice_rows(df, tilt_deg=tilt)
        a_s, a_d = (_area(rows, steps, mirror, condition=c) for c in ("drag_suction", "drag"))
        _put(out, "suction_gain_pct_tilted", _gain(a_s, a_d))
        if a_s is not None:
            _put_resolution(
                out,
                "suction_gain_pct_tilted",
                gain_resolution_pct(cell_pair_area_m2(steps, mirror), a_d),
            )
        cells = two_finger_cells(rows)
        _put(out, "two_finger_grasp_count_tilted", float(len(cells)))
        distances: list[float] = []
        for condition, group in cells.groupby("condition", sort=True):
            slice_ = slice_rows(rows, condition=condition)
            pairs = list(zip(group["x_m"], group["y_m"], strict=True))
            distances += edge_distance_cells(slice_, pairs, steps, mirror)
        if distances:
            _put(out, "two_finger_grasp_mean_edge_distance_cells", float(np.mean(distances)))
    return out
