"""The report of a run: ``report.md`` and one PNG per paper figure, in the run directory.

`write_report(run_dir)` scores the run (`harness.scoring.check.check_run`) and writes

- ``figures/fig05_suction_force.png``: eq. (5)'s curve (Fig. 5) and the force each engine
  applied at each gap;
- ``figures/fig07_pvc_grid.png``: the grid outcomes per engine and condition with the 12° and
  30° rays (Sec. IV-A, Fig. 7);
- ``figures/fig09_area_vs_mass.png``: region area vs mass, with and without suction, per
  engine (Sec. IV-B, Fig. 9);
- ``figures/fig10_pump_gain.png``: suction gain vs mass per pump scale (Sec. IV-C, Fig. 10);
- ``figures/fig11_tilt_regions.png``: aligned vs 5° tilted regions, two-finger grasps marked
  (Sec. IV-D, Fig. 11);
- ``figures/fig14_pinch_map.png``: the eq. (7)-(8) pull-out map over α and μ with the α_c line
  (Sec. V-B, Fig. 14), purely from `harness.physics.pinch_max_pullout`;
- ``figures/fig15_squeeze_limit.png``: eq. (7)'s squeeze limit vs α for the static and dynamic
  μ against each engine's measured squeeze at ejection (Sec. V-B, Fig. 15);
- ``figures/table1_friction.png``: each engine's measured μ beside Table I (Sec. V-A);

and ``report.md`` with the claims table, which claims were calibration and which held-out
validation, Table I, where the engines disagree and why (IoU of their regions, spread of each
metric, the solver settings they used), and a line per experiment that was not run. Every
figure is always written: one whose data is missing says "not run" on it. Matplotlib draws
with the Agg canvas directly (no pyplot, no global backend switch).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure

from suctionbench.harness.physics import (
    FRICTION_MATERIALS,
    FRICTION_MEDIA,
    FRICTION_STATES,
    critical_angle,
    friction_coefficient,
    friction_std,
    pinch_max_pullout,
    pinch_squeeze_limit,
    suction_force,
    transition_distance,
)
from suctionbench.harness.scoring.check import CheckReport, RunData, check_run
from suctionbench.harness.scoring.claims import PublishedResults, load_published
from suctionbench.harness.scoring.metrics import (
    disagreement,
    metric_key,
    pump_gain_table,
    region_cells,
    slice_rows,
    suction_inputs,
    two_finger_cells,
)

__all__ = ["FIGURES", "REPORT_FILE", "FIGURES_DIR", "write_report"]

REPORT_FILE = "report.md"
FIGURES_DIR = "figures"
FIGURES: tuple[tuple[str, str, str], ...] = (
    ("fig05", "fig05_suction_force.png", "Fig. 5: suction force vs gap, eq. (5)"),
    ("fig07", "fig07_pvc_grid.png", "Fig. 7: PVC tube grasp regions and rays"),
    ("fig09", "fig09_area_vs_mass.png", "Fig. 9: region area vs object mass"),
    ("fig10", "fig10_pump_gain.png", "Fig. 10: suction gain vs mass per pump scale"),
    ("fig11", "fig11_tilt_regions.png", "Fig. 11: aligned vs 5° tilted regions"),
    ("fig14", "fig14_pinch_map.png", "Fig. 14: maximum pull-out force over α and μ"),
    ("fig15", "fig15_squeeze_limit.png", "Fig. 15: squeeze limit vs vertex angle"),
    ("table1", "table1_friction.png", "Table I: measured friction coefficients"),
)
"""(key, file name under ``figures/``, caption) of every figure the report writes."""

_DPI = 90
_ENGINE_COLORS = {
    "mujoco": "tab:blue",
    "pybullet": "tab:orange",
    "dart": "tab:green",
    "klampt": "tab:red",
}
_OUTCOME_COLORS = (
    ("power_grasp", "#1f5fbf"),
    ("two_finger_grasp", "#d62728"),
    ("pinch", "#ff9f1c"),
    ("pushed_away", "#bdbdbd"),
    ("missed", "#f2f2f2"),
    ("diverged", "#000000"),
    ("error", "#c51bc5"),
)
_CONDITION_LABELS = {
    "no_hydro": "no hydrodynamics",
    "drag": "drag",
    "drag_suction": "drag + suction",
}


# ----------------------------------------------------------------------------- helpers


def _color(engine: str, index: int = 0) -> str:
    return _ENGINE_COLORS.get(engine, f"C{3 + index % 7}")


def _new_figure(width_in: float, height_in: float) -> Figure:
    fig = Figure(figsize=(width_in, height_in), dpi=_DPI)
    FigureCanvasAgg(fig)
    return fig


def _not_run(ax, text: str = "not run") -> None:
    ax.text(
        0.5,
        0.5,
        text,
        ha="center",
        va="center",
        transform=ax.transAxes,
        fontsize=13,
        color="0.35",
        bbox={"boxstyle": "round", "fc": "0.95", "ec": "0.6"},
    )


def _table(run: RunData, name: str) -> pd.DataFrame | None:
    data = run.experiments.get(name)
    if data is None or data.table is None or data.table.empty:
        return None
    return data.table


def _params(run: RunData, name: str) -> dict[str, Any]:
    data = run.experiments.get(name)
    return dict(data.params) if data is not None else {}


def _engines_of(df: pd.DataFrame) -> list[str]:
    return sorted({str(e) for e in df["engine"].dropna()}) if "engine" in df.columns else []


def _grid_step(params: Mapping[str, Any]) -> tuple[float, float] | None:
    step = params.get("grid_step_m")
    if step is None:
        return None
    if isinstance(step, int | float):
        return float(step), float(params.get("grid_step_y_m") or step)
    dx, dy = step
    return float(dx), float(dy)


def _mirrored_cells(cells: pd.DataFrame, mirror: bool) -> pd.DataFrame:
    if not mirror:
        return cells
    side = cells[cells["x_m"] > 1e-9].copy()
    side["x_m"] = -side["x_m"]
    return pd.concat([cells, side], ignore_index=True)


def _fmt(value: float | None, digits: int = 4) -> str:
    if value is None:
        return "–"
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    return f"{value:.{digits}g}"


# ----------------------------------------------------------------------------- figures


def _fig05(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    params = _params(run, "suction_force_curve")
    inputs = suction_inputs(params)
    fig = _new_figure(7.5, 4.8)
    ax = fig.add_subplot()
    gap = np.linspace(0.0, 0.01, 401)
    force = np.asarray(suction_force(gap, **inputs))
    delta_t = float(transition_distance(**inputs))
    ax.plot(gap * 1e3, force, "k--", lw=1.6, label="eq. (5) model, $F_{s,alt}$")
    ax.axvline(delta_t * 1e3, color="0.5", ls=":", lw=1)
    ax.annotate(
        f"δ_t = {delta_t * 1e3:.3f} mm (eq. 6)",
        (delta_t * 1e3, inputs["max_force_n"] / 3),
        xytext=(8, 10),
        textcoords="offset points",
        fontsize=8,
    )
    ax.plot(
        [0.0],
        [1.2],
        marker="*",
        ms=13,
        color="tab:blue",
        ls="none",
        label="paper: 1.2 N blocked pull-off (Sec. II-B)",
    )
    df = _table(run, "suction_force_curve")
    note = ""
    if df is None or "applied_force_n" not in df.columns:
        _not_run(ax, "engines: not run")
        note = "not run: no suction_force_curve trials"
    else:
        errors = report.metrics.get("suction_force_curve", {})
        markers = "os^DvP"
        for i, engine in enumerate(_engines_of(df)):
            rows = df[df["engine"] == engine].sort_values("gap_m")
            err = errors.get(engine, {}).get("engine_force_rel_error")
            ax.plot(
                rows["gap_m"] * 1e3,
                rows["applied_force_n"],
                marker=markers[i % 6],
                ls="none",
                mfc="none",
                color=_color(engine, i),
                label=f"{engine} applied (max error {_fmt(err, 2)} F_max)",
            )
    ax.set_xlabel("gap δ [mm]")
    ax.set_ylabel("suction force [N]")
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 1.1 * max(inputs["max_force_n"], 1.2))
    ax.set_title("Fig. 5: simplified suction model and the force each engine applied", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig, note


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


def _fig07(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    df = _table(run, "pvc_tube_grid")
    params = _params(run, "pvc_tube_grid")
    step = _grid_step(params)
    if df is None or step is None:
        fig = _new_figure(7.5, 4.5)
        ax = fig.add_subplot()
        _not_run(ax, "not run" if df is None else "not run: grid step unknown")
        ax.set_axis_off()
        fig.suptitle(
            "Fig. 7: PVC tube grasp regions (paper: suction +34 %, Sec. IV-A)", fontsize=10
        )
        return fig, "not run"
    mirror = bool(params.get("mirror_x", False))
    engines = _engines_of(df)
    conditions = [c for c in ("no_hydro", "drag", "drag_suction") if c in set(df["condition"])]
    x_span = 2 * float(df["x_m"].abs().max()) if mirror else float(np.ptp(df["x_m"]))
    aspect = (float(np.ptp(df["y_m"])) + step[1]) / max(x_span + step[0], 1e-9)
    fig = _new_figure(
        3.3 * max(len(conditions), 1) + 1.0, (3.0 * aspect + 0.9) * len(engines) + 1.1
    )
    metrics = report.metrics.get("pvc_tube_grid", {})
    reach = 100 * max(float(df["x_m"].abs().max()), float(df["y_m"].max()), 1e-3) * 1.05
    for i, engine in enumerate(engines):
        for j, condition in enumerate(conditions):
            ax = fig.add_subplot(len(engines), len(conditions), i * len(conditions) + j + 1)
            rows = slice_rows(df[df["engine"] == engine], condition=condition)
            if rows.empty:
                _not_run(ax)
                continue
            _draw_outcomes(ax, rows, mirror, step)
            for angle in (12.0, 30.0):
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
            ax.set_title(
                f"{engine}: {_CONDITION_LABELS.get(condition, condition)}\n"
                f"area {_fmt(None if area is None else area * 1e4, 3)} cm²",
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
    fig.suptitle(
        "Fig. 7: PVC tube grid outcomes (blue power, red two-finger, orange pinch, grey "
        f"pushed, white missed), 12° and 30° rays\nsuction gain: paper +34 % "
        f"(Sec. IV-A); {gains}",
        fontsize=9,
    )
    fig.subplots_adjust(top=1.0 - 0.9 / fig.get_figheight(), hspace=0.6)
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
    if metrics:
        ax.legend(fontsize=7, ncol=2, loc="lower left")
    ax.grid(alpha=0.3, which="both")
    return fig, note


def _fig10(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    df = _table(run, "pump_sweep")
    params = _params(run, "pump_sweep")
    step = _grid_step(params)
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


def _fig14(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    params = _params(run, "pinch_map")
    f_s = float(params.get("max_force_n", 1.2))
    squeeze = float(params.get("max_squeeze_n", 5.5))
    alpha_deg = np.linspace(0.25, 89.75, 180)
    mu = np.linspace(0.0, 1.2, 121)
    a, m = np.meshgrid(np.radians(alpha_deg), mu)
    fig = _new_figure(10.0, 4.4)
    maps = (("without suction", 0.0), (f"with suction, F_s = {f_s:g} N", f_s))
    vmax = float(np.max(pinch_max_pullout(a, m, f_s, squeeze)))
    image = None
    for k, (label, force) in enumerate(maps):
        ax = fig.add_subplot(1, 2, k + 1)
        pull = np.asarray(pinch_max_pullout(a, m, force, squeeze))
        image = ax.pcolormesh(
            alpha_deg, mu, pull, shading="auto", cmap="viridis", vmin=0, vmax=vmax
        )
        ax.plot(np.degrees(np.asarray(critical_angle(mu))), mu, "w--", lw=1.4, label="α_c = atan μ")
        ax.set_xlabel("vertex angle α [deg]")
        ax.set_title(label, fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
    fig.axes[0].set_ylabel("friction coefficient μ")
    fig.colorbar(image, ax=fig.axes, label="max external force F_e [N]")
    fig.suptitle(f"Fig. 14: eqs. (7)-(8), max squeeze {squeeze:g} N (analytic)", fontsize=10)
    return fig, ""


def _fig15(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    params = _params(run, "triangle_pinch")
    material = str(params.get("material", "acrylic"))
    f_s = float(params.get("max_force_n", 1.2))
    squeeze = float(params.get("max_squeeze_n", 5.5))
    df = _table(run, "triangle_pinch")
    if df is not None and "suction_force_n" in df.columns:  # the F_s the trials applied
        applied = [f for f in pd.to_numeric(df["suction_force_n"], errors="coerce") if f > 0]
        f_s = float(np.median(applied)) if applied else f_s
    fig = _new_figure(7.5, 5.0)
    ax = fig.add_subplot()
    alpha = np.linspace(0.5, 89.5, 400)
    for state, ls in (("static", "-"), ("dynamic", "--")):
        mu_s = friction_coefficient(material, "suction", state)
        limit = np.asarray(pinch_squeeze_limit(np.radians(alpha), mu_s, f_s))
        ax.plot(
            alpha,
            np.minimum(limit, squeeze),
            ls,
            color="tab:red",
            label=f"eq. (7) limit with suction, {state} μ = {mu_s:g}",
        )
        mu_w = friction_coefficient(material, "water", state)
        ax.axvline(
            math.degrees(math.atan(mu_w)),
            color="tab:blue",
            ls=ls,
            lw=1,
            label=f"no-suction limit α_c, {state} μ = {mu_w:g}",
        )
    ax.axhline(squeeze, color="0.5", lw=0.8, ls=":")
    note = ""
    if df is None or "max_squeeze_n" not in df.columns:
        _not_run(ax, "engines: not run")
        note = "not run"
    else:
        markers = "os^DvP"
        for i, engine in enumerate(_engines_of(df)):
            rows = df[df["engine"] == engine]
            color = _color(engine, i)
            for state in sorted({str(s) for s in rows.get("friction_state", ["-"])}):
                part = (
                    rows if "friction_state" not in rows else rows[rows["friction_state"] == state]
                )
                fill = color if state == "dynamic" else "none"
                sx = slice_rows(part, condition="suction")
                ejected = sx[sx["outcome"].isin(["ejected", "ejected_initial"])]
                held = sx[sx["outcome"] == "held"]
                ax.plot(
                    ejected["vertex_angle_deg"],
                    ejected["max_squeeze_n"],
                    markers[i % 6],
                    color=color,
                    mfc=fill,
                    ls="none",
                    label=f"{engine} ({state} μ): squeeze at ejection",
                )
                ax.plot(
                    held["vertex_angle_deg"],
                    held["max_squeeze_n"],
                    "^",
                    color=color,
                    mfc=fill,
                    ls="none",
                    alpha=0.5,
                )
                ns = slice_rows(part, condition="no_suction")
                held0 = ns[ns["outcome"] == "held"]
                if not held0.empty:
                    lim = float(held0["vertex_angle_deg"].max())
                    ax.plot([lim], [0.15 + 0.2 * i], "d", color=color, mfc=fill, ms=8, ls="none")
    ax.set_xlim(0, 90)
    ax.set_ylim(0, squeeze * 1.1)
    ax.set_xlabel("vertex angle α [deg]")
    ax.set_ylabel("squeeze force F_a [N]")
    ax.set_title(
        "Fig. 15: squeeze limit before ejection; ▲ held to max squeeze, ◆ largest α held "
        "without suction",
        fontsize=8,
    )
    ax.legend(fontsize=6, loc="upper right")
    ax.grid(alpha=0.3)
    return fig, note


def _table1_rows(run: RunData, report: CheckReport) -> list[dict[str, Any]]:
    metrics = report.metrics.get("friction_table", {})
    rows = []
    for material in FRICTION_MATERIALS:
        for medium in FRICTION_MEDIA:
            for state in FRICTION_STATES:
                key = metric_key(f"mu_{state}", {"material": material, "medium": medium})
                rows.append(
                    {
                        "material": material,
                        "medium": medium,
                        "state": state,
                        "paper": friction_coefficient(material, medium, state),
                        "std": friction_std(material, medium, state),
                        "engines": {e: m.get(key) for e, m in sorted(metrics.items())},
                    }
                )
    return rows


def _table1(run: RunData, report: CheckReport) -> tuple[Figure, str]:
    rows = _table1_rows(run, report)
    engines = sorted(report.metrics.get("friction_table", {}))
    fig = _new_figure(10.0, 4.6)
    ax = fig.add_subplot()
    n = len(engines) + 1
    width = 0.8 / n
    x = np.arange(len(rows))
    ax.bar(
        x - 0.4 + width / 2,
        [r["paper"] for r in rows],
        width,
        yerr=[r["std"] for r in rows],
        color="0.6",
        label="Table I (± 1 std)",
        capsize=2,
    )
    for k, engine in enumerate(engines):
        values = [r["engines"].get(engine) for r in rows]
        ax.bar(
            x - 0.4 + (k + 1.5) * width,
            [np.nan if v is None else v for v in values],
            width,
            color=_color(engine, k),
            label=engine,
        )
    ax.set_xticks(
        x, [f"{r['material'][:4]}\n{r['medium']}\n{r['state'][:3]}" for r in rows], fontsize=6
    )
    ax.set_ylabel("μ")
    ax.set_title(
        "Table I: fingertip friction coefficient, paper vs each engine's measured μ", fontsize=10
    )
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, axis="y")
    note = ""
    if not engines:
        _not_run(ax, "engines: not run")
        note = "not run"
    return fig, note


_DRAWERS: dict[str, Callable[[RunData, CheckReport], tuple[Figure, str]]] = {
    "fig05": _fig05,
    "fig07": _fig07,
    "fig09": _fig09,
    "fig10": _fig10,
    "fig11": _fig11,
    "fig14": _fig14,
    "fig15": _fig15,
    "table1": _table1,
}


def _draw_all(run: RunData, report: CheckReport, out_dir: Path) -> dict[str, str]:
    """Write every figure; returns key -> note ("" when drawn with data)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    notes: dict[str, str] = {}
    for key, filename, caption in FIGURES:
        try:
            fig, note = _DRAWERS[key](run, report)
        except Exception as exc:  # one odd table must not cost the report its other figures
            fig = _new_figure(7.5, 4.0)
            ax = fig.add_subplot()
            ax.set_axis_off()
            _not_run(ax, f"could not draw: {type(exc).__name__}: {exc}"[:120])
            fig.suptitle(caption, fontsize=10)
            note = f"could not draw: {type(exc).__name__}: {exc}"
        fig.savefig(out_dir / filename, dpi=_DPI)
        notes[key] = note
    return notes


