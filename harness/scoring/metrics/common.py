"""What every metric module builds on: keys, grid steps, table slicing, series, spread.

`metric_key` (a metric on one claim condition), `grid_steps_m` and the grid-step check against a
table, `slice_rows`, `reduce_series` (the scalar a trend claim scores), `engine_spread` and
`scalar_metrics`, plus the private helpers that several modules of `harness.scoring.metrics` share
(``_put``, ``_peak``, ``_finite``, ``_unique_floats``, ``_acq_setup``, ...). Inside the package,
imports go: common < regions < acquisition; common < suction_curve, friction, pinch; those <
dispatch < disagreement.

Conventions of the whole package (Stuart et al., IEEE T-RO 2019, Secs. IV-V):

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
- Resolutions (`RESOLUTION_KEY`): a metric that counts grid cells or bisection steps also
  records what its sampling resolves, in its own unit: one mirrored cell pair for an area, the
  gain that one cell pair makes for a gain, the last bracket of the bisection for a ray's
  reach. ``metrics[RESOLUTION_KEY][name]`` holds it; `harness.scoring.claims.evaluate_claim`
  takes it as the smallest change that counts.
- A metric a table cannot support (a column or a sweep point missing) is absent from the
  result, which scores ``not_run``. Missing data never becomes a number.

SI units throughout, in the names (``_m2``, ``_kg``, ``_n``, ``_deg`` for angles as published).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

Series = list[tuple[float, float]]
"""A ``*_vs_<x>`` metric: ``(x, value)`` pairs sorted by x."""

Metrics = dict[str, Any]
"""Metric name -> float or `Series`; plus `RESOLUTION_KEY` -> {metric name -> resolution}."""

RESOLUTION_KEY = "resolution"
"""The entry of an engine's metrics that maps a metric to what its sampling resolves."""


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


def _engines(df: pd.DataFrame) -> list[str]:
    if "engine" not in df.columns:
        return []
    return sorted({str(e) for e in df["engine"].dropna()})


# ----------------------------------------------------------------------------- grid steps


def _check_step(df: pd.DataFrame, grid_step_m: float | Sequence[float]) -> None:
    """Raise if the table's grid is finer than the given step (a wrong step, not a guess)."""
    for column, step in zip(("x_m", "y_m"), grid_steps_m(grid_step_m), strict=True):
        values = _unique_floats(df, column)
        if len(values) > 1:
            spacing = min(b - a for a, b in itertools.pairwise(values))
            if spacing < step * (1.0 - 1e-6):
                raise ValueError(
                    f"grid step {step:.4g} m is larger than the table's {column} spacing "
                    f"{spacing:.4g} m"
                )


def _acq_setup(df: pd.DataFrame, params: Mapping[str, Any]) -> tuple[tuple[float, float], bool]:
    if "grid_step_m" not in params:
        raise KeyError("grid_step_m")
    step = params["grid_step_m"]
    if params.get("grid_step_y_m") is not None and isinstance(step, int | float):
        step = (float(step), float(params["grid_step_y_m"]))
    steps = grid_steps_m(step)
    _check_step(df, steps)
    return steps, bool(params.get("mirror_x", False))


# ----------------------------------------------------------------------------- metric tables


def _put(out: Metrics, name: str, value: float | Series | None) -> None:
    if value is None:
        return
    if isinstance(value, list):
        if value:
            out[name] = sorted(value)
        return
    out[name] = float(value)


def _put_resolution(out: Metrics, name: str, value: float | None) -> None:
    """Records what metric ``name``'s sampling resolves (module docstring)."""
    if value is not None and not math.isnan(value):
        out.setdefault(RESOLUTION_KEY, {})[name] = float(value)


def cell_pair_area_m2(steps: tuple[float, float], mirror: bool) -> float:
    """One mirrored cell pair of a region: the smallest area change its grid resolves [m^2]."""
    return steps[0] * steps[1] * (2.0 if mirror else 1.0)


def gain_resolution_pct(cell_m2: float, area_without_m2: float | None) -> float | None:
    """The gain one cell pair makes over the region without the effect [%]; inf if empty."""
    if area_without_m2 is None:
        return None
    return math.inf if area_without_m2 <= 0.0 else 100.0 * cell_m2 / area_without_m2


def _peak(df: pd.DataFrame, *columns: str) -> float | None:
    for column in columns:
        if column in df.columns:
            values = _finite(df[column])
            if values:
                return float(max(values))
    return None


def _looks_like_acquisition(df: pd.DataFrame) -> bool:
    return {"condition", "x_m", "y_m"} <= set(df.columns)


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
