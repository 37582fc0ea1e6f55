"""The paper's success test: the object pulled into the palm and held at rest (Sec. IV-D)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from suctionbench.harness.model.hand_model import hand_spec
from suctionbench.harness.trials.outcome import (
    PULLED_IN_GAP_M,
    SUCCESS,
    classify,
    palm_face,
    palm_gap_m,
)

TIPS = {f: {f"{f}_p3"} for f in ("left_rear", "left_front", "right_rear")}
TUBE = {"radius_m": 0.024, "length_m": 0.1}


def test_three_fingertip_hold_away_from_the_palm_is_a_pinch_not_a_success():
    outcome = classify(False, 0.0, 0.0, TIPS, palm=False, palm_gap=0.03, ever_touched=True)
    assert outcome == "pinch"
    assert outcome not in SUCCESS


def test_pulled_into_the_palm_by_fingers_of_both_sides_is_a_power_grasp():
    assert classify(False, 0.0, 0.0, TIPS, False, PULLED_IN_GAP_M, True) == "power_grasp"
    two = {"left_rear": {"left_rear_p2"}, "right_front": {"right_front_p2"}}
    assert classify(False, 0.0, 0.0, two, True, -0.001, True) == "power_grasp"
    assert classify(False, 0.0, 0.0, two, False, 0.004, True) == "two_finger_grasp"
    assert classify(False, 0.0, 0.0, two, False, 0.006, True) == "pinch"


def test_a_held_object_must_be_at_rest_in_position_and_orientation():
    assert classify(False, 0.049, 0.9, TIPS, True, 0.0, True) == "power_grasp"
    # held by both sides but moving: a grasp that did not settle, named so, not a success
    assert classify(False, 0.051, 0.0, TIPS, True, 0.0, True) == "unsettled"
    assert classify(False, 0.0, 1.1, TIPS, True, 0.0, True) == "unsettled"
    assert classify(False, 0.051, 0.0, TIPS, False, 0.02, True) == "unsettled"
    assert "unsettled" not in SUCCESS
    one_side = {f: TIPS[f] for f in ("left_rear", "left_front")}
    assert classify(False, 0.0, 0.0, one_side, True, 0.0, True) == "pushed_away"
    assert classify(False, 0.0, 0.0, {}, False, 0.05, False) == "missed"
    assert classify(True, 0.0, 0.0, TIPS, True, 0.0, True) == "diverged"


def test_palm_gap_of_a_tube_over_beside_and_tilted_above_the_palm():
    face = palm_face(hand_spec().urdf_path)
    assert face == pytest.approx((0.0, 0.055, 0.04))
    eye = np.eye(3)
    assert palm_gap_m("cylinder", TUBE, [0.0, 0.030, 0.0], eye, face) == pytest.approx(0.006)
    assert palm_gap_m("cylinder", TUBE, [0.0, 0.021, 0.0], eye, face) == pytest.approx(-0.003)
    # beside the palm: 10 mm past its edge in x, axis 10 mm above its plane
    beside = palm_gap_m("cylinder", TUBE, [0.065, 0.010, 0.0], eye, face)
    assert beside == pytest.approx(math.hypot(0.010, 0.010) - 0.024)
    c, s = math.cos(math.radians(5.0)), math.sin(math.radians(5.0))
    tilted = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])  # about +x
    gap = palm_gap_m("cylinder", TUBE, [0.0, 0.030, 0.0], tilted, face)
    # nearest where the lowered end of the axis leaves the palm, at its edge z = 0.04 m
    assert gap == pytest.approx(0.030 - 0.040 * s / c - 0.024, abs=5e-4)
    assert palm_gap_m("sphere", {"radius_m": 0.02}, [0.0, 0.05, 0.0], eye, face) == pytest.approx(
        0.03
    )
    box = {"half_extents_m": (0.01, 0.02, 0.01)}
    assert palm_gap_m("box", box, [0.0, 0.025, 0.0], eye, face) == pytest.approx(0.005)