# ----------------------------------------------------------------------------- markdown


def _md_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    def clean(cell: str) -> str:
        return str(cell).replace("|", "\\|").replace("\n", " ")

    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(clean(c) for c in row) + " |" for row in rows]
    return out


def _claims_section(report: CheckReport) -> list[str]:
    rows = [r for r in report.rows if not r.claim.startswith("baseline.")]
    out = ["## Claims", ""]
    if not rows:
        return out + ["No claims were scored.", ""]
    c = {"pass": 0, "fail": 0, "not_run": 0}
    for r in rows:
        c[r.verdict] += 1
    out.append(
        f"{len(rows)} claim × engine rows: {c['pass']} pass, {c['fail']} fail, "
        f"{c['not_run']} not run. Exit code of `suctionbench check`: {report.exit_code}."
    )
    out.append("")
    out += _md_table(
        (
            "claim",
            "engine",
            "source",
            "expected",
            "simulated",
            "error / margin",
            "verdict",
            "required",
            "calibrated",
            "note",
        ),
        [
            (
                r.claim,
                r.engine,
                r.source,
                r.expected,
                _fmt(r.simulated),
                _fmt(r.error),
                r.verdict,
                "yes" if r.required else "no",
                "yes" if r.calibrated else "no",
                r.note,
            )
            for r in rows
        ],
    )
    return out + [""]


