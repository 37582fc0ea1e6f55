"""Klamp't adapter (klampt 0.10.1): what only Klamp't needs checking.

Klamp't-only, and why:
    * URDF copy: only Klamp't needs a `world` root link to weld the palm and a `<klampt>` tag to
      make the orifice frames virtual (their inertia folded into the pads);
    * driver mapping: only Klamp't names drivers after child links and indexes configurations
      per link (17) but torques per driver (12); one step of torque checks the mapping and the
      folded inertia against Pinocchio's mass matrix;
    * torque persistence: Klamp't keeps a torque command until replaced;
    * padding: only Klamp't keeps bodies apart by a collision padding; the resting gap is the
      padding without preshrink and zero with it, a fingertip touches a plate 4 mm away
      without it, while the harness's suction gap stays the analytic distance between the
      true surfaces;
    * friction: only Klamp't combines μ by 0.707 × the harmonic mean;
    * `SimBody.setVelocity` sets ω = (w_y, w_y, w_z): teleports go through the WorldModel;
    * console: Klamp't prints with printf and logs to stdout, which would corrupt `--json`;
    * the process-global contact RNG: seeded per episode, a trial repeats whatever ran before.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

pytest.importorskip("klampt")

from suctionbench.adapters.klampt import KlamptAdapter  # noqa: E402
from suctionbench.adapters.klampt_model import (  # noqa: E402
    PAIR_FRICTION_FACTOR,
    body_mesh,
    klampt_urdf,
)
from suctionbench.harness.model.geometry import (  # noqa: E402
    make_body,
    matrix_to_quat,
    quat_to_matrix,
)
from suctionbench.harness.model.hand_model import hand_spec  # noqa: E402
from suctionbench.harness.model.scene import BodyState, PairFriction, Scene  # noqa: E402
from suctionbench.harness.model.water import WaterForces  # noqa: E402
from suctionbench.harness.physics import SuctionModel  # noqa: E402
from suctionbench.harness.trials.acquisition import (  # noqa: E402
    AcquisitionTrial,
    run_acquisition,
)

DT = 1e-3


def _tube(position=(0.0, 0.5, 0.0), **kw):
    return make_body(
        "object", "cylinder", {"radius_m": 0.024, "length_m": 0.1}, 0.110, position_m=position, **kw
    )


def _built(scene: Scene, **solver) -> KlamptAdapter:
    adapter = KlamptAdapter(solver or None)
    adapter.build(scene)
    return adapter


def _box_on_plate(gap_m: float, mu: float = 0.5, **solver) -> KlamptAdapter:
    """A 1 kg, 5 cm box with weight, its face `gap_m` above a fixed plate (top face z = 0)."""
    plate = make_body(
        "plate", "box", {"half_extents_m": (0.2, 0.2, 0.01)}, 10.0, (0, 0, -0.01), fixed=True
    )
    box = make_body(
        "box",
        "box",
        {"half_extents_m": (0.025, 0.025, 0.025)},
        1.0,
        position_m=(0, 0, 0.025 + gap_m),
        neutrally_buoyant=False,
    )
    return _built(
        Scene(bodies=(plate, box), friction=(PairFriction("plate", "box", mu),)), **solver
    )


# ------------------------------------------------------------------------- URDF and names


def test_urdf_copy_welds_the_palm_and_makes_the_orifices_virtual():
    hand = hand_spec()
    root = ET.parse(klampt_urdf(hand)).getroot()
    weld = [j for j in root.findall("joint") if j.find("parent").get("link") == "world"]
    assert len(weld) == 1 and weld[0].get("type") == "fixed"
    assert weld[0].find("child").get("link") == "palm"
    virtual = {el.get("name") for el in root.find("klampt").findall("link")}
    assert virtual == set(hand.frame_names)
    assert all(el.get("physical") == "0" for el in root.find("klampt").findall("link"))
    links = {el.get("name"): el for el in root.findall("link")}
    source = {el.get("name"): el for el in ET.parse(hand.urdf_path).getroot().findall("link")}
    for frame, distal in zip(hand.frame_names, hand.distal_link_names, strict=True):
        assert links[frame].find("inertial") is None  # folded into the pad
        folded = float(links[distal].find("inertial/mass").get("value"))
        pad = float(source[distal].find("inertial/mass").get("value"))
        orifice = float(source[frame].find("inertial/mass").get("value"))
        assert folded == pytest.approx(pad + orifice, rel=1e-15)


def test_hand_keeps_17_links_and_maps_12_joints_to_their_child_links_drivers():
    hand = hand_spec()
    adapter = _built(Scene(bodies=(_tube(),), hand=hand))
    robot = adapter._robot
    assert adapter.link_names() == hand.link_names and robot.numLinks() == 17
    assert robot.numDrivers() == 12
    children = {
        j.get("name"): j.find("child").get("link")
        for j in ET.parse(hand.urdf_path).getroot().findall("joint")
    }
    for k, joint in enumerate(hand.joint_names):
        assert robot.driver(int(adapter._driver_index[k])).getName() == children[joint]
        assert robot.link(children[joint]).getIndex() == adapter._q_index[k]
    # Klamp't orders links depth-first with children by name: left_front before left_rear.
    order = [robot.link(i).getName() for i in range(17)]
    assert order.index("left_front_p1") < order.index("left_rear_p1")


def test_one_step_of_torque_matches_pinocchio_mass_matrix():
    # Maps every joint to its driver and checks the folded orifice inertia: Δq̇ = dt M⁻¹ τ.
    pin = pytest.importorskip("pinocchio")
    hand = hand_spec()
    adapter = _built(Scene(bodies=(_tube(),), hand=hand, gravity_ms2=(0.0, 0.0, 0.0)))
    q0 = np.full(12, 0.3)
    adapter.set_joint_state(q0, np.zeros(12))
    tau = np.linspace(1e-3, 2.2e-3, 12)
    adapter.set_joint_torques(tau)
    adapter.step()
    qd = adapter.joint_state()[1]
    model = pin.buildModelFromUrdf(hand.urdf_path)
    data = model.createData()
    index = [model.joints[model.getJointId(n)].idx_v for n in hand.joint_names]
    q_pin = pin.neutral(model)
    q_pin[index] = q0
    mass = pin.crba(model, data, q_pin)
    mass = np.triu(mass) + np.triu(mass, 1).T
    tau_pin = np.zeros(model.nv)
    tau_pin[index] = tau
    expected = DT * np.linalg.solve(mass, tau_pin)[index]
    np.testing.assert_allclose(qd, expected, rtol=1e-4, atol=1e-9)


def test_torque_acts_for_one_step_only():
    adapter = _built(Scene(bodies=(_tube(),), hand=hand_spec(), gravity_ms2=(0.0, 0.0, 0.0)))
    adapter.set_joint_state(np.full(12, 0.3), np.zeros(12))
    adapter.set_joint_torques(np.full(12, 1e-6))  # tiny: no velocity-dependent terms
    adapter.step()
    after_one = adapter.joint_state()[1]
    adapter.step()  # no new command: Klamp't would keep the old one and double the speed
    np.testing.assert_allclose(adapter.joint_state()[1], after_one, rtol=1e-3)


def test_palm_stays_welded_under_a_large_force():
    adapter = _built(Scene(bodies=(_tube(),), hand=hand_spec()))
    for _ in range(200):
        adapter.apply_force("palm", np.array([100.0, -50.0, 20.0]), np.zeros(3))
        adapter.step()
    pos, rot = adapter.link_poses(("palm",))
    assert np.abs(pos).max() < 1e-6
    np.testing.assert_allclose(rot[0], np.eye(3), atol=1e-6)


def test_virtual_orifice_has_no_body_and_its_force_goes_to_the_pad():
    hand = hand_spec()
    adapter = _built(Scene(bodies=(_tube(),), hand=hand, gravity_ms2=(0.0, 0.0, 0.0)))
    adapter.set_joint_state(np.full(12, 0.3), np.zeros(12))
    orifice = adapter._robot.link(hand.frame_names[0])
    assert adapter._sim.body(orifice).getTransform()[1] == [0.0, 0.0, 0.0]  # no ODE body
    position = adapter.frame_poses()[0][0]
    adapter.apply_force(hand.frame_names[0], np.array([0.0, 0.0, 1e-3]), position)
    adapter.step()
    assert np.abs(adapter.joint_state()[1]).max() > 0.0  # the pad felt it


# ------------------------------------------------------------------------------ padding


@pytest.mark.parametrize(
    "solver,start_gap_m,rest_gap_m",
    [
        ({}, 0.0, 0.0),  # preshrink (default): padded surface = true surface
        ({"preshrink": False}, 0.0025, 0.0025),  # Klamp't's own default: the padding
        ({"preshrink": False, "collision_padding_m": 0.0005}, 0.0005, 0.0005),
    ],
)
def test_resting_gap_is_the_padding_unless_preshrunk(solver, start_gap_m, rest_gap_m):
    adapter = _box_on_plate(start_gap_m, **solver)  # the plate (a terrain) has no padding
    for _ in range(300):
        adapter.step()
    gap = adapter.body_state("box").position_m[2] - 0.025
    assert gap == pytest.approx(rest_gap_m, abs=2e-5)
    settings = adapter.solver_settings()
    assert settings["preshrink"] is solver.get("preshrink", True)
    assert settings["collision_padding_m"] == solver.get("collision_padding_m", 0.0025)


def test_preshrink_insets_every_face_by_the_padding():
    # Klamp't's own preshrink moved a 16 deg wedge's apex by 0.2 mm instead of 2.5 mm.
    prism = make_body(
        "prism",
        "prism",
        {"vertex_angle_rad": math.radians(8.0), "side_length_m": 0.06, "length_m": 0.03},
        0.03,
    )
    verts, tris = body_mesh(prism, 0.0025)
    true_verts, _ = body_mesh(prism)
    a, b, c = verts[tris[:, 0]], verts[tris[:, 1]], verts[tris[:, 2]]
    normals = np.cross(b - a, c - a)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    ta, tb, tc = true_verts[tris[:, 0]], true_verts[tris[:, 1]], true_verts[tris[:, 2]]
    true_normals = np.cross(tb - ta, tc - ta)
    true_normals /= np.linalg.norm(true_normals, axis=1)[:, None]
    np.testing.assert_allclose(normals, true_normals, atol=1e-12)  # faces stay parallel
    depth = np.einsum("ij,ij->i", ta - a, true_normals)
    np.testing.assert_allclose(depth, 0.0025, atol=1e-12)  # each moved in by the padding


@pytest.mark.parametrize(
    "solver,gap_m,touches",
    [
        ({"preshrink": False}, 0.004, True),  # inside padding(pad) + padding(plate) = 5 mm
        ({"preshrink": False}, 0.006, False),
        ({}, 0.004, False),  # preshrink: contact only where the true surfaces meet
        ({}, 0.0005, False),
    ],
)
def test_boundary_layer_contact_and_the_analytic_suction_gap(solver, gap_m, touches):
    # A plate facing the straight left rear finger's orifice, one step of suction. The
    # harness's gap is the distance between the true surfaces whatever the padding.
    hand = hand_spec()
    probe = _built(Scene(bodies=(_tube(),), hand=hand))
    probe.set_joint_state(np.zeros(12), np.zeros(12))
    positions, rotations = probe.frame_poses()
    normal = rotations[0][:, 2]
    plate = make_body(
        "plate",
        "box",
        {"half_extents_m": (0.02, 0.02, 0.0025)},
        0.02,
        position_m=tuple(positions[0] + (gap_m + 0.0025) * normal),
        quat_wxyz=matrix_to_quat(rotations[0]),
    )
    adapter = _built(Scene(bodies=(plate,), hand=hand, gravity_ms2=(0, 0, 0)), **solver)
    adapter.set_joint_state(np.zeros(12), np.zeros(12))
    water = WaterForces(plate, hand.distal_link_names, SuctionModel(), drag=False)
    state = adapter.body_state("plate")
    water.apply(adapter, state, quat_to_matrix(state.quat_wxyz), adapter.frame_poses())
    assert water.gap_m[0] == pytest.approx(gap_m, abs=1e-9)
    adapter.step()
    pad = [c for c in adapter.contacts() if {c.body_a, c.body_b} == {"left_rear_p3", "plate"}]
    assert bool(pad) is touches


# ----------------------------------------------------------------------------- friction


def test_contact_mu_is_the_pair_mu_through_the_harmonic_rule():
    adapter = _box_on_plate(0.0, mu=0.37)
    for _ in range(50):
        adapter.step()
    ids = adapter._contact_pairs[0]
    mus = adapter._sim.getContacts(ids[1], ids[3])[:, 6]
    assert len(mus) > 0
    np.testing.assert_allclose(mus, 0.37, rtol=1e-12)
    u = {n: 1.0 / m for n, m in adapter._entity_mu.items()}
    assert PAIR_FRICTION_FACTOR * 2.0 / (u["box"] + u["plate"]) == pytest.approx(0.37)


def test_three_bodies_with_different_pair_mu_get_each_pair_exactly():
    bodies = tuple(
        make_body(n, "box", {"half_extents_m": (0.01, 0.01, 0.01)}, 0.1, (k * 0.1, 0, 0))
        for k, n in enumerate(("a", "b", "c"))
    )
    table = {("a", "b"): 0.3, ("a", "c"): 0.4, ("b", "c"): 0.5}
    friction = tuple(PairFriction(a, b, mu) for (a, b), mu in table.items())
    adapter = _built(Scene(bodies=bodies, friction=friction))
    for (a, b), mu in table.items():
        assert adapter.pair_friction(a, b) == pytest.approx(mu, rel=1e-12)
    adapter.set_pair_friction("a", "b", 0.35)
    assert adapter.pair_friction("a", "b") == pytest.approx(0.35, rel=1e-12)
    with pytest.raises(ValueError, match="harmonic mean"):
        adapter.set_pair_friction("a", "b", 5.0)  # would need a negative 1/μ for b
    assert adapter.pair_friction("a", "b") == pytest.approx(0.35, rel=1e-12)  # unchanged


# --------------------------------------------------------------------- state and settings


def test_set_body_state_sets_any_angular_velocity():
    # SimBody.setVelocity would give ω = (2, 2, 3) here.
    adapter = _built(Scene(bodies=(_tube(position=(0.1, 0.2, 0.3)),), gravity_ms2=(0, 0, 0)))
    state = BodyState(
        np.array([0.1, 0.2, 0.3]),
        np.array([math.cos(0.2), math.sin(0.2), 0.0, 0.0]),
        np.array([0.01, -0.02, 0.03]),
        np.array([1.0, 2.0, 3.0]),
    )
    adapter.set_body_state("object", state)
    back = adapter.body_state("object")
    np.testing.assert_allclose(back.angular_velocity_rads, [1.0, 2.0, 3.0], rtol=1e-12)
    np.testing.assert_allclose(back.linear_velocity_ms, state.linear_velocity_ms, rtol=1e-12)
    np.testing.assert_allclose(back.quat_wxyz, state.quat_wxyz, atol=1e-12)


def test_unknown_solver_setting_is_rejected():
    with pytest.raises(ValueError, match="solver setting"):
        KlamptAdapter({"padding": 0.001})


def test_a_trial_repeats_bit_for_bit_after_other_trials_in_the_process():
    # The contact RNG is process-global; seeded before each episode, history does not matter.
    trial = AcquisitionTrial(
        engine="klampt", x_m=0.03, y_m=0.02, close_time_s=0.3, hold_time_s=0.05
    )
    first = run_acquisition(trial)
    run_acquisition(
        AcquisitionTrial(engine="klampt", x_m=-0.02, close_time_s=0.3, hold_time_s=0.05)
    )
    again = run_acquisition(trial)
    assert again.final_position_m == first.final_position_m
    assert again.peak_suction_n == first.peak_suction_n and again.outcome == first.outcome


# ------------------------------------------------------------------- console and the CLI


def test_build_and_step_print_nothing(capfd):
    # Loading prints "WorldModel::LoadRobot", preshrink "Working... Done.", an overlapping
    # start logs a warning; all of it goes to stdout without the adapter's care.
    adapter = _built(
        Scene(bodies=(_tube(position=(0.0, 0.02, 0.0)),), hand=hand_spec()),
        adaptive_time_stepping=True,
    )
    for _ in range(20):
        adapter.set_joint_torques(np.full(12, 0.01))
        adapter.step()
    adapter.set_joint_state(np.zeros(12), np.zeros(12))
    adapter.reset()
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def _cli_trial(x_m: float) -> subprocess.CompletedProcess:
    args = [
        sys.executable,
        "-m",
        "suctionbench.harness.cli",
        "trial",
        "--engine",
        "klampt",
        "--object",
        "cylinder",
        "--diameter-m",
        "0.048",
        "--length-m",
        "0.1",
        "--mass-kg",
        "0.110",
        "--x-m",
        str(x_m),
        "--y-m",
        "0.0",
        "--condition",
        "drag_suction",
        "--json",
    ]
    return subprocess.run(args, capture_output=True, text=True, timeout=300, check=False)


def test_cli_grasps_the_centred_tube_twice_bit_identically_printing_only_json():
    runs = [_cli_trial(0.0), _cli_trial(0.0)]
    reports = []
    for proc in runs:
        assert proc.returncode == 0, proc.stderr
        assert proc.stderr == ""  # nothing from Klamp't
        assert len(proc.stdout.splitlines()) == 1  # one JSON object, nothing else
        report = json.loads(proc.stdout)
        assert report["outcome"] == "power_grasp" and report["success"]
        assert report["solver_settings"]["collision_padding_m"] == 0.0025
        assert report["solver_settings"]["preshrink"] is True
        report.pop("wall_time_s")
        reports.append(report)
    assert reports[0] == reports[1]


def test_cli_misses_the_tube_30cm_away_printing_only_json():
    proc = _cli_trial(0.3)
    assert proc.returncode == 1
    assert proc.stderr == "" and len(proc.stdout.splitlines()) == 1
    assert json.loads(proc.stdout)["outcome"] == "missed"


def test_a_runaway_state_raises_before_the_step_instead_of_aborting_in_ode():
    """ODE aborts the process on a non-finite quaternion inside `simulate`; the adapter checks
    its state before each step and raises what the stepping loop records as `diverged`."""
    adapter = _built(Scene(bodies=(_tube(),)))
    adapter.step()
    s = adapter.body_state("object")
    adapter.set_body_state(
        "object",
        BodyState(s.position_m, s.quat_wxyz, np.array([1e200, 0, 0]), s.angular_velocity_rads),
    )
    with pytest.raises(FloatingPointError, match="running away"):
        adapter.step()
    adapter.reset()
    adapter.step()
    adapter.step()  # a reset state steps again
