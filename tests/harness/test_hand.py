"""The tendon hand law: routing, preloaded softening springs, and the 5.5 N tension cap."""

from __future__ import annotations

import numpy as np
import pytest

from suctionbench.harness.model.hand import HandMechanics, TendonHand
from suctionbench.harness.model.hand_model import FINGERS, hand_spec
from suctionbench.harness.model.kinematics import ReferenceKinematics


@pytest.fixture(scope="module")
def hand():
    return hand_spec()


def test_tension_cap_gives_the_papers_5p5_newton_pinch(hand):
    tendon = TendonHand(hand)
    m = tendon.mechanics
    kin = ReferenceKinematics(hand.urdf_path)
    tau = {
        f"left_rear_j{k + 1}": r * tendon.max_tension_n - p
        for k, (r, p) in enumerate(zip(m.moment_arms_m, m.preload_nm, strict=True))
    }
    assert kin.pad_normal_force({}, "left_rear_orifice", tau) == pytest.approx(5.5, rel=1e-9)


def test_open_hand_at_rest_feels_only_the_preload(hand):
    tendon = TendonHand(hand, closing_time_s=1.0)
    q_open = np.asarray(hand.joint_lower_rad)
    tau = tendon.torques(0.0, q_open, np.zeros(12))
    # t = 0: the spool sits where the tendon is (no stretch); only the tendon's damping against
    # the spool's first-step speed pulls, against the springs' preload.
    drive = tendon.drive
    np.testing.assert_allclose(drive.spool_speed_ms, drive.spool_speed_ms[0])
    tension = drive.damping_ns_per_m * drive.spool_speed_ms[0]
    assert 0.0 < tension < 5.0
    expected = np.tile([0.006, 0.005, 0.004], 4) * tension - np.tile([0.010, 0.015, 0.020], 4)
    np.testing.assert_allclose(tau, expected, atol=1e-15)

def test_base_joint_has_the_smallest_preload_and_stiffness_falls_with_curl(hand):
    m = HandMechanics.load()
    assert m.preload_nm[0] == min(m.preload_nm)
    tendon = TendonHand(hand)
    q_open = np.asarray(hand.joint_lower_rad)
    u_max = np.asarray(hand.joint_upper_rad) - q_open
    eps = 1e-6
    k_open = (tendon.spring_torque(q_open + eps) - tendon.spring_torque(q_open)) / eps
    k_full = tendon.spring_torque(q_open + u_max) - tendon.spring_torque(q_open + u_max - eps)
    k_full /= eps
    np.testing.assert_allclose(k_full / k_open, 0.5, rtol=1e-4)


def test_tendon_routing_torque_is_moment_arm_times_tension(hand):
    tendon = TendonHand(hand)
    q = np.asarray(hand.joint_lower_rad)
    tendon.torques(0.0, q, np.zeros(12))
    # a stalled motor: every spool a full cap's stretch ahead of its blocked finger
    tendon.drive.spool_m[:] = tendon.drive.max_stretch_m
    tau = tendon.torques(0.001, q, np.zeros(12))  # tension clipped at the cap
    assert np.all(tendon.tension_n == pytest.approx(tendon.max_tension_n))
    spring = tendon.spring_torque(q)
    idx = {n: i for i, n in enumerate(hand.joint_names)}
    for finger in FINGERS:
        for k, r in enumerate((0.006, 0.005, 0.004)):
            j = idx[f"{finger}_j{k + 1}"]
            assert tau[j] == pytest.approx(r * tendon.max_tension_n - spring[j], rel=1e-12)


def test_excursion_reference_shuts_in_the_closing_time(hand):
    tendon = TendonHand(hand, closing_time_s=1.0)
    s_half = tendon.excursion_reference(0.5)
    assert np.all((0.0 < s_half) & (s_half < tendon.full_excursion_m))
    np.testing.assert_allclose(tendon.excursion_reference(1.0), tendon.full_excursion_m)
    s_end = tendon.excursion_reference(1.2)
    np.testing.assert_allclose(s_end, tendon.full_excursion_m)
    rate_end = tendon.profile.rate_ms(s_end)
    np.testing.assert_allclose(rate_end, 0.0)
