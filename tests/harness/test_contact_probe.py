"""The contact probe (issue 13): the pad's resting gap is the analytic distance from the engine's
poses, the suction at rest is eq. (5) at that gap, and the matched contact profile puts every
engine's pad at the same gap (and the tunable ones at the same stiffness) at 1 N."""

from __future__ import annotations

import math

import numpy as np
import pytest

from suctionbench.adapters import ENGINES
from suctionbench.adapters.contact_profiles import (
    MATCHED_GAP_TOLERANCE_M,
    MATCHED_STIFFNESS_TOLERANCE,
    MATCHED_TARGET_GAP_M,
    MATCHED_TARGET_STIFFNESS_N_PER_M,
    contact_settings,
)
from suctionbench.harness.model.geometry import quat_to_matrix
from suctionbench.harness.model.scene import BodyState
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.contact_probe import (
    TUBE_RADIUS_M,
    ContactProbeTrial,
    build_scene,
    orifice_gap_m,
    run_contact_probe,
)
from suctionbench.harness.trials.friction import PAD_HALF_EXTENTS_M

SURFACES = ("plate", "tube")
TUNABLE = ("mujoco", "pybullet")
"""Engines whose contact stiffness the matched profile sets (DART has no knob in dartpy 6.20,
Klamp't's kStiffness gives no settled linear spring: docs/contact_compliance.md)."""


def _gap_by_hand(surface: str, position_m, quat_wxyz) -> float:
    """The orifice (bottom-face centre) to the surface, written out again independently."""
    rotation = quat_to_matrix(np.asarray(quat_wxyz, dtype=float))
    orifice = np.asarray(position_m) - PAD_HALF_EXTENTS_M[2] * rotation[:, 2]
    if surface == "plate":
        return float(orifice[2])
    return float(math.sqrt(orifice[1] ** 2 + orifice[2] ** 2) - TUBE_RADIUS_M)


def _matched(engine: str) -> tuple:
    settings = contact_settings("matched", engine)
    return tuple(sorted((k, v) for k, v in settings.items()))


@pytest.mark.parametrize("engine", list(ENGINES))
@pytest.mark.parametrize("surface", SURFACES)
def test_measured_gap_is_the_distance_from_the_engines_pad_pose(engine, surface):
    row = run_contact_probe(ContactProbeTrial(engine, surface, 1.0))
    assert row.outcome in ("static", "moving")
    by_hand = _gap_by_hand(surface, row.pad_position_m, row.pad_quat_wxyz)
    assert row.resting_gap_m == pytest.approx(by_hand, abs=1e-12)
    assert abs(row.resting_gap_m) < 2e-3  # pressed on the surface, not through or off it


@pytest.mark.parametrize("engine", list(ENGINES))
def test_gap_of_a_pad_placed_by_the_engine_is_its_analytic_distance(engine):
    # The pad teleported 0.3 mm above the tube's crown and rolled 2 deg about x: the gap read
    # back from the engine's pose is the distance from the orifice to the tube surface.
    trial = ContactProbeTrial(engine, "tube", 1.0)
    scene = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    angle = math.radians(2.0)
    quat = (math.cos(0.5 * angle), math.sin(0.5 * angle), 0.0, 0.0)
    centre = np.array([0.0, 0.0, TUBE_RADIUS_M + 3e-4 + PAD_HALF_EXTENTS_M[2]])
    zero = np.zeros(3)
    adapter.set_body_state("pad", BodyState(centre, np.asarray(quat), zero, zero))
    state = adapter.body_state("pad")
    gap = orifice_gap_m("tube", state.position_m, state.quat_wxyz)
    orifice_y = PAD_HALF_EXTENTS_M[2] * math.sin(angle)
    orifice_z = centre[2] - PAD_HALF_EXTENTS_M[2] * math.cos(angle)
    expected = math.hypot(orifice_y, orifice_z) - TUBE_RADIUS_M
    assert gap == pytest.approx(expected, abs=1e-9)
    assert 3.0e-4 < gap < 3.1e-4  # the roll lifts the orifice off the crown by 3.7 um


@pytest.mark.parametrize("engine", list(ENGINES))
def test_suction_at_rest_is_eq5_at_the_resting_gap(engine):
    trial = ContactProbeTrial(engine, "plate", 1.0)
    row = run_contact_probe(trial)
    assert row.suction_at_rest_n == pytest.approx(
        float(trial.suction_model().force(row.resting_gap_m)), rel=1e-12
    )
    assert row.contact_force_n == pytest.approx(1.0, rel=0.02)  # static: contact carries N


def test_mujoco_default_pad_sinks_most_and_is_softest():
    # MuJoCo's default soft contact (solref 0.02 s, solimp 0.9-0.95) on the 7 g pad at 1 N.
    row = run_contact_probe(ContactProbeTrial("mujoco", "plate", 1.0))
    assert row.outcome == "static"
    assert 0.7e-3 < row.penetration_m < 0.9e-3
    assert 1.8e3 < row.normal_stiffness_n_per_m < 2.5e3
    assert row.suction_at_rest_n == pytest.approx(1.2)  # sealed: F_max


@pytest.mark.parametrize("engine", list(ENGINES))
def test_matched_profile_gap_at_1n_is_the_common_target(engine):
    row = run_contact_probe(ContactProbeTrial(engine, "plate", 1.0, solver=_matched(engine)))
    assert row.outcome == "static"
    assert abs(row.resting_gap_m - MATCHED_TARGET_GAP_M) <= MATCHED_GAP_TOLERANCE_M


@pytest.mark.parametrize("engine", TUNABLE)
def test_matched_profile_stiffness_at_1n_is_the_common_target(engine):
    row = run_contact_probe(ContactProbeTrial(engine, "plate", 1.0, solver=_matched(engine)))
    target = MATCHED_TARGET_STIFFNESS_N_PER_M
    assert abs(row.normal_stiffness_n_per_m - target) <= MATCHED_STIFFNESS_TOLERANCE * target
