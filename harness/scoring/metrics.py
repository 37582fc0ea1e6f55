"""The paper's quantities, computed from the trial tables (`trials.parquet`) of each experiment.

Pure functions on pandas DataFrames, one per quantity of Stuart et al., IEEE T-RO 2019, plus
`experiment_metrics`, which computes every metric of `harness.scoring.claims.METRICS` that a table
supports, per engine, and `disagreement`, which says how much the engines disagree (what none
of the paper's anchors reports).

Conventions:

- Grasp regions (Sec. IV, Figs. 7-11). A grid cell is in the region when at least half of its
  trials succeeded (``success``: power or two-finger grasp, `harness.trials.acquisition.SUCCESS`);
  with one
  seed per cell that is simply a successful trial. Region area = cell area x cells in the
  region, where a mirrored experiment (``mirror_x``: only x >= 0 simulated) counts a cell at
  x > 0 twice and a cell at x = 0 once. The grid step is never inferred from the data: pass the
  experiment's ``grid_step_m`` (a float, or ``(dx, dy)``); it is only checked against the data.
- Gains are percentages, ``100 (A_with - A_without) / A_without`` (Sec. IV-A "increases the
  grasp region area by 34%"). Two empty regions give 0 % ("no change", Sec. IV-B at 10 kg); an
  empty baseline with a non-empty region gives ``inf``.
- Metrics named ``*_vs_<x>`` are series, lists of ``(x, value)`` sorted by x;
  `reduce_series` reduces one to the scalar a trend claim scores (`harness.scoring.claims`).
- Metrics that depend on a claim's ``condition`` (Table I's material and medium, Fig. 14's μ)
  are keyed ``metric_key(metric, condition)``, e.g. ``mu_static{material=acrylic,medium=air}``.
- A metric a table cannot support (a column or a sweep point missing) is absent from the
  result, which scores ``not_run``. Missing data never becomes a number.

SI units throughout, in the names (``_m2``, ``_kg``, ``_n``, ``_deg`` for angles as published).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from suctionbench.harness.physics import (
    CYLINDER_DRAG_COEFFICIENT,
    WATER_DENSITY_KGM3,
    Orifice,
    Pump,
    bernoulli_force,
    friction_coefficient,
    pinch_squeeze_limit,
    suction_force,
    transition_distance,
)
from suctionbench.harness.scoring import truncation

__all__ = [
    "ACQUISITION_EXPERIMENTS",
    "WATER_VISCOSITY_PAS",
    "Series",
    "acquisition_slices",
    "cell_weights",
    "claim_conditions",
    "critical_angle_from_map_deg",
    "disagreement",
    "drag_gain_pct",
    "edge_distance_cells",
    "engine_spread",
    "experiment_metrics",
    "gain_pct",
    "grid_steps_m",
    "initial_limit_angle_deg",
    "limit_angle_deg",
    "measured_mu",
    "metric_key",
    "pinch_dataset",
    "pump_gain_table",
    "ray_reach_m",
    "reduce_series",
    "region_area_m2",
    "region_cells",
    "region_iou",
    "scalar_metrics",
    "slice_rows",
    "squeeze_limit_rmse_n",
    "suction_gain_pct",
    "suction_inputs",
    "suction_model_metrics",
    "two_finger_cells",
]

Series = list[tuple[float, float]]
"""A ``*_vs_<x>`` metric: ``(x, value)`` pairs sorted by x."""

Metrics = dict[str, float | Series]

ACQUISITION_EXPERIMENTS = ("pvc_tube_grid", "mass_sweep", "pump_sweep", "tilt_5deg")
"""Experiments whose tables hold grasp-acquisition trials (Sec. IV)."""

WATER_VISCOSITY_PAS = 1.0e-3
"""Dynamic viscosity of water at about 20 °C [Pa s], for the Reynolds number (Sec. III-A)."""

_DECIMALS = (
    9  # coordinates are rounded to 1e-9 m (as `harness.runs.schema.Range.values` does)
)
_SUCCESS_OUTCOMES = frozenset({"power_grasp", "two_finger_grasp"})
_RAY_ANGLES_DEG = (12.0, 30.0)  # Sec. IV-A, Fig. 7
_DEFAULT_GAIN_THRESHOLD_PCT = 10.0  # "no notable effect" (stuart2019.yaml, mass_sweep)


# ----------------------------------------------------------------------------- small helpers


def metric_key(metric: str, condition: Mapping[str, Any] | None = None) -> str:
    """The key of a metric taken on one slice of an experiment's results.

    Args:
        metric: A metric name of `harness.scoring.claims.METRICS`.
        condition: The claim's ``condition`` (e.g. ``{material: acrylic, medium: air}``), or
            None.

    Returns:
        ``metric`` without a condition, else ``metric{k1=v1,k2=v2}`` with the keys sorted and
        integral floats written without a fraction (``2.0`` -> ``2``).
    """
    if not condition:
        return metric
    items = ",".join(f"{k}={_fmt(v)}" for k, v in sorted(condition.items()))
    return f"{metric}{{{items}}}"


def _fmt(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        return str(value)
    v = float(value)
    return str(int(v)) if v.is_integer() else repr(v)


def grid_steps_m(grid_step_m: float | Sequence[float]) -> tuple[float, float]:
    """``(dx, dy)`` of a grid step given as one float or a pair (Sec. IV: 5 mm or 1 cm grids).

    Raises:
        ValueError: Unless both steps are finite and > 0.
    """
    if isinstance(grid_step_m, int | float | np.floating | np.integer):
        dx = dy = float(grid_step_m)
    else:
        dx, dy = (float(s) for s in grid_step_m)
    if not (math.isfinite(dx) and math.isfinite(dy) and dx > 0.0 and dy > 0.0):
        raise ValueError(f"grid_step_m must be finite and > 0, got {grid_step_m!r}")
    return dx, dy


def _finite(values: Iterable[Any]) -> list[float]:
    out = []
    for v in values:
        try:
            f = float(v)
        except (TypeError, ValueError):
            continue
        if math.isfinite(f):
            out.append(f)
    return out


def slice_rows(df: pd.DataFrame, **equal: Any) -> pd.DataFrame:
    """Rows where every named column equals the value (floats compared to 1e-9 relative).

    Args:
        df: A trial table.
        **equal: Column name -> value; a value of None is ignored.

    Returns:
        The matching rows (a copy-free view may be returned).

    Raises:
        KeyError: If a named column is missing.
    """
    mask = np.ones(len(df), dtype=bool)
    for column, value in equal.items():
        if value is None:
            continue
        col = df[column]
        if isinstance(value, int | float | np.floating | np.integer) and not isinstance(
            value, bool
        ):
            data = pd.to_numeric(col, errors="coerce").to_numpy(dtype=float)
            mask &= np.isclose(data, float(value), rtol=1e-9, atol=1e-12)
        else:
            mask &= (col == value).to_numpy(dtype=bool)
    return df[mask]


def _unique_floats(df: pd.DataFrame, column: str) -> list[float]:
    if column not in df.columns:
        return []
    values = sorted(set(_finite(df[column])))
    out: list[float] = []
    for v in values:  # merge values equal to 1e-9 relative
        if not out or not math.isclose(v, out[-1], rel_tol=1e-9, abs_tol=1e-12):
            out.append(v)
    return out


def _success(df: pd.DataFrame) -> np.ndarray:
    """Per-row success: the ``success`` column, else ``outcome`` in power/two-finger grasp."""
    if "success" in df.columns:
        return df["success"].fillna(False).to_numpy(dtype=bool)
    return df["outcome"].isin(_SUCCESS_OUTCOMES).to_numpy(dtype=bool)


def _engines(df: pd.DataFrame) -> list[str]:
    if "engine" not in df.columns:
        return []
    return sorted({str(e) for e in df["engine"].dropna()})


# ----------------------------------------------------------------------------- grasp regions


def region_cells(df: pd.DataFrame) -> pd.DataFrame:
    """The grid cells of one slice of an acquisition table and whether each is in the region.

    Args:
        df: Acquisition trials of one engine and one condition / mass / tilt / pump scale
            (Sec. IV), with ``x_m``, ``y_m`` and ``success`` (or ``outcome``).

    Returns:
        One row per cell: ``x_m``, ``y_m`` (rounded to 1e-9 m), ``success_frac`` (fraction of
        its trials that succeeded), ``in_region`` (``success_frac >= 0.5``), ``trials``.
    """
    if df.empty:
        return pd.DataFrame(
            {
                "x_m": pd.Series([], dtype=float),
                "y_m": pd.Series([], dtype=float),
                "success_frac": pd.Series([], dtype=float),
                "in_region": pd.Series([], dtype=bool),
                "trials": pd.Series([], dtype=int),
            }
        )
    frame = pd.DataFrame(
        {
            "x_m": np.round(df["x_m"].to_numpy(dtype=float), _DECIMALS),
            "y_m": np.round(df["y_m"].to_numpy(dtype=float), _DECIMALS),
            "ok": _success(df).astype(float),
        }
    )
    cells = frame.groupby(["x_m", "y_m"], sort=True)["ok"].agg(["mean", "size"]).reset_index()
    cells = cells.rename(columns={"mean": "success_frac", "size": "trials"})
    cells["in_region"] = cells["success_frac"] >= 0.5
    return cells[["x_m", "y_m", "success_frac", "in_region", "trials"]]


def cell_weights(
    x_m: Sequence[float] | np.ndarray, mirror_x: bool, grid_step_m: float | Sequence[float]
) -> np.ndarray:
    """How many cells of the full (mirrored) grid each simulated cell stands for (Fig. 7).

    Args:
        x_m: Cell x coordinates [m].
        mirror_x: Whether the experiment simulated x >= 0 only and mirrors the region.
        grid_step_m: The grid step (float or ``(dx, dy)``) [m]; sets the tolerance on x = 0.

    Returns:
        1 everywhere without mirroring; with it 2 at x > 0 and 1 at x = 0.

    Raises:
        ValueError: If a mirrored table holds cells at x < 0.
    """
    x = np.asarray(x_m, dtype=float)
    if not mirror_x:
        return np.ones_like(x)
    tol = 1e-6 * grid_steps_m(grid_step_m)[0]
    if np.any(x < -tol):
        raise ValueError("a mirrored experiment simulates x >= 0 only, but the table has x < 0")
    return np.where(x > tol, 2.0, 1.0)


def _check_step(df: pd.DataFrame, grid_step_m: float | Sequence[float]) -> None:
    """Raise if the table's grid is finer than the given step (a wrong step, not a guess)."""
    for column, step in zip(("x_m", "y_m"), grid_steps_m(grid_step_m), strict=True):
        values = _unique_floats(df, column)
        if len(values) > 1:
            spacing = min(b - a for a, b in itertools.pairwise(values))
            if spacing < step * (1.0 - 1e-6):
                raise ValueError(
                    f"grid step {step!r} m is larger than the table's {column} spacing "
                    f"{spacing!r} m"
                )


