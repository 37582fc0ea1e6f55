"""Metrics of the pinch experiments (Sec. V-B): triangle_pinch, triangle_pinch_hand, pinch_map.

triangle_pinch (Figs. 13, 15): limit angles with and without suction, and the squeeze at
ejection against the eq. (7) limit. triangle_pinch_hand: the same limit angles for the pinch by
the hand, with squeezes read from the contacts (`harness.trials.hand_pinch`). pinch_map
(Fig. 14, eqs. 7-8): the critical angle where the optimal squeeze switches, and the pull-out
with suction outside the slippery corner.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from suctionbench.harness.physics import Pump, friction_coefficient, pinch_squeeze_limit
from suctionbench.harness.scoring.metrics.common import (
    Metrics,
    _finite,
    _peak,
    _put,
    _unique_floats,
    slice_rows,
)


def pinch_dataset(df: pd.DataFrame, params: Mapping[str, Any]) -> pd.DataFrame:
    """The pinch trials that stand for an engine's measurements (Sec. V-B, Fig. 15).

    The pinch sweep may run Table I's static and dynamic μ. The "measured" trials are those
    of ``params["measured_friction_state"]`` when given, else the dynamic-μ trials when the
    table has them (the paper finds its data closer to the dynamic-μ prediction: the contacts
    slide), else every trial.
    """
    if "friction_state" not in df.columns:
        return df
    state = params.get("measured_friction_state")
    if state is None:
        states = set(df["friction_state"].dropna().astype(str))
        state = "dynamic" if "dynamic" in states else None
    return df if state is None else slice_rows(df, friction_state=str(state))


def limit_angle_deg(df: pd.DataFrame) -> float | None:
    """The largest vertex angle held at full squeeze, Fig. 15's limit angle (Sec. V-B).

    Args:
        df: Pinch trials of one engine and condition (``vertex_angle_deg``, ``outcome``).

    Returns:
        The largest α [deg] whose trial ended ``held`` (never ejected up to the actuators'
        maximum squeeze), or None when none was held.
    """
    held = df[df["outcome"] == "held"]
    angles = _finite(held["vertex_angle_deg"])
    return max(angles) if angles else None


def initial_limit_angle_deg(df: pd.DataFrame) -> float | None:
    """The largest vertex angle not ejected by the initial ≈1 N squeeze (Fig. 15 inset, step 2).

    Args:
        df: Pinch trials of one engine and condition.

    Returns:
        The largest α [deg] whose trial ended ``held`` or ``ejected`` (later, during the
        ramp), or None.
    """
    kept = df[df["outcome"].isin(["held", "ejected"])]
    angles = _finite(kept["vertex_angle_deg"])
    return max(angles) if angles else None


def squeeze_limit_rmse_n(
    df: pd.DataFrame, mu: float, suction_force_n: float
) -> tuple[float | None, float | None]:
    """RMS of the squeeze at ejection minus the eq. (7) limit, and the conservative fraction.

    Over the vertex angles above ``α_c = atan(mu)`` (where the limit
    ``F_s sin α / (sin α - μ cos α)`` of Fig. 15, the F_sc = 0 case, is finite): the RMS uses
    the trials that were ejected (``ejected``, or ``ejected_initial`` with the squeeze the
    trial recorded for it, 0 N in `harness.trials.pinch`: far below the limit, as it should
    count), squeeze = ``max_squeeze_n``; the fraction counts a held trial as at or above the
    prediction (it was never ejected).

    Args:
        df: Pinch trials with suction of one engine.
        mu: The friction coefficient of the prediction (Table I).
        suction_force_n: F_s of the prediction [N].

    Returns:
        ``(rmse_n, fraction)``, each None when no angle qualifies.
    """
    alpha = np.radians(df["vertex_angle_deg"].to_numpy(dtype=float))
    limit = np.asarray(pinch_squeeze_limit(alpha, mu, suction_force_n), dtype=float)
    above = np.isfinite(limit)
    outcome = df["outcome"].to_numpy()
    squeeze = df["max_squeeze_n"].to_numpy(dtype=float)
    ejected = above & np.isin(outcome, ["ejected", "ejected_initial"])
    held = above & (outcome == "held")
    rmse = None
    if np.any(ejected):
        rmse = float(np.sqrt(np.mean((squeeze[ejected] - limit[ejected]) ** 2)))
    scored = ejected | held
    fraction = None
    if np.any(scored):
        ok = held | (ejected & (squeeze >= limit - 1e-9))
        fraction = float(np.sum(ok & scored) / np.sum(scored))
    return rmse, fraction


def _limit_angles(
    out: Metrics, df: pd.DataFrame, params: Mapping[str, Any]
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Puts the limit angles of both pinch rigs into `out`: held at full squeeze
    (`limit_angle_deg`), with and without suction, their difference, and the largest angles
    that survived the initial squeeze (`initial_limit_angle_deg`). Returns the measured trials
    (`pinch_dataset`) without and with suction."""
    data = pinch_dataset(df, params)
    no_suction = slice_rows(data, condition="no_suction")
    suction = slice_rows(data, condition="suction")
    lim_0 = limit_angle_deg(no_suction) if not no_suction.empty else None
    lim_s = limit_angle_deg(suction) if not suction.empty else None
    _put(out, "limit_angle_no_suction_deg", lim_0)
    _put(out, "limit_angle_suction_deg", lim_s)
    if lim_0 is not None and lim_s is not None:
        _put(out, "limit_angle_increase_deg", lim_s - lim_0)
    if not no_suction.empty:
        _put(out, "initial_limit_angle_no_suction_deg", initial_limit_angle_deg(no_suction))
    if not suction.empty:
        _put(out, "initial_limit_angle_suction_deg", initial_limit_angle_deg(suction))
    return no_suction, suction


