"""PyBullet adapter: URDF parity with Pinocchio, analytic dynamics, friction, limits, determinism.

Numbers seen on pybullet 3.2.7 (dt = 1 ms): orifice frames vs Pinocchio 6e-17 m; one-step
Δv, Δω of an off-centre force 2e-16 relative (Bullet integrates in double precision; only its
float32 link-frame outputs are avoided); neutrally buoyant drift 0; box on plate
(μ 0.5) slides 1 mm at F/N = 0.506 under a 0.02/s ramp (onset lag ≈ 0.006).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest

from suctionbench.adapters.base import EngineAdapter
from suctionbench.adapters.pybullet import PybulletAdapter
from suctionbench.harness.model.geometry import make_body, quat_to_matrix
from suctionbench.harness.model.hand_model import hand_spec
from suctionbench.harness.model.scene import BodyState, PairFriction, Scene

DT = 1e-3
CLOSE_TORQUE_NM = 0.02


@pytest.fixture(scope="module")
def hand():
    return hand_spec()


def _cylinder(**kw):
    return make_body(
        "object",
        "cylinder",
        {"radius_m": 0.024, "length_m": 0.1},
        0.110,
        position_m=(0, 0.044, 0),
        **kw,
    )


@pytest.fixture
def grasp(hand):
    adapter = PybulletAdapter()
    adapter.build(
        Scene(bodies=(_cylinder(),), hand=hand, friction=(PairFriction("hand", "object", 0.7),))
    )
    yield adapter
    adapter.close()


def _pin_model(hand):
    model = pin.buildModelFromUrdf(hand.urdf_path)
    return model, model.createData()


def _pin_q(model, hand, q):
    qp = pin.neutral(model)
    for name, value in zip(hand.joint_names, q, strict=True):
        qp[model.joints[model.getJointId(name)].idx_q] = value
    return qp


def _close_run(adapter, steps=1000):
    """Fingers closing under a constant torque; the full state after every step."""
    n = len(adapter.joint_state()[0])
    tau = np.full(n, CLOSE_TORQUE_NM)
    rows = []
    for _ in range(steps):
        adapter.set_joint_torques(tau)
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


def test_solver_settings_and_unknown_key():
    assert PybulletAdapter.name == "pybullet"
    with pytest.raises(ValueError, match="num_solver_iterations"):
        PybulletAdapter({"iterations": 10})
    adapter = PybulletAdapter({"num_solver_iterations": 80})
    assert isinstance(adapter, EngineAdapter)
    adapter.build(Scene(bodies=(_cylinder(),), timestep_s=2e-3))
    settings = adapter.solver_settings()
    assert settings["num_solver_iterations"] == 80
    assert settings["enable_cone_friction"] is True
    assert settings["timestep_s"] == 2e-3
    assert adapter.engine_version().startswith("pybullet 3.2.7")
    assert adapter.capabilities().friction_cone == "cone"
    adapter.step()
    assert adapter.time_s == pytest.approx(2e-3, abs=0)


def test_loads_and_steps_1000_with_finite_state(grasp):
    rows = _close_run(grasp)
    assert rows.shape == (1000, 12 + 12 + 13 + 12)
    assert np.all(np.isfinite(rows))
    assert not grasp.diverged()
    assert grasp.time_s == pytest.approx(1.0, rel=1e-12)
    contacts = grasp.contacts()
    # The closed fingers squeeze the cylinder: every distal pad touches it, forces positive.
    assert {"left_rear_p3", "left_front_p3", "right_rear_p3", "right_front_p3"} <= {
        c.body_a for c in contacts if c.body_b == "object"
    } | {c.body_b for c in contacts if c.body_a == "object"}
    assert all(c.normal_force_n > 0.0 for c in contacts)
    links = set(grasp.link_names())
    assert not [c for c in contacts if c.body_a in links and c.body_b in links]  # no self-contact
    assert all(abs(np.linalg.norm(c.normal) - 1.0) < 1e-9 for c in contacts)


def test_link_and_joint_names_match_urdf(grasp, hand):
    root = ET.parse(hand.urdf_path).getroot()
    urdf_links = tuple(el.get("name") for el in root.findall("link"))
    urdf_joints = tuple(
        el.get("name") for el in root.findall("joint") if el.get("type") == "revolute"
    )
    assert grasp.link_names() == urdf_links
    assert len(urdf_links) == 17  # palm + 4 × (3 phalanges + orifice): fixed links kept
    assert hand.joint_names == urdf_joints
    q, qd = grasp.joint_state()
    assert q.shape == qd.shape == (len(urdf_joints),)
    assert q.dtype == np.float64


def test_frames_match_pinocchio(grasp, hand):
    model, data = _pin_model(hand)
    rng = np.random.default_rng(7)
    lower, upper = np.array(hand.joint_lower_rad), np.array(hand.joint_upper_rad)
    pos_err = rot_err = link_err = 0.0
    links = grasp.link_names()
    for _ in range(20):
        q = rng.uniform(lower, upper)
        grasp.set_joint_state(q, np.zeros_like(q))
        assert np.allclose(grasp.joint_state()[0], q, atol=1e-12)
        pin.framesForwardKinematics(model, data, _pin_q(model, hand, q))
        pos, rot = grasp.frame_poses()
        for k, name in enumerate(hand.frame_names):
            ref = data.oMf[model.getFrameId(name)]
            pos_err = max(pos_err, np.abs(ref.translation - pos[k]).max())
            rot_err = max(rot_err, np.abs(ref.rotation - rot[k]).max())
        lpos, lrot = grasp.link_poses(links)
        for k, name in enumerate(links):
            assert model.existFrame(name)
            ref = data.oMf[model.getFrameId(name)]
            link_err = max(link_err, np.abs(ref.translation - lpos[k]).max())
            link_err = max(link_err, np.abs(ref.rotation - lrot[k]).max())
    print(f"orifice error vs Pinocchio: {pos_err:.1e} m, rotation {rot_err:.1e}")
    # Frames are rebuilt in float64 from COM poses; Bullet's own link frames are float32.
    assert pos_err < 1e-6
    assert pos_err < 1e-12 and rot_err < 1e-12 and link_err < 1e-12


def test_off_centre_force_gives_analytic_one_step_change():
    angle = 0.7
    axis = np.array([0.6, 0.0, 0.8])
    quat = np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis]
    body = make_body(
        "object",
        "cylinder",
        {"radius_m": 0.024, "length_m": 0.1},
        0.110,
        position_m=(0.1, 0.2, 0.3),
        quat_wxyz=quat,
    )
    adapter = PybulletAdapter()
    adapter.build(Scene(bodies=(body,)))  # gravity on, neutrally buoyant
    com = np.array(body.position_m)
    force = np.array([0.3, -0.2, 0.5])
    point = com + np.array([0.02, -0.01, 0.04])
    torque = np.array([0.001, 0.0, -0.002])
    adapter.apply_force("object", force, point, torque)
    adapter.step()
    s = adapter.body_state("object")
    rot = quat_to_matrix(quat)
    inertia = rot @ np.diag(body.inertia_diag_kgm2) @ rot.T
    dv = force * DT / body.mass_kg
    dw = np.linalg.solve(inertia, np.cross(point - com, force) + torque) * DT
    v_err = np.abs(s.linear_velocity_ms - dv).max() / np.abs(dv).max()
    w_err = np.abs(s.angular_velocity_rads - dw).max() / np.abs(dw).max()
    print(f"one-step Δv error {v_err:.1e}, Δω error {w_err:.1e} (relative)")
    # Bullet integrates the base in double precision (semi-implicit Euler): exact to rounding.
    assert v_err < 1e-6 and w_err < 1e-6
    # The force acted during that step only: the next step leaves the momentum alone.
    adapter.step()
    s2 = adapter.body_state("object")
    np.testing.assert_array_equal(s2.linear_velocity_ms, s.linear_velocity_ms)
    np.testing.assert_allclose(
        s2.position_m, s.position_m + DT * s.linear_velocity_ms, rtol=0, atol=1e-15
    )


def test_force_on_hand_link_equals_jacobian_transpose_torque(hand):
    """A world force at a world point on a distal link acts like J(p)ᵀF on the joints."""
    model, data = _pin_model(hand)
    link = hand.distal_link_names[0]
    force = np.array([0.05, -0.02, 0.01])
    q0 = np.linspace(0.1, 0.6, 12)
    qp = _pin_q(model, hand, q0)
    pin.computeJointJacobians(model, data, qp)
    pin.framesForwardKinematics(model, data, qp)
    fid = model.getFrameId(link)
    jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
    origin = data.oMf[fid].translation
    point = origin + data.oMf[fid].rotation @ np.array([0.006, 0.02, 0.003])
    r = point - origin
    skew = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    tau_pin = (jac[:3] - skew @ jac[3:]).T @ force
    tau = np.array([tau_pin[model.joints[model.getJointId(n)].idx_v] for n in hand.joint_names])

    adapter = PybulletAdapter()
    adapter.build(Scene(bodies=(), hand=hand))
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


def test_neutrally_buoyant_object_does_not_drift(hand):
    adapter = PybulletAdapter()
    body = make_body(
        "object",
        "cylinder",
        {"radius_m": 0.024, "length_m": 0.1},
        0.110,
        position_m=(0.0, 0.1, 0.0),
    )
    adapter.build(Scene(bodies=(body,), hand=hand, gravity_ms2=(0.0, -9.81, 0.0)))
    start = adapter.body_state("object").position_m
    for _ in range(1000):
        adapter.step()
    drift = np.linalg.norm(adapter.body_state("object").position_m - start)
    print(f"neutrally buoyant drift in 1 s: {drift:.1e} m")
    assert drift < 1e-3
    # A non-buoyant copy falls by g t²/2 (semi-implicit Euler: g dt² n(n+1)/2).
    heavy = make_body(
        "object",
        "cylinder",
        {"radius_m": 0.024, "length_m": 0.1},
        0.110,
        position_m=(0.0, 0.3, 0.0),
        neutrally_buoyant=False,
    )
    adapter.build(Scene(bodies=(heavy,), gravity_ms2=(0.0, 0.0, -9.81)))
    for _ in range(100):
        adapter.step()
    z = adapter.body_state("object").position_m[2]
    assert z == pytest.approx(-9.81 * DT**2 * 100 * 101 / 2, rel=1e-9)


def _box_on_plate(mu=0.5, solver=None):
    box = make_body(
        "box",
        "box",
        {"half_extents_m": (0.025, 0.025, 0.025)},
        0.5,
        position_m=(0.0, 0.0, 0.025),
        neutrally_buoyant=False,
    )
    plate = make_body(
        "plate",
        "box",
        {"half_extents_m": (0.2, 0.2, 0.01)},
        1.0,
        position_m=(0.0, 0.0, -0.01),
        fixed=True,
    )
    adapter = PybulletAdapter(solver)
    adapter.build(Scene(bodies=(box, plate), friction=(PairFriction("box", "plate", mu),)))
    return adapter


def test_box_breaks_away_at_pair_mu():
    mu, mass, g = 0.5, 0.5, 9.81
    adapter = _box_on_plate(mu)
    for _ in range(200):  # settle
        adapter.step()
    contacts = adapter.contacts()
    assert sum(c.normal_force_n for c in contacts) == pytest.approx(mass * g, rel=1e-6)
    for c in contacts:  # normal from a to b: +z when the plate is a
        sign = 1.0 if c.body_a == "plate" else -1.0
        np.testing.assert_allclose(c.normal, [0.0, 0.0, sign], atol=1e-9)
    start = adapter.body_state("box").position_m
    normal_force = mass * g
    ratio = None
    for i in range(6000):
        r = 0.45 + 0.02 * i * DT  # a slow ramp: slide lag ≈ 0.006 in F/N
        com = adapter.body_state("box").position_m
        adapter.apply_force("box", np.array([r * normal_force, 0.0, 0.0]), com)
        adapter.step()
        if np.linalg.norm(adapter.body_state("box").position_m[:2] - start[:2]) > 1e-3:
            ratio = r
            break
    print(f"breakaway F/N = {ratio} for pair μ {mu}")
    assert ratio is not None
    assert ratio == pytest.approx(mu, rel=0.05)


def test_runtime_friction_switch_sets_sliding_acceleration():
    """Static μ 0.5 holds F/N = 0.4; switched to 0.2 the box accelerates at (0.4 − 0.2) g."""
    adapter = _box_on_plate(0.5)
    for _ in range(200):
        adapter.step()
    push = np.array([0.4 * 0.5 * 9.81, 0.0, 0.0])

    def pushed(steps):
        for _ in range(steps):
            adapter.apply_force("box", push, adapter.body_state("box").position_m)
            adapter.step()
        return adapter.body_state("box").linear_velocity_ms[0]

    assert abs(pushed(200)) < 1e-6
    adapter.set_pair_friction("box", "plate", 0.2)
    v1 = pushed(100)
    v2 = pushed(100)
    assert (v2 - v1) / (100 * DT) == pytest.approx(0.2 * 9.81, rel=1e-6)


def test_pair_friction_is_exact_under_product_rule(hand):
    plate = make_body(
        "plate",
        "box",
        {"half_extents_m": (0.2, 0.01, 0.2)},
        1.0,
        position_m=(0.0, -0.1, 0.0),
        fixed=True,
    )
    friction = (PairFriction("hand", "object", 0.8), PairFriction("object", "plate", 0.3))
    adapter = PybulletAdapter()
    adapter.build(Scene(bodies=(_cylinder(), plate), hand=hand, friction=friction))
    assert adapter.pair_friction("hand", "object") == pytest.approx(0.8, rel=1e-12)
    assert adapter.pair_friction("object", "plate") == pytest.approx(0.3, rel=1e-12)
    assert adapter.pair_friction("hand", "plate") == pytest.approx(1.0, rel=1e-12)
    adapter.set_pair_friction("object", "hand", 0.55)  # static -> dynamic on slip
    assert adapter.pair_friction("hand", "object") == pytest.approx(0.55, rel=1e-12)
    assert adapter.pair_friction("object", "plate") == pytest.approx(0.3, rel=1e-12)
    with pytest.raises(ValueError, match="unknown friction partner"):
        adapter.set_pair_friction("hand", "table", 0.5)
    # Four partners whose table no per-body values can multiply out to: refused, named.
    pad = make_body(
        "pad",
        "box",
        {"half_extents_m": (0.01, 0.01, 0.01)},
        0.1,
        position_m=(0.2, 0.2, 0.0),
        fixed=True,
    )
    table = friction + (PairFriction("object", "pad", 0.6),)
    with pytest.raises(ValueError, match="multiplies per-body friction"):
        adapter.build(Scene(bodies=(_cylinder(), plate, pad), hand=hand, friction=table))
    # Hand + one body: partner 1.0, the body carries the pair μ exactly.
    adapter.build(Scene(bodies=(_cylinder(),), hand=hand, friction=friction[:1]))
    assert adapter.pair_friction("hand", "object") == 0.8


def test_reset_gives_bit_identical_runs(grasp):
    first = _close_run(grasp)
    grasp.reset()
    assert grasp.time_s == 0.0
    second = _close_run(grasp)
    grasp.set_pair_friction("hand", "object", 0.2)
    grasp.reset()  # also restores the scene's friction
    third = _close_run(grasp)
    np.testing.assert_array_equal(first, second)
    np.testing.assert_array_equal(first, third)


def test_two_adapters_in_one_process_are_independent(grasp, hand):
    alone = _close_run(grasp, steps=300)
    grasp.reset()
    other = PybulletAdapter()
    other.build(
        Scene(bodies=(_cylinder(),), hand=hand, friction=(PairFriction("hand", "object", 0.7),))
    )
    tau = np.full(12, CLOSE_TORQUE_NM)
    rows = []
    for _ in range(300):
        grasp.set_joint_torques(tau)
        other.set_joint_torques(0.5 * tau)  # another client: must not leak into `grasp`
        other.apply_force("object", np.array([0.0, 0.0, 0.5]), np.zeros(3))
        other.step()
        grasp.step()
        rows.append(grasp.joint_state()[0])
    np.testing.assert_array_equal(np.array(rows), alone[:, :12])
    other.close()


def test_joint_limits_hold(hand):
    upper = 1.6
    adapter = PybulletAdapter()
    adapter.build(Scene(bodies=(), hand=hand))
    # A distal joint resting near its limit, pushed past it.
    q0 = np.zeros(12)
    q0[2] = 1.58
    adapter.set_joint_state(q0, np.zeros(12))
    tau = np.zeros(12)
    tau[2] = CLOSE_TORQUE_NM
    peak = 0.0
    for _ in range(500):
        adapter.set_joint_torques(tau)
        adapter.step()
        peak = max(peak, adapter.joint_state()[0][2])
    assert peak <= upper + 0.02
    assert adapter.joint_state()[0][2] == pytest.approx(upper, abs=1e-3)
    # Unloaded fingers slammed into the limits (≈ 140 rad/s) overshoot by v·dt, then return:
    # regression for split impulse, which left them 0.08 rad past the limit for good.
    adapter.reset()
    history = []
    for _ in range(1000):
        adapter.set_joint_torques(np.full(12, CLOSE_TORQUE_NM))
        adapter.step()
        history.append(adapter.joint_state()[0].max())
    history = np.array(history)
    assert np.all(history[200:] <= upper + 0.02)
    assert history[-1] == pytest.approx(upper, abs=1e-3)
    assert not adapter.diverged()


def test_diverged_flags_runaway_body(grasp):
    assert not grasp.diverged()
    state = grasp.body_state("object")
    grasp.set_body_state(
        "object",
        BodyState(state.position_m, state.quat_wxyz, np.array([0.0, 150.0, 0.0]), np.zeros(3)),
    )
    assert grasp.diverged()