def region_area_m2(df: pd.DataFrame, grid_step_m: float | Sequence[float], mirror_x: bool) -> float:
    """Area of the grasp region of one slice, Sec. IV (Figs. 7, 9, 11): cell area x cells.

    Args:
        df: Acquisition trials of one engine and one condition / mass / tilt / pump scale.
        grid_step_m: The experiment's grid step [m] (float or ``(dx, dy)``).
        mirror_x: Whether only x >= 0 was simulated (cells at x > 0 count twice).

    Returns:
        The area [m^2]; 0 for an empty table.
    """
    dx, dy = grid_steps_m(grid_step_m)
    cells = region_cells(df)
    if cells.empty:
        return 0.0
    weights = cell_weights(cells["x_m"].to_numpy(), mirror_x, (dx, dy))
    return float(dx * dy * np.sum(weights * cells["in_region"].to_numpy(dtype=float)))


def gain_pct(area_with_m2: float, area_without_m2: float) -> float:
    """Percentage gain of a region, ``100 (A_with - A_without) / A_without`` (Sec. IV).

    Args:
        area_with_m2: Region area with the effect (suction, or drag) [m^2].
        area_without_m2: Region area without it [m^2].

    Returns:
        The gain [%]: 0 when both are empty, ``inf`` when only the baseline is empty.
    """
    a, b = float(area_with_m2), float(area_without_m2)
    if b == 0.0:
        return 0.0 if a == 0.0 else math.inf
    return 100.0 * (a - b) / b


def suction_gain_pct(
    df: pd.DataFrame, grid_step_m: float | Sequence[float], mirror_x: bool
) -> float:
    """Suction gain of one slice, Sec. IV-A "Suction increases the grasp region area by 34%".

    Args:
        df: Acquisition trials of one engine at one mass / tilt / pump scale, holding both the
            ``drag`` and the ``drag_suction`` conditions.
        grid_step_m: The grid step [m].
        mirror_x: Whether the region is mirrored.

    Returns:
        ``100 (A_drag_suction - A_drag) / A_drag`` [%] (see `gain_pct`).

    Raises:
        ValueError: If either condition has no trials.
    """
    return _condition_gain(df, "drag_suction", "drag", grid_step_m, mirror_x)


def drag_gain_pct(df: pd.DataFrame, grid_step_m: float | Sequence[float], mirror_x: bool) -> float:
    """Drag's effect on the region, Sec. IV-A: ``100 (A_drag - A_no_hydro) / A_no_hydro`` [%].

    Raises:
        ValueError: If either condition has no trials.
    """
    return _condition_gain(df, "drag", "no_hydro", grid_step_m, mirror_x)


def _condition_gain(df, with_, without, grid_step_m, mirror_x) -> float:
    a, b = slice_rows(df, condition=with_), slice_rows(df, condition=without)
    if a.empty or b.empty:
        raise ValueError(f"a gain needs both {with_!r} and {without!r} trials")
    return gain_pct(
        region_area_m2(a, grid_step_m, mirror_x), region_area_m2(b, grid_step_m, mirror_x)
    )