def _pinch_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """triangle_pinch (Sec. V-B, Figs. 13, 15) metrics of one engine.

    The limit angles of the claims are those held at full squeeze (`limit_angle_deg`, as
    `harness.scoring.claims.METRICS` defines them); ``initial_limit_angle_*_deg`` (extra) are the
    largest angles that survived the initial ≈1 N squeeze (`initial_limit_angle_deg`).

    The predictions use Table I's μ of ``params["material"]`` (default acrylic) under suction
    and F_s = the trials' ``suction_force_n`` (else ``params["max_force_n"]``, else 1.2 N).
    """
    out: Metrics = {}
    _put(out, "max_pinch_force_n", _peak(df, "max_squeeze_n"))
    no_suction, suction = _limit_angles(out, df, params)
    if not suction.empty:
        material = str(params.get("material", "acrylic"))
        f_s = float(params.get("max_force_n", Pump().max_force_n))
        if "suction_force_n" in suction.columns:  # the F_s each trial applied (pump scale)
            applied = [f for f in _finite(suction["suction_force_n"]) if f > 0.0]
            f_s = float(np.median(applied)) if applied else f_s
        for state in ("dynamic", "static"):
            mu = friction_coefficient(material, "suction", state)
            rmse, frac = squeeze_limit_rmse_n(suction, mu, f_s)
            _put(out, f"squeeze_limit_rmse_{state}_n", rmse)
            if state == "dynamic":
                _put(out, "frac_limits_at_or_above_dynamic_prediction", frac)
    return out


def _hand_pinch_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """triangle_pinch_hand (Sec. V-B, Figs. 13-15) metrics of one engine.

    The limit angles are those held at full tension (`limit_angle_deg`) in the measured trials
    (`pinch_dataset`). ``max_pinch_force_n`` is the largest held squeeze without suction, read
    from the contacts: the actuators' pinch (with suction the contact also carries the
    suction's reaction, eq. 8). ``ejection_squeeze_rmse_n`` compares the contacts' squeeze at
    ejection with eq. (7)'s normal force ``predicted_limit_n`` over the suction trials ejected
    during the ramp (those of finite prediction).
    """
    out: Metrics = {}
    no_suction, suction = _limit_angles(out, df, params)
    if not no_suction.empty:
        _put(out, "max_pinch_force_n", _peak(no_suction, "held_squeeze_n"))
    if not suction.empty:
        rows = suction[suction["outcome"] == "ejected"]
        measured = rows["ejection_squeeze_n"].to_numpy(dtype=float)
        predicted = rows["predicted_limit_n"].to_numpy(dtype=float)
        ok = np.isfinite(measured) & np.isfinite(predicted)
        if np.any(ok):
            rmse = float(np.sqrt(np.mean((measured[ok] - predicted[ok]) ** 2)))
            _put(out, "ejection_squeeze_rmse_n", rmse)
    return out


