"""MuJoCo adapter: loading, kinematics against Pinocchio, forces, friction, limits, determinism.

Self-contained (no conftest): builds its scenes from `harness.model.geometry` and
`harness.model.hand_model`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from suctionbench.adapters.mujoco import MujocoAdapter  # noqa: E402
from suctionbench.harness.model.geometry import make_body, quat_to_matrix  # noqa: E402
from suctionbench.harness.model.hand_model import hand_spec  # noqa: E402
from suctionbench.harness.model.scene import BodyState, PairFriction, Scene  # noqa: E402

DT = 1e-3
G = 9.81


def _cylinder(position_m=(0.0, 0.044, 0.0), quat_wxyz=(1.0, 0.0, 0.0, 0.0)):
    return make_body(
        "object",
        "cylinder",
        {"radius_m": 0.024, "length_m": 0.1},
        0.110,
        position_m=position_m,
        quat_wxyz=quat_wxyz,
    )


@pytest.fixture(scope="module")
def hand():
    return hand_spec()


@pytest.fixture(scope="module")
def hand_cylinder(hand):
    adapter = MujocoAdapter()
    scene = Scene(bodies=(_cylinder(),), hand=hand, friction=(PairFriction("hand", "object", 0.8),))
    adapter.build(scene)
    return adapter


def test_solver_overrides_and_unknown_keys():
    adapter = MujocoAdapter(solver={"iterations": 30})
    assert adapter.solver_settings()["iterations"] == 30
    assert adapter.solver_settings()["cone"] == "elliptic"
    with pytest.raises(ValueError, match="iterations"):
        MujocoAdapter(solver={"iteratoins": 30})
    with pytest.raises(ValueError, match="elliptic"):
        MujocoAdapter(solver={"cone": "round"})


def test_loads_and_steps_1000_with_finite_state(hand_cylinder):
    a = hand_cylinder
    a.reset()
    assert a.model.nbody == 19  # world + 17 hand links (orifices kept) + the cylinder
    assert a.solver_settings()["timestep_s"] == DT
    tau = np.full(12, 0.02)
    for _ in range(1000):
        a.set_joint_torques(tau)
        a.step()
    q, qd = a.joint_state()
    s = a.body_state("object")
    assert a.time_s == pytest.approx(1.0)
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(qd))
    assert np.all(np.isfinite(np.concatenate([s.position_m, s.linear_velocity_ms])))
    assert not a.diverged()


def test_no_engine_output_on_load_and_step(hand, capfd, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo's default warning handler writes MUJOCO_LOG.TXT here
    a = MujocoAdapter()
    a.build(Scene(bodies=(_cylinder(),), hand=hand))
    for _ in range(200):
        a.set_joint_torques(np.full(12, 0.02))
        a.step()
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert all(w.number == 0 for w in a.data.warning)


def test_hand_contacts_named_by_link_with_normal_from_a_to_b(hand, hand_cylinder):
    a = hand_cylinder
    a.reset()
    seen = set()
    for _ in range(30):  # the distal pads reach the cylinder after ~25 steps
        a.set_joint_torques(np.full(12, 0.02))
        a.step()
        centre = a.body_state("object").position_m
        for c in a.contacts():
            assert c.normal_force_n > 0.0
            assert np.linalg.norm(c.normal) == pytest.approx(1.0, abs=1e-12)
            link = c.body_b if c.body_a == "object" else c.body_a
            seen.add(link)
            outward = (c.position_m - centre) * np.array([1.0, 1.0, 0.0])  # from the axis
            sign = 1.0 if c.body_a == "object" else -1.0
            assert sign * np.dot(c.normal, outward) > 0.0
    a.reset()
    assert seen == set(hand.distal_link_names)


def test_link_and_joint_names_match_urdf(hand, hand_cylinder):
    root = ET.parse(hand.urdf_path).getroot()
    urdf_links = tuple(el.get("name") for el in root.findall("link"))
    urdf_joints = tuple(el.get("name") for el in root.findall("joint") if el.get("type") != "fixed")
    m = hand_cylinder.model
    hinges = tuple(m.joint(j).name for j in range(m.njnt) if m.jnt_type[j] == 3)
    assert hand_cylinder.link_names() == urdf_links
    assert len(urdf_links) == 17
    assert hinges == urdf_joints == hand.joint_names


def test_orifice_frames_match_pinocchio(hand, hand_cylinder):
    pin = pytest.importorskip("pinocchio")
    model = pin.buildModelFromUrdf(hand.urdf_path)
    data = model.createData()
    a = hand_cylinder
    lo, hi = np.array(hand.joint_lower_rad), np.array(hand.joint_upper_rad)
    rng = np.random.default_rng(7)
    worst_p, worst_r = 0.0, 0.0
    for _ in range(20):
        q = rng.uniform(lo, hi)
        a.set_joint_state(q, np.zeros(12))
        pos, rot = a.frame_poses()
        qpin = pin.neutral(model)
        for name, value in zip(hand.joint_names, q, strict=True):
            qpin[model.joints[model.getJointId(name)].idx_q] = value
        pin.framesForwardKinematics(model, data, qpin)
        for i, frame in enumerate(hand.frame_names):
            assert model.existFrame(frame)
            oMf = data.oMf[model.getFrameId(frame)]
            worst_p = max(worst_p, float(np.abs(pos[i] - oMf.translation).max()))
            worst_r = max(worst_r, float(np.abs(rot[i] - oMf.rotation).max()))
        lpos, _ = a.link_poses(hand.distal_link_names)
        for i, link in enumerate(hand.distal_link_names):
            ref = data.oMf[model.getFrameId(link)].translation
            worst_p = max(worst_p, float(np.abs(lpos[i] - ref).max()))
    a.reset()
    assert worst_p < 1e-6, worst_p
    assert worst_r < 1e-9, worst_r


def test_off_centre_force_gives_analytic_velocity_change(hand):
    quat = np.array([0.9, 0.2, -0.3, 0.25])
    quat /= np.linalg.norm(quat)
    body = make_body(
        "object", "box", {"half_extents_m": (0.03, 0.02, 0.05)}, 0.2, (0.0, 0.5, 0.0), tuple(quat)
    )
    a = MujocoAdapter()
    a.build(Scene(bodies=(body,), hand=hand))  # gravity on, neutrally buoyant
    s0 = a.body_state("object")
    force = np.array([0.3, -0.7, 0.45])
    point = s0.position_m + np.array([0.01, 0.02, -0.015])
    torque = np.array([0.002, 0.001, -0.003])
    a.apply_force("object", force, point, torque)
    a.step()
    s1 = a.body_state("object")
    dv_ref = force * DT / body.mass_kg
    rot = quat_to_matrix(quat)
    inertia_world = rot @ np.diag(body.inertia_diag_kgm2) @ rot.T
    dw_ref = np.linalg.solve(inertia_world, np.cross(point - s0.position_m, force) + torque) * DT
    dv, dw = s1.linear_velocity_ms - s0.linear_velocity_ms, s1.angular_velocity_rads
    err_v = np.linalg.norm(dv - dv_ref) / np.linalg.norm(dv_ref)
    err_w = np.linalg.norm(dw - dw_ref) / np.linalg.norm(dw_ref)
    assert err_v < 1e-6, err_v
    assert err_w < 1e-6, err_w
    # The force acted during that one step only.
    a.step()
    s2 = a.body_state("object")
    assert np.linalg.norm(s2.linear_velocity_ms - s1.linear_velocity_ms) < 1e-12


def test_body_state_roundtrip_world_angular_velocity(hand_cylinder):
    a = hand_cylinder
    quat = np.array([0.8, 0.1, 0.5, -0.3]) / np.linalg.norm([0.8, 0.1, 0.5, -0.3])
    state = BodyState(
        np.array([0.0, 0.2, 0.01]), quat, np.array([0.1, -0.2, 0.3]), np.array([1.0, -2.0, 3.0])
    )
    a.set_body_state("object", state)
    back = a.body_state("object")
    a.reset()
    for got, want in zip(
        (back.position_m, back.quat_wxyz, back.linear_velocity_ms, back.angular_velocity_rads),
        (state.position_m, state.quat_wxyz, state.linear_velocity_ms, state.angular_velocity_rads),
        strict=True,
    ):
        np.testing.assert_allclose(got, want, atol=1e-12)


def test_neutrally_buoyant_object_does_not_drift(hand_cylinder):
    a = hand_cylinder
    a.reset()
    p0 = a.body_state("object").position_m
    q0, _ = a.joint_state()
    for _ in range(1000):
        a.step()
    drift = np.linalg.norm(a.body_state("object").position_m - p0)
    assert drift < 1e-3, drift
    assert np.abs(a.joint_state()[0] - q0).max() < 1e-6  # the hand is neutrally buoyant too


def _box_on_plate(mu=0.5, solver=None):
    box = make_body(
        "box", "box", {"half_extents_m": (0.025,) * 3}, 0.1, (0.0, 0.0, 0.025),
        neutrally_buoyant=False,
    )  # fmt: skip
    plate = make_body(
        "plate", "box", {"half_extents_m": (0.3, 0.3, 0.01)}, 1.0, (0.0, 0.0, -0.01), fixed=True
    )
    scene = Scene(bodies=(box, plate), friction=(PairFriction("box", "plate", mu),))
    a = MujocoAdapter(solver)
    a.build(scene)
    return a, box


@pytest.mark.parametrize("cone", ["elliptic", "pyramidal"])
def test_resting_contacts_carry_the_weight_with_pair_mu(cone):
    a, box = _box_on_plate(solver={"cone": cone})
    assert np.all(a.model.pair_friction[:, :2] == 0.5)
    assert np.all(a.model.pair_friction[:, 2:] == 0.0)
    for _ in range(300):
        a.step()
    contacts = a.contacts()
    assert contacts and all({c.body_a, c.body_b} == {"box", "plate"} for c in contacts)
    total = sum(c.normal_force_n for c in contacts)
    assert total == pytest.approx(box.mass_kg * G, rel=1e-3)
    for c in contacts:  # normal from a to b: from the box down into the plate
        expected = -1.0 if c.body_a == "box" else 1.0
        assert c.normal[2] == pytest.approx(expected, abs=1e-9)
    a.set_pair_friction("plate", "box", 0.3)
    assert np.all(a.model.pair_friction[:, :2] == 0.3)
    a.reset()
    assert np.all(a.model.pair_friction[:, :2] == 0.5)
    with pytest.raises(KeyError):
        a.set_pair_friction("box", "nothing", 0.3)


def test_box_breaks_away_at_pair_mu():
    """Force ramp at COM height from 0.4 N_w at 0.02 N_w/s: the 1 mm test overshoots by ~1 %."""
    a, box = _box_on_plate(mu=0.5)
    weight = box.mass_kg * G
    for _ in range(200):
        a.step()
    x0 = a.body_state("box").position_m[0]
    ratio = None
    for k in range(8000):
        r = 0.4 + 0.02 * k * DT
        s = a.body_state("box")
        if s.position_m[0] - x0 > 1e-3:
            ratio = r
            break
        a.apply_force("box", np.array([r * weight, 0.0, 0.0]), s.position_m)
        a.step()
    print(f"MuJoCo breakaway F/N = {ratio}")
    assert ratio is not None
    assert ratio == pytest.approx(0.5, rel=0.05)


def test_box_does_not_creep_below_breakaway():
    """Soft contacts creep: 160 µm/s at 0.9 μ without noslip, 0.4 µm/s with the defaults."""
    a, box = _box_on_plate(mu=0.5)
    for _ in range(200):
        a.step()
    push = np.array([0.9 * 0.5 * box.mass_kg * G, 0.0, 0.0])
    x = [a.body_state("box").position_m[0]]
    for k in range(1500):
        a.apply_force("box", push, a.body_state("box").position_m)
        a.step()
        if k in (499, 1499):
            x.append(a.body_state("box").position_m[0])
    assert abs(x[1] - x[0]) < 1e-4, x  # the step load's settling (50 µm)
    assert abs(x[2] - x[1]) < 5e-6, x  # then creep over 1 s


def test_same_trajectory_after_reset(hand_cylinder):
    a = hand_cylinder

    def run():
        a.reset()
        out = []
        for k in range(1000):
            a.set_joint_torques(np.full(12, 0.02 * np.sin(0.01 * k)))
            a.apply_force("object", np.array([0.0, -0.01, 0.0]), np.array([0.0, 0.05, 0.01]))
            a.step()
            q, qd = a.joint_state()
            s = a.body_state("object")
            out.append(np.concatenate([q, qd, s.position_m, s.quat_wxyz, s.angular_velocity_rads]))
        return np.array(out)

    first, second = run(), run()
    assert np.array_equal(first, second)


def test_joint_limits_hold(hand):
    """Every joint starts at rest at its 1.6 rad stop; a torque ramped to 0.05 N m pushes it on.

    Limits act once crossed, so a joint slamming into its stop overshoots by about v·dt for a
    step (an undamped distal link closing under 0.02 N m reaches 140 rad/s: 0.08 rad). The load
    here is quasi-static, as behind the harness's tendon-driven hand law: 8e-4 rad past the stop.
    With MuJoCo's default limit softness (solref 0.02 s, solimp 0.9-0.95) it would be 2.2 rad.
    """
    a = MujocoAdapter()
    a.build(Scene(bodies=(), hand=hand))
    a.set_joint_state(np.array(hand.joint_upper_rad), np.zeros(12))
    worst = 0.0
    for k in range(1000):
        a.set_joint_torques(np.full(12, 0.05 * min(1.0, k / 200)))
        a.step()
        worst = max(worst, float(a.joint_state()[0].max()))
    assert worst > 1.6  # the torque really pushed the joints into the stop
    assert worst <= 1.6 + 0.02, worst


def test_diverged_on_runaway_speed_and_nan(hand_cylinder):
    a = hand_cylinder
    a.reset()
    assert not a.diverged()
    a.data.qpos[0] = np.nan  # written behind the adapter's back: no mj_step1, no warning
    assert a.diverged()
    a.reset()
    a.set_body_state(
        "object", BodyState(np.zeros(3), np.array([1.0, 0, 0, 0]), np.array([200.0, 0, 0]),
                            np.zeros(3))
    )  # fmt: skip
    assert a.diverged()
    a.reset()
    assert not a.diverged()
