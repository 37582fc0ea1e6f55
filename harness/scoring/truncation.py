"""Grasp regions cut by the grid, not by the physics: flagged, and their claims not run.

A region (the success cells of one slice of an acquisition table: one condition, mass, tilt,
pump scale) is truncated when a success cell lies on the sampled grid's outer edge: the
largest x, the smallest x when the grid reaches x < 0 (a grid from x = 0 is a half grid, its
x = 0 the hand's centre line), the largest y, and the smallest y only when it is off the palm
(y = 0 is the object touching the palm, a physical boundary). Its area is a lower bound, so
every area and gain metric that uses it is dropped from the metrics (`apply`) and its claims
score `not_run`, with the reason `note` gives; the flags stay in the metrics as
``region_truncated{...} = 1``, and ``region_truncated`` counts them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import pandas as pd

FLAG = "region_truncated"
_SLICE_COLUMNS = ("condition", "object_mass_kg", "tilt_deg", "pump_scale")
_TOL_M = 1e-9


def _key(slice_: Mapping[str, Any]) -> str:
    inner = ",".join(f"{k}={slice_[k]}" for k in sorted(slice_))
    return f"{FLAG}{{{inner}}}"


def _parse(key: str) -> dict[str, Any]:
    inner = key[len(FLAG) + 1 : -1]
    out: dict[str, Any] = {}
    for part in inner.split(","):
        name, _, value = part.partition("=")
        try:
            out[name] = float(value)
        except ValueError:
            out[name] = value
    return out


def truncated_conditions(metrics: Mapping[str, Any]) -> set[str]:
    """The conditions with a slice whose region touches the grid's edge, read from one
    engine's metrics (the ``region_truncated{...}`` flags `apply` sets)."""
    return {
        str(_parse(key).get("condition"))
        for key, value in metrics.items()
        if key.startswith(f"{FLAG}{{") and value
    }


def truncated_slices(df: pd.DataFrame) -> list[dict[str, Any]]:
    """Every slice of one engine's acquisition table, with whether its region is truncated.

    Returns:
        Dicts of the slice's column values, plus ``truncated`` (bool) and ``edge`` (where).
    """
    if df.empty or not {"x_m", "y_m"} <= set(df.columns):
        return []
    from suctionbench.harness.scoring.metrics import region_cells

    x_all, y_all = df["x_m"].astype(float), df["y_m"].astype(float)
    x_max, x_min, y_max, y_min = x_all.max(), x_all.min(), y_all.max(), y_all.min()
    columns = [c for c in _SLICE_COLUMNS if c in df.columns]
    out = []
    groups = df.groupby(columns, sort=True) if columns else [((), df)]
    for values, rows in groups:
        values = values if isinstance(values, tuple) else (values,)
        slice_ = {
            c: (float(v) if c != "condition" else str(v))
            for c, v in zip(columns, values, strict=True)
        }
        cells = region_cells(rows)
        cells = cells[cells["in_region"]]
        edges = []
        if (cells["x_m"] >= x_max - _TOL_M).any():
            edges.append(f"x = {x_max:g} m")
        if x_min < -_TOL_M and (cells["x_m"] <= x_min + _TOL_M).any():
            edges.append(f"x = {x_min:g} m")
        if (cells["y_m"] >= y_max - _TOL_M).any():
            edges.append(f"y = {y_max:g} m")
        if y_min > _TOL_M and (cells["y_m"] <= y_min + _TOL_M).any():
            edges.append(f"y = {y_min:g} m")
        out.append({**slice_, "truncated": bool(edges), "edge": ", ".join(edges)})
    return out


def _depends(name: str, metric: str, slice_: Mapping[str, Any], all_slices) -> bool:
    """Whether an area or gain metric of experiment `name` uses the region of `slice_`."""
    if "area" not in metric and "gain" not in metric and "ray_reach" not in metric:
        return False
    condition = slice_.get("condition")
    mass = slice_.get("object_mass_kg")
    if name in ("mass_sweep", "pump_sweep"):
        scales = [s.get("pump_scale") for s in all_slices if s.get("pump_scale") is not None]
        if metric.endswith("at_10kg_max_scale"):
            return _close(mass, 10.0) and (
                condition != "drag_suction" or _close(slice_.get("pump_scale"), max(scales))
            )
        for tag, test in (
            ("_at_10kg", lambda m: _close(m, 10.0)),
            ("_at_1kg", lambda m: _close(m, 1.0)),
            ("_50g_to_100g", lambda m: _close(m, 0.05) or _close(m, 0.1)),
            ("above_2kg", lambda m: m is not None and m > 2.0 * (1 + 1e-9)),
            ("below_1kg", lambda m: m is not None and m < 1.0 * (1 - 1e-9)),
        ):
            if tag in metric:
                return test(mass)
        return True
    if name == "tilt_5deg":
        tilt = slice_.get("tilt_deg", 0.0)
        if metric.endswith("_aligned"):
            return abs(tilt) < 1e-9
        return abs(tilt) >= 1e-9
    uses = {
        "area_none_m2": {"no_hydro"},
        "area_drag_m2": {"drag"},
        "area_drag_suction_m2": {"drag_suction"},
        "suction_gain_pct": {"drag_suction", "drag"},
        "drag_gain_pct": {"drag", "no_hydro"},
    }.get(metric)
    if uses is None and metric.startswith("ray_reach_"):
        uses = {"drag_suction"} if metric.startswith("ray_reach_drag_suction") else {"drag"}
    return uses is None or condition in uses


def _close(a, b) -> bool:
    return a is not None and b is not None and math.isclose(a, b, rel_tol=1e-9)


def apply(
    name: str, df: pd.DataFrame, params: Mapping[str, Any], metrics: dict[str, Any]
) -> dict[str, Any]:
    """One engine's metrics without the area and gain metrics of truncated regions, with a
    ``region_truncated{slice} = 1.0`` flag per truncated slice and ``region_truncated`` = how
    many."""
    slices = truncated_slices(df)
    cut = [s for s in slices if s["truncated"]]
    metrics[FLAG] = float(len(cut))
    for s in cut:
        key = {k: v for k, v in s.items() if k not in ("truncated", "edge")}
        metrics[_key(key)] = 1.0
        for metric in [m for m in metrics if not m.startswith(FLAG)]:
            base = metric.split("{", 1)[0]
            if _depends(name, base, key, slices):
                del metrics[metric]
    return metrics


def note(name: str, metric: str, metrics: Mapping[str, Any] | None) -> str:
    """Why an area or gain metric is missing: the truncated regions it uses, or ""."""
    if not metrics:
        return ""
    base = metric.split("{", 1)[0]
    slices = [_parse(k) for k in metrics if k.startswith(FLAG + "{")]
    used = [s for s in slices if _depends(name, base, s, slices)]
    if not used:
        return ""
    def label(slice_: Mapping[str, Any]) -> str:
        return ", ".join(
            f"{k} {v:g}" if isinstance(v, float) else f"{k} {v}" for k, v in sorted(slice_.items())
        )

    where = "; ".join(label(s) for s in used)
    return f"region truncated by the grid's edge ({where}): widen the grid"