def ray_reach_m(df: pd.DataFrame, angle_deg: float, grid_step_m: float | Sequence[float]) -> float:
    """Farthest successful start along a ray from the palm centre, Sec. IV-A, Fig. 7.

    The ray leaves the origin (object touching the palm at its centre) at ``angle_deg``
    anticlockwise from the palm plane, direction ``(cos a, sin a)`` in (x, y). A region cell
    lies on it when its distance to the ray is at most half a grid step.

    Args:
        df: Acquisition trials of one engine and condition.
        angle_deg: Ray angle [deg] (the paper's 12 and 30).
        grid_step_m: The grid step [m]; the smaller of (dx, dy) sets the half-cell band.

    Returns:
        The largest distance along the ray [m] of a region cell on it; 0 if none.
    """
    dx, dy = grid_steps_m(grid_step_m)
    cells = region_cells(df)
    cells = cells[cells["in_region"]]
    if cells.empty:
        return 0.0
    a = math.radians(angle_deg)
    ux, uy = math.cos(a), math.sin(a)
    x, y = cells["x_m"].to_numpy(), cells["y_m"].to_numpy()
    along = x * ux + y * uy
    across = np.abs(-x * uy + y * ux)
    on_ray = (along >= -1e-12) & (across <= 0.5 * min(dx, dy) * (1.0 + 1e-9))
    return float(along[on_ray].max()) if np.any(on_ray) else 0.0


def _cell_set(
    region: pd.DataFrame | Iterable[tuple[float, float]],
) -> set[tuple[float, float]]:
    if isinstance(region, pd.DataFrame):
        if "in_region" not in region.columns:
            region = region_cells(region)
        region = region[region["in_region"]]
        pairs: Iterable[tuple[float, float]] = zip(
            region["x_m"].to_numpy(dtype=float), region["y_m"].to_numpy(dtype=float), strict=True
        )
    else:
        pairs = region
    return {(round(float(x), _DECIMALS), round(float(y), _DECIMALS)) for x, y in pairs}


def region_iou(
    a: pd.DataFrame | Iterable[tuple[float, float]],
    b: pd.DataFrame | Iterable[tuple[float, float]],
    mirror_x: bool = False,
) -> float:
    """Intersection over union of two grasp regions (engine agreement; not in the paper).

    Args:
        a: A region: acquisition trials of one slice (cells in the region are taken), the
            output of `region_cells`, or an iterable of ``(x_m, y_m)`` region cells.
        b: The other region, in the same forms.
        mirror_x: Weight the cells as the mirrored region does (x > 0 twice, x = 0 once).

    Returns:
        ``|A ∩ B| / |A ∪ B|`` in [0, 1], areas counted with the mirror weights; 1 when both
        regions are empty (they agree).
    """
    sa, sb = _cell_set(a), _cell_set(b)
    union = sa | sb
    if not union:
        return 1.0

    def weight(cells: set[tuple[float, float]]) -> float:
        if not cells:
            return 0.0
        xs = np.array([x for x, _ in cells])
        if not mirror_x:
            return float(len(cells))
        return float(np.sum(np.where(xs > 1e-9, 2.0, 1.0)))

    return weight(sa & sb) / weight(union)


def two_finger_cells(df: pd.DataFrame) -> pd.DataFrame:
    """The cells where a trial settled in a two-finger grasp (Sec. IV-D, Fig. 11 asterisks).

    Args:
        df: Acquisition trials (any slices).

    Returns:
        The unique ``(condition, x_m, y_m)`` (``condition`` only if the table has it) of the
        trials whose outcome is ``two_finger_grasp``.
    """
    keys = [c for c in ("condition", "x_m", "y_m") if c in df.columns]
    rows = df[df["outcome"] == "two_finger_grasp"]
    out = pd.DataFrame({k: rows[k].to_numpy() for k in keys})
    for k in ("x_m", "y_m"):
        out[k] = np.round(out[k].to_numpy(dtype=float), _DECIMALS)
    return out.drop_duplicates().sort_values(keys).reset_index(drop=True)


def edge_distance_cells(
    df: pd.DataFrame,
    cells: Iterable[tuple[float, float]],
    grid_step_m: float | Sequence[float],
    mirror_x: bool,
) -> list[float]:
    """Distance of each given cell to the nearest cell outside the region, in cells (Fig. 11).

    Outside means a grid cell of the slice not in the region, or any position beyond the
    simulated grid (a one-cell ring around it). A mirrored region is mirrored first, so x = 0
    is no edge.

    Args:
        df: Acquisition trials of one slice (one engine, condition, mass, tilt).
        cells: The ``(x_m, y_m)`` cells to measure (e.g. two-finger grasps).
        grid_step_m: The grid step [m].
        mirror_x: Whether the region is mirrored.

    Returns:
        One Euclidean distance [cells] per given cell (>= 1 for a cell in the region).
    """
    dx, dy = grid_steps_m(grid_step_m)
    grid = region_cells(df)
    if grid.empty:
        return [math.nan for _ in cells]
    x, y, inside = grid["x_m"].to_numpy(), grid["y_m"].to_numpy(), grid["in_region"].to_numpy()
    if mirror_x:
        side = x > 1e-6 * dx
        x = np.concatenate([x, -x[side]])
        y = np.concatenate([y, y[side]])
        inside = np.concatenate([inside, inside[side]])
    x0, y0 = x.min(), y.min()
    ix = np.rint((x - x0) / dx).astype(int) + 1
    iy = np.rint((y - y0) / dy).astype(int) + 1
    occupied = np.zeros((ix.max() + 2, iy.max() + 2), dtype=bool)
    occupied[ix, iy] = inside
    out_i, out_j = np.nonzero(~occupied)
    distances = []
    for cx, cy in cells:
        ci = (float(cx) - x0) / dx + 1
        cj = (float(cy) - y0) / dy + 1
        distances.append(float(np.sqrt(np.min((out_i - ci) ** 2 + (out_j - cj) ** 2))))
    return distances


# ----------------------------------------------------------------------------- series, spread


def reduce_series(series: Sequence[tuple[float, float]], direction: str) -> float | None:
    """The scalar a trend claim scores for a ``*_vs_<x>`` series (`harness.scoring.claims`
    docstring).

    Args:
        series: ``(x, value)`` pairs (any order; sorted by x here).
        direction: The claim's direction. ``increasing`` / ``non_decreasing``: the smallest
            successive step; ``decreasing`` / ``non_increasing``: the largest;
            ``positive`` / ``negative`` / ``zero``: the smallest / largest / largest-magnitude
            value.

    Returns:
        The reduced value, None with fewer than two points (one for the value directions), or
        NaN when a value is not finite (a claim scores NaN as fail).

    Raises:
        ValueError: For an unknown direction.
    """
    points = sorted((float(x), float(v)) for x, v in series)
    values = np.array([v for _, v in points], dtype=float)
    if direction in ("positive", "negative", "zero"):
        if len(values) == 0:
            return None
        if not np.all(np.isfinite(values)):
            return math.nan
        if direction == "positive":
            return float(values.min())
        if direction == "negative":
            return float(values.max())
        return float(values[np.argmax(np.abs(values))])
    if direction not in ("increasing", "non_decreasing", "decreasing", "non_increasing"):
        raise ValueError(f"unknown trend direction {direction!r}")
    if len(values) < 2:
        return None
    if not np.all(np.isfinite(values)):
        return math.nan
    steps = np.diff(values)
    if direction in ("increasing", "non_decreasing"):
        return float(steps.min())
    return float(steps.max())


