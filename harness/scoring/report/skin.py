"""The skin finding: the PVC tube's suction and drag gains against the skin's stiffness.

Pure tables and text of `harness.skin_study`'s ``skin_report.md`` (its figure is
`draw_gains_vs_stiffness`): one row per engine x setting, each setting a skin stiffness or
`RIGID` (no skin, the engines' stiff contact (`contact: stiff`)); the engines' spread of the suction
gain at each setting; and where, if anywhere in the sampled range, each engine's gain crosses
the paper's 34 % (Sec. IV-A, "suction increases the grasp region area by 34 %"). No number is
written in by hand.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from suctionbench.harness.scoring.metrics import experiment_metrics

RIGID = "rigid"
"""The setting without the skin: the engines' own contacts, stiff (`contact: stiff`)."""
PAPER_SUCTION_GAIN_PCT = 34.0
"""Sec. IV-A: "suction increases the grasp region area by 34 %"."""
COLUMNS = (
    "engine", "setting", "stiffness_n_per_m", "suction_gain_pct", "drag_gain_pct", "grid_step_m"
)


def setting_name(stiffness_n_per_m: float | None) -> str:
    """`skin-<k>` for a skin of k N/m, `RIGID` for none."""
    return RIGID if stiffness_n_per_m is None else f"skin-{stiffness_n_per_m:g}"


def gains_of(
    setting: str,
    stiffness_n_per_m: float | None,
    table: pd.DataFrame | None,
    params: Mapping,
    grid_step_m: float = math.nan,
) -> list[dict[str, Any]]:
    """One row per engine of a PVC grid run: its suction and drag gains as the claims score
    them (`experiment_metrics`; None where a region is cut by the grid's edge), and the step
    its grid was sampled or searched to."""
    if table is None or table.empty:
        return []
    metrics = experiment_metrics("pvc_tube_grid", table, params)
    return [
        {
            "engine": engine,
            "setting": setting,
            "stiffness_n_per_m": math.inf if stiffness_n_per_m is None else stiffness_n_per_m,
            "suction_gain_pct": m.get("suction_gain_pct"),
            "drag_gain_pct": m.get("drag_gain_pct"),
            "grid_step_m": grid_step_m,
        }
        for engine, m in sorted(metrics.items())
    ]


def _fmt(value, fmt: str = ".1f") -> str:
    return "-" if value is None or not math.isfinite(float(value)) else format(float(value), fmt)


def _stiffness_label(k: float) -> str:
    return "rigid" if math.isinf(k) else f"{k:g}"


def table_markdown(rows: pd.DataFrame) -> list[str]:
    """Engine x setting: suction gain / drag gain [%]."""
    settings = rows.drop_duplicates("setting").sort_values("stiffness_n_per_m")
    header = "| engine | " + " | ".join(
        f"{_stiffness_label(k)} N/m" if not math.isinf(k) else "rigid"
        for k in settings["stiffness_n_per_m"]
    )
    lines = [
        header + " |",
        "|---|" + "---|" * len(settings),
    ]
    for engine, group in rows.groupby("engine", sort=True):
        steps = sorted({float(v) for v in group["grid_step_m"] if math.isfinite(float(v))})
        label = engine + "".join(f" ({v * 1e3:g} mm grid)" for v in steps)
        cells = []
        for setting in settings["setting"]:
            hit = group[group["setting"] == setting]
            if hit.empty:
                cells.append("not run")
                continue
            r = hit.iloc[0]
            cells.append(f"{_fmt(r['suction_gain_pct'])} / {_fmt(r['drag_gain_pct'])}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def spread_sentences(rows: pd.DataFrame) -> list[str]:
    """Per setting, the engines' spread of the suction gain, in points."""
    out = []
    for _, group in sorted(
        rows.groupby("setting"), key=lambda kv: kv[1]["stiffness_n_per_m"].iloc[0]
    ):
        gains = {
            str(r["engine"]): float(r["suction_gain_pct"])
            for _, r in group.iterrows()
            if r["suction_gain_pct"] is not None and math.isfinite(float(r["suction_gain_pct"]))
        }
        if len(gains) < 2:
            continue
        low, high = min(gains, key=gains.get), max(gains, key=gains.get)
        label = _stiffness_label(float(group["stiffness_n_per_m"].iloc[0]))
        where = "without the skin" if label == "rigid" else f"with a {label} N/m skin"
        out.append(
            f"{where[0].upper()}{where[1:]}, the PVC suction gain spreads "
            f"{gains[high] - gains[low]:.1f} points across {len(gains)} engines "
            f"({low} {gains[low]:.1f} % to {high} {gains[high]:.1f} %)."
        )
    return out


def paper_crossings(rows: pd.DataFrame, paper_pct: float = PAPER_SUCTION_GAIN_PCT) -> list[str]:
    """Per engine, the stiffness at which its suction gain crosses `paper_pct` (linear in
    log stiffness between sampled skins), or that it does not in the sampled range."""
    out = []
    for engine, group in rows.groupby("engine", sort=True):
        skins = group[np.isfinite(group["stiffness_n_per_m"].astype(float))]
        skins = skins[skins["suction_gain_pct"].notna()].sort_values("stiffness_n_per_m")
        k = skins["stiffness_n_per_m"].to_numpy(dtype=float)
        gain = skins["suction_gain_pct"].to_numpy(dtype=float)
        if len(k) == 0:
            out.append(f"{engine}: no skin was scored.")
            continue
        hits = []
        for i in range(len(k) - 1):
            a, b = gain[i] - paper_pct, gain[i + 1] - paper_pct
            if a == 0.0:
                hits.append(k[i])
            elif a * b < 0.0:
                t = a / (a - b)
                hits.append(float(np.exp(np.log(k[i]) + t * (np.log(k[i + 1]) - np.log(k[i])))))
        if gain[-1] == paper_pct:
            hits.append(k[-1])
        if hits:
            at = ", ".join(f"{h:.3g} N/m" for h in hits)
            out.append(f"{engine} reaches the paper's {paper_pct:g} % at {at}.")
        else:
            out.append(
                f"{engine} does not reach the paper's {paper_pct:g} % between {k[0]:g} and "
                f"{k[-1]:g} N/m (gain {gain.min():.1f} to {gain.max():.1f} %)."
            )
    return out
