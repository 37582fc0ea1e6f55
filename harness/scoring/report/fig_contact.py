"""Figures of the contact finding: `harness.contact_study`'s report.

- `draw_gain_vs_gap`: PVC suction gain (Sec. IV-A) against the pad's resting gap on the tube
  under 1 N (eq. 5's gap, Sec. III-B), one marker per engine and contact setting;
- `draw_outlines`: one panel per condition, every engine's grasp-region outline over the
  others, solid with default contact, dashed with matched, drawn as the paper's Fig. 7 draws
  its regions (outlines, mirrored about x = 0 when the grid is).

A region's outline is the 0.5 level of its 0/1 membership grid (`membership_grid`): the cells
the metrics count (`harness.scoring.metrics.regions.region_table`: a refined search's lattice
points classified by the corners of their cells), with a ring of outside cells around them, so
that the contour closes and runs half-way between a cell in the region and one out of it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import contourpy
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from suctionbench.harness.scoring.metrics import region_cells, slice_rows
from suctionbench.harness.scoring.metrics.regions import region_table
from suctionbench.harness.scoring.report.canvas import _color, _new_figure, _not_run
from suctionbench.harness.scoring.report.common import _grid_step, _mirrored_cells

CONDITIONS = ("no_hydro", "drag", "drag_suction")
_CONDITION_LABELS = {
    "no_hydro": "no hydrodynamics",
    "drag": "drag",
    "drag_suction": "drag + suction",
}
_LINESTYLES = {"default": "solid", "matched": "dashed"}
_LINE_LOOKS = {
    "default": {"linewidths": 3.2, "alpha": 0.45, "zorder": 2},
    "matched": {"linewidths": 1.4, "alpha": 1.0, "zorder": 3},
}
"""A wide pale default line under a thin dashed matched one: both seen where they coincide."""
_MARKERS = {"default": "o", "matched": "s"}


def membership_grid(
    cells: pd.DataFrame, step_m: tuple[float, float], mirror_x: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The 0/1 membership of a region on its lattice, with a ring of outside cells around it.

    Args:
        cells: `region_cells` of one slice (``x_m``, ``y_m``, ``in_region``).
        step_m: The lattice step ``(dx, dy)`` [m].
        mirror_x: Mirror the cells at x > 0 to -x (the region of a mirrored grid, Fig. 7).

    Returns:
        ``(x_m, y_m, grid)``: the cell-centre coordinates of the columns and rows [m] and the
        membership, ``grid[j, i]`` 1.0 when the cell at ``(x_m[i], y_m[j])`` is in the region;
        lattice points the table lacks, and the ring, are 0.
    """
    dx, dy = step_m
    cells = _mirrored_cells(cells[["x_m", "y_m", "in_region"]], mirror_x)
    x0, y0 = float(cells["x_m"].min()) - dx, float(cells["y_m"].min()) - dy
    ix = np.rint((cells["x_m"].to_numpy(dtype=float) - x0) / dx).astype(int)
    iy = np.rint((cells["y_m"].to_numpy(dtype=float) - y0) / dy).astype(int)
    grid = np.zeros((iy.max() + 2, ix.max() + 2))
    grid[iy, ix] = cells["in_region"].to_numpy(dtype=float)
    return x0 + dx * np.arange(grid.shape[1]), y0 + dy * np.arange(grid.shape[0]), grid


def outline_lines(x_m: np.ndarray, y_m: np.ndarray, grid: np.ndarray) -> list[np.ndarray]:
    """The closed 0.5-level lines of a membership grid (matplotlib's contour algorithm).

    Returns:
        One ``(n, 2)`` array of ``(x, y)`` [m] per closed outline (a region in pieces has more
        than one, a region with a hole one more for the hole); none for an empty region.
    """
    generator = contourpy.contour_generator(
        x_m, y_m, grid, name="mpl2014", line_type=contourpy.LineType.SeparateCode
    )
    points, _codes = generator.lines(0.5)
    return [np.asarray(line) for line in points]


def slice_regions(
    table: pd.DataFrame | None, params: Mapping[str, Any]
) -> dict[tuple[str, str], pd.DataFrame]:
    """(engine, condition) -> `region_cells` of a PVC grid as the metrics count it."""
    if table is None or table.empty:
        return {}
    rows = region_table(table, params)
    out = {}
    for engine in sorted({str(e) for e in rows["engine"].dropna()}):
        for condition in CONDITIONS:
            part = slice_rows(rows[rows["engine"].astype(str) == engine], condition=condition)
            if not part.empty:
                out[(engine, condition)] = region_cells(part)
    return out