def engine_spread(values_by_engine: Mapping[str, float | None]) -> dict[str, Any]:
    """How far the engines are apart on one metric (engine agreement; not in the paper).

    Args:
        values_by_engine: Engine -> value; None and non-finite values are left out.

    Returns:
        ``{"by_engine", "n", "min", "max", "spread" (max - min), "mean", "std" (population),
        "cv" (std / |mean|)}``; with no finite value the statistics are NaN, ``cv`` is NaN
        when the mean is 0.
    """
    kept = {
        e: float(v)
        for e, v in values_by_engine.items()
        if isinstance(v, int | float | np.floating | np.integer)
        and not isinstance(v, bool)
        and math.isfinite(float(v))
    }
    out: dict[str, Any] = {"by_engine": dict(sorted(kept.items())), "n": len(kept)}
    if not kept:
        out.update(min=math.nan, max=math.nan, spread=math.nan, mean=math.nan, std=math.nan)
        out["cv"] = math.nan
        return out
    v = np.array(list(kept.values()))
    mean, std = float(v.mean()), float(v.std()) if v.max() > v.min() else 0.0
    out.update(min=float(v.min()), max=float(v.max()), spread=float(v.max() - v.min()))
    out.update(mean=mean, std=std, cv=std / abs(mean) if mean != 0.0 else math.nan)
    return out


def scalar_metrics(metrics: Mapping[str, Any]) -> dict[str, float]:
    """The scalar metrics of one engine, series flattened to ``metric@x`` (for baselines).

    Args:
        metrics: One engine's metrics (`experiment_metrics` value).

    Returns:
        Metric -> float, with each series point as ``f"{metric}@{x}"``.
    """
    out: dict[str, float] = {}
    for name, value in metrics.items():
        if isinstance(value, list):
            for x, v in value:
                out[f"{name}@{_fmt(x)}"] = float(v)
        elif isinstance(value, int | float | np.floating | np.integer):
            out[name] = float(value)
    return out


# ----------------------------------------------------------------------------- acquisition


def _acq_setup(df: pd.DataFrame, params: Mapping[str, Any]) -> tuple[tuple[float, float], bool]:
    if "grid_step_m" not in params:
        raise KeyError("grid_step_m")
    step = params["grid_step_m"]
    if params.get("grid_step_y_m") is not None and isinstance(step, int | float):
        step = (float(step), float(params["grid_step_y_m"]))
    steps = grid_steps_m(step)
    _check_step(df, steps)
    return steps, bool(params.get("mirror_x", False))


def _area(df: pd.DataFrame, steps, mirror: bool, **equal: Any) -> float | None:
    rows = slice_rows(df, **equal)
    return None if rows.empty else region_area_m2(rows, steps, mirror)


def _gain(with_: float | None, without: float | None) -> float | None:
    return None if with_ is None or without is None else gain_pct(with_, without)


def _put(out: Metrics, name: str, value: float | Series | None) -> None:
    if value is None:
        return
    if isinstance(value, list):
        if value:
            out[name] = sorted(value)
        return
    out[name] = float(value)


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


def _peak(df: pd.DataFrame, *columns: str) -> float | None:
    for column in columns:
        if column in df.columns:
            values = _finite(df[column])
            if values:
                return float(max(values))
    return None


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


def _grid_metrics(df: pd.DataFrame, params: Mapping[str, Any], rays: bool) -> Metrics:
    """pvc_tube_grid (Sec. IV-A, Figs. 6-7) metrics of one engine; also any new grid."""
    steps, mirror = _acq_setup(df, params)
    out: Metrics = {}
    areas = {c: _area(df, steps, mirror, condition=c) for c in ("no_hydro", "drag", "drag_suction")}
    _put(out, "area_none_m2", areas["no_hydro"])
    _put(out, "area_drag_m2", areas["drag"])
    _put(out, "area_drag_suction_m2", areas["drag_suction"])
    _put(out, "suction_gain_pct", _gain(areas["drag_suction"], areas["drag"]))
    _put(out, "drag_gain_pct", _gain(areas["drag"], areas["no_hydro"]))
    _put(out, "closing_time_s", _closing_time_s(df))
    _put(out, "max_fingertip_speed_ms", _empty_hand_peak_speed_ms(df))
    speeds = _finite(df["peak_fingertip_speed_ms"]) if "peak_fingertip_speed_ms" in df else []
    if speeds:  # over every trial of the grid: contacts included (reported, not claimed)
        _put(out, "fingertip_speed_p95_ms", float(np.percentile(speeds, 95)))
        _put(out, "fingertip_speed_max_ms", float(max(speeds)))
    _put(out, "max_object_reynolds", _max_reynolds(df, params))
    if rays:
        for condition in ("drag", "drag_suction"):
            rows = slice_rows(df, condition=condition)
            if rows.empty:
                continue
            for angle in _RAY_ANGLES_DEG:
                name = f"ray_reach_{condition}_{angle:.0f}deg_m"
                _put(out, name, ray_reach_m(rows, angle, steps))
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
    """mass_sweep (Sec. IV-B, Figs. 8-9) metrics of one engine."""
    steps, mirror = _acq_setup(df, params)
    area_d, area_s, gain = _mass_series(df, steps, mirror)
    out: Metrics = {}
    _put(out, "area_no_suction_m2_vs_mass", area_d)
    _put(out, "area_suction_m2_vs_mass", area_s)
    _put(out, "suction_gain_pct_vs_mass", gain)
    _put(out, "suction_gain_pct_at_10kg", _at(gain, 10.0))
    _put(out, "suction_gain_pct_at_1kg", _at(gain, 1.0))
    above = [g for m, g in gain if m > 2.0 * (1.0 + 1e-9)]
    below = [g for m, g in gain if m < 1.0 * (1.0 - 1e-9)]
    _put(out, "max_suction_gain_pct_above_2kg", max(above) if above else None)
    _put(out, "min_suction_gain_pct_below_1kg", min(below) if below else None)
    a50, a100 = _at(area_d, 0.05), _at(area_d, 0.1)
    if a50 is not None and a100 is not None:
        _put(out, "area_ratio_50g_to_100g", 1.0 + gain_pct(a50, a100) / 100.0)
    g50, g100 = _at(gain, 0.05), _at(gain, 0.1)
    if g50 is not None and g100 is not None and math.isfinite(g50) and math.isfinite(g100):
        _put(out, "suction_gain_pct_diff_50g_to_100g", g50 - g100)
    rows = slice_rows(df, object_mass_kg=0.1)
    inertia = _peak(rows, "peak_inertia_n")
    if inertia is None:
        accel = _peak(rows, "peak_object_accel_ms2", "peak_accel_ms2")
        inertia = None if accel is None else 0.1 * accel
    drag = _peak(rows, "peak_drag_n")
    if drag is not None and inertia is not None and inertia > 0.0:
        _put(out, "max_drag_to_inertia_ratio_at_100g", drag / inertia)
    threshold = float(params.get("gain_threshold_pct", _DEFAULT_GAIN_THRESHOLD_PCT))
    _put(out, "mass_gain_below_threshold_kg", _fade_mass_kg(gain, threshold))
    return out


