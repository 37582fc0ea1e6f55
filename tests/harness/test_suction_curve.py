"""Suction-curve trial (Fig. 5): every engine applies exactly the suction the harness computes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from suctionbench.adapters import ENGINES
from suctionbench.harness.model.geometry import matrix_to_quat, quat_to_matrix
from suctionbench.harness.physics import Pump, SuctionModel, suction_force
from suctionbench.harness.trials.suction_curve import (
    SuctionCurveTrial,
    analytic_curve,
    run_suction_curve,
    suction_curve_rows,
)

GAPS_M = (2e-4, 1e-3, 5e-3)


@pytest.mark.parametrize("engine", list(ENGINES))
@pytest.mark.parametrize("gap_m", GAPS_M)
def test_engine_applies_the_intended_force(engine, gap_m):
    # Measured (mujoco 4.0.1, pybullet 3.2.7, dartpy 6.20): rel_error < 1e-18 in all three;
    # PyBullet's velocities are double precision, so no looser bound is needed for it.
    trial = SuctionCurveTrial(engine, gap_m)
    row = run_suction_curve(trial)
    assert row.outcome == "ok", row.message
    assert row.rel_error < 1e-6
    assert row.applied_force_n == pytest.approx(row.intended_force_n, rel=1e-6)
    exact = suction_force(
        gap_m, trial.max_flow_m3s, trial.max_force_n, trial.orifice_diameter_m, trial.pad_width_m
    )
    assert row.model_force_n == float(exact)
    # The harness saw the gap that was set, and gave that orifice the model force.
    assert row.harness_gap_m == pytest.approx(gap_m, abs=1e-12)
    assert row.orifice_force_n == pytest.approx(row.model_force_n, rel=1e-9)
    # The other three orifices add a far-field pull of under 1 % at these gaps.
    assert row.intended_force_n == pytest.approx(row.model_force_n, rel=0.01)
    # The pull is towards the orifice: along -x, the left rear orifice's normal being +x.
    assert row.intended_force_vec_n[0] < 0.0


def test_rows_cover_the_gaps_and_record_the_engine():
    rows = suction_curve_rows("mujoco", (1e-3, 2e-3), pump_scale=0.5)
    assert [r["gap_m"] for r in rows] == [1e-3, 2e-3]
    assert all(r["engine_version"] and r["solver_settings"]["timestep_s"] == 1e-3 for r in rows)
    half = SuctionModel(Pump().scaled(0.5))
    assert rows[0]["model_force_n"] == pytest.approx(float(half.force(1e-3)), rel=1e-12)


def test_analytic_curve_branches_meet_at_the_transition_distance():
    model = SuctionModel()
    curve = analytic_curve(np.array([0.0, 1e-4, 1e-3, 5e-3]), model)
    delta_t = curve.transition_distance_m
    assert delta_t == pytest.approx(model.transition_distance_m)
    assert 1e-4 < delta_t < 1e-3
    assert curve.bernoulli_force_n[0] == math.inf
    assert curve.simplified_force_n[0] == pytest.approx(1.2)
    # Beyond delta_t, eq. (5) is eq. (2); at delta_t, eq. (2) is F_max / 3 (eq. 6).
    np.testing.assert_allclose(curve.simplified_force_n[2:], curve.bernoulli_force_n[2:])
    at_t = analytic_curve(np.array([delta_t]), model)
    assert at_t.bernoulli_force_n[0] == pytest.approx(curve.max_force_n / 3.0, rel=1e-12)
    assert at_t.simplified_force_n[0] == pytest.approx(curve.max_force_n / 3.0, rel=1e-12)


def test_matrix_to_quat_round_trips():
    rng = np.random.default_rng(0)
    rotations = [quat_to_matrix(q / np.linalg.norm(q)) for q in rng.normal(size=(200, 4))]
    rotations += [np.diag(d) for d in ([1, -1, -1], [-1, 1, -1], [-1, -1, 1], [1, 1, 1])]
    for rot in rotations:
        back = quat_to_matrix(np.asarray(matrix_to_quat(rot)))
        np.testing.assert_allclose(back, rot, atol=1e-12)
