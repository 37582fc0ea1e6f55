"""DART adapter (dartpy 6.20): loading, kinematics against Pinocchio, forces, friction, determinism.

Self-contained: every scene is built here from `harness.model.geometry.make_body` and the one xacro.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

dart = pytest.importorskip("dartpy")

from suctionbench.adapters.dart import DartAdapter  # noqa: E402
from suctionbench.harness.model.geometry import make_body, quat_to_matrix  # noqa: E402
from suctionbench.harness.model.hand_model import hand_spec  # noqa: E402
from suctionbench.harness.model.scene import BodyState, PairFriction, Scene  # noqa: E402

DT = 1e-3
G = (0.0, 0.0, -9.81)


def _cylinder(**kw):
    return make_body(
        "object",
        "cylinder",
        {"radius_m": 0.024, "length_m": 0.1},
        0.110,
        position_m=(0, 0.044, 0),
        **kw,
    )


def _hand_scene(**kw) -> Scene:
    return Scene(
        bodies=(_cylinder(),),
        hand=hand_spec(),
        timestep_s=DT,
        gravity_ms2=G,
        friction=(PairFriction("hand", "object", 0.6),),
        **kw,
    )


@pytest.fixture(scope="module")
def hand_adapter():
    adapter = DartAdapter()
    adapter.build(_hand_scene())
    return adapter


def _run_closing(adapter: DartAdapter, steps: int, tau: float = 0.02) -> np.ndarray:
    """Fingers closing under a constant torque; returns every step's joint and object state."""
    torques = np.full(12, tau)
    rows = []
    for _ in range(steps):
        adapter.set_joint_torques(torques)
        adapter.step()
        q, qd = adapter.joint_state()
        s = adapter.body_state("object")
        rows.append(
            np.concatenate(
                [q, qd, s.position_m, s.quat_wxyz, s.linear_velocity_ms, s.angular_velocity_rads]
            )
        )
    return np.array(rows)


def test_loads_and_steps_1000_with_finite_state_and_no_output(capfd):
    adapter = DartAdapter()
    adapter.build(_hand_scene())
    states = _run_closing(adapter, 1000)
    out, err = capfd.readouterr()
    assert out == "" and err == ""  # no engine warnings on load or step
    assert np.isfinite(states).all()
    assert not adapter.diverged()
    assert adapter.time_s == pytest.approx(1.0, abs=1e-9)
    # The closing fingers touch the object: hand–body contacts, named by link, pushing outward.
    contacts = adapter.contacts()
    names = {c.body_a for c in contacts} | {c.body_b for c in contacts}
    assert "object" in names and names - {"object"} <= set(hand_spec().link_names)
    assert all(c.normal_force_n > 0.0 for c in contacts)


def test_link_and_joint_names_match_urdf(hand_adapter):
    hand = hand_spec()
    root = ET.parse(hand.urdf_path).getroot()
    urdf_links = tuple(el.get("name") for el in root.findall("link"))
    urdf_joints = {el.get("name") for el in root.findall("joint") if el.get("type") == "revolute"}
    assert hand_adapter.link_names() == urdf_links
    assert len(urdf_links) == 17
    skel = hand_adapter._hand
    dart_joints = {skel.getDof(i).getName() for i in range(skel.getNumDofs())}
    assert dart_joints == urdf_joints == set(hand.joint_names)
    q, qd = hand_adapter.joint_state()
    assert q.shape == qd.shape == (12,)


def test_orifice_poses_match_pinocchio_at_random_configurations(hand_adapter):
    pin = pytest.importorskip("pinocchio")
    hand = hand_spec()
    model = pin.buildModelFromUrdf(hand.urdf_path)
    data = model.createData()
    q_index = [model.joints[model.getJointId(n)].idx_q for n in hand.joint_names]
    frame_ids = []
    for name in hand.frame_names:
        assert model.existFrame(name)
        frame_ids.append(model.getFrameId(name))
    lower = model.lowerPositionLimit[q_index]
    upper = model.upperPositionLimit[q_index]
    rng = np.random.default_rng(0)
    worst_pos = worst_rot = 0.0
    for _ in range(20):
        q = rng.uniform(lower, upper)
        hand_adapter.set_joint_state(q, np.zeros(12))
        pos, rot = hand_adapter.frame_poses()
        q_pin = pin.neutral(model)
        q_pin[q_index] = q
        pin.framesForwardKinematics(model, data, q_pin)
        for i, fid in enumerate(frame_ids):
            worst_pos = max(worst_pos, np.abs(pos[i] - data.oMf[fid].translation).max())
            worst_rot = max(worst_rot, np.abs(rot[i] - data.oMf[fid].rotation).max())
        # The same through link_poses, and joint_state reads back what was set.
        lp, _ = hand_adapter.link_poses(hand.frame_names)
        np.testing.assert_array_equal(lp, pos)
        np.testing.assert_allclose(hand_adapter.joint_state()[0], q, rtol=0, atol=0)
    assert worst_pos < 1e-6  # seen: ~2e-17 m
    assert worst_rot < 1e-9
    hand_adapter.reset()


