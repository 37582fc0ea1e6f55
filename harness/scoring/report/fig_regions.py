"""Figures of the grasp-region experiments (Sec. IV): Figs. 7, 9, 10 and 11.

- ``fig07``: the PVC tube grid outcomes per engine and condition with the 12° and 30° rays
  (Sec. IV-A);
- ``fig09``: region area vs mass, with and without suction, per engine (Sec. IV-B);
- ``fig10``: suction gain vs mass per pump scale (Sec. IV-C);
- ``fig11``: aligned vs 5° tilted regions, two-finger grasps marked (Sec. IV-D).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure

from suctionbench.harness.scoring.metrics import (
    pump_gain_table,
    region_cells,
    slice_rows,
    two_finger_cells,
)
from suctionbench.harness.scoring.metrics.regions import ray_rows, region_table
from suctionbench.harness.scoring.report.canvas import _color, _new_figure, _not_run
from suctionbench.harness.scoring.report.common import (
    _engines_of,
    _fmt,
    _grid_step,
    _mirrored_cells,
    _params,
    _table,
)
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.scoring.run_data import RunData
from suctionbench.harness.scoring.truncation import truncated_conditions

_OUTCOME_COLORS = (
    ("power_grasp", "#1f5fbf"),
    ("two_finger_grasp", "#d62728"),
    ("pinch", "#ff9f1c"),
    ("unsettled", "#8c6d31"),
    ("pushed_away", "#bdbdbd"),
    ("missed", "#f2f2f2"),
    ("diverged", "#000000"),
    ("starts_inside_hand", "#7b5aa6"),  # not a start: the object overlaps the open hand
    ("error", "#c51bc5"),
    ("inferred_inside", "#9dbbe6"),  # not sampled by a search: inside its sampled neighbours
    ("inferred_outside", "#fbfbfb"),
)
_CONDITION_LABELS = {
    "no_hydro": "no hydrodynamics",
    "drag": "drag",
    "drag_suction": "drag + suction",
}


def _outcome_image(cells_df: pd.DataFrame, mirror: bool, step: tuple[float, float]):
    """(codes image transposed for imshow, extent) of the majority outcome of each cell."""
    codes = {name: i for i, (name, _) in enumerate(_OUTCOME_COLORS)}
    df = cells_df.copy()
    df["x_m"] = np.round(df["x_m"].astype(float), 9)
    df["y_m"] = np.round(df["y_m"].astype(float), 9)
    mode = df.groupby(["x_m", "y_m"])["outcome"].agg(lambda s: s.value_counts().index[0])
    cells = mode.reset_index()
    cells = _mirrored_cells(cells, mirror)
    dx, dy = step
    x0, y0 = cells["x_m"].min(), cells["y_m"].min()
    ix = np.rint((cells["x_m"] - x0) / dx).astype(int)
    iy = np.rint((cells["y_m"] - y0) / dy).astype(int)
    image = np.full((iy.max() + 1, ix.max() + 1), np.nan)
    image[iy, ix] = [codes.get(str(o), codes["error"]) for o in cells["outcome"]]
    extent = (x0 - dx / 2, x0 + (ix.max() + 0.5) * dx, y0 - dy / 2, y0 + (iy.max() + 0.5) * dy)
    return image, extent


def _draw_outcomes(ax, rows: pd.DataFrame, mirror: bool, step: tuple[float, float]) -> None:
    image, extent = _outcome_image(rows, mirror, step)
    cmap = ListedColormap([c for _, c in _OUTCOME_COLORS]).with_extremes(bad="white")
    ax.imshow(
        np.ma.masked_invalid(image),
        origin="lower",
        extent=[v * 100 for v in extent],
        cmap=cmap,
        vmin=-0.5,
        vmax=len(_OUTCOME_COLORS) - 0.5,
        interpolation="nearest",
    )
    ax.set_aspect("equal")


_LEGEND = (
    "blue power, red two-finger, orange pinch, brown unsettled, grey pushed, white missed,\n"
    "purple starts inside the open hand; light blue / near-white: not sampled by the search,\n"
    "inside / outside its neighbours"
)


def _fig07(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    return draw_regions(
        run,
        report,
        "pvc_tube_grid",
        "Fig. 7: PVC tube grid outcomes",
        "paper +34 % (Sec. IV-A)",
        rays_deg=(12.0, 30.0),
    )


def draw_regions(
    run: RunData,
    report: CheckReport,
    name: str,
    title: str,
    paper_gain: str = "",
    rays_deg: tuple[float, ...] = (),
) -> tuple[Figure, str]:
    """The outcome of every grid cell of acquisition experiment `name`, one panel per engine
    and condition, with each panel's area, the rays `rays_deg` and the bisection samples;
    the title gives the suction gain per engine beside `paper_gain`."""
    df = _table(run, name)
    params = _params(run, name)
    step = _grid_step(params)
    rays = ray_rows(df) if df is not None else None
    if df is not None and step is not None:
        df = region_table(df, params)
    if df is None or step is None:
        fig = _new_figure(7.5, 4.5)
        ax = fig.add_subplot()
        _not_run(ax, "not run" if df is None else "not run: grid step unknown")
        ax.set_axis_off()
        fig.suptitle(f"{title}: not run", fontsize=10)
        return fig, "not run"
    mirror = bool(params.get("mirror_x", False))
    engines = _engines_of(df)
    conditions = [c for c in ("no_hydro", "drag", "drag_suction") if c in set(df["condition"])]
    x_span = 2 * float(df["x_m"].abs().max()) if mirror else float(np.ptp(df["x_m"]))
    aspect = (float(np.ptp(df["y_m"])) + step[1]) / max(x_span + step[0], 1e-9)
    fig = _new_figure(
        3.3 * max(len(conditions), 1) + 1.0, (3.0 * aspect + 0.9) * len(engines) + 1.1
    )
    metrics = report.metrics.get(name, {})
    reach = 100 * max(float(df["x_m"].abs().max()), float(df["y_m"].max()), 1e-3) * 1.05
    for i, engine in enumerate(engines):
        for j, condition in enumerate(conditions):
            ax = fig.add_subplot(len(engines), len(conditions), i * len(conditions) + j + 1)
            rows = slice_rows(df[df["engine"] == engine], condition=condition)
            if rows.empty:
                _not_run(ax)
                continue
            _draw_outcomes(ax, rows, mirror, step)
            samples = slice_rows(rays[rays["engine"] == engine], condition=condition)
            if not samples.empty:  # the bisection's trials (sweep.rays): filled where held
                held = samples["success"].fillna(False).to_numpy(dtype=bool)
                for sign in (1, -1) if mirror else (1,):
                    x = sign * samples["x_m"].to_numpy() * 100
                    y = samples["y_m"].to_numpy() * 100
                    ax.scatter(x[held], y[held], s=6, c="k", zorder=3)
                    ax.scatter(x[~held], y[~held], s=6, facecolors="none", edgecolors="k",
                               linewidths=0.5, zorder=3)  # fmt: skip
            for angle in rays_deg:
                a = math.radians(angle)
                for sign in (1, -1) if mirror else (1,):
                    ax.plot(
                        [0, sign * reach * math.cos(a)],
                        [0, reach * math.sin(a)],
                        "k-",
                        lw=0.8,
                        alpha=0.7,
                    )
            key = {"no_hydro": "area_none_m2"}.get(condition, f"area_{condition}_m2")
            area = metrics.get(engine, {}).get(key)
            cut = condition in truncated_conditions(metrics.get(engine, {}))
            area_text = (
                "area: the region touches the grid's edge"
                if area is None and cut
                else f"area {_fmt(None if area is None else area * 1e4, 3)} cm²"
            )
            ax.set_title(
                f"{engine}: {_CONDITION_LABELS.get(condition, condition)}\n{area_text}",
                fontsize=8,
            )
            ax.tick_params(labelsize=7)
            if j == 0:
                ax.set_ylabel("y [cm]", fontsize=8)
            if i == len(engines) - 1:
                ax.set_xlabel("x [cm]", fontsize=8)
    gains = ", ".join(
        f"{e} {_fmt(metrics.get(e, {}).get('suction_gain_pct'), 3)} %" for e in engines
    )
    rays = f", {' and '.join(f'{a:g}°' for a in rays_deg)} rays" if rays_deg else ""
    paper = f"{paper_gain}; " if paper_gain else ""
    fig.suptitle(
        f"{title}{rays}\n{_LEGEND}\nsuction gain: {paper}{gains}",
        fontsize=8,
    )
    fig.subplots_adjust(top=1.0 - 1.45 / fig.get_figheight(), hspace=0.6)
    return fig, ""


def _fig09(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    fig = _new_figure(7.5, 4.8)
    ax = fig.add_subplot()
    metrics = report.metrics.get("mass_sweep", {})
    note = ""
    if not metrics:
        _not_run(ax)
        note = "not run"
    for i, (engine, m) in enumerate(sorted(metrics.items())):
        for metric, style, label in (
            ("area_no_suction_m2_vs_mass", "-o", "no suction"),
            ("area_suction_m2_vs_mass", "--s", "suction"),
        ):
            series = m.get(metric)
            if series:
                xs, ys = zip(*series, strict=True)
                ax.plot(
                    xs,
                    np.array(ys) * 1e4,
                    style,
                    color=_color(engine, i),
                    mfc="none",
                    label=f"{engine}, {label}",
                )
    ax.axvline(2.0, color="0.4", ls=":", lw=1)
    ax.text(
        2.0,
        0.97,
        " paper: no notable effect of\n suction above 2 kg (Fig. 9)",
        fontsize=7,
        va="top",
        transform=ax.get_xaxis_transform(),
    )
    ax.axvline(0.1, color="0.6", ls=":", lw=1)
    ax.text(
        0.1, 0.03, " paper: plateau below 100 g", fontsize=7, transform=ax.get_xaxis_transform()
    )
    ax.set_xscale("log")
    ax.set_xlim(0.03, 15)
    ax.set_xlabel("object mass [kg]")
    ax.set_ylabel("grasp region area [cm²]")
    ax.set_title("Fig. 9: region area vs mass, 6 cm cylinder, ± suction", fontsize=10)
    if ax.get_legend_handles_labels()[0]:  # an engine without a mass series draws no line
        ax.legend(fontsize=7, ncol=2, loc="lower left")
    ax.grid(alpha=0.3, which="both")
    return fig, note


def _fig10(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    df = _table(run, "pump_sweep")
    params = _params(run, "pump_sweep")
    step = _grid_step(params)
    if df is not None and step is not None:
        df = region_table(df, params)
    engines = _engines_of(df) if df is not None and step is not None else []
    fig = _new_figure(max(4.0 * len(engines), 7.5), 4.6)
    if not engines:
        ax = fig.add_subplot()
        _not_run(ax, "not run" if df is None else "not run: grid step unknown")
        ax.set_title("Fig. 10: suction gain vs mass per pump scale", fontsize=10)
        return fig, "not run"
    mirror = bool(params.get("mirror_x", False))
    first = None
    for i, engine in enumerate(engines):
        ax = fig.add_subplot(1, len(engines), i + 1, sharey=first)
        first = first or ax
        table = pump_gain_table(df[df["engine"] == engine], step, mirror)
        for k, (scale, series) in enumerate(sorted(table.items())):
            pts = [(m, g) for m, g in series if math.isfinite(g)]
            if pts:
                xs, ys = zip(*pts, strict=True)
                ax.plot(xs, ys, "-o", color=f"C{k}", ms=4, label=f"{scale:g}x")
        ax.axvspan(0.5, 2.0, color="0.85", alpha=0.6, lw=0)
        ax.text(
            0.5,
            0.97,
            " paper: most\n sensitive\n 0.5–2 kg",
            fontsize=7,
            va="top",
            transform=ax.get_xaxis_transform(),
        )
        ax.set_xscale("log")
        ax.set_xlabel("object mass [kg]")
        ax.set_title(engine, fontsize=9)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.grid(alpha=0.3, which="both")
        ax.legend(title="pump", fontsize=7, title_fontsize=7)
    first.set_ylabel("suction gain [%]")
    fig.suptitle("Fig. 10: suction gain vs mass per pump scale (RSRX pump = 1x)", fontsize=10)
    return fig, ""


def _membership(rows: pd.DataFrame, mirror: bool, step: tuple[float, float]):
    cells = _mirrored_cells(region_cells(rows), mirror)
    dx, dy = step
    x0, y0 = cells["x_m"].min(), cells["y_m"].min()
    ix = np.rint((cells["x_m"] - x0) / dx).astype(int).to_numpy()
    iy = np.rint((cells["y_m"] - y0) / dy).astype(int).to_numpy()
    z = np.zeros((iy.max() + 3, ix.max() + 3))
    z[iy + 1, ix + 1] = cells["in_region"].to_numpy(dtype=float)
    xs = x0 + (np.arange(z.shape[1]) - 1) * dx
    ys = y0 + (np.arange(z.shape[0]) - 1) * dy
    return xs, ys, z


def _fig11(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    df = _table(run, "tilt_5deg")
    params = _params(run, "tilt_5deg")
    step = _grid_step(params)
    if df is not None and step is not None:
        df = region_table(df, params)
    engines = _engines_of(df) if df is not None and step is not None else []
    fig = _new_figure(max(4.0 * len(engines), 7.5), 4.8)
    if not engines:
        ax = fig.add_subplot()
        _not_run(ax, "not run" if df is None else "not run: grid step unknown")
        ax.set_title("Fig. 11: aligned vs tilted regions", fontsize=10)
        return fig, "not run"
    mirror = bool(params.get("mirror_x", False))
    tilts = sorted({round(float(t), 9) for t in df["tilt_deg"]}) if "tilt_deg" in df else [0.0]
    metrics = report.metrics.get("tilt_5deg", {})
    for i, engine in enumerate(engines):
        ax = fig.add_subplot(1, len(engines), i + 1)
        rows_e = df[df["engine"] == engine]
        for tilt in tilts:
            color = "tab:blue" if abs(tilt) < 1e-9 else "black"
            for condition, ls in (("drag", "-"), ("drag_suction", "--")):
                rows = slice_rows(rows_e, condition=condition, tilt_deg=tilt)
                if rows.empty:
                    continue
                xs, ys, z = _membership(rows, mirror, step)
                if z.max() > 0.0:
                    ax.contour(
                        xs * 100,
                        ys * 100,
                        z,
                        levels=[0.5],
                        colors=[color],
                        linestyles=[ls],
                        linewidths=3.0 if abs(tilt) < 1e-9 else 1.3,  # aligned shows beneath
                        alpha=0.55 if abs(tilt) < 1e-9 else 1.0,
                    )
            if abs(tilt) >= 1e-9:
                cells = two_finger_cells(slice_rows(rows_e, tilt_deg=tilt))
                if not cells.empty:
                    x = cells["x_m"].to_numpy()
                    y = cells["y_m"].to_numpy()
                    if mirror:
                        side = x > 1e-9
                        x, y = np.concatenate([x, -x[side]]), np.concatenate([y, y[side]])
                    ax.plot(x * 100, y * 100, "*", color="red", ms=9, ls="none")
        m = metrics.get(engine, {})
        ax.set_title(
            f"{engine}: gain aligned {_fmt(m.get('suction_gain_pct_aligned'), 3)} %, "
            f"tilted {_fmt(m.get('suction_gain_pct_tilted'), 3)} %",
            fontsize=8,
        )
        ax.set_aspect("equal")
        ax.set_xlabel("x [cm]")
        ax.grid(alpha=0.3)
    fig.axes[0].set_ylabel("y [cm]")
    fig.suptitle(
        "Fig. 11: blue aligned, black 5° tilted; solid no suction, dashed suction; "
        "red * two-finger grasps\npaper: suction enlarges both, less when tilted "
        "(Sec. IV-D)",
        fontsize=9,
    )
    fig.subplots_adjust(top=0.8)
    return fig, ""
