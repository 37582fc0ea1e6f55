"""The pinch by the hand (Sec. V-B, Figs. 13-15): straight fingers, a tendon, contacts' squeeze."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from suctionbench.adapters import ENGINES
from suctionbench.adapters.mujoco import MujocoAdapter
from suctionbench.harness.model.scene import Contact
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.hand_pinch import (
    HandPinchTrial,
    _HandPinch,
    build_scene,
    finger_geometry,
    max_vertex_angle_deg,
    pad_squeezes_n,
    run_hand_pinch,
)

# as experiments/triangle_pinch_hand.yaml: DART's NSGS (the set μ in a two-sided pinch), MuJoCo's
# stiff contact (the light fingertip stays flush)
SOLVER = {"dart": (("lcp_solver", "nsgs"),), "mujoco": (("contact_solref", (0.002, 1.0)),)}


def _trial(engine: str, alpha_deg: float, condition: str, **kw) -> HandPinchTrial:
    return HandPinchTrial(
        engine, alpha_deg, condition, "dynamic", solver=SOLVER.get(engine, ()), **kw
    )


def test_pad_squeezes_sum_each_fingers_contacts_with_the_prism():
    o, n = np.zeros(3), np.array([1.0, 0.0, 0.0])
    contacts = [
        Contact("left_rear_p1", "prism", o, n, 1.25),
        Contact("prism", "left_rear_p1", o, n, 0.5),
        Contact("right_rear_p1", "prism", o, n, 2.0),
        Contact("left_front_p1", "prism", o, n, 7.0),  # not a pinching finger
        Contact("right_rear_p1", "palm", o, n, 9.0),  # not the prism
    ]
    squeezes = pad_squeezes_n(contacts, ("left_rear_p1", "right_rear_p1"))
    assert squeezes.tolist() == [1.75, 2.0]


def test_the_prism_sits_flush_on_the_distal_pads_and_the_fingertips_stop_short_of_its_apex():
    g = finger_geometry()
    # xacro defaults: bases 45 mm off the axis, 6 mm half thickness, 120 mm finger whose distal
    # phalanx starts at 90 mm, orifice 8 mm further
    assert (g.base_x_m, g.half_thickness_m, g.length_m) == (0.045, 0.006, 0.12)
    assert g.distal_start_m == pytest.approx(0.090) and g.orifice_m == pytest.approx(0.098)
    alpha = math.radians(16.0)
    s_apex = (0.045 - 0.006 * math.cos(alpha)) / math.sin(alpha)
    assert g.apex_distance_m(alpha) == pytest.approx(s_apex) == pytest.approx(0.1423, abs=1e-4)
    assert g.side_length_m(alpha) == pytest.approx(s_apex - 0.090)
    # beyond 19.13 deg the fingertips (120 mm) would reach past the apex
    top = max_vertex_angle_deg()
    assert top == pytest.approx(19.13, abs=0.01)
    assert g.apex_distance_m(math.radians(top)) == pytest.approx(0.120, abs=1e-6)
    with pytest.raises(ValueError, match="past the prism's apex"):
        HandPinchTrial("mujoco", 20.0, "no_suction", "dynamic")
    # the pads' orifices lie on the prism's faces at the pinch pose (suction sealed, gap 0)
    trial = _trial("mujoco", 16.0, "suction")
    scene, hand = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    pinch = _HandPinch(trial, adapter, scene, hand)
    adapter.set_joint_state(pinch.q_pose, np.zeros(len(hand.joint_names)))
    pinch.before(0.0)
    assert np.all(np.abs(pinch.water.gap_m) < 1e-9)
    assert pinch.water.suction_n.tolist() == pytest.approx([1.2, 1.2])


def test_the_tension_cap_gives_the_5p5_n_pinch_at_a_straight_fingers_orifice():
    trial = _trial("mujoco", 10.0, "no_suction")
    scene, hand = build_scene(trial)
    pinch = _HandPinch(trial, rig.build_engine(trial, scene), scene, hand)
    # T_max r1 = 5.5 N x 98 mm + the 10 mN m preload (Sec. II-A; mechanics.yaml)
    assert pinch.tension_max == pytest.approx((5.5 * 0.098 + 0.010) / 0.006)
    # 1 N initial squeeze at the pose: the spring has wound up by alpha + 1.35 rad
    u = math.radians(10.0) + 1.35
    spring = 0.010 + 0.015 * u * (1.0 - 0.5 * u / (2.0 * 2.95))
    assert pinch.tension_0 == pytest.approx((1.0 * 0.098 + spring) / 0.006)


@pytest.mark.parametrize("engine", list(ENGINES))
def test_the_hand_holds_below_the_critical_angle_and_ejects_well_above_it(engine):
    # dynamic μ 0.20 (acrylic, water): α_c = 11.3 deg. A fast ramp keeps the test short.
    fast = {"ramp_rate_ns": 10.0, "final_hold_s": 0.1}
    held = run_hand_pinch(_trial(engine, 8.0, "no_suction", **fast))
    assert held.outcome == "held", held.message
    assert held.tension_at_release_n == pytest.approx(91.5)
    # the pads' measured squeeze, not the input: within 1 N of the tension's ideal 5.3 N
    assert 4.3 < held.held_squeeze_n < 6.3
    assert held.held_squeeze_n == held.max_squeeze_n
    assert abs(held.prism_displacement_m) < 1e-3
    out = run_hand_pinch(_trial(engine, 16.0, "no_suction", **fast))
    assert out.outcome == "ejected_initial", out.message
    # squeezed out wide end first, towards the palm
    assert out.prism_displacement_m > 1e-3 and out.ejection_time_s < 0.3


def test_the_squeeze_at_ejection_is_the_contacts_own_force_not_the_tensions(monkeypatch):
    # 19 deg with suction: the tension ramps until eq. (7) ejects the prism. The contact carries
    # the squeeze of the tension and the suction's reaction on the finger (eq. 8, F_sc = F_s),
    # so what it measures exceeds the tension's ideal squeeze at the orifice.
    trial = _trial("mujoco", 19.0, "suction")
    row = run_hand_pinch(trial)
    assert row.outcome == "ejected", row.message
    assert row.predicted_limit_n == pytest.approx(3.614, abs=1e-3)
    assert row.ejection_squeeze_n == pytest.approx(row.predicted_limit_n, abs=0.05)
    assert row.ejection_squeeze_n - row.ideal_ejection_squeeze_n > 0.6
    # the readout is the engine's contacts: doubling the normal forces they report (the physics
    # untouched) doubles the measured squeeze and leaves the tension's ideal squeeze alone
    real = MujocoAdapter.contacts

    def doubled(self):
        return [dataclasses.replace(c, normal_force_n=2.0 * c.normal_force_n) for c in real(self)]

    monkeypatch.setattr(MujocoAdapter, "contacts", doubled)
    twice = run_hand_pinch(trial)
    assert twice.outcome == "ejected"
    assert twice.ejection_squeeze_n == pytest.approx(2.0 * row.ejection_squeeze_n, rel=1e-9)
    assert twice.ideal_ejection_squeeze_n == row.ideal_ejection_squeeze_n
    assert twice.ejection_time_s == row.ejection_time_s


def test_without_suction_the_held_squeeze_falls_short_of_the_ideal_by_the_contacts_lever():
    # The contact force acts beyond the orifice (the pad runs to the fingertip), on a longer
    # lever than the ideal squeeze assumes: the pads measure less than the tension gives there.
    row = run_hand_pinch(_trial("mujoco", 8.0, "no_suction"))
    assert row.outcome == "held"
    assert row.ideal_held_squeeze_n == pytest.approx(5.30, abs=0.01)
    assert 0.2 < row.ideal_held_squeeze_n - row.held_squeeze_n < 1.0