def _calibration_section(report: CheckReport, published: PublishedResults) -> list[str]:
    cal = [c for c in published.claims if c.calibrated]
    held = [c for c in published.claims if not c.calibrated]
    out = ["## Calibrated and held-out claims", ""]
    if cal:
        ids = ", ".join(f"`{c.id}`" for c in cal)
        out.append(
            f"Calibration targets (a model parameter was fitted on them, so agreement "
            f"there is by construction, not validation): {ids}."
        )
        for c in cal:
            if c.note:
                out.append(f"- `{c.id}`: {c.note}")
    else:
        out.append("No claim was used to calibrate the model.")
    rows = [r for r in report.rows if not r.claim.startswith("baseline.") and not r.calibrated]
    c = {"pass": 0, "fail": 0, "not_run": 0}
    for r in rows:
        c[r.verdict] += 1
    out.append("")
    out.append(
        f"The other {len(held)} claims are held-out validation. Over this run's "
        f"held-out rows: {c['pass']} pass, {c['fail']} fail, {c['not_run']} not run."
    )
    return out + [""]


def _runs_section(run: RunData, report: CheckReport) -> list[str]:
    out = ["## Experiments", ""]
    for name, data in run.experiments.items():
        if data.table is None:
            out.append(f"- `{name}`: not run")
            continue
        engines = ", ".join(sorted({str(e) for e in data.table.get("engine", [])})) or "-"
        line = f"- `{name}`: {len(data.table)} trials ({engines})"
        if name in report.errors:
            line += f"; {report.errors[name]}"
        out.append(line)
    return out + [""]


