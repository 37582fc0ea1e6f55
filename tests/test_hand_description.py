"""The one xacro compiles, and its URDF loads in Pinocchio and in every engine."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from suctionbench.harness.cli import main
from suctionbench.harness.model.hand_model import FINGERS, compile_urdf, hand_spec
from suctionbench.harness.model.kinematics import ReferenceKinematics


@pytest.fixture(scope="module")
def urdf(tmp_path_factory) -> str:
    out = tmp_path_factory.mktemp("hand") / "hand.urdf"
    assert main(["hand", "export", "--format", "urdf", "--out", str(out)]) == 0
    return str(out)


def test_urdf_has_four_fingers_of_three_revolute_joints_and_orifices(urdf):
    root = ET.parse(urdf).getroot()
    revolute = [j.get("name") for j in root.findall("joint") if j.get("type") == "revolute"]
    assert sorted(revolute) == sorted(f"{f}_j{i}" for f in FINGERS for i in (1, 2, 3))
    links = {link.get("name") for link in root.findall("link")}
    assert {f"{f}_orifice" for f in FINGERS} <= links
    assert len(links) == 1 + 4 * 4


def test_every_link_has_a_real_inertial_and_only_box_collisions(urdf):
    root = ET.parse(urdf).getroot()
    for link in root.findall("link"):
        mass = float(link.find("inertial/mass").get("value"))
        assert 0.0 < mass < 1.0, link.get("name")
        for geometry in link.findall("collision/geometry"):
            assert [child.tag for child in geometry] == ["box"]


def test_pinocchio_loads_12_joints_and_4_orifice_frames(urdf):
    kin = ReferenceKinematics(urdf)
    assert kin.model.nq == 12
    open_pose = {f"{f}_j1": -1.35 for f in FINGERS}
    positions, rotations = kin.frame_poses(open_pose, tuple(f"{f}_orifice" for f in FINGERS))
    # Open pose: base joints at -1.35 rad lean the fingers outwards, beyond the finger bases.
    assert positions.shape == (4, 3)
    np.testing.assert_allclose(positions[:, 2], [-0.030, 0.010, -0.010, 0.030], atol=1e-12)
    assert np.all(positions[:2, 0] < -0.045) and np.all(positions[2:, 0] > 0.045)
    np.testing.assert_allclose(np.linalg.det(rotations), 1.0, atol=1e-12)


def test_straight_finger_orifice_sits_on_the_inner_pad_face(urdf):
    kin = ReferenceKinematics(urdf)
    q = {f"{f}_j1": 0.0 for f in FINGERS}
    positions, rotations = kin.frame_poses(q, ("left_rear_orifice", "right_front_orifice"))
    # 55 mm + 35 mm phalanges, then 8 mm into the distal one; 6 mm = half the thickness.
    np.testing.assert_allclose(positions[0], [-0.045 + 0.006, 0.098, -0.030], atol=1e-9)
    np.testing.assert_allclose(positions[1], [0.045 - 0.006, 0.098, 0.030], atol=1e-9)
    np.testing.assert_allclose(rotations[0][:, 2], [1.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(rotations[1][:, 2], [-1.0, 0.0, 0.0], atol=1e-12)


def test_xacro_arguments_change_the_model(tmp_path):
    out = tmp_path / "two.urdf"
    assert (
        main(
            [
                "hand",
                "export",
                "--format",
                "urdf",
                "--out",
                str(out),
                "--arg",
                "joints_per_finger=2",
            ]
        )
        == 0
    )
    root = ET.parse(out).getroot()
    assert sum(j.get("type") == "revolute" for j in root.findall("joint")) == 8


def test_unknown_xacro_argument_is_bad_input(tmp_path, capsys):
    out = tmp_path / "x.urdf"
    assert (
        main(["hand", "export", "--format", "urdf", "--out", str(out), "--arg", "fingers=5"]) == 2
    )
    assert "unknown hand argument 'fingers'" in capsys.readouterr().err
    assert not out.exists()


def test_mjcf_export_loads_in_mujoco_with_every_joint(tmp_path):
    import mujoco

    out = tmp_path / "hand.xml"
    assert main(["hand", "export", "--format", "mjcf", "--out", str(out)]) == 0
    model = mujoco.MjModel.from_xml_path(str(out))
    assert model.njnt == 12


def test_exported_urdf_loads_in_mujoco_pybullet_and_dart(urdf):
    import dartpy as dart
    import mujoco
    import pybullet
    from pybullet_utils.bullet_client import BulletClient

    spec = mujoco.MjSpec.from_file(urdf)
    spec.compiler.fusestatic = False
    assert spec.compile().nbody == 1 + 17

    client = BulletClient(pybullet.DIRECT)
    body = client.loadURDF(urdf, useFixedBase=True, flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
    assert client.getNumJoints(body) == 16
    client.disconnect()

    loader = dart.utils.DartLoader()
    skeleton = loader.parseSkeleton(urdf)
    assert skeleton.getNumBodyNodes() == 17
    assert skeleton.getNumDofs() >= 12


def test_compiled_urdf_is_cached_by_arguments():
    assert compile_urdf() == compile_urdf({})
    assert compile_urdf({"pad_width_m": 0.02}) != compile_urdf()
    spec = hand_spec()
    assert spec.distal_link_names == tuple(f"{f}_p3" for f in FINGERS)
    assert spec.joint_lower_rad[0] == pytest.approx(-1.35)
