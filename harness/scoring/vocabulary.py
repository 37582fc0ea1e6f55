"""The metric vocabulary of the published claims: experiment -> metric -> meaning, with units.

A claim (`harness.scoring.claims.Claim`) can only name a metric (and an ordering's
``other_metric``) of its own experiment; each experiment's scorer
(`harness.scoring.metrics`) computes them. `harness.scoring.claims` re-exports `METRICS`.
"""

from __future__ import annotations

from collections.abc import Mapping

__all__ = ["METRICS"]

# Keep this in sync with `harness.scoring.claims.load_published`'s docstring (a test checks
# that).
METRICS: Mapping[str, Mapping[str, str]] = {
    "suction_force_curve": {
        "max_flow_lpm": "Q_max used by the suction model [L/min]",
        "blocked_force_n": "model force at gap <= 0, i.e. F_max [N]",
        "orifice_area_mm2": "orifice area pi d1^2 / 4 [mm^2]",
        "orifice_diameter_mm": "orifice diameter d1 [mm]",
        "transition_distance_m": "delta_t of eq. (6) [m]",
        "force_at_transition_n": "eq. (5) force at delta_t [N]",
        "tangent_slope_rel_error": "relative slope mismatch of the eq. (5) branches at delta_t [1]",
        "engine_force_rel_error": "max |F_engine - F_model| / F_max over engines and gaps [1]",
    },
    "pvc_tube_grid": {
        "area_none_m2": "region area without hydrodynamic forces [m^2]",
        "area_drag_m2": "region area with drag only [m^2]",
        "area_drag_suction_m2": "region area with drag and suction [m^2]",
        "suction_gain_pct": "100 (area_drag_suction / area_drag - 1) [%]",
        "drag_gain_pct": "100 (area_drag / area_none - 1) [%]",
        "closing_time_s": "time for the tendons to close the empty hand [s]",
        "max_fingertip_speed_ms": "peak fingertip speed relative to the palm, empty hand [m/s]",
        "max_object_reynolds": "peak object Reynolds number rho v D / mu [1]",
        "ray_reach_drag_12deg_m": "farthest success along the 12 deg ray, drag only [m]",
        "ray_reach_drag_suction_12deg_m": "same with drag and suction [m]",
        "ray_reach_drag_30deg_m": "farthest success along the 30 deg ray, drag only [m]",
        "ray_reach_drag_suction_30deg_m": "same with drag and suction [m]",
        "ray_reach_none_12deg_m": "farthest success along the 12 deg ray, no hydrodynamics [m]",
        "ray_reach_none_30deg_m": "farthest success along the 30 deg ray, no hydrodynamics [m]",
    },
    "mass_sweep": {
        "area_no_suction_m2_vs_mass": "largest successive step of the no-suction area as mass "
        "grows [m^2]",
        "area_suction_m2_vs_mass": "largest successive step of the suction area as mass grows "
        "[m^2]",
        "suction_gain_pct_vs_mass": "largest successive step of the suction gain as mass grows [%]",
        "suction_gain_pct_at_10kg": "suction gain at 10 kg [%]",
        "suction_gain_pct_at_1kg": "suction gain at 1 kg [%]",
        "max_suction_gain_pct_above_2kg": "largest suction gain over masses > 2 kg [%]",
        "min_suction_gain_pct_below_1kg": "smallest suction gain over masses < 1 kg [%]",
        "area_ratio_50g_to_100g": "no-suction area at 50 g / at 100 g [1]",
        "suction_gain_pct_diff_50g_to_100g": "gain(50 g) - gain(100 g) [%]",
        "ray_reach_drag_12deg_at_10kg_m": "reach along the 12 deg ray at 10 kg, drag only [m]",
        "ray_reach_drag_suction_12deg_at_10kg_m": "same with drag and suction [m]",
        "ray_reach_drag_30deg_at_10kg_m": "reach along the 30 deg ray at 10 kg, drag only [m]",
        "ray_reach_drag_suction_30deg_at_10kg_m": "same with drag and suction [m]",
        "ray_reach_suction_change_12deg_at_10kg_m": "|reach with suction - without| along the "
        "12 deg ray at 10 kg [m]",
        "ray_reach_suction_change_30deg_at_10kg_m": "same along the 30 deg ray [m]",
    },
    "pump_sweep": {
        "suction_gain_pct_vs_pump_scale": "smallest successive step of the mass-averaged gain "
        "as the pump scale grows [%]",
        "sensitivity_vs_mass_linear_r2": "R^2 of a line fit of d(gain)/d(scale) vs mass [1]",
        "most_sensitive_mass_kg": "mass with the largest d(gain)/d(scale) [kg]",
        "suction_gain_pct_at_10kg_max_scale": "gain at 10 kg with the largest pump scale [%]",
    },
    "tilt_5deg": {
        "suction_gain_pct_aligned": "suction gain, cylinder axis normal to the finger plane [%]",
        "suction_gain_pct_tilted": "suction gain, axis tilted 5 deg about +x [%]",
        "two_finger_grasp_count_tilted": "number of two-finger-grasp cells, tilted [count]",
        "two_finger_grasp_mean_edge_distance_cells": "mean distance of those cells to the "
        "region edge [cells]",
    },
    "triangle_pinch": {
        "limit_angle_no_suction_deg": "largest vertex angle held at full squeeze, no suction [deg]",
        "limit_angle_suction_deg": "largest vertex angle held at full squeeze, suction [deg]",
        "limit_angle_increase_deg": "limit_angle_suction_deg - limit_angle_no_suction_deg [deg]",
        "squeeze_limit_rmse_dynamic_n": "RMS of squeeze-at-ejection minus eq. (7) limit, "
        "dynamic mu [N]",
        "squeeze_limit_rmse_static_n": "same with the static mu [N]",
        "frac_limits_at_or_above_dynamic_prediction": "fraction of angles whose limit is >= "
        "the dynamic-mu prediction [1]",
        "max_pinch_force_n": "largest squeeze force the actuators reach [N]",
    },
    "triangle_pinch_hand": {
        "limit_angle_no_suction_deg": "largest vertex angle held at full tension, no suction "
        "[deg]",
        "limit_angle_suction_deg": "largest vertex angle held at full tension, suction [deg]",
        "limit_angle_increase_deg": "limit_angle_suction_deg - limit_angle_no_suction_deg [deg]",
        "max_pinch_force_n": "largest held squeeze without suction, read from the contacts [N]",
        "ejection_squeeze_rmse_n": "RMS of the contacts' squeeze at ejection minus eq. (7)'s "
        "normal force, suction [N]",
    },
    "pinch_map": {
        "critical_angle_deg": "angle where the optimal squeeze switches from max to min, at "
        "condition.mu [deg]",
        "max_pullout_above_critical_no_suction_n": "max F_e over alpha > alpha_c, no suction [N]",
        "min_pullout_with_suction_outside_slippery_corner_n": "min F_e with suction outside "
        "the low-mu, low-alpha corner given by condition [N]",
        "pullout_mu_spread_large_angle_n": "max over alpha > alpha_c(mu_max) of max_mu F_e - "
        "min_mu F_e, suction [N]",
    },
    "friction_table": {
        "mu_static": "measured static mu at condition (material, medium) [1]",
        "mu_dynamic": "measured dynamic mu at condition (material, medium) [1]",
        "suction_increase_pct": "100 (mu_suction / mu_water - 1) at condition (material, "
        "state) [%]",
        "water_change_pct": "100 (mu_water / mu_air - 1) at condition (material, state) [%]",
    },
    "pulloff": {
        "smooth_force_n": "normal pull-off force on a smooth flat surface [N]",
        "sponge_force_n": "normal pull-off force on sponge [N]",
        "perforated_force_n": "normal pull-off force on the perforated panel [N]",
    },
}