def _settings_by_engine(run: RunData) -> dict[str, list[dict[str, Any]]]:
    out: dict[str, list[dict[str, Any]]] = {}
    for data in run.experiments.values():
        df = data.table
        if df is None or "solver_settings_json" not in df.columns or "engine" not in df.columns:
            continue
        for engine, text in zip(df["engine"], df["solver_settings_json"], strict=True):
            if not isinstance(text, str):
                continue
            try:
                settings = json.loads(text)
            except json.JSONDecodeError:
                continue
            if settings and settings not in out.setdefault(str(engine), []):
                out[str(engine)].append(settings)
    return out


def _settings_text(s: Mapping[str, Any], *keys: tuple[str, str]) -> str:
    """``label value`` for each recorded key, comma separated (missing keys left out)."""
    return ", ".join(f"{label} {s[key]}" for key, label in keys if key in s)


def _why(engine: str, s: Mapping[str, Any]) -> str:
    """One sentence on how an engine's contact handling differs, from its recorded settings."""
    if engine == "mujoco":
        solver = _settings_text(
            s, ("solver", "solver"), ("iterations", "iterations"), ("integrator", "integrator")
        )
        soft = _settings_text(s, ("contact_solref", "solref"), ("contact_solimp", "solimp"))
        cone = _settings_text(
            s, ("cone", "cone"), ("impratio", "impratio"), ("noslip_iterations", "noslip")
        )
        return (
            f"MuJoCo: soft contacts from a convex optimisation ({solver or 'defaults'}); "
            f"contacts are springs-dampers ({soft or 'default solref / solimp'}), so they "
            f"penetrate slightly and static friction can creep; friction {cone or 'cone'}."
        )
    if engine == "pybullet":
        cone = "circular cone" if s.get("enable_cone_friction") else "linearised pyramid"
        solver = _settings_text(
            s,
            ("num_solver_iterations", "iterations"),
            ("solver_residual_threshold", "residual"),
            ("use_split_impulse", "split impulse"),
        )
        return (
            f"PyBullet: rigid contacts solved by Bullet's sequential-impulse (projected "
            f"Gauss-Seidel) LCP ({solver or 'defaults'}); friction {cone}; penetration "
            f"corrected by ERP."
        )
    if engine == "dart":
        cone = "circular cone (NSGS)" if s.get("lcp_solver") == "nsgs" else "pyramid (boxed LCP)"
        solver = _settings_text(
            s,
            ("lcp_solver", "LCP solver"),
            ("collision_detector", "collision detector"),
            ("split_impulse", "split impulse"),
        )
        return (
            f"DART: rigid contacts as a boxed LCP ({solver or 'defaults'}); friction {cone}, "
            f"so with a pyramid the breakaway force depends on the push direction; "
            f"penetration corrected by velocity bias."
        )
    if engine == "klampt":
        padding = s.get("collision_padding_m")
        layer = "padding"
        if isinstance(padding, int | float):
            layer = f"padding {padding * 1e3:g} mm per body"
        shrink = (
            "meshes inset by the padding (preshrink), so padded surfaces are the true ones"
            if s.get("preshrink")
            else "no preshrink, so bodies rest padding(a) + padding(b) apart"
        )
        solver = _settings_text(
            s,
            ("max_contacts", "max contacts"),
            ("error_reduction_parameter", "ERP"),
            ("adaptive_time_stepping", "adaptive stepping"),
        )
        return (
            f"Klamp't (the paper's engine): rigid contacts in ODE's dense LCP where padded "
            f"meshes meet ({layer}; {shrink}); friction 0.707 x harmonic mean of the bodies' "
            f"μ, solved so each pair gets its μ, on a pyramid ({solver or 'defaults'})."
        )
    return f"{engine}: settings {dict(s)}."


