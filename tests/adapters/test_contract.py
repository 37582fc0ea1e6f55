"""The contract every engine adapter passes, generated from the one registry (`ENGINES`).

Engine-specific checks (creep, friction bookkeeping, speed) live beside each adapter's tests.
`ENGINE_EXPECTATIONS` holds, per engine, the tolerances of a physics that differs and the
expected failures (strict xfail, with the measured number and the physical reason) of every
engine-parametrised test in the suite; `tests/conftest.py` applies the xfails by test id.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from suctionbench.adapters import ENGINES, make_adapter
from suctionbench.harness.model.geometry import make_body, quat_about_x
from suctionbench.harness.model.hand_model import hand_spec
from suctionbench.harness.model.kinematics import ReferenceKinematics
from suctionbench.harness.model.scene import PairFriction, Scene
from suctionbench.harness.model.water import WaterForces
from suctionbench.harness.physics import SuctionModel, suction_force
from suctionbench.harness.trials.acquisition import AcquisitionTrial, run_acquisition

ENGINE_NAMES = tuple(ENGINES)

# Klamp't 0.10.1 at its adapter defaults (padding 2.5 mm, preshrink, maxContacts 20), dt 1 ms.
# Keys are test ids (`name[params]`), anywhere in the suite; "xfail" entries are strict.
ENGINE_EXPECTATIONS: dict[str, dict[str, dict]] = {
    "klampt": {
        "test_box_with_pair_mu_half_breaks_away_at_half_the_normal_force[klampt]": {
            "xfail": "breaks away (0.1 mm) at F/N = 0.403 for μ 0.5: the mesh-mesh contact set "
            "flickers (7-11 points, up to maxContacts 20) and the box creeps from 0.8 μ",
        },
        "test_acrylic_in_water_reproduces_table_i[klampt]": {
            "xfail": "breakaway 0.021 (Table I 0.34), sliding 0.150 (0.20): the 7 g pad's contact "
            "set flickers and its speed rings past the 1 mm/s slip threshold at F_t = 0.02 N",
        },
        **{
            f"test_every_table_i_cell[klampt-{cell}]": {
                "xfail": f"breakaway {b} (set μ_s {mu}): the 7 g pad rings past the 1 mm/s slip "
                "threshold at F_t = 0.02 N (flickering mesh-mesh contacts)",
            }
            for cell, b, mu in (
                ("acrylic-air", 0.024, 0.51),
                ("acrylic-water", 0.021, 0.34),
                ("acrylic-suction", 0.024, 0.40),
                ("sandpaper-air", 0.024, 0.85),
                ("sandpaper-water", 0.024, 0.76),
                ("sandpaper-suction", 0.024, 1.16),
            )
        },
        "test_centred_tube_is_grasped_and_one_30cm_away_is_missed[klampt]": {
            "xfail": "pushed_away: the tube ends in the palm, held by all four fingers, but "
            "moving at 0.128 m/s: contact-set flicker kicks a held tube to 0.2 m/s in 1.2 % of "
            "the hold's steps, and the last step is one (the tube at y 0 is grasped)",
        },
        "test_below_the_critical_angle_the_pinch_holds_at_full_squeeze[klampt]": {
            "xfail": "ejected at F_a = 1.288 N (eq. 7: holds to 5.5 N at 8 deg, μ 0.20): the "
            "pads' mesh-mesh contacts creep below μ",
        },
        "test_with_suction_25_deg_holds_up_to_eq_7[klampt-pads]": {
            "xfail": "ejected during the initial 1 N hold (eq. 7: 1.168 N): contacts creep below μ",
        },
        "test_with_suction_25_deg_holds_up_to_eq_7[klampt-ground]": {
            "xfail": "ejected at F_a = 1.832 N (eq. 7: 2.368 N): contacts creep below μ",
        },
    },
}


@pytest.fixture(scope="module")
def hand():
    return hand_spec()


def _tube(position=(0.0, 0.044, 0.0), **kw):
    return make_body(
        "object", "cylinder", {"radius_m": 0.024, "length_m": 0.1}, 0.110, position_m=position, **kw
    )


def _built(engine, scene):
    adapter = make_adapter(engine)
    adapter.build(scene)
    return adapter


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_loads_and_steps_without_output_and_stays_finite(engine, hand, capfd):
    adapter = _built(engine, Scene(bodies=(_tube(),), hand=hand))
    adapter.set_joint_torques(np.full(12, 0.01))
    for _ in range(200):
        adapter.step()
    q, qd = adapter.joint_state()
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(qd))
    assert not adapter.diverged()
    out, err = capfd.readouterr()
    assert "warning" not in (out + err).lower()


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_joint_and_link_names_match_pinocchio(engine, hand):
    adapter = _built(engine, Scene(bodies=(_tube(),), hand=hand))
    kin = ReferenceKinematics(hand.urdf_path)
    assert sorted(hand.joint_names) == sorted(kin.joint_names)
    assert len(adapter.joint_state()[0]) == kin.model.nq == 12
    pin_bodies = {f.name for f in kin.model.frames if f.type.name == "BODY"}
    assert set(adapter.link_names()) == pin_bodies
    assert len(adapter.link_names()) == 17


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_orifice_poses_match_pinocchio_at_20_random_configurations(engine, hand):
    adapter = _built(engine, Scene(bodies=(_tube(position=(0.0, 0.5, 0.0)),), hand=hand))
    kin = ReferenceKinematics(hand.urdf_path)
    rng = np.random.default_rng(7)
    lower, upper = np.array(hand.joint_lower_rad), np.array(hand.joint_upper_rad)
    worst = 0.0
    for _ in range(20):
        q = rng.uniform(lower, upper)
        adapter.set_joint_state(q, np.zeros(12))
        positions, rotations = adapter.frame_poses()
        ref_p, ref_r = kin.frame_poses(
            dict(zip(hand.joint_names, q, strict=True)), hand.frame_names
        )
        worst = max(worst, float(np.max(np.abs(positions - ref_p))))
        np.testing.assert_allclose(rotations, ref_r, atol=1e-6)
    assert worst < 1e-6


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_off_centre_force_gives_the_analytic_velocity_change_in_one_step(engine):
    body = make_body(
        "object",
        "box",
        {"half_extents_m": (0.03, 0.02, 0.01)},
        0.5,
        position_m=(0.1, 0.2, 0.3),
        quat_wxyz=quat_about_x(0.4),
    )
    adapter = _built(engine, Scene(bodies=(body,), timestep_s=1e-3))
    state = adapter.body_state("object")
    force = np.array([0.3, -0.2, 0.5])
    point = state.position_m + np.array([0.02, 0.01, -0.005])
    adapter.apply_force("object", force, point)
    adapter.step()
    after = adapter.body_state("object")
    dt = 1e-3
    np.testing.assert_allclose(after.linear_velocity_ms, force * dt / 0.5, rtol=1e-5, atol=1e-12)
    rot = np.array(_rotation(state.quat_wxyz))
    inertia_world = rot @ np.diag(body.inertia_diag_kgm2) @ rot.T
    expected_w = np.linalg.solve(inertia_world, np.cross(point - state.position_m, force)) * dt
    np.testing.assert_allclose(after.angular_velocity_rads, expected_w, rtol=1e-4, atol=1e-9)


def _rotation(q):
    from suctionbench.harness.model.geometry import quat_to_matrix

    return quat_to_matrix(np.asarray(q))


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_applied_suction_equals_the_shared_model_at_the_analytic_gap(engine, hand):
    # A plate 2 mm in front of the straight left_rear finger's orifice; one step of suction.
    adapter = _built(engine, Scene(bodies=(_tube(position=(0.0, 0.5, 0.0)),), hand=hand))
    adapter.set_joint_state(np.zeros(12), np.zeros(12))
    positions, rotations = adapter.frame_poses()
    gap = 0.002
    centre = positions[0] + rotations[0][:, 2] * (gap + 0.024)
    plate = _tube(position=tuple(centre))
    adapter = _built(engine, Scene(bodies=(plate,), hand=hand, gravity_ms2=(0, 0, 0)))
    adapter.set_joint_state(np.zeros(12), np.zeros(12))
    model = SuctionModel()
    water = WaterForces(plate, hand.distal_link_names, model, drag=False)
    state = adapter.body_state("object")
    water.apply(adapter, state, np.eye(3), adapter.frame_poses())
    assert water.gap_m[0] == pytest.approx(gap, abs=1e-9)
    assert water.suction_n[0] == pytest.approx(
        float(
            suction_force(
                gap,
                model.pump.max_flow_m3s,
                model.pump.max_force_n,
                model.orifice.diameter_m,
                model.orifice.pad_width_m,
            )
        ),
        rel=1e-12,
    )
    adapter.step()
    dv = adapter.body_state("object").linear_velocity_ms
    applied = dv * 0.110 / 1e-3
    # The net force includes the three far orifices' eq. (2) pulls (~1e-5 N).
    np.testing.assert_allclose(applied, water.net_force_n, rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_neutrally_buoyant_object_drifts_less_than_1mm_in_1s(engine, hand):
    adapter = _built(engine, Scene(bodies=(_tube(position=(0.0, 0.3, 0.0)),), hand=hand))
    start = adapter.body_state("object").position_m.copy()
    for _ in range(1000):
        adapter.step()
    assert np.linalg.norm(adapter.body_state("object").position_m - start) < 1e-3


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_box_with_pair_mu_half_breaks_away_at_half_the_normal_force(engine):
    plate = make_body(
        "plate",
        "box",
        {"half_extents_m": (0.2, 0.2, 0.01)},
        10.0,
        position_m=(0, 0, -0.01),
        fixed=True,
    )
    box = make_body(
        "box",
        "box",
        {"half_extents_m": (0.025, 0.025, 0.025)},
        1.0,
        position_m=(0, 0, 0.025),
        neutrally_buoyant=False,
    )
    scene = Scene(bodies=(plate, box), friction=(PairFriction("plate", "box", 0.5),))
    adapter = _built(engine, scene)
    for _ in range(300):  # settle
        adapter.step()
    start = adapter.body_state("box").position_m.copy()
    weight = 9.81
    ratio = math.nan
    for step in range(4000):
        f_over_n = 0.40 + 0.05 * step * 1e-3  # from 0.4 N/N, 0.05 (N/N)/s
        state = adapter.body_state("box")
        adapter.apply_force("box", np.array([f_over_n * weight, 0, 0]), state.position_m)
        adapter.step()
        if abs(adapter.body_state("box").position_m[0] - start[0]) > 1e-4:
            ratio = f_over_n
            break
    assert ratio == pytest.approx(0.5, rel=0.05)


@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_same_trial_twice_is_identical(engine):
    trial = AcquisitionTrial(engine=engine, x_m=0.03, y_m=0.02, close_time_s=0.3, hold_time_s=0.05)
    a, b = run_acquisition(trial), run_acquisition(trial)
    assert a.final_position_m == b.final_position_m
    assert a.outcome == b.outcome and a.peak_suction_n == b.peak_suction_n


@pytest.mark.slow
@pytest.mark.parametrize("engine", ENGINE_NAMES)
def test_centred_tube_is_grasped_and_one_30cm_away_is_missed(engine):
    centred = run_acquisition(AcquisitionTrial(engine=engine, x_m=0.0, y_m=0.02))
    far = run_acquisition(AcquisitionTrial(engine=engine, x_m=0.3, y_m=0.02))
    assert centred.outcome == "power_grasp" and centred.success
    assert all(n > 0 for n in centred.finger_contacts.values())
    assert far.outcome == "missed" and not far.success
    assert 0.5 < centred.closing_time_s < 1.2