def critical_angle_from_map_deg(df: pd.DataFrame, mu: float) -> float | None:
    """Where the optimal squeeze switches from maximum to minimum on the Fig. 14 grid.

    Without suction the best pull-out is positive below α_c and 0 above it (Sec. V-B), and
    near α_c it falls linearly to 0 (eq. 7: ``F_e = 2 F_a (μ cos α - sin α)``). The switch is
    bracketed by the largest grid α with positive no-suction pull-out and the next one; inside
    that bracket it is placed where the straight line through the last two positive points
    reaches 0 (the bracket's midpoint when only one point is positive).

    Args:
        df: pinch_map rows (``vertex_angle_deg``, ``mu``, ``pullout_no_suction_n``).
        mu: The friction coefficient (must be on the grid).

    Returns:
        α_c [deg], or None when μ is not on the grid or the switch is not bracketed.
    """
    rows = slice_rows(df, mu=mu).sort_values("vertex_angle_deg")
    if rows.empty:
        return None
    alpha = rows["vertex_angle_deg"].to_numpy(dtype=float)
    pull = rows["pullout_no_suction_n"].to_numpy(dtype=float)
    holds = pull > 0.0
    if not holds[0] or holds[-1]:
        return None
    last = int(np.nonzero(holds)[0].max())
    low, high = alpha[last], alpha[last + 1]
    if last >= 1 and holds[last - 1] and pull[last - 1] > pull[last]:
        slope = (pull[last] - pull[last - 1]) / (alpha[last] - alpha[last - 1])
        return float(min(max(alpha[last] - pull[last] / slope, low), high))
    return 0.5 * (low + high)


def _pinch_map_conditioned(df: pd.DataFrame, metric: str, cond: Mapping[str, Any]):
    if metric == "critical_angle_deg":
        return critical_angle_from_map_deg(df, float(cond["mu"]))
    if metric == "min_pullout_with_suction_outside_slippery_corner_n":
        corner = (df["mu"].to_numpy(dtype=float) < float(cond["corner_mu_below"])) & (
            df["vertex_angle_deg"].to_numpy(dtype=float) < float(cond["corner_alpha_below_deg"])
        )
        values = _finite(df.loc[~corner, "pullout_suction_n"])
        return min(values) if values else None
    return None


def _pinch_map_metrics(df: pd.DataFrame, params: Mapping[str, Any]) -> Metrics:
    """pinch_map (Fig. 14, eqs. 7-8) metrics: analytic, one "engine"."""
    out: Metrics = {}
    alpha = df["vertex_angle_deg"].to_numpy(dtype=float)
    mu = df["mu"].to_numpy(dtype=float)
    alpha_c = np.degrees(np.arctan(mu))
    above = alpha > alpha_c
    if np.any(above):
        _put(
            out,
            "max_pullout_above_critical_no_suction_n",
            float(df.loc[above, "pullout_no_suction_n"].max()),
        )
    if len(mu):
        large = alpha > math.degrees(math.atan(float(mu.max())))
        rows = df[large]
        if not rows.empty:
            spread = rows.groupby("vertex_angle_deg")["pullout_suction_n"].agg(
                lambda s: float(s.max() - s.min())
            )
            _put(out, "pullout_mu_spread_large_angle_n", float(spread.max()))
    return out


def _pinch_map_default_conditions(df: pd.DataFrame) -> list[tuple[str, dict[str, Any]]]:
    return [("critical_angle_deg", {"mu": m}) for m in _unique_floats(df, "mu")]