def _disagreement_section(run: RunData, report: CheckReport) -> list[str]:
    out = ["## Where the engines disagree", ""]
    out.append(
        "The paper reports one simulator (SimGrasp on Klamp't); this section measures what "
        "it cannot: how far engines given the same hand, forces and protocol are "
        "apart. IoU is the intersection over union of two engines' grasp regions "
        "(mirrored); spread is max − min over engines, CV the coefficient of variation "
        "(std / |mean|)."
    )
    out.append("")
    any_data = False
    for name, data in run.experiments.items():
        if data.table is None or name in report.errors:
            continue
        try:
            d = disagreement(name, data.table, data.params, metrics=report.metrics.get(name, {}))
        except (KeyError, ValueError) as exc:
            out.append(f"- `{name}`: not computed ({exc})")
            continue
        if not d["iou"] and not d["spread"]:
            continue
        any_data = True
        out.append(f"### {name}")
        out.append("")
        if d["iou"]:
            pairs = sorted({p for entry in d["iou"] for p in entry["pairs"]})
            out += _md_table(
                ("region", *[p.replace("|", " vs ") for p in pairs], "all engines"),
                [
                    (e["label"], *[_fmt(e["pairs"].get(p), 3) for p in pairs], _fmt(e["all"], 3))
                    for e in d["iou"]
                ],
            )
            out.append("")
        if d["spread"]:
            engines = d["engines"]
            out += _md_table(
                ("metric", *engines, "spread (max − min)", "CV"),
                [
                    (
                        metric,
                        *[_fmt(s["by_engine"].get(e)) for e in engines],
                        _fmt(s["spread"]),
                        _fmt(s["cv"], 3) if math.isfinite(s["cv"]) else "–",
                    )
                    for metric, s in d["spread"].items()
                ],
            )
            out.append("")
    if not any_data:
        out += ["No experiment was run by two or more engines.", ""]
    out += ["### Why they differ", ""]
    out.append(
        "Every force law (drag, suction, Table I friction switching) and every hand law "
        "is applied by the harness identically for all engines, so what differs is each "
        "engine's own contact handling: the solver, the friction cone and the contact "
        "softness, with these settings."
    )
    out.append("")
    settings = _settings_by_engine(run)
    if not settings:
        out += ["No solver settings were recorded (no engine trials).", ""]
    for engine, variants in sorted(settings.items()):
        out.append(f"- {_why(engine, variants[0])}")
    out.append("")
    if settings:
        out += ["### Settings used", ""]
        for engine, variants in sorted(settings.items()):
            out.append(
                f"`{engine}`" + (f" ({len(variants)} variants)" if len(variants) > 1 else "")
            )
            out.append("")
            out.append("```json")
            out += [json.dumps(v, sort_keys=True) for v in variants]
            out.append("```")
            out.append("")
    return out


