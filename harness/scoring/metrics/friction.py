"""Metrics of the friction table, Table I (Sec. V-A): measured static and dynamic mu per
material and medium, and the change in water and under suction, each keyed by its condition.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from suctionbench.harness.scoring.metrics.common import _finite, slice_rows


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
