"""Pinch trial (Sec. V-B, eqs. 7-8, Fig. 15): ejection of a squeezed triangular prism."""

from __future__ import annotations

import math

import numpy as np
import pytest

from suctionbench.adapters import ENGINES
from suctionbench.harness.model.geometry import ClosestPoint, quat_to_matrix
from suctionbench.harness.trials.pinch import (
    PinchTrial,
    _pad_frames,
    build_scene,
    predicted_limits,
    rotation_vector,
    run_pinch,
)

NSGS = (("lcp_solver", "nsgs"),)
# NSGS capped at 30 sweeps (dartpy's default 100): 4.3x cheaper in a held grasp, same μ here.
NSGS_30 = (("lcp_solver", "nsgs"), ("nsgs_max_sweeps", 30))
# DART's default boxed LCP (Dantzig) gives 0.8-0.9 of the set μ in this two-sided pinch
# (measured); its NSGS solver gives the set μ. Cases that need the μ exactly are xfail there.
_DART_DANTZIG = {
    "pads": "DART dantzig: ejected during the initial 1 N hold (measured), eq. (7) says 1.168 N",
    "ground": "DART dantzig: ejected at F_a = 2.070 N (measured), eq. (7) says 2.368 N",
}


@pytest.mark.parametrize("engine", list(ENGINES))
def test_below_the_critical_angle_the_pinch_holds_at_full_squeeze(engine):
    # alpha = 8 deg < alpha_c = 11.3 deg (dynamic μ 0.20, water): any squeeze holds.
    row = run_pinch(PinchTrial(engine, 8.0, "no_suction", "dynamic"))
    assert row.outcome == "held", row.message
    assert not row.ejected
    assert row.max_squeeze_n == 5.5 == row.predicted_limit_n
    assert abs(row.prism_displacement_m) < 1e-3
    assert row.pad_tangential_error_m < 1e-3


@pytest.mark.parametrize("engine", list(ENGINES))
@pytest.mark.parametrize("state", ["static", "dynamic"])
def test_above_the_critical_angle_the_initial_squeeze_ejects(engine, state):
    # alpha = 25 deg > alpha_c (18.8 deg static, 11.3 deg dynamic): -N sin(alpha) ejects.
    row = run_pinch(PinchTrial(engine, 25.0, "no_suction", state))
    assert row.outcome == "ejected_initial", row.message
    assert row.ejected and row.max_squeeze_n == 0.0 == row.predicted_limit_n
    # pushed out along +y, away from the palm (5 mm, or contact lost before that)
    assert row.prism_displacement_m > 1e-3
    assert row.ejection_time_s < 0.1


def _suction_cases():
    for engine in ENGINES:
        for reaction in ("pads", "ground"):
            marks = ()
            if engine == "dart":
                marks = pytest.mark.xfail(strict=True, reason=_DART_DANTZIG[reaction])
            yield pytest.param(engine, reaction, (), marks=marks, id=f"{engine}-{reaction}")
    for reaction in ("pads", "ground"):
        yield pytest.param("dart", reaction, NSGS, id=f"dart_nsgs-{reaction}")
        yield pytest.param("dart", reaction, NSGS_30, id=f"dart_nsgs30-{reaction}")


def _effective_mu(row, reaction: str) -> float:
    """The μ for which eq. (7) ejects at the measured squeeze F_a (F_s the mean suction).

    Ground: F_a = F_s sin a / (sin a - μ cos a), so μ = tan a (F_a - F_s) / F_a. Pads
    (N = F_a + F_s): F_a = F_s μ cos a / (sin a - μ cos a), so μ = tan a F_a / (F_a + F_s).
    """
    tan_a = math.tan(math.radians(row.vertex_angle_deg))
    f_a, f_s = row.max_squeeze_n, row.mean_suction_n
    return tan_a * (f_a - f_s) / f_a if reaction == "ground" else tan_a * f_a / (f_a + f_s)


