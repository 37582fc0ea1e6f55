"""Water on the fingers: eq. (1)'s drag on each phalanx, a switch recorded in every row."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from suctionbench.harness.model.finger_water import FingerWater
from suctionbench.harness.model.hand_model import hand_spec
from suctionbench.harness.model.kinematics import ReferenceKinematics
from suctionbench.harness.physics import FLAT_PLATE_DRAG_COEFFICIENT
from suctionbench.harness.trials.acquisition import AcquisitionTrial, prepare
from suctionbench.harness.trials.records import record_columns


def _poses(hand, water, q_by_name):
    kin = ReferenceKinematics(hand.urdf_path)
    pin.framesForwardKinematics(kin.model, kin.data, kin.q_from_names(q_by_name))
    ids = [kin.frame_id(link) for link in water.links]
    return (
        np.array([kin.data.oMf[i].translation for i in ids]),
        np.array([kin.data.oMf[i].rotation for i in ids]),
    )


def test_straight_finger_swinging_about_its_base_feels_the_flat_plate_integral():
    hand = hand_spec()
    water = FingerWater(hand)
    positions, rotations = _poses(hand, water, {})
    qd = np.zeros(len(hand.joint_names))
    j1 = hand.joint_names.index("left_rear_j1")
    qd[j1] = 2.0
    tau = water.torques(positions, rotations, qd).copy()  # the buffer is reused
    # -1/2 rho C_d w omega^2 int_0^L r^3 dr over the 120 mm x 16 mm finger, face-on
    exact = -0.5 * 1000.0 * FLAT_PLATE_DRAG_COEFFICIENT * 0.016 * 2.0**2 * 0.12**4 / 4.0
    assert FLAT_PLATE_DRAG_COEFFICIENT == 1.2
    assert tau[j1] == pytest.approx(exact, rel=0.01)
    others = [i for i, n in enumerate(hand.joint_names) if not n.startswith("left_rear")]
    np.testing.assert_array_equal(tau[others], 0.0)
    # drag opposes motion at every joint of that finger; reversing the swing flips it
    assert np.all(tau[:3] < 0.0)
    np.testing.assert_allclose(water.torques(positions, rotations, -qd), -tau, rtol=1e-12)


def test_the_switch_is_off_by_default_recorded_and_only_acts_in_water():
    trial = AcquisitionTrial(engine="mujoco", condition="drag")
    assert record_columns(trial)["finger_hydrodynamics"] is False
    assert prepare(trial)[1].finger_water is None
    on = AcquisitionTrial(engine="mujoco", condition="drag", finger_hydrodynamics=True)
    assert record_columns(on)["finger_hydrodynamics"] is True
    assert prepare(on)[1].finger_water is not None
    dry = AcquisitionTrial(engine="mujoco", condition="no_hydro", finger_hydrodynamics=True)
    assert prepare(dry)[1].finger_water is None  # "without any hydrodynamic forces"
