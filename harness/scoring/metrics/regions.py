"""Grasp regions of the acquisition grids (Sec. IV, Figs. 7-11) and their comparisons.

Region cells and areas (a cell is in the region when at least half of its trials succeeded;
mirrored grids count x > 0 twice), suction and drag gains (Sec. IV-A), ray reach along 12 and 30
degrees (Fig. 7), the IoU of two regions (engine agreement), two-finger cells and their distance
to the region's edge (Sec. IV-D, Fig. 11). Conventions: `harness.scoring.metrics.common`.

Searched regions and rays (`harness.runs.rounds`): a table may hold ray samples (rows with
``ray_angle_deg``), which `grid_rows` leaves out of every region and `bisection_reach_m`
measures; a refined grid (``sweep.grid.refine``) holds only the points its search sampled, and
`refined_region_table` adds the others, classified by the corners of their smallest sampled
cell (`harness.runs.sampling.classify_region`), so that every region metric counts the refined
lattice exactly as it counts a dense grid.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
import pandas as pd

from suctionbench.harness.runs.sampling import (
    classify_region,
    lattice_coordinate_m,
    ray_reach_from_samples,
)
from suctionbench.harness.scoring.metrics.common import grid_steps_m, slice_rows

_DECIMALS = 9  # coordinates are rounded to 1e-9 m (as `harness.runs.schema.Range.values` does)
_SUCCESS_OUTCOMES = frozenset({"power_grasp", "two_finger_grasp"})
RAY_ANGLE_COLUMN = "ray_angle_deg"
"""The column that marks a ray sample (`harness.runs.rounds.RayTrial`); NaN on grid rows."""
RAY_RADIUS_COLUMN = "ray_radius_m"
SLICE_COLUMNS = ("engine", "condition", "object_mass_kg", "pump_scale", "tilt_deg")
"""The columns that tell one region of an acquisition table from another."""
INFERRED_OUTCOMES = ("inferred_inside", "inferred_outside")
"""Outcomes of the lattice points a refined search did not sample (`refined_region_table`)."""


def _success(df: pd.DataFrame) -> np.ndarray:
    """Per-row success: the ``success`` column, else ``outcome`` in power/two-finger grasp."""
    if "success" in df.columns:
        return df["success"].fillna(False).to_numpy(dtype=bool)
    return df["outcome"].isin(_SUCCESS_OUTCOMES).to_numpy(dtype=bool)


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


# ----------------------------------------------------------------------------- searched tables


def _ray_mask(df: pd.DataFrame) -> np.ndarray:
    if RAY_ANGLE_COLUMN not in df.columns:
        return np.zeros(len(df), dtype=bool)
    return pd.to_numeric(df[RAY_ANGLE_COLUMN], errors="coerce").notna().to_numpy()


def grid_rows(df: pd.DataFrame) -> pd.DataFrame:
    """The rows of an acquisition table that sample its grid (ray samples left out)."""
    mask = _ray_mask(df)
    return df if not mask.any() else df[~mask]


def ray_rows(df: pd.DataFrame) -> pd.DataFrame:
    """The ray samples of an acquisition table (`harness.runs.rounds.RayTrial` rows)."""
    return df[_ray_mask(df)]


def refined_region_table(
    df: pd.DataFrame, x0_m: float, y0_m: float, step_m: float, coarse_step_m: float
) -> pd.DataFrame:
    """A refined grid's table with every lattice point its search did not sample added.

    Each region (one slice: `SLICE_COLUMNS`) is classified on its own: a sampled point is in
    the region when at least half of its trials succeeded; a point not sampled takes the
    class of the corners of the smallest sampled cell that holds it (cells classified by
    their corners, `harness.runs.sampling.classify_region`, not marching squares). Added rows
    have the slice's columns, ``x_m``, ``y_m``, ``success`` and an ``outcome`` of
    ``inferred_inside`` or ``inferred_outside``; every other column is missing (NaN).

    Args:
        df: Grid rows of an acquisition table (`grid_rows`).
        x0_m: The grid's x start (lattice index 0) [m].
        y0_m: The grid's y start [m].
        step_m: The resolution (the grid's step) [m].
        coarse_step_m: The step of the search's first lattice [m].

    Returns:
        The sampled rows, then the added ones (by slice, then x, then y).
    """
    if df.empty:
        return df
    coarse = int(round(coarse_step_m / step_m))
    keys = [c for c in SLICE_COLUMNS if c in df.columns]
    i = np.rint((df["x_m"].to_numpy(dtype=float) - x0_m) / step_m).astype(int)
    j = np.rint((df["y_m"].to_numpy(dtype=float) - y0_m) / step_m).astype(int)
    frame = pd.DataFrame({"i": i, "j": j, "ok": _success(df).astype(float)}, index=df.index)
    added: list[dict] = []
    for values, group in df.groupby(keys, sort=True, dropna=False) if keys else [((), df)]:
        cells = frame.loc[group.index].groupby(["i", "j"], sort=True)["ok"].mean()
        samples = {(int(a), int(b)): bool(v >= 0.5) for (a, b), v in cells.items()}
        base = dict(zip(keys, values if isinstance(values, tuple) else (values,), strict=True))
        for point, inside in sorted(classify_region(samples, coarse).items()):
            if point in samples:
                continue
            added.append(
                {
                    **base,
                    "x_m": lattice_coordinate_m(x0_m, step_m, point[0]),
                    "y_m": lattice_coordinate_m(y0_m, step_m, point[1]),
                    "success": inside,
                    "outcome": INFERRED_OUTCOMES[0] if inside else INFERRED_OUTCOMES[1],
                }
            )
    if not added:
        return df
    return pd.concat([df, pd.DataFrame(added)], ignore_index=True)


def region_table(df: pd.DataFrame, params) -> pd.DataFrame:
    """The grid rows of an acquisition table as the region metrics count them: ray samples
    left out, and a refined grid (params ``refine_coarse_step_m``) filled in
    (`refined_region_table`)."""
    rows = grid_rows(df)
    coarse = params.get("refine_coarse_step_m")
    if coarse is None:
        return rows
    step = grid_steps_m(params["grid_step_m"])[0]
    return refined_region_table(
        rows, float(params.get("grid_x0_m", 0.0)), float(params.get("grid_y0_m", 0.0)), step,
        float(coarse),
    )  # fmt: skip


def _ray_samples(df: pd.DataFrame, angle_deg: float) -> pd.Series | None:
    """Radius -> fraction of successful trials of one ray's bisection samples, or None."""
    if df.empty or RAY_ANGLE_COLUMN not in df.columns:
        return None
    angles = pd.to_numeric(df[RAY_ANGLE_COLUMN], errors="coerce").to_numpy(dtype=float)
    rows = df[np.isclose(angles, angle_deg, rtol=0.0, atol=1e-9)]
    if rows.empty:
        return None
    frame = pd.DataFrame(
        {"r": np.round(rows[RAY_RADIUS_COLUMN].to_numpy(dtype=float), _DECIMALS),
         "ok": _success(rows).astype(float)}
    )  # fmt: skip
    return frame.groupby("r", sort=True)["ok"].mean()


def bisection_step_m(df: pd.DataFrame, angle_deg: float) -> float | None:
    """What one ray's bisection resolves: its last bracket, from the reach to the nearest
    failed radius beyond it [m] (1.25 mm for a 0.16 m bracket halved to 2 mm or less).

    Returns:
        The bracket width [m]; None without samples or without a failed radius beyond the reach
        (the search stopped at its limit).
    """
    per_radius = _ray_samples(df, angle_deg)
    if per_radius is None:
        return None
    reach = ray_reach_from_samples({float(r): bool(v >= 0.5) for r, v in per_radius.items()})
    beyond = [float(r) for r, v in per_radius.items() if v < 0.5 and float(r) > reach]
    return round(min(beyond) - reach, _DECIMALS) if beyond else None


def bisection_reach_m(df: pd.DataFrame, angle_deg: float) -> float | None:
    """The reach of one slice along one ray, from its bisection samples (Sec. IV-A, Fig. 7).

    A radius is a success when at least half of its trials succeeded; the reach is the
    largest successful radius (`harness.runs.sampling.ray_reach_from_samples`), 0 when none
    succeeded.

    Args:
        df: Ray samples of one engine and condition (and mass, pump scale, tilt).
        angle_deg: The ray [deg].

    Returns:
        The reach [m]; None when the table has no samples on that ray.
    """
    per_radius = _ray_samples(df, angle_deg)
    if per_radius is None:
        return None
    return ray_reach_from_samples({float(r): bool(v >= 0.5) for r, v in per_radius.items()})