def draw_outlines(
    runs: Mapping[str, tuple[pd.DataFrame | None, Mapping[str, Any]]],
) -> tuple[Figure, str]:
    """One panel per condition, every engine's outline per setting (solid default, dashed matched).

    Args:
        runs: Setting -> (PVC grid table, its params) of each contact setting's run.

    Returns:
        The figure and a note ("" when drawn with data).
    """
    fig = _new_figure(4.0 * len(CONDITIONS), 3.6)
    drawn = 0
    engines: set[str] = set()
    axes = [fig.add_subplot(1, len(CONDITIONS), 1)]
    axes += [
        fig.add_subplot(1, len(CONDITIONS), j + 1, sharex=axes[0], sharey=axes[0])
        for j in range(1, len(CONDITIONS))
    ]  # one scale: the regions of the three conditions compare across panels too
    for setting, (table, params) in runs.items():
        step = _grid_step(params)
        if step is None:
            continue
        mirror = bool(params.get("mirror_x", False))
        for (engine, condition), cells in slice_regions(table, params).items():
            ax = axes[CONDITIONS.index(condition)]
            x, y, grid = membership_grid(cells, step, mirror)
            engines.add(engine)
            if not grid.any():
                continue
            ax.contour(
                100 * x, 100 * y, grid, levels=[0.5], colors=[_color(engine)],
                linestyles=_LINESTYLES.get(setting, "dotted"), **_LINE_LOOKS.get(setting, {}),
            )  # fmt: skip
            drawn += 1
    for ax, condition in zip(axes, CONDITIONS, strict=True):
        ax.set_title(_CONDITION_LABELS[condition], fontsize=10)
        ax.set_xlabel("x [cm]")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y [cm]")
    if not drawn:
        for ax in axes:
            _not_run(ax)
    handles = [Line2D([], [], color=_color(e), lw=2, label=e) for e in sorted(engines)]
    handles += [
        Line2D(
            [],
            [],
            color="0.3",
            ls=ls,
            lw=_LINE_LOOKS[s]["linewidths"],
            alpha=_LINE_LOOKS[s]["alpha"],
            label=f"{s} contact",
        )  # fmt: skip
        for s, ls in _LINESTYLES.items()
        if s in runs
    ]
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle("PVC tube grasp regions (Fig. 7 style outlines): default vs matched contact")
    fig.subplots_adjust(bottom=0.22, top=0.86, wspace=0.25)
    return fig, "" if drawn else "not run"


def draw_gain_vs_gap(table: pd.DataFrame, surface: str) -> tuple[Figure, str]:
    """PVC suction gain [%] against the resting gap [mm] on `surface` at 1 N, per engine x setting.

    Args:
        table: `harness.scoring.report.contact.study_table`.
        surface: The probe surface the gaps are on (for the axis label).

    Returns:
        The figure and a note ("" when at least one marker was drawn).
    """
    fig = _new_figure(6.5, 4.5)
    ax = fig.add_subplot()
    drawn = 0
    for row in table.to_dict("records"):
        engine = row["engine"]
        points = {}
        for setting, marker in _MARKERS.items():
            gap, gain = row[f"gap_{setting}_m"], row[f"gain_{setting}_pct"]
            if not (np.isfinite(gap) and np.isfinite(gain)):
                continue
            points[setting] = (1e3 * gap, gain)
            ax.plot(
                [1e3 * gap], [gain], marker=marker, ms=9, ls="none", color=_color(engine),
                mfc=_color(engine) if setting == "default" else "none", mew=2,
                label=f"{engine}, {setting}",
            )  # fmt: skip
            drawn += 1
        if len(points) == 2:
            (x0, y0), (x1, y1) = points["default"], points["matched"]
            ax.annotate(
                "", (x1, y1), (x0, y0),
                arrowprops={"arrowstyle": "->", "color": _color(engine), "alpha": 0.6},
            )  # fmt: skip
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel(f"resting gap of the orifice on the {surface} under 1 N [mm] (< 0: in it)")
    ax.set_ylabel("PVC suction gain [%]")
    ax.grid(alpha=0.3)
    if drawn:
        ax.legend(fontsize=8)
    else:
        _not_run(ax)
    ax.set_title("PVC suction gain vs resting gap: filled default, open matched contact")
    fig.tight_layout()
    return fig, "" if drawn else "not run"
