"""How much the engines disagree on one experiment (engine agreement; not in the paper).

Per acquisition slice (Sec. IV: condition, mass, tilt, pump scale) the IoU of the engines'
grasp regions, pairwise and over all engines; for every scalar metric two or more engines
computed (`harness.scoring.metrics.dispatch.experiment_metrics`), their spread.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any

import pandas as pd

from suctionbench.harness.scoring.metrics.common import (
    Metrics,
    _acq_setup,
    _engines,
    _fmt,
    _looks_like_acquisition,
    _unique_floats,
    engine_spread,
    slice_rows,
)
from suctionbench.harness.scoring.metrics.dispatch import experiment_metrics
from suctionbench.harness.scoring.metrics.regions import _cell_set, region_iou, region_table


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
        df = region_table(df, params)  # the grid cells as the areas count them, no ray samples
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
    names = sorted(
        {k for m in metrics.values() for k, v in m.items() if not isinstance(v, list | dict)}
    )
    for metric in names:
        values = {e: m.get(metric) for e, m in metrics.items()}
        values = {e: v for e, v in values.items() if v is not None}
        if len(values) >= 2:
            out["spread"][metric] = engine_spread(values)
    return out
