"""Metrics of the suction force curve (Sec. II-B, Sec. III-B, Fig. 5, eqs. 2-6).

`suction_inputs` (the pump and orifice of an experiment, RSRX defaults), `suction_model_metrics`
(the eq. 5-6 model quantities: blocked force, transition distance, tangent slopes) and the
per-engine check that each engine applied the shared eq. (5) force.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from suctionbench.harness.physics import (
    WATER_DENSITY_KGM3,
    Orifice,
    Pump,
    bernoulli_force,
    suction_force,
    transition_distance,
)
from suctionbench.harness.scoring.metrics.common import Metrics


def suction_inputs(params: Mapping[str, Any]) -> dict[str, float]:
    """The keyword inputs of `harness.physics.suction_force` for an experiment (eq. 5).

    Args:
        params: ``max_flow_lpm`` (or ``max_flow_m3s``), ``max_force_n``, ``orifice_area_mm2``
            (or ``orifice_diameter_m``), ``pad_width_m``, ``density_kgm3``; each missing one
            takes the RSRX default (`harness.physics.Pump`, `harness.physics.Orifice`).

    Returns:
        ``max_flow_m3s``, ``max_force_n``, ``orifice_diameter_m``, ``pad_width_m``,
        ``density_kgm3``.
    """
    pump, orifice = Pump(), Orifice()
    area_mm2 = params.get("orifice_area_mm2")
    diameter = (
        math.sqrt(4.0 * float(area_mm2) * 1e-6 / math.pi)
        if area_mm2 is not None
        else float(params.get("orifice_diameter_m", orifice.diameter_m))
    )
    flow_lpm = params.get("max_flow_lpm")
    return {
        "max_flow_m3s": float(flow_lpm) * 1e-3 / 60.0
        if flow_lpm is not None
        else float(params.get("max_flow_m3s", pump.max_flow_m3s)),
        "max_force_n": float(params.get("max_force_n", pump.max_force_n)),
        "orifice_diameter_m": diameter,
        "pad_width_m": float(params.get("pad_width_m", orifice.pad_width_m)),
        "density_kgm3": float(params.get("density_kgm3", WATER_DENSITY_KGM3)),
    }


def suction_model_metrics(params: Mapping[str, Any]) -> Metrics:
    """The eq. (5)-(6) model quantities of Sec. II-B / III-B for the experiment's pump.

    Args:
        params: ``max_flow_lpm``, ``max_force_n``, ``orifice_area_mm2``, ``pad_width_m``,
            ``density_kgm3``; each missing one takes the RSRX default of `harness.physics`.

    Returns:
        ``max_flow_lpm``, ``blocked_force_n`` (eq. 5 at δ = 0), ``orifice_area_mm2``,
        ``orifice_diameter_mm``, ``transition_distance_m`` (eq. 6), ``force_at_transition_n``
        and ``tangent_slope_rel_error`` (slopes of both eq. 5 branches at δ_t).
    """
    p = suction_inputs(params)
    delta_t = float(transition_distance(**p))
    blocked = float(suction_force(0.0, **p))
    at_t = float(suction_force(delta_t, **p))
    bern = float(
        bernoulli_force(
            p["max_flow_m3s"], delta_t, p["orifice_diameter_m"], p["pad_width_m"], p["density_kgm3"]
        )
    )
    slope_bernoulli = -2.0 * bern / delta_t
    slope_line = -2.0 * p["max_force_n"] / (3.0 * delta_t)
    d1 = p["orifice_diameter_m"]
    return {
        "max_flow_lpm": p["max_flow_m3s"] * 60.0e3,
        "blocked_force_n": blocked,
        "orifice_area_mm2": 0.25 * math.pi * d1 * d1 * 1e6,
        "orifice_diameter_mm": d1 * 1e3,
        "transition_distance_m": delta_t,
        "force_at_transition_n": at_t,
        "tangent_slope_rel_error": abs(slope_bernoulli - slope_line) / abs(slope_line),
    }


def _suction_curve_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """suction_force_curve (Fig. 5, eqs. 2-6) metrics of one engine.

    ``engine_force_rel_error`` is the largest difference, over the gaps, between the force
    the engine applied and the force the harness handed it, over F_max (Sec. IV-A: every
    engine must apply the shared eq. 5 force). The reference is the harness's intended force
    when the table has it (``rel_error`` x ``intended_force_n`` is the norm of the vector
    difference, `harness.trials.suction_curve`), else ``intended_force_n``, else ``model_force_n``
    (eq. 5 for one orifice). A non-finite force gives NaN, which fails.
    """
    out = suction_model_metrics(params)
    f_max = suction_inputs(params)["max_force_n"]
    if "applied_force_n" not in df.columns or not len(df) or f_max <= 0.0:
        return out
    applied = df["applied_force_n"].to_numpy(dtype=float)
    if {"rel_error", "intended_force_n"} <= set(df.columns):
        diff = df["rel_error"].to_numpy(dtype=float) * df["intended_force_n"].to_numpy(dtype=float)
    elif "intended_force_n" in df.columns:
        diff = applied - df["intended_force_n"].to_numpy(dtype=float)
    elif "model_force_n" in df.columns:
        diff = applied - df["model_force_n"].to_numpy(dtype=float)
    else:
        return out
    finite = np.all(np.isfinite(diff)) and np.all(np.isfinite(applied))
    out["engine_force_rel_error"] = float(np.max(np.abs(diff)) / f_max) if finite else math.nan
    return out