@pytest.mark.parametrize("engine,reaction,solver", list(_suction_cases()))
def test_with_suction_25_deg_holds_up_to_eq_7(engine, reaction, solver):
    # Dynamic μ under suction (Table I: 0.23), F_s = 1.2 N. Eq. (7) with F_sc = 0 (reaction
    # grounded) gives F_s sin a / (sin a - μ cos a) = 2.368 N; with the reaction on the pads the
    # contact carries F_sc = F_s and eq. (7) gives 1.168 N. Measured: mujoco 1.180 / 2.380,
    # pybullet 1.182 / 2.382, dart nsgs 1.178 / 2.382, dart nsgs 30 sweeps 1.178 / 2.382.
    trial = PinchTrial(engine, 25.0, "suction", "dynamic", suction_reaction=reaction, solver=solver)
    row = run_pinch(trial)
    assert row.mu == 0.23 and row.contact_medium == "suction"
    assert row.outcome == "ejected", row.message
    expected = row.predicted_limit_n if reaction == "ground" else row.predicted_limit_full_fsc_n
    assert expected == pytest.approx(2.368 if reaction == "ground" else 1.168, abs=1e-3)
    assert row.max_squeeze_n == pytest.approx(expected, abs=0.5)
    assert row.max_squeeze_n >= expected - 0.05  # never fails before eq. (7) says it must
    assert row.mean_suction_n == pytest.approx(1.2, rel=1e-3)  # sealed orifices throughout
    # The engine-fidelity tolerance: the μ eq. (7) infers from the ejection is the set μ
    # within 5 % (dart nsgs and nsgs 30 sweeps: 0.2310 / 0.2309).
    assert _effective_mu(row, reaction) == pytest.approx(row.mu, rel=0.05)


@pytest.mark.parametrize("solver", [NSGS, NSGS_30], ids=["nsgs", "nsgs30"])
def test_dart_nsgs_pinch_holds_just_below_the_critical_angle(solver):
    # alpha_c = atan(0.20) = 11.31 deg (dynamic μ, water, no suction): 11 deg holds, 11.6 deg
    # ejects at the first squeeze. DART's Dantzig ejects at 11 deg too (measured): its
    # two-contact pinch holds only 0.8-0.9 of μ.
    below = run_pinch(PinchTrial("dart", 11.0, "no_suction", "dynamic", solver=solver))
    assert below.outcome == "held", below.message
    above = run_pinch(PinchTrial("dart", 11.6, "no_suction", "dynamic", solver=solver))
    assert above.outcome == "ejected_initial", above.message


def test_with_static_suction_friction_25_deg_holds_to_the_max():
    # Static μ under suction 0.40: both limits of eq. (7) exceed 5.5 N.
    row = run_pinch(PinchTrial("mujoco", 25.0, "suction", "static"))
    assert row.mu == 0.40
    assert row.outcome == "held" and row.max_squeeze_n == 5.5


def test_predicted_limits_are_the_two_ends_of_eq_8():
    a = math.radians(25.0)
    trial = PinchTrial("mujoco", 25.0, "suction", "dynamic", friction_under_suction=False)
    limit, full = predicted_limits(trial)
    assert trial.mu == 0.20
    gap = math.sin(a) - 0.2 * math.cos(a)
    assert limit == pytest.approx(1.2 * math.sin(a) / gap)
    assert full == pytest.approx(1.2 * 0.2 * math.cos(a) / gap)
    assert predicted_limits(PinchTrial("mujoco", 8.0, "suction", "dynamic")) == (5.5, 5.5)


def test_pads_sit_flush_at_mid_face_facing_the_prism():
    trial = PinchTrial("mujoco", 20.0, "suction", "dynamic")
    scene = build_scene(trial)
    prism = scene.body("prism")
    rotation = quat_to_matrix(np.asarray(prism.quat_wxyz))
    np.testing.assert_allclose(rotation[:2, :2], -np.eye(2), atol=1e-15)  # apex towards -y
    closest = ClosestPoint(prism)
    for name, (com, rot) in zip(("pad_left", "pad_right"), _pad_frames(trial), strict=True):
        pad = scene.body(name)
        np.testing.assert_allclose(pad.position_m, com)
        face = com + 0.003 * rot[:, 2]
        gap, _ = closest.query(((face - prism.position_m) @ rotation)[None])
        assert abs(gap[0]) < 1e-12  # flush
        # the pad's normal points into the prism and has a -y component (eq. 7's -N sin a)
        assert rot[1, 2] == pytest.approx(math.sin(math.radians(20.0)))
        assert abs(rot[0, 2]) == pytest.approx(math.cos(math.radians(20.0)))
        assert rot[0, 2] * com[0] < 0.0


def test_rotation_vector_round_trips():
    rng = np.random.default_rng(1)
    for _ in range(100):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = rng.uniform(0.0, math.pi - 1e-3)
        q = np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])
        np.testing.assert_allclose(rotation_vector(quat_to_matrix(q)), angle * axis, atol=1e-9)


def test_record_rejects_unknown_names():
    with pytest.raises(ValueError, match="condition"):
        PinchTrial("mujoco", 25.0, "vacuum", "dynamic")
    with pytest.raises(ValueError, match="suction_reaction"):
        PinchTrial("mujoco", 25.0, "suction", "dynamic", suction_reaction="arm")