def _table1_section(run: RunData, report: CheckReport) -> list[str]:
    rows = _table1_rows(run, report)
    engines = sorted(report.metrics.get("friction_table", {}))
    out = ["## Table I: friction coefficients", ""]
    out.append(
        "Each engine's measured μ (static: breakaway ratio; dynamic: sliding ratio) beside "
        "the paper's mean ± std (Sec. V-A, Table I). Figure: "
        "`figures/table1_friction.png`."
    )
    out.append("")
    if not engines:
        out.append("friction_table: not run.")
        out.append("")
    out += _md_table(
        ("material", "medium", "state", "paper", *engines),
        [
            (
                r["material"],
                r["medium"],
                r["state"],
                f"{r['paper']:.2f} ± {r['std']:.3f}",
                *[_fmt(r["engines"].get(e), 3) for e in engines],
            )
            for r in rows
        ],
    )
    return out + [""]


def _figures_section(notes: Mapping[str, str]) -> list[str]:
    out = ["## Figures", ""]
    for key, filename, caption in FIGURES:
        out.append(f"### {caption}")
        out.append("")
        out.append(f"![{caption}]({FIGURES_DIR}/{filename})")
        out.append("")
        out.append(
            f"File: `{FIGURES_DIR}/{filename}`." + (f" {notes[key]}." if notes.get(key) else "")
        )
        out.append("")
    return out