def _slope(xs: Sequence[float], ys: Sequence[float]) -> float | None:
    x, y = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    if len(x) < 2:
        return None
    var = float(np.sum((x - x.mean()) ** 2))
    return None if var == 0.0 else float(np.sum((x - x.mean()) * (y - y.mean())) / var)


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
    steps, mirror = _acq_setup(df, params)
    table = pump_gain_table(df, steps, mirror)
    out: Metrics = {}
    if not table:
        return out
    for scale, series in table.items():
        _put(out, metric_key("suction_gain_pct_vs_mass", {"pump_scale": scale}), series)
    scales = sorted(table)
    masses = sorted({m for s in table.values() for m, g in s if math.isfinite(g)})
    averaged: Series = []
    for scale in scales:
        gains = [g for _, g in table[scale] if math.isfinite(g)]
        if gains:
            averaged.append((scale, float(np.mean(gains))))
    _put(out, "suction_gain_pct_vs_pump_scale", averaged)
    sensitivity: Series = []
    for mass in masses:
        pts = [(s, _at(table[s], mass)) for s in scales]
        pts = [(s, g) for s, g in pts if g is not None and math.isfinite(g)]
        slope = _slope([s for s, _ in pts], [g for _, g in pts])
        if slope is not None:
            sensitivity.append((mass, slope))
    _put(out, "sensitivity_pct_per_scale_vs_mass", sensitivity)
    if len(sensitivity) >= 3:  # a line through two points, or a maximum of one, says nothing
        _put(out, "sensitivity_vs_mass_linear_r2", _r2_line(*zip(*sensitivity, strict=True)))
        best = max(sensitivity, key=lambda p: p[1])
        _put(out, "most_sensitive_mass_kg", best[0])
    _put(out, "suction_gain_pct_at_10kg_max_scale", _at(table[scales[-1]], 10.0))
    return out


def _tilt_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """tilt_5deg (Sec. IV-D, Fig. 11) metrics of one engine.

    The tilted slice is the largest |tilt| of the table; two-finger cells are counted once per
    simulated cell and condition (both conditions, not mirrored).
    """
    steps, mirror = _acq_setup(df, params)
    out: Metrics = {}
    tilts = _unique_floats(df, "tilt_deg")
    aligned = [t for t in tilts if abs(t) < 1e-9]
    tilted = [t for t in tilts if abs(t) >= 1e-9]
    if aligned:
        rows = slice_rows(df, tilt_deg=0.0)
        a_s, a_d = (_area(rows, steps, mirror, condition=c) for c in ("drag_suction", "drag"))
        _put(out, "suction_gain_pct_aligned", _gain(a_s, a_d))
    if tilted:
        tilt = max(tilted, key=abs)
        rows = slice_rows(df, tilt_deg=tilt)
        a_s, a_d = (_area(rows, steps, mirror, condition=c) for c in ("drag_suction", "drag"))
        _put(out, "suction_gain_pct_tilted", _gain(a_s, a_d))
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


# ----------------------------------------------------------------------------- suction curve


def suction_inputs(params: Mapping[str, Any]) -> dict[str, float]:
    """The keyword inputs of `harness.physics.suction_force` for an experiment (eq. 5).

    Args:
        params: ``max_flow_lpm`` (or ``max_flow_m3s``), ``max_force_n``, ``orifice_area_mm2``
            (or ``orifice_diameter_m``), ``pad_width_m``, ``density_kgm3``; each missing one
            takes the RSRX default (`harness.physics.Pump`, `harness.physics.Orifice`).

    Returns:
        ``max_flow_m3s``, ``max_force_n``, ``orifice_diameter_m``, ``pad_width_m``,
        ``density_kgm3``.
    """
    pump, orifice = Pump(), Orifice()
    area_mm2 = params.get("orifice_area_mm2")
    diameter = (
        math.sqrt(4.0 * float(area_mm2) * 1e-6 / math.pi)
        if area_mm2 is not None
        else float(params.get("orifice_diameter_m", orifice.diameter_m))
    )
    flow_lpm = params.get("max_flow_lpm")
    return {
        "max_flow_m3s": float(flow_lpm) * 1e-3 / 60.0
        if flow_lpm is not None
        else float(params.get("max_flow_m3s", pump.max_flow_m3s)),
        "max_force_n": float(params.get("max_force_n", pump.max_force_n)),
        "orifice_diameter_m": diameter,
        "pad_width_m": float(params.get("pad_width_m", orifice.pad_width_m)),
        "density_kgm3": float(params.get("density_kgm3", WATER_DENSITY_KGM3)),
    }


def suction_model_metrics(params: Mapping[str, Any]) -> Metrics:
    """The eq. (5)-(6) model quantities of Sec. II-B / III-B for the experiment's pump.

    Args:
        params: ``max_flow_lpm``, ``max_force_n``, ``orifice_area_mm2``, ``pad_width_m``,
            ``density_kgm3``; each missing one takes the RSRX default of `harness.physics`.

    Returns:
        ``max_flow_lpm``, ``blocked_force_n`` (eq. 5 at δ = 0), ``orifice_area_mm2``,
        ``orifice_diameter_mm``, ``transition_distance_m`` (eq. 6), ``force_at_transition_n``
        and ``tangent_slope_rel_error`` (slopes of both eq. 5 branches at δ_t).
    """
    p = suction_inputs(params)
    delta_t = float(transition_distance(**p))
    blocked = float(suction_force(0.0, **p))
    at_t = float(suction_force(delta_t, **p))
    bern = float(
        bernoulli_force(
            p["max_flow_m3s"], delta_t, p["orifice_diameter_m"], p["pad_width_m"], p["density_kgm3"]
        )
    )
    slope_bernoulli = -2.0 * bern / delta_t
    slope_line = -2.0 * p["max_force_n"] / (3.0 * delta_t)
    d1 = p["orifice_diameter_m"]
    return {
        "max_flow_lpm": p["max_flow_m3s"] * 60.0e3,
        "blocked_force_n": blocked,
        "orifice_area_mm2": 0.25 * math.pi * d1 * d1 * 1e6,
        "orifice_diameter_mm": d1 * 1e3,
        "transition_distance_m": delta_t,
        "force_at_transition_n": at_t,
        "tangent_slope_rel_error": abs(slope_bernoulli - slope_line) / abs(slope_line),
    }


def _suction_curve_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """suction_force_curve (Fig. 5, eqs. 2-6) metrics of one engine.

    ``engine_force_rel_error`` is the largest difference, over the gaps, between the force
    the engine applied and the force the harness handed it, over F_max (Sec. IV-A: every
    engine must apply the shared eq. 5 force). The reference is the harness's intended force
    when the table has it (``rel_error`` x ``intended_force_n`` is the norm of the vector
    difference, `harness.trials.suction_curve`), else ``intended_force_n``, else ``model_force_n``
    (eq. 5 for one orifice). A non-finite force gives NaN, which fails.
    """
    out = suction_model_metrics(params)
    f_max = suction_inputs(params)["max_force_n"]
    if "applied_force_n" not in df.columns or not len(df) or f_max <= 0.0:
        return out
    applied = df["applied_force_n"].to_numpy(dtype=float)
    if {"rel_error", "intended_force_n"} <= set(df.columns):
        diff = df["rel_error"].to_numpy(dtype=float) * df["intended_force_n"].to_numpy(dtype=float)
    elif "intended_force_n" in df.columns:
        diff = applied - df["intended_force_n"].to_numpy(dtype=float)
    elif "model_force_n" in df.columns:
        diff = applied - df["model_force_n"].to_numpy(dtype=float)
    else:
        return out
    finite = np.all(np.isfinite(diff)) and np.all(np.isfinite(applied))
    out["engine_force_rel_error"] = float(np.max(np.abs(diff)) / f_max) if finite else math.nan
    return out


