"""Every metric an experiment's table supports, per engine (Secs. IV-V).

`experiment_metrics` computes, for each engine, the metrics of `harness.scoring.claims.METRICS`
with the scorer of the experiment (the acquisition, suction curve, friction and pinch modules),
plus the conditioned metrics the claims ask for (`claim_conditions`, keyed `metric_key`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import pandas as pd

from suctionbench.harness.scoring import truncation
from suctionbench.harness.scoring.metrics.acquisition import (
    ACQUISITION_EXPERIMENTS,
    _grid_metrics,
    _mass_sweep_metrics,
    _pump_sweep_metrics,
    _tilt_metrics,
)
from suctionbench.harness.scoring.metrics.common import (
    Metrics,
    _engines,
    _looks_like_acquisition,
    _put,
    metric_key,
)
from suctionbench.harness.scoring.metrics.friction import (
    _friction_default_conditions,
    _friction_metric,
)
from suctionbench.harness.scoring.metrics.pinch import (
    _hand_pinch_metrics,
    _pinch_map_conditioned,
    _pinch_map_default_conditions,
    _pinch_map_metrics,
    _pinch_metrics,
)
from suctionbench.harness.scoring.metrics.suction_curve import _suction_curve_metrics

_Scorer = Callable[[pd.DataFrame, Mapping[str, Any]], Metrics]
_SCORERS: dict[str, _Scorer] = {
    "pvc_tube_grid": lambda df, p: _grid_metrics(df, p, rays=True),
    "mass_sweep": _mass_sweep_metrics,
    "pump_sweep": _pump_sweep_metrics,
    "tilt_5deg": _tilt_metrics,
    "suction_force_curve": _suction_curve_metrics,
    "triangle_pinch": _pinch_metrics,
    "triangle_pinch_hand": _hand_pinch_metrics,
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
