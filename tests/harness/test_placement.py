"""The start of an acquisition trial against the open hand (harness.model.placement)."""

from __future__ import annotations

import math

import pytest

from suctionbench.harness.model.geometry import quat_about_x
from suctionbench.harness.model.hand_model import hand_spec
from suctionbench.harness.model.placement import start_penetration_m

TUBE = {"radius_m": 0.024, "length_m": 0.1}  # the 48 mm PVC tube (Sec. IV-A)


@pytest.fixture(scope="module")
def open_hand():
    hand = hand_spec({})
    return hand, dict(zip(hand.joint_names, hand.open_pose(), strict=True))


def _depth(open_hand, x_m, y_m, tilt_deg=0.0):
    hand, q_open = open_hand
    centre = (x_m, TUBE["radius_m"] + y_m, 0.0)
    quat = quat_about_x(math.radians(tilt_deg))
    return start_penetration_m(hand.urdf_path, q_open, "cylinder", TUBE, centre, quat)


def test_a_tube_touching_the_palm_between_the_fingers_starts_clear(open_hand):
    assert _depth(open_hand, 0.0, 0.0) == (0.0, None)


def test_a_tube_4_cm_off_the_palm_starts_clear_of_every_finger(open_hand):
    for x_m in (0.0, 0.04, 0.08, 0.12, 0.16):
        assert _depth(open_hand, x_m, 0.04) == (0.0, None)


def test_tubes_on_the_palm_beside_it_start_inside_the_open_fingers(open_hand):
    # MuJoCo's contact distances at the same starts: -5.49, -14.25, -23.01, -26.54 mm
    for x_m, depth_mm in ((0.04, 5.49), (0.08, 14.25), (0.12, 23.01), (0.16, 26.54)):
        depth, link = _depth(open_hand, x_m, 0.0)
        assert depth * 1e3 == pytest.approx(depth_mm, abs=0.01)
        assert link.startswith("right_")


def test_a_tube_tilted_5_degrees_with_its_centre_a_radius_off_the_palm_dips_into_it(open_hand):
    depth, link = _depth(open_hand, 0.0, 0.0, tilt_deg=5.0)
    assert link == "palm"
    # its end sits (L/2) sin 5 deg - r (1 - cos 5 deg) = 4.27 mm below the centre's level;
    # the palm's face ends before the tube's end, so the overlap is less
    assert 3.0e-3 < depth < 4.27e-3


def test_a_trial_starting_inside_the_fingers_is_not_run_in_any_engine():
    from suctionbench.harness.trials.acquisition import AcquisitionTrial, run_acquisition

    for engine in ("mujoco", "pybullet", "dart", "klampt"):
        result = run_acquisition(AcquisitionTrial(engine=engine, condition="drag", x_m=0.08))
        assert result.outcome == "starts_inside_hand" and not result.success
        assert result.steps == 0
        assert result.start_penetration_m * 1e3 == pytest.approx(14.25, abs=0.01)
        assert result.message.startswith("starts 14.25 mm inside right_")


def test_a_trial_starting_clear_records_no_penetration_and_runs():
    from suctionbench.harness.trials.acquisition import AcquisitionTrial, run_acquisition

    result = run_acquisition(AcquisitionTrial(engine="mujoco", condition="drag", y_m=0.04))
    assert result.start_penetration_m == 0.0 and result.steps > 0


def test_a_tilted_tube_is_placed_touching_the_palm_with_the_rim_of_its_end():
    from suctionbench.harness.trials.acquisition import AcquisitionTrial, build_scene

    scene, _ = build_scene(AcquisitionTrial(engine="mujoco", tilt_deg=5.0))
    tilt = math.radians(5.0)
    expected_y_m = 0.024 * math.cos(tilt) + 0.05 * math.sin(tilt)  # 28.27 mm
    assert scene.body("object").position_m[1] == pytest.approx(expected_y_m, abs=1e-12)
    hand = hand_spec({})
    q_open = dict(zip(hand.joint_names, hand.open_pose(), strict=True))
    body = scene.body("object")
    depth, link = start_penetration_m(
        hand.urdf_path, q_open, body.shape, dict(body.dims), body.position_m, body.quat_wxyz
    )
    assert (depth, link) == (0.0, None)