# ----------------------------------------------------------------------------- friction


def measured_mu(df: pd.DataFrame, material: str, medium: str, state: str) -> float | None:
    """An engine's measured friction coefficient, Table I (Sec. V-A).

    Args:
        df: friction_table trials of one engine.
        material: ``acrylic`` or ``sandpaper``.
        medium: ``air``, ``water`` or ``suction``.
        state: ``static`` (the breakaway ratio F_t/N) or ``dynamic`` (the sliding ratio).

    Returns:
        The mean over the matching trials of the finite ratios, or None.
    """
    column = {"static": "breakaway_ratio", "dynamic": "sliding_ratio"}[state]
    rows = slice_rows(df, material=material, medium=medium)
    values = _finite(rows[column]) if column in rows.columns else []
    return float(np.mean(values)) if values else None


def _ratio_pct(a: float | None, b: float | None) -> float | None:
    if a is None or b is None or b == 0.0:
        return None
    return 100.0 * (a / b - 1.0)


def _friction_metric(df: pd.DataFrame, metric: str, cond: Mapping[str, Any]) -> float | None:
    material = str(cond["material"])
    if metric in ("mu_static", "mu_dynamic"):
        return measured_mu(df, material, str(cond["medium"]), metric.split("_")[1])
    state = str(cond["state"])
    if metric == "suction_increase_pct":
        return _ratio_pct(
            measured_mu(df, material, "suction", state), measured_mu(df, material, "water", state)
        )
    if metric == "water_change_pct":
        return _ratio_pct(
            measured_mu(df, material, "water", state), measured_mu(df, material, "air", state)
        )
    return None


def _friction_default_conditions(df: pd.DataFrame) -> list[tuple[str, dict[str, Any]]]:
    pairs = sorted({(str(a), str(b)) for a, b in zip(df["material"], df["medium"], strict=True)})
    out: list[tuple[str, dict[str, Any]]] = []
    for material, medium in pairs:
        for metric in ("mu_static", "mu_dynamic"):
            out.append((metric, {"material": material, "medium": medium}))
    for material in sorted({m for m, _ in pairs}):
        for state in ("static", "dynamic"):
            for metric in ("suction_increase_pct", "water_change_pct"):
                out.append((metric, {"material": material, "state": state}))
    return out


# ----------------------------------------------------------------------------- pinch


def pinch_dataset(df: pd.DataFrame, params: Mapping[str, Any]) -> pd.DataFrame:
    """The pinch trials that stand for an engine's measurements (Sec. V-B, Fig. 15).

    The pinch sweep may run Table I's static and dynamic μ. The "measured" trials are those
    of ``params["measured_friction_state"]`` when given, else the dynamic-μ trials when the
    table has them (the paper finds its data closer to the dynamic-μ prediction: the contacts
    slide), else every trial.
    """
    if "friction_state" not in df.columns:
        return df
    state = params.get("measured_friction_state")
    if state is None:
        states = set(df["friction_state"].dropna().astype(str))
        state = "dynamic" if "dynamic" in states else None
    return df if state is None else slice_rows(df, friction_state=str(state))


def limit_angle_deg(df: pd.DataFrame) -> float | None:
    """The largest vertex angle held at full squeeze, Fig. 15's limit angle (Sec. V-B).

    Args:
        df: Pinch trials of one engine and condition (``vertex_angle_deg``, ``outcome``).

    Returns:
        The largest α [deg] whose trial ended ``held`` (never ejected up to the actuators'
        maximum squeeze), or None when none was held.
    """
    held = df[df["outcome"] == "held"]
    angles = _finite(held["vertex_angle_deg"])
    return max(angles) if angles else None


def initial_limit_angle_deg(df: pd.DataFrame) -> float | None:
    """The largest vertex angle not ejected by the initial ≈1 N squeeze (Fig. 15 inset, step 2).

    Args:
        df: Pinch trials of one engine and condition.

    Returns:
        The largest α [deg] whose trial ended ``held`` or ``ejected`` (later, during the
        ramp), or None.
    """
    kept = df[df["outcome"].isin(["held", "ejected"])]
    angles = _finite(kept["vertex_angle_deg"])
    return max(angles) if angles else None


def squeeze_limit_rmse_n(
    df: pd.DataFrame, mu: float, suction_force_n: float
) -> tuple[float | None, float | None]:
    """RMS of the squeeze at ejection minus the eq. (7) limit, and the conservative fraction.

    Over the vertex angles above ``α_c = atan(mu)`` (where the limit
    ``F_s sin α / (sin α - μ cos α)`` of Fig. 15, the F_sc = 0 case, is finite): the RMS uses
    the trials that were ejected (``ejected``, or ``ejected_initial`` with the squeeze the
    trial recorded for it, 0 N in `harness.trials.pinch`: far below the limit, as it should
    count), squeeze = ``max_squeeze_n``; the fraction counts a held trial as at or above the
    prediction (it was never ejected).

    Args:
        df: Pinch trials with suction of one engine.
        mu: The friction coefficient of the prediction (Table I).
        suction_force_n: F_s of the prediction [N].

    Returns:
        ``(rmse_n, fraction)``, each None when no angle qualifies.
    """
    alpha = np.radians(df["vertex_angle_deg"].to_numpy(dtype=float))
    limit = np.asarray(pinch_squeeze_limit(alpha, mu, suction_force_n), dtype=float)
    above = np.isfinite(limit)
    outcome = df["outcome"].to_numpy()
    squeeze = df["max_squeeze_n"].to_numpy(dtype=float)
    ejected = above & np.isin(outcome, ["ejected", "ejected_initial"])
    held = above & (outcome == "held")
    rmse = None
    if np.any(ejected):
        rmse = float(np.sqrt(np.mean((squeeze[ejected] - limit[ejected]) ** 2)))
    scored = ejected | held
    fraction = None
    if np.any(scored):
        ok = held | (ejected & (squeeze >= limit - 1e-9))
        fraction = float(np.sum(ok & scored) / np.sum(scored))
    return rmse, fraction


