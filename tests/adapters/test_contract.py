"""The contract every engine adapter meets: loading, kinematics, dynamics, limits, determinism.

Written once and generated for every engine in `ENGINES`; what engines may differ in (a
tolerance, a known failure) is data in `engine_expectations.py`. Friction and contacts are in
`test_contract_friction.py`, settings and metadata in `test_contract_registry.py`; the
per-engine files keep only what needs one engine's own handles.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest
from adapter_scenes import (
    CLOSE_TORQUE_NM,
    CYLINDER_MASS_KG,
    DT_S,
    G_MS2,
    built,
    contact_names,
    cylinder,
    grasp_scene,
)
from engine_expectations import over_engines, tolerance

from suctionbench.harness.model.geometry import make_body, quat_to_matrix
from suctionbench.harness.model.kinematics import ReferenceKinematics
from suctionbench.harness.model.scene import BodyState, PairFriction, Scene
from suctionbench.harness.model.water import WaterForces
from suctionbench.harness.physics import SuctionModel, suction_force
from suctionbench.harness.trials.acquisition import AcquisitionTrial, run_acquisition


def _drive(
    adapter, steps: int, mean_nm=CLOSE_TORQUE_NM, swing_nm=0.0, push_object=False
) -> np.ndarray:
    """Every joint driven by mean_nm + swing_nm sin(0.01 k); the full state after each step.

    Each row: q, qd (12 each), the object's position, quaternion, linear and angular velocity,
    and the four orifice positions. `push_object` adds a small off-centre force on the object.
    """
    rows = []
    for k in range(steps):
        adapter.set_joint_torques(np.full(12, mean_nm + swing_nm * np.sin(0.01 * k)))
        if push_object:
            adapter.apply_force("object", np.array([0.0, -0.01, 0.0]), np.array([0.0, 0.05, 0.01]))
        adapter.step()
        q, qd = adapter.joint_state()
        s = adapter.body_state("object")
        pos, _ = adapter.frame_poses()
        rows.append(
            np.concatenate(
                [
                    q,
                    qd,
                    s.position_m,
                    s.quat_wxyz,
                    s.linear_velocity_ms,
                    s.angular_velocity_rads,
                    pos.ravel(),
                ]
            )
        )
    return np.array(rows)


# -- loading and names -------------------------------------------------------------------------


@over_engines
def test_closing_for_1000_steps_is_silent_finite_and_timed(
    engine, hand, capfd, tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)  # MuJoCo's default warning handler would write MUJOCO_LOG.TXT here
    adapter = built(engine, grasp_scene(hand))
    rows = _drive(adapter, 1000)
    out, err = capfd.readouterr()
    assert out == "" and err == ""  # no engine banner or warning on load or step
    assert list(tmp_path.iterdir()) == []  # and no log file
    assert rows.shape == (1000, 12 + 12 + 13 + 12)
    assert np.isfinite(rows).all()
    assert not adapter.diverged()
    assert adapter.time_s == pytest.approx(1.0, rel=1e-12)


@over_engines
def test_link_and_joint_names_match_the_urdf_and_pinocchio(engine, hand):
    adapter = built(engine, grasp_scene(hand))
    root = ET.parse(hand.urdf_path).getroot()
    urdf_links = tuple(el.get("name") for el in root.findall("link"))
    urdf_joints = tuple(
        el.get("name") for el in root.findall("joint") if el.get("type") == "revolute"
    )
    assert adapter.link_names() == urdf_links == hand.link_names
    assert len(urdf_links) == 17  # palm + 4 × (3 phalanges + orifice): fixed links kept
    assert hand.joint_names == urdf_joints
    kin = ReferenceKinematics(hand.urdf_path)
    assert sorted(hand.joint_names) == sorted(kin.joint_names)
    assert kin.model.nq == 12
    assert set(adapter.link_names()) == {f.name for f in kin.model.frames if f.type.name == "BODY"}
    q, qd = adapter.joint_state()
    assert q.shape == qd.shape == (12,)
    assert q.dtype == qd.dtype == np.float64


# -- kinematics against Pinocchio ---------------------------------------------------------------


@over_engines
def test_frames_and_links_match_pinocchio_at_40_random_configurations(engine, hand):
    adapter = built(engine, Scene(bodies=(cylinder(position_m=(0.0, 0.5, 0.0)),), hand=hand))
    kin = ReferenceKinematics(hand.urdf_path)
    links = adapter.link_names()
    lower, upper = np.array(hand.joint_lower_rad), np.array(hand.joint_upper_rad)
    worst = {"orifice position": 0.0, "orifice rotation": 0.0, "link pose": 0.0}
    for seed in (0, 7):
        rng = np.random.default_rng(seed)
        for _ in range(20):
            q = rng.uniform(lower, upper)
            adapter.set_joint_state(q, np.zeros(12))
            np.testing.assert_array_equal(adapter.joint_state()[0], q)  # reads back what was set
            by_name = dict(zip(hand.joint_names, q, strict=True))
            pos, rot = adapter.frame_poses()
            ref_p, ref_r = kin.frame_poses(by_name, hand.frame_names)
            worst["orifice position"] = max(worst["orifice position"], np.abs(pos - ref_p).max())
            worst["orifice rotation"] = max(worst["orifice rotation"], np.abs(rot - ref_r).max())
            lpos, lrot = adapter.link_poses(links)
            ref_lp, ref_lr = kin.frame_poses(by_name, links)
            link_err = max(np.abs(lpos - ref_lp).max(), np.abs(lrot - ref_lr).max())
            worst["link pose"] = max(worst["link pose"], link_err)
            # The orifices are links too: link_poses gives exactly the frame poses.
            np.testing.assert_array_equal(adapter.link_poses(hand.frame_names)[0], pos)
    # Every engine's frames are float64 (Bullet's own float32 link frames are not used):
    # seen ≤ 8e-16 in all three.
    assert max(worst.values()) < 1e-12, worst


@over_engines
def test_force_on_a_hand_link_equals_its_jacobian_transpose_torque(engine, hand):
    """A world force at a world point on a distal link acts like J(p)ᵀF on the joints."""
    kin = ReferenceKinematics(hand.urdf_path)
    model, data = kin.model, kin.data
    link = hand.distal_link_names[0]
    force = np.array([0.05, -0.02, 0.01])
    q0 = np.linspace(0.1, 0.6, 12)
    qp = kin.q_from_names(dict(zip(hand.joint_names, q0, strict=True)))
    pin.computeJointJacobians(model, data, qp)
    pin.framesForwardKinematics(model, data, qp)
    fid = kin.frame_id(link)
    jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
    origin = data.oMf[fid].translation
    point = origin + data.oMf[fid].rotation @ np.array([0.006, 0.02, 0.003])
    r = point - origin
    skew = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    tau_pin = (jac[:3] - skew @ jac[3:]).T @ force
    tau = np.array([tau_pin[model.joints[model.getJointId(n)].idx_v] for n in hand.joint_names])

    adapter = built(engine, Scene(bodies=(), hand=hand))
    results = []
    for use_force in (True, False):
        adapter.reset()
        adapter.set_joint_state(q0, np.zeros(12))
        if use_force:
            adapter.apply_force(link, force, point)
        else:
            adapter.set_joint_torques(tau)
        adapter.step()
        results.append(adapter.joint_state()[1])
    scale = np.abs(results[1]).max()
    assert scale > 1e-3
    np.testing.assert_allclose(results[0], results[1], rtol=0, atol=1e-9 * scale)


@over_engines
def test_set_body_state_round_trips_pose_and_world_twist(engine, hand):
    adapter = built(engine, grasp_scene(hand))
    for position, quat, omega in (
        ((0.01, 0.05, -0.02), (0.8, 0.2, -0.4, 0.4), (1.0, 2.0, -3.0)),
        ((0.0, 0.2, 0.01), (0.8, 0.1, 0.5, -0.3), (1.0, -2.0, 3.0)),
    ):
        q = np.array(quat) / np.linalg.norm(quat)
        state = BodyState(np.array(position), q, np.array([0.1, -0.2, 0.3]), np.array(omega))
        adapter.set_body_state("object", state)
        back = adapter.body_state("object")
        np.testing.assert_allclose(back.position_m, state.position_m, rtol=0, atol=1e-15)
        np.testing.assert_allclose(back.quat_wxyz, q, rtol=0, atol=1e-12)  # same sign, too
        velocity = state.linear_velocity_ms
        np.testing.assert_allclose(back.linear_velocity_ms, velocity, rtol=0, atol=1e-12)
        np.testing.assert_allclose(back.angular_velocity_rads, omega, rtol=0, atol=1e-12)
        adapter.reset()


@over_engines
def test_diverged_flags_runaway_speed_and_spin_until_reset(engine, hand):
    adapter = built(engine, grasp_scene(hand))
    assert not adapter.diverged()
    s = adapter.body_state("object")
    for v, w in (((150.0, 0, 0), (0, 0, 0)), ((0, 150.0, 0), (0, 0, 0)), ((0, 0, 0), (0, 0, 2e4))):
        adapter.set_body_state("object", BodyState(s.position_m, s.quat_wxyz, np.array(v), w))
        assert adapter.diverged()  # above 100 m/s or 1e4 rad/s
        adapter.reset()
        assert not adapter.diverged()


# -- forces on free bodies ----------------------------------------------------------------------


def _tilted(shape: str):
    if shape == "cylinder":
        axis, angle = np.array([0.6, 0.0, 0.8]), 0.7
        quat = np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis]
        return cylinder(position_m=(0.1, 0.2, 0.3), quat_wxyz=quat)
    half, mass, quat = {
        "brick": ((0.02, 0.03, 0.05), 0.2, (np.cos(0.3), 0.6 * np.sin(0.3), 0, 0.8 * np.sin(0.3))),
        "tile": ((0.03, 0.02, 0.01), 0.5, (np.cos(0.2), np.sin(0.2), 0.0, 0.0)),
        "block": ((0.03, 0.02, 0.05), 0.2, (0.9, 0.2, -0.3, 0.25)),
    }[shape]
    quat = np.array(quat) / np.linalg.norm(quat)
    return make_body("object", "box", {"half_extents_m": half}, mass, (0.1, 0.2, 0.3), quat)


@over_engines
@pytest.mark.parametrize("shape", ["brick", "tile", "block", "cylinder"])
def test_off_centre_force_and_torque_give_the_analytic_one_step_change(engine, hand, shape):
    body = _tilted(shape)
    adapter = built(engine, Scene(bodies=(body,), hand=hand))  # gravity on, neutrally buoyant
    s0 = adapter.body_state("object")
    com = s0.position_m
    force = np.array([0.3, -0.2, 0.5])
    point = com + np.array([0.01, 0.02, -0.015])
    torque = np.array([0.002, 0.001, -0.003])
    adapter.apply_force("object", force, point, torque)
    adapter.step()
    s1 = adapter.body_state("object")
    rot = quat_to_matrix(s0.quat_wxyz)
    inertia_world = rot @ np.diag(body.inertia_diag_kgm2) @ rot.T
    dv = force * DT_S / body.mass_kg
    dw = np.linalg.solve(inertia_world, np.cross(point - com, force) + torque) * DT_S
    # Semi-implicit Euler on one rigid body is exact to rounding: seen ≤ 3e-15 relative.
    np.testing.assert_allclose(s1.linear_velocity_ms - s0.linear_velocity_ms, dv, 1e-6, 1e-12)
    np.testing.assert_allclose(s1.angular_velocity_rads, dw, rtol=1e-6, atol=1e-12)
    # The force acted during that step only: the next step keeps the momentum and moves by v dt.
    adapter.step()
    s2 = adapter.body_state("object")
    atol = tolerance(engine, "next_step_velocity_change_ms")
    np.testing.assert_allclose(s2.linear_velocity_ms, s1.linear_velocity_ms, rtol=0, atol=atol)
    np.testing.assert_allclose(
        s2.position_m, s1.position_m + DT_S * s1.linear_velocity_ms, rtol=0, atol=1e-15
    )
    # ω turns with the free precession of an unsymmetric body: seen ≤ 4e-4 per step.
    np.testing.assert_allclose(s2.angular_velocity_rads, s1.angular_velocity_rads, rtol=1e-3)


@over_engines
@pytest.mark.parametrize("gravity_ms2", [(0.0, 0.0, -G_MS2), (0.0, -G_MS2, 0.0)], ids=["z", "y"])
def test_neutrally_buoyant_cylinder_and_hand_stay_put_for_1s(engine, hand, gravity_ms2):
    scene = Scene(
        bodies=(cylinder(),),
        hand=hand,
        gravity_ms2=gravity_ms2,
        friction=(PairFriction("hand", "object", 0.6),),
    )
    adapter = built(engine, scene)
    start = adapter.body_state("object").position_m.copy()
    q0, _ = adapter.joint_state()
    for _ in range(1000):
        adapter.step()
    drift = np.linalg.norm(adapter.body_state("object").position_m - start)
    assert drift < 1e-3  # seen: 0 (the weight is cancelled in every engine)
    assert np.abs(adapter.joint_state()[0] - q0).max() < 1e-6  # the hand is neutrally buoyant too


@over_engines
def test_a_body_with_weight_falls_by_semi_implicit_euler(engine):
    heavy = cylinder(position_m=(0.0, 0.3, 0.0), neutrally_buoyant=False)
    adapter = built(engine, Scene(bodies=(heavy,)))
    for _ in range(100):
        adapter.step()
    z = adapter.body_state("object").position_m[2]
    assert z == pytest.approx(-G_MS2 * DT_S**2 * 100 * 101 / 2, rel=1e-9)  # g dt² n(n+1)/2


@over_engines
def test_applied_suction_equals_the_shared_model_at_the_analytic_gap(engine, hand):
    # A plate 2 mm in front of the straight left_rear finger's orifice; one step of suction.
    adapter = built(engine, Scene(bodies=(cylinder(position_m=(0.0, 0.5, 0.0)),), hand=hand))
    adapter.set_joint_state(np.zeros(12), np.zeros(12))
    positions, rotations = adapter.frame_poses()
    gap = 0.002
    centre = positions[0] + rotations[0][:, 2] * (gap + 0.024)
    plate = cylinder(position_m=tuple(centre))
    adapter = built(engine, Scene(bodies=(plate,), hand=hand, gravity_ms2=(0, 0, 0)))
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
    applied = dv * CYLINDER_MASS_KG / DT_S
    # The net force includes the three far orifices' eq. (2) pulls (~1e-5 N).
    np.testing.assert_allclose(applied, water.net_force_n, rtol=1e-6, atol=1e-9)


# -- joint limits -------------------------------------------------------------------------------


def _joint_history(adapter, torques_nm, steps: int) -> np.ndarray:
    """q after each of `steps` steps under `torques_nm(k)`."""
    history = []
    for k in range(steps):
        adapter.set_joint_torques(torques_nm(k))
        adapter.step()
        history.append(adapter.joint_state()[0])
    return np.array(history)


@over_engines
def test_joint_limits_hold_under_1_nm_both_ways(engine, hand):
    limits = {
        el.get("name"): el.find("limit")
        for el in ET.parse(hand.urdf_path).getroot().findall("joint")
        if el.get("type") == "revolute"
    }
    lower = np.array([float(limits[n].get("lower")) for n in hand.joint_names])
    upper = np.array([float(limits[n].get("upper")) for n in hand.joint_names])
    assert np.allclose(upper, 1.6)
    adapter = built(engine, Scene(bodies=(), hand=hand))
    for sign, bound in ((1.0, upper), (-1.0, lower)):
        adapter.reset()
        q = _joint_history(adapter, lambda k, s=sign: np.full(12, s), 1000)[-1]
        assert (sign * (q - bound) <= 0.02).all()  # seen: ≤ 9e-3 rad past it
        assert (np.abs(q - bound) < 0.02).all()  # the torque did drive every joint there


@over_engines
def test_joints_at_their_stops_stay_there_under_growing_or_closing_torques(engine, hand):
    """A joint pushed into its 1.6 rad stop, slowly or from 1.58 rad, stays within 0.02 rad.

    Limits act once crossed, so a joint slamming into its stop overshoots by about v·dt for a
    step (an undamped distal link closing under 0.02 N m reaches 140 rad/s: 0.08 rad). The load
    here is quasi-static, as behind the harness's tendon-driven hand law: 8e-4 rad past the stop
    in MuJoCo; with MuJoCo's default limit softness (solref 0.02 s, solimp 0.9-0.95) 2.2 rad.
    """
    upper = 1.6
    adapter = built(engine, Scene(bodies=(), hand=hand))
    adapter.set_joint_state(np.array(hand.joint_upper_rad), np.zeros(12))
    history = _joint_history(adapter, lambda k: np.full(12, 0.05 * min(1.0, k / 200)), 1000)
    assert history.max() > upper  # the torque really pushed the joints into the stop
    assert history.max() <= upper + 0.02
    # A distal joint resting near its limit, pushed past it.
    adapter.reset()
    q0 = np.zeros(12)
    q0[2] = 1.58
    adapter.set_joint_state(q0, np.zeros(12))
    tau = np.zeros(12)
    tau[2] = CLOSE_TORQUE_NM
    history = _joint_history(adapter, lambda k: tau, 500)[:, 2]
    assert history.max() <= upper + 0.02
    assert history[-1] == pytest.approx(upper, abs=1e-3)


@over_engines
def test_joints_slammed_into_their_stops_come_back_to_them(engine, hand):
    # Unloaded fingers slammed into the limits (≈ 140 rad/s) overshoot by v·dt, then return:
    # regression for PyBullet's split impulse, which left them 0.08 rad past the limit for good.
    upper = 1.6
    adapter = built(engine, Scene(bodies=(), hand=hand))
    history = _joint_history(adapter, lambda k: np.full(12, CLOSE_TORQUE_NM), 1000).max(axis=1)
    assert np.all(history[200:] <= upper + 0.02)
    assert history[-1] == pytest.approx(upper, abs=1e-3)
    assert not adapter.diverged()


# -- determinism --------------------------------------------------------------------------------


_DRIVES = {
    "closing": {},  # 0.02 N m on every joint: the fingers squeeze the cylinder
    "swinging_and_pushed": {"mean_nm": 0.0, "swing_nm": 0.02, "push_object": True},
}


@over_engines
@pytest.mark.parametrize("drive", list(_DRIVES))
def test_reset_and_a_fresh_build_give_bit_identical_runs(engine, hand, drive):
    adapter = built(engine, grasp_scene(hand))
    first = _drive(adapter, 1000, **_DRIVES[drive])
    adapter.reset()
    assert adapter.time_s == 0.0
    second = _drive(adapter, 1000, **_DRIVES[drive])
    adapter.set_pair_friction("hand", "object", 0.2)
    adapter.reset()  # also restores the scene's friction
    third = _drive(adapter, 1000, **_DRIVES[drive])
    fresh = _drive(built(engine, grasp_scene(hand)), 1000, **_DRIVES[drive])
    np.testing.assert_array_equal(second, first)
    np.testing.assert_array_equal(third, first)
    np.testing.assert_array_equal(fresh, first)  # reset == just built


@over_engines
def test_two_adapters_in_one_process_are_independent(engine, hand):
    adapter = built(engine, grasp_scene(hand))
    alone = _drive(adapter, 300)
    adapter.reset()
    other = built(engine, grasp_scene(hand))
    rows = []
    for _ in range(300):
        adapter.set_joint_torques(np.full(12, CLOSE_TORQUE_NM))
        other.set_joint_torques(np.full(12, 0.5 * CLOSE_TORQUE_NM))  # must not leak into `adapter`
        other.apply_force("object", np.array([0.0, 0.0, 0.5]), np.zeros(3))
        other.step()
        adapter.step()
        rows.append(adapter.joint_state()[0])
    np.testing.assert_array_equal(np.array(rows), alone[:, :12])


@over_engines
def test_same_trial_twice_is_identical(engine):
    trial = AcquisitionTrial(engine=engine, x_m=0.03, y_m=0.02, close_time_s=0.3, hold_time_s=0.05)
    a, b = run_acquisition(trial), run_acquisition(trial)
    assert a.final_position_m == b.final_position_m
    assert a.outcome == b.outcome and a.peak_suction_n == b.peak_suction_n


# -- contacts of the closing hand ---------------------------------------------------------------


@over_engines
def test_closing_fingers_touch_the_cylinder_first_with_every_distal_pad(engine, hand):
    adapter = built(engine, grasp_scene(hand, mu=0.8))
    seen = set()
    for _ in range(30):  # the distal pads reach the cylinder after ~25 steps
        adapter.set_joint_torques(np.full(12, CLOSE_TORQUE_NM))
        adapter.step()
        centre = adapter.body_state("object").position_m
        for c in adapter.contacts():
            assert c.normal_force_n > 0.0
            assert np.linalg.norm(c.normal) == pytest.approx(1.0, abs=1e-12)
            link = c.body_b if c.body_a == "object" else c.body_a
            seen.add(link)
            outward = (c.position_m - centre) * np.array([1.0, 1.0, 0.0])  # from the axis
            sign = 1.0 if c.body_a == "object" else -1.0  # normal from body_a to body_b
            assert sign * np.dot(c.normal, outward) > 0.0
    assert seen == set(hand.distal_link_names)


@over_engines
def test_closed_fingers_hold_the_cylinder_against_the_palm(engine, hand):
    adapter = built(engine, grasp_scene(hand))
    _drive(adapter, 1000)
    contacts = adapter.contacts()
    on_object = {c.body_a for c in contacts if c.body_b == "object"} | {
        c.body_b for c in contacts if c.body_a == "object"
    }
    assert set(hand.distal_link_names) <= on_object  # every distal pad squeezes the cylinder
    assert contact_names(contacts) - {"object"} <= set(hand.link_names)
    assert all(c.normal_force_n > 0.0 for c in contacts)
    links = set(adapter.link_names())
    assert not [c for c in contacts if c.body_a in links and c.body_b in links]  # no self-contact
    assert all(abs(np.linalg.norm(c.normal) - 1.0) < 1e-12 for c in contacts)


@pytest.mark.slow
@over_engines
def test_centred_tube_is_grasped_and_one_30cm_away_is_missed(engine):
    centred = run_acquisition(AcquisitionTrial(engine=engine, x_m=0.0, y_m=0.02))
    far = run_acquisition(AcquisitionTrial(engine=engine, x_m=0.3, y_m=0.02))
    assert centred.outcome == "power_grasp" and centred.success
    assert all(n > 0 for n in centred.finger_contacts.values())
    assert far.outcome == "missed" and not far.success
    assert 0.5 < centred.closing_time_s < 1.2


@pytest.mark.slow
@over_engines
def test_centred_tube_held_for_the_full_hold_is_still_grasped(engine):
    """The same grasp without the early end (harness.trials.settling): classified after the
    whole 0.5 s hold."""
    trial = AcquisitionTrial(engine=engine, x_m=0.0, y_m=0.02, end_when_settled=False)
    full = run_acquisition(trial)
    assert full.outcome == "power_grasp" and full.steps == 1500