def test_off_centre_force_gives_analytic_velocity_change():
    quat = np.array([np.cos(0.3), np.sin(0.3) * 0.6, 0.0, np.sin(0.3) * 0.8])
    body = make_body(
        "box",
        "box",
        {"half_extents_m": (0.02, 0.03, 0.05)},
        0.2,
        position_m=(0.1, 0.2, 0.3),
        quat_wxyz=quat,
    )
    adapter = DartAdapter()
    adapter.build(Scene(bodies=(body,), timestep_s=DT, gravity_ms2=G))
    com = np.array(body.position_m)
    force = np.array([0.3, -0.2, 0.5])
    point = com + np.array([0.01, 0.02, -0.015])
    torque = np.array([0.002, 0.001, -0.003])
    adapter.apply_force("box", force, point, torque)
    adapter.step()
    s = adapter.body_state("box")
    rot = quat_to_matrix(quat)
    inertia_world = rot @ np.diag(body.inertia_diag_kgm2) @ rot.T
    dv = force * DT / body.mass_kg
    dw = np.linalg.solve(inertia_world, np.cross(point - com, force) + torque) * DT
    np.testing.assert_allclose(s.linear_velocity_ms, dv, rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(s.angular_velocity_rads, dw, rtol=1e-6, atol=1e-12)
    # The force acted for one step only (buoyant: no gravity either).
    adapter.step()
    np.testing.assert_allclose(
        adapter.body_state("box").linear_velocity_ms, s.linear_velocity_ms, rtol=1e-12
    )
    np.testing.assert_allclose(
        adapter.body_state("box").angular_velocity_rads, s.angular_velocity_rads, rtol=1e-3
    )


def test_set_body_state_round_trips_world_twist():
    adapter = DartAdapter()
    adapter.build(Scene(bodies=(_cylinder(),), timestep_s=DT, gravity_ms2=G))
    q = np.array([0.8, 0.2, -0.4, 0.4])
    q /= np.linalg.norm(q)
    state = BodyState(
        np.array([0.01, 0.05, -0.02]), q, np.array([0.1, -0.2, 0.3]), np.array([1.0, 2.0, -3.0])
    )
    adapter.set_body_state("object", state)
    s = adapter.body_state("object")
    np.testing.assert_allclose(s.position_m, state.position_m, atol=1e-15)
    np.testing.assert_allclose(s.quat_wxyz * np.sign(s.quat_wxyz[0]), q, atol=1e-12)
    np.testing.assert_allclose(s.linear_velocity_ms, state.linear_velocity_ms, atol=1e-12)
    np.testing.assert_allclose(s.angular_velocity_rads, state.angular_velocity_rads, atol=1e-12)
    # body_state reads FreeJoint coordinates directly: check them against DART's own frame
    # queries after tumbling (guards dartpy's FreeJoint convention: [rotvec, p], [ω, v] world).
    for _ in range(777):
        adapter.step()
    s = adapter.body_state("object")
    node = adapter._body_nodes["object"]
    tf = node.getTransform()
    np.testing.assert_allclose(quat_to_matrix(s.quat_wxyz), tf.rotation(), atol=1e-12)
    np.testing.assert_allclose(s.position_m, node.getCOM(), atol=1e-15)
    np.testing.assert_allclose(s.angular_velocity_rads, node.getAngularVelocity(), atol=1e-12)
    np.testing.assert_allclose(s.linear_velocity_ms, node.getCOMLinearVelocity(), atol=1e-12)


def test_neutrally_buoyant_object_at_rest_drifts_less_than_1mm_in_1s():
    adapter = DartAdapter()
    adapter.build(_hand_scene())
    start = adapter.body_state("object").position_m
    for _ in range(1000):
        adapter.step()
    drift = np.linalg.norm(adapter.body_state("object").position_m - start)
    assert drift < 1e-3  # seen: 0 (weight switched off by gravity mode)


def _box_on_plate(mu: float):
    box = make_body(
        "box",
        "box",
        {"half_extents_m": (0.025, 0.025, 0.025)},
        0.1,
        position_m=(0.0, 0.0, 0.025),
        neutrally_buoyant=False,
    )
    plate = make_body(
        "plate",
        "box",
        {"half_extents_m": (0.2, 0.2, 0.01)},
        1.0,
        position_m=(0, 0, -0.01),
        fixed=True,
    )
    return Scene(
        bodies=(box, plate),
        timestep_s=DT,
        gravity_ms2=G,
        friction=(PairFriction("box", "plate", mu),),
    )


def _breakaway_ratio(adapter, name: str, normal_n: float, rate_ns: float, steps: int):
    """F/N at slip onset (speed > 1 µm/s) and once slid 1 mm, under a force ramped at rate_ns."""
    start = adapter.body_state(name).position_m
    onset = None
    for k in range(1, steps + 1):
        force = rate_ns * k * DT
        com = adapter.body_state(name).position_m
        adapter.apply_force(name, np.array([force, 0.0, 0.0]), com)
        adapter.step()
        s = adapter.body_state(name)
        if onset is None and abs(s.linear_velocity_ms[0]) > 1e-6:
            onset = force / normal_n
        if abs(s.position_m[0] - start[0]) > 1e-3:
            return onset, force / normal_n
    raise AssertionError(f"{name} never slid 1 mm")


def test_box_on_plate_breaks_away_at_pair_mu():
    adapter = DartAdapter()
    adapter.build(_box_on_plate(0.5))
    for _ in range(200):  # settle
        adapter.step()
    normal = sum(c.normal_force_n for c in adapter.contacts())
    np.testing.assert_allclose(normal, 0.1 * 9.81, rtol=1e-6)
    for c in adapter.contacts():  # normal from body_a to body_b
        sign = 1.0 if c.body_a == "plate" else -1.0
        np.testing.assert_allclose(c.normal * sign, [0.0, 0.0, 1.0], atol=1e-9)
    onset, ratio = _breakaway_ratio(adapter, "box", normal, rate_ns=0.1, steps=8000)
    print(f"DART breakaway F/N = {ratio:.4f} at 1 mm, {onset:.4f} at onset (pair mu 0.5)")
    assert ratio == pytest.approx(0.5, rel=0.05)  # seen: 0.5185 (the ramp grows while it slides)
    assert onset == pytest.approx(0.5, rel=0.01)  # seen: 0.5001


def test_pair_friction_is_exact_per_pair_with_shared_partner():
    """Plate touches two boxes with different μ: min rule alone could not give both."""
    a = make_body(
        "a",
        "box",
        {"half_extents_m": (0.025,) * 3},
        0.1,
        position_m=(-0.1, 0, 0.025),
        neutrally_buoyant=False,
    )
    b = make_body(
        "b",
        "box",
        {"half_extents_m": (0.025,) * 3},
        0.1,
        position_m=(0.1, 0, 0.025),
        neutrally_buoyant=False,
    )
    plate = make_body(
        "plate",
        "box",
        {"half_extents_m": (0.2, 0.2, 0.01)},
        1.0,
        position_m=(0, 0, -0.01),
        fixed=True,
    )
    scene = Scene(
        bodies=(a, b, plate),
        timestep_s=DT,
        gravity_ms2=G,
        friction=(PairFriction("a", "plate", 0.3), PairFriction("plate", "b", 0.7)),
    )
    adapter = DartAdapter()
    adapter.build(scene)
    total_mass = adapter._body_nodes["plate"].getSkeleton().getMass()
    assert total_mass == pytest.approx(1.0, abs=1e-15)  # copies take their mass from the parent
    n = 0.1 * 9.81

    def slides(factor: float, mu_a: float, mu_b: float, runtime_mu_a: float | None = None):
        adapter.reset()
        if runtime_mu_a is not None:
            adapter.set_pair_friction("plate", "a", runtime_mu_a)
        for _ in range(100):
            adapter.step()
        start = np.array([adapter.body_state(k).position_m[0] for k in "ab"])
        for _ in range(300):
            for k, mu in (("a", mu_a), ("b", mu_b)):
                com = adapter.body_state(k).position_m
                adapter.apply_force(k, np.array([factor * mu * n, 0.0, 0.0]), com)
            adapter.step()
        return np.array([adapter.body_state(k).position_m[0] for k in "ab"]) - start

    # 5 % below the pair's μ·N both hold (< 0.05 mm in 0.3 s); 5 % above both slide (> 1 mm).
    assert (slides(0.95, 0.3, 0.7) < 5e-5).all()
    assert (slides(1.05, 0.3, 0.7) > 1e-3).all()
    # Runtime change of one pair (a–plate to 0.1) leaves the other pair alone.
    assert (slides(0.95, 0.1, 0.7, runtime_mu_a=0.1) < 5e-5).all()
    assert (slides(1.05, 0.1, 0.7, runtime_mu_a=0.1) > 1e-3).all()
    # reset() restores the build-time μ: 1.05 × 0.1 N no longer moves a.
    assert slides(1.05, 0.1, 0.7)[0] < 5e-5
    with pytest.raises(KeyError):
        adapter.set_pair_friction("a", "nobody", 0.5)


def test_hand_object_plate_contacts_are_single_and_named_by_link():
    """Three groups: the hand and the plate both get shape copies; contacts are not doubled."""
    obj = _cylinder(neutrally_buoyant=False)
    plate = make_body(
        "plate",
        "box",
        {"half_extents_m": (0.1, 0.1, 0.005)},
        1.0,
        position_m=(0.0, 0.044, -0.055),
        fixed=True,
    )
    scene = Scene(
        bodies=(obj, plate),
        hand=hand_spec(),
        timestep_s=DT,
        gravity_ms2=G,
        friction=(PairFriction("hand", "object", 0.6), PairFriction("object", "plate", 0.4)),
    )
    adapter = DartAdapter()
    adapter.build(scene)
    for _ in range(300):  # the object settles on the plate, the open hand does not touch it
        adapter.step()
    contacts = adapter.contacts()
    assert {frozenset((c.body_a, c.body_b)) for c in contacts} == {frozenset(("object", "plate"))}
    for c in contacts:  # normal from body_a to body_b: +z from the plate up into the object
        sign = 1.0 if c.body_a == "plate" else -1.0
        np.testing.assert_allclose(c.normal * sign, [0.0, 0.0, 1.0], atol=1e-6)
    np.testing.assert_allclose(sum(c.normal_force_n for c in contacts), 0.110 * 9.81, rtol=1e-4)
    assert adapter.link_names() == hand_spec().link_names
    for _ in range(700):
        adapter.set_joint_torques(np.full(12, 0.02))
        adapter.step()
    names = {c.body_a for c in adapter.contacts()} | {c.body_b for c in adapter.contacts()}
    assert {"object", "plate"} <= names
    assert names <= {"object", "plate"} | set(hand_spec().link_names)
    assert len(names) > 2  # the fingers reached the object
    assert not adapter.diverged()


def test_same_run_twice_after_reset_is_bit_identical(hand_adapter):
    hand_adapter.reset()
    first = _run_closing(hand_adapter, 1000)
    hand_adapter.reset()
    assert hand_adapter.time_s == 0.0
    second = _run_closing(hand_adapter, 1000)
    hand_adapter.reset()
    third = _run_closing(hand_adapter, 1000)
    np.testing.assert_array_equal(first, second)
    np.testing.assert_array_equal(first, third)
    hand_adapter.reset()
    fresh = DartAdapter()
    fresh.build(_hand_scene())
    np.testing.assert_array_equal(_run_closing(fresh, 1000), first)  # reset == just built


def test_joint_limits_hold_under_large_torque():
    hand = hand_spec()
    limits = {
        el.get("name"): el.find("limit")
        for el in ET.parse(hand.urdf_path).getroot().findall("joint")
        if el.get("type") == "revolute"
    }
    lower = np.array([float(limits[n].get("lower")) for n in hand.joint_names])
    upper = np.array([float(limits[n].get("upper")) for n in hand.joint_names])
    assert np.allclose(upper, 1.6)
    adapter = DartAdapter()
    adapter.build(Scene(bodies=(), hand=hand, timestep_s=DT, gravity_ms2=G))
    for sign, bound in ((1.0, upper), (-1.0, lower)):
        adapter.reset()
        for _ in range(1000):
            adapter.set_joint_torques(np.full(12, sign))
            adapter.step()
        q, _ = adapter.joint_state()
        assert (sign * (q - bound) <= 0.02).all()  # seen: exactly at the limit
        assert (np.abs(q - bound) < 0.02).all()  # the torque did drive every joint there


def test_solver_settings_merge_and_reject_unknown_keys():
    with pytest.raises(ValueError, match="collision_detector"):
        DartAdapter({"iterations": 3})
    with pytest.raises(ValueError, match="valid"):
        DartAdapter({"lcp_solver": "lemke"})
    adapter = DartAdapter({"lcp_solver": "nsgs"})
    adapter.build(_box_on_plate(0.5))
    settings = adapter.solver_settings()
    assert settings["lcp_solver"] == "nsgs" and settings["collision_detector"] == "ode"
    assert settings["timestep_s"] == DT
    assert adapter.engine_version() == dart.__version__
    assert adapter.capabilities().friction_combination == "min"


def test_diverged_flags_runaway_speed(hand_adapter):
    hand_adapter.reset()
    assert not hand_adapter.diverged()
    s = hand_adapter.body_state("object")
    hand_adapter.set_body_state(
        "object", BodyState(s.position_m, s.quat_wxyz, np.array([150.0, 0, 0]), np.zeros(3))
    )
    assert hand_adapter.diverged()
    hand_adapter.reset()
    assert not hand_adapter.diverged()