def _pinch_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """triangle_pinch (Sec. V-B, Figs. 13, 15) metrics of one engine.

    The limit angles of the claims are those held at full squeeze (`limit_angle_deg`, as
    `harness.scoring.claims.METRICS` defines them); ``initial_limit_angle_*_deg`` (extra) are the
    largest angles that survived the initial ≈1 N squeeze (`initial_limit_angle_deg`).

    The predictions use Table I's μ of ``params["material"]`` (default acrylic) under suction
    and F_s = the trials' ``suction_force_n`` (else ``params["max_force_n"]``, else 1.2 N).
    """
    out: Metrics = {}
    _put(out, "max_pinch_force_n", _peak(df, "max_squeeze_n"))
    data = pinch_dataset(df, params)
    no_suction = slice_rows(data, condition="no_suction")
    suction = slice_rows(data, condition="suction")
    lim_0 = limit_angle_deg(no_suction) if not no_suction.empty else None
    lim_s = limit_angle_deg(suction) if not suction.empty else None
    _put(out, "limit_angle_no_suction_deg", lim_0)
    _put(out, "limit_angle_suction_deg", lim_s)
    if lim_0 is not None and lim_s is not None:
        _put(out, "limit_angle_increase_deg", lim_s - lim_0)
    if not no_suction.empty:
        _put(out, "initial_limit_angle_no_suction_deg", initial_limit_angle_deg(no_suction))
    if not suction.empty:
        _put(out, "initial_limit_angle_suction_deg", initial_limit_angle_deg(suction))
    if not suction.empty:
        material = str(params.get("material", "acrylic"))
        f_s = float(params.get("max_force_n", Pump().max_force_n))
        if "suction_force_n" in suction.columns:  # the F_s each trial applied (pump scale)
            applied = [f for f in _finite(suction["suction_force_n"]) if f > 0.0]
            f_s = float(np.median(applied)) if applied else f_s
        for state in ("dynamic", "static"):
            mu = friction_coefficient(material, "suction", state)
            rmse, frac = squeeze_limit_rmse_n(suction, mu, f_s)
            _put(out, f"squeeze_limit_rmse_{state}_n", rmse)
            if state == "dynamic":
                _put(out, "frac_limits_at_or_above_dynamic_prediction", frac)
    return out


def critical_angle_from_map_deg(df: pd.DataFrame, mu: float) -> float | None:
    """Where the optimal squeeze switches from maximum to minimum on the Fig. 14 grid.

    Without suction the best pull-out is positive below α_c and 0 above it (Sec. V-B), and
    near α_c it falls linearly to 0 (eq. 7: ``F_e = 2 F_a (μ cos α - sin α)``). The switch is
    bracketed by the largest grid α with positive no-suction pull-out and the next one; inside
    that bracket it is placed where the straight line through the last two positive points
    reaches 0 (the bracket's midpoint when only one point is positive).

    Args:
        df: pinch_map rows (``vertex_angle_deg``, ``mu``, ``pullout_no_suction_n``).
        mu: The friction coefficient (must be on the grid).

    Returns:
        α_c [deg], or None when μ is not on the grid or the switch is not bracketed.
    """
    rows = slice_rows(df, mu=mu).sort_values("vertex_angle_deg")
    if rows.empty:
        return None
    alpha = rows["vertex_angle_deg"].to_numpy(dtype=float)
    pull = rows["pullout_no_suction_n"].to_numpy(dtype=float)
    holds = pull > 0.0
    if not holds[0] or holds[-1]:
        return None
    last = int(np.nonzero(holds)[0].max())
    low, high = alpha[last], alpha[last + 1]
    if last >= 1 and holds[last - 1] and pull[last - 1] > pull[last]:
        slope = (pull[last] - pull[last - 1]) / (alpha[last] - alpha[last - 1])
        return float(min(max(alpha[last] - pull[last] / slope, low), high))
    return 0.5 * (low + high)


def _pinch_map_conditioned(df: pd.DataFrame, metric: str, cond: Mapping[str, Any]):
    if metric == "critical_angle_deg":
        return critical_angle_from_map_deg(df, float(cond["mu"]))
    if metric == "min_pullout_with_suction_outside_slippery_corner_n":
        corner = (df["mu"].to_numpy(dtype=float) < float(cond["corner_mu_below"])) & (
            df["vertex_angle_deg"].to_numpy(dtype=float) < float(cond["corner_alpha_below_deg"])
        )
        values = _finite(df.loc[~corner, "pullout_suction_n"])
        return min(values) if values else None
    return None


def _pinch_map_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """pinch_map (Fig. 14, eqs. 7-8) metrics: analytic, one "engine"."""
    out: Metrics = {}
    alpha = df["vertex_angle_deg"].to_numpy(dtype=float)
    mu = df["mu"].to_numpy(dtype=float)
    alpha_c = np.degrees(np.arctan(mu))
    above = alpha > alpha_c
    if np.any(above):
        _put(
            out,
            "max_pullout_above_critical_no_suction_n",
            float(df.loc[above, "pullout_no_suction_n"].max()),
        )
    if len(mu):
        large = alpha > math.degrees(math.atan(float(mu.max())))
        rows = df[large]
        if not rows.empty:
            spread = rows.groupby("vertex_angle_deg")["pullout_suction_n"].agg(
                lambda s: float(s.max() - s.min())
            )
            _put(out, "pullout_mu_spread_large_angle_n", float(spread.max()))
    return out


def _pinch_map_default_conditions(df: pd.DataFrame) -> list[tuple[str, dict[str, Any]]]:
    return [("critical_angle_deg", {"mu": m}) for m in _unique_floats(df, "mu")]


# ----------------------------------------------------------------------------- dispatch

_Scorer = Callable[[pd.DataFrame, Mapping[str, Any]], Metrics]
_SCORERS: dict[str, _Scorer] = {
    "pvc_tube_grid": lambda df, p: _grid_metrics(df, p, rays=True),
    "mass_sweep": _mass_sweep_metrics,
    "pump_sweep": _pump_sweep_metrics,
    "tilt_5deg": _tilt_metrics,
    "suction_force_curve": _suction_curve_metrics,
    "triangle_pinch": _pinch_metrics,
    "pinch_map": _pinch_map_metrics,
    "friction_table": lambda df, p: {},
}
_CONDITIONED: dict[str, Callable[[pd.DataFrame, str, Mapping[str, Any]], float | None]] = {
    "friction_table": _friction_metric,
    "pinch_map": _pinch_map_conditioned,
}
_DEFAULT_CONDITIONS = {
    "friction_table": _friction_default_conditions,
    "pinch_map": _pinch_map_default_conditions,
}


def claim_conditions(claims: Iterable[Any]) -> dict[str, list[tuple[str, dict[str, Any]]]]:
    """The ``(metric, condition)`` pairs the claims take, per experiment.

    Args:
        claims: `harness.scoring.claims.Claim` objects (anything with ``experiment``, ``metric``,
            ``other_metric`` and ``condition``).

    Returns:
        Experiment -> list of ``(metric, condition)`` for the claims with a condition (an
        ordering claim's ``other_metric`` included).
    """
    out: dict[str, list[tuple[str, dict[str, Any]]]] = {}
    for claim in claims:
        if not claim.condition:
            continue
        for metric in (claim.metric, claim.other_metric):
            if metric is None:
                continue
            pair = (metric, dict(claim.condition))
            if pair not in out.setdefault(claim.experiment, []):
                out[claim.experiment].append(pair)
    return out


def _looks_like_acquisition(df: pd.DataFrame) -> bool:
    return {"condition", "x_m", "y_m"} <= set(df.columns)