def _baseline_section(report: CheckReport) -> list[str]:
    rows = [r for r in report.rows if r.claim.startswith("baseline.")]
    if report.baseline is None and not report.notes:
        return []
    out = ["## Baseline", ""]
    if report.baseline is not None:
        bad = [r for r in rows if r.verdict != "pass"]
        out.append(
            f"Compared with `{report.baseline}`: {len(rows) - len(bad)} of {len(rows)} "
            "metrics within tolerance."
        )
        if bad:
            out.append("")
            out += _md_table(
                ("metric", "engine", "accepted", "now", "allowed change", "verdict", "note"),
                [
                    (
                        r.claim,
                        r.engine,
                        _fmt(r.published),
                        _fmt(r.simulated),
                        _fmt(r.tolerance),
                        r.verdict,
                        r.note,
                    )
                    for r in bad
                ],
            )
    out += [f"{n}." for n in report.notes]
    return out + [""]


def write_report(
    run_dir: str | Path,
    published: PublishedResults | None = None,
    baselines_dir: str | Path | None = None,
    report: CheckReport | None = None,
) -> Path:
    """Writes ``report.md`` and ``figures/*.png`` into the run directory (module docstring).

    Args:
        run_dir: A reproduce run or a single-experiment run (`harness.scoring.check`).
        published: The claims; default ``results/published/stuart2019.yaml``.
        baselines_dir: Also compare with the baseline of the run's profile there.
        report: A `harness.scoring.check.CheckReport` already computed for this run (saves a
        rescore).

    Returns:
        The path of ``report.md``.

    Raises:
        suctionbench.harness.scoring.check.RunDirError: The directory is not a run directory.
    """
    published = published or load_published()
    if report is None:
        report = check_run(run_dir, baselines_dir=baselines_dir, published=published)
    run = report.run
    notes = _draw_all(run, report, run.path / FIGURES_DIR)
    versions = _versions(run)
    lines = [f"# suctionbench report: {run.path.name}", ""]
    lines.append(
        f'Stuart et al., "{published.paper.title}", {published.paper.venue} '
        f"{published.paper.year} (doi {published.paper.doi}), replayed in "
        f"{', '.join(sorted(e for e in versions if e != 'analytic')) or 'no engine'}."
    )
    lines.append("")
    lines.append(f"- run directory: `{run.path}` ({run.kind} run)")
    lines.append(f"- profile: {run.profile or '-'}")
    for engine, version in sorted(versions.items()):
        lines.append(f"- {engine}: {version}")
    lines.append("")
    lines += _runs_section(run, report)
    lines += _calibration_section(report, published)
    lines += _claims_section(report)
    lines += _figures_section(notes)
    lines += _table1_section(run, report)
    lines += _disagreement_section(run, report)
    lines += _baseline_section(report)
    path = run.path / REPORT_FILE
    path.write_text("\n".join(lines).rstrip() + "\n", encoding="utf-8")
    return path


def _versions(run: RunData) -> dict[str, str]:
    out: dict[str, set[str]] = {}
    for data in run.experiments.values():
        df = data.table
        if df is None or "engine_version" not in df.columns:
            continue
        for engine, version in zip(df["engine"], df["engine_version"], strict=True):
            if isinstance(version, str):
                out.setdefault(str(engine), set()).add(version)
    return {e: ", ".join(sorted(v)) for e, v in out.items()}
