"""Figures of the force laws: suction (Fig. 5, eq. 5), pinch (Figs. 14-15, eqs. 7-8), Table I.

- ``fig05``: eq. (5)'s curve and the force each engine applied at each gap (Sec. II-B);
- ``fig14``: the eq. (7)-(8) pull-out map over α and μ with the α_c line (Sec. V-B), purely
  from `harness.physics.pinch_max_pullout`;
- ``fig15``: eq. (7)'s squeeze limit vs α for the static and dynamic μ against each engine's
  measured squeeze at ejection (Sec. V-B);
- ``table1``: each engine's measured μ beside Table I (Sec. V-A).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suctionbench.harness.physics import (
    critical_angle,
    friction_coefficient,
    pinch_max_pullout,
    pinch_squeeze_limit,
    suction_force,
    transition_distance,
)
from suctionbench.harness.scoring.metrics import slice_rows, suction_inputs
from suctionbench.harness.scoring.report.canvas import _color, _new_figure, _not_run
from suctionbench.harness.scoring.report.common import (
    _engines_of,
    _fmt,
    _params,
    _table,
    _table1_rows,
)
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.scoring.run_data import RunData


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