def experiment_metrics(
    name: str,
    df: pd.DataFrame,
    params: Mapping[str, Any] | None = None,
    conditions: Sequence[tuple[str, Mapping[str, Any]]] | None = None,
) -> dict[str, Metrics]:
    """Every metric of `harness.scoring.claims.METRICS[name]` the table supports, per engine.

    Args:
        name: The experiment (e.g. ``pvc_tube_grid``). A name the paper does not have, whose
            table holds acquisition trials, gets the grid metrics (areas and gains per
            condition): a user's new grid experiment is measured the same way.
        df: Its ``trials.parquet`` table.
        params: What the table does not say, from the experiment: ``grid_step_m`` (float or
            ``(dx, dy)``; or ``grid_step_m`` and ``grid_step_y_m``) and ``mirror_x`` for the
            acquisition experiments; the pump and orifice (``max_flow_lpm``, ``max_force_n``,
            ``orifice_area_mm2``, ``pad_width_m``; RSRX defaults) for the suction curve and the
            pinch predictions; ``material`` (default acrylic) and optionally
            ``measured_friction_state`` for the pinch (`pinch_dataset`); optionally
            ``gain_threshold_pct`` (default 10) for ``mass_gain_below_threshold_kg``.
        conditions: ``(metric, condition)`` pairs to compute for conditioned metrics (Table I,
            Fig. 14), keyed `metric_key`; None computes every condition the table holds.

    Returns:
        Engine -> metric -> value (a float, or a `Series` for ``*_vs_<x>`` metrics). Extra
        metrics beyond the vocabulary: ``mass_gain_below_threshold_kg`` (mass_sweep: the
        smallest swept mass from which the gain stays below the threshold),
        ``suction_gain_pct_vs_mass{pump_scale=s}`` and ``sensitivity_pct_per_scale_vs_mass``
        (pump_sweep, Fig. 10). An experiment without a scorer, or an empty table, gives {}.

    Raises:
        KeyError: If an acquisition experiment's params lack ``grid_step_m``.
        ValueError: If the table contradicts the params (a finer grid, x < 0 when mirrored).
    """
    params = dict(params or {})
    if df is None or df.empty or "engine" not in df.columns:
        return {}
    scorer = _SCORERS.get(name)
    if scorer is None:
        if not _looks_like_acquisition(df):
            return {}

        def scorer(d, p):
            return _grid_metrics(d, p, rays=False)

    conditioned = _CONDITIONED.get(name)
    pairs: Sequence[tuple[str, Mapping[str, Any]]] = []
    if conditioned is not None:
        if conditions is not None:
            pairs = conditions
        else:
            try:
                pairs = _DEFAULT_CONDITIONS[name](df)
            except KeyError:  # a column the conditions come from is missing
                pairs = []
    result: dict[str, Metrics] = {}
    for engine in _engines(df):
        rows = df[df["engine"].astype(str) == engine]
        metrics = scorer(rows, params)
        if name in ACQUISITION_EXPERIMENTS or _looks_like_acquisition(rows):
            metrics = truncation.apply(name, rows, params, metrics)
        for metric, condition in pairs:
            try:
                value = conditioned(rows, metric, condition)
            except KeyError:  # the condition lacks a key this metric needs, or a column
                value = None
            _put(metrics, metric_key(metric, condition), value)
        result[engine] = metrics
    return result


# ----------------------------------------------------------------------------- disagreement


def _slice_label(slice_: Mapping[str, Any]) -> str:
    parts = [str(slice_["condition"])]
    if "object_mass_kg" in slice_:
        parts.append(f"{_fmt(slice_['object_mass_kg'])} kg")
    if "tilt_deg" in slice_:
        parts.append(f"tilt {_fmt(slice_['tilt_deg'])}°")
    if "pump_scale" in slice_:
        parts.append(f"pump {_fmt(slice_['pump_scale'])}x")
    return ", ".join(parts)


def acquisition_slices(df: pd.DataFrame) -> list[dict[str, Any]]:
    """The distinct (condition, mass, tilt, pump scale) slices of an acquisition table.

    Returns:
        One dict per slice with ``condition`` and each of ``object_mass_kg``, ``tilt_deg``,
        ``pump_scale`` that varies in the table.
    """
    varying = [
        c for c in ("object_mass_kg", "tilt_deg", "pump_scale") if len(_unique_floats(df, c)) > 1
    ]
    out: list[dict[str, Any]] = []
    conditions = sorted({str(c) for c in df["condition"].dropna()}) if len(df) else []
    for condition in conditions:
        rows = slice_rows(df, condition=condition)
        axes = [_unique_floats(rows, c) for c in varying]
        for values in itertools.product(*axes):
            slice_ = {"condition": condition, **dict(zip(varying, values, strict=True))}
            if not slice_rows(rows, **{k: v for k, v in slice_.items() if k != "condition"}).empty:
                out.append(slice_)
    return out


def disagreement(
    name: str,
    df: pd.DataFrame,
    params: Mapping[str, Any] | None = None,
    conditions: Sequence[tuple[str, Mapping[str, Any]]] | None = None,
    metrics: Mapping[str, Metrics] | None = None,
) -> dict[str, Any]:
    """How much the engines disagree on one experiment (not reported by the paper).

    Args:
        name: The experiment.
        df: Its trial table.
        params: As for `experiment_metrics`.
        conditions: As for `experiment_metrics`.
        metrics: `experiment_metrics` output, if already computed.

    Returns:
        ``{"engines": [...], "iou": [...], "spread": {...}}``. ``iou`` (acquisition tables
        only) has one entry per slice (`acquisition_slices`): ``{"slice", "label", "pairs":
        {"a|b": IoU}, "all": |∩ all| / |∪ all|}``. ``spread`` maps every scalar metric two or
        more engines computed to `engine_spread`.
    """
    params = dict(params or {})
    if metrics is None:
        metrics = experiment_metrics(name, df, params, conditions)
    engines = sorted(metrics) if metrics else _engines(df) if df is not None else []
    out: dict[str, Any] = {"engines": engines, "iou": [], "spread": {}}
    if df is not None and not df.empty and _looks_like_acquisition(df) and "grid_step_m" in params:
        _, mirror = _acq_setup(df, params)
        for slice_ in acquisition_slices(df):
            regions = {}
            for engine in _engines(df):
                rows = slice_rows(df[df["engine"].astype(str) == engine], **slice_)
                if not rows.empty:
                    regions[engine] = _cell_set(rows)
            if len(regions) < 2:
                continue
            pairs = {
                f"{a}|{b}": region_iou(regions[a], regions[b], mirror)
                for a, b in itertools.combinations(sorted(regions), 2)
            }
            inter = set.intersection(*regions.values())
            union = set.union(*regions.values())
            overall = region_iou(inter, union, mirror) if union else 1.0
            out["iou"].append(
                {"slice": slice_, "label": _slice_label(slice_), "pairs": pairs, "all": overall}
            )
    names = sorted({k for m in metrics.values() for k, v in m.items() if not isinstance(v, list)})
    for metric in names:
        values = {e: m.get(metric) for e, m in metrics.items()}
        values = {e: v for e, v in values.items() if v is not None}
        if len(values) >= 2:
            out["spread"][metric] = engine_spread(values)
    return out
