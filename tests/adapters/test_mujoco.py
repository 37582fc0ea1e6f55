"""MuJoCo-only checks: the MJCF conversion, explicit contact pairs and MjData's warnings.

These tests check what only MuJoCo has, through the adapter's `model` (MjModel) and `data`
(MjData): every URDF link kept as a body with the URDF's hinge names, each pair's μ stored in
an explicit `<pair>` under either friction cone, the engine's own warning counters, and a NaN
written into `qpos` behind the adapter's back. Everything every engine must do is in the
contract suite (`test_contract*.py`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from adapter_scenes import CLOSE_TORQUE_NM, box_on_plate, built, grasp_scene

pytest.importorskip("mujoco")


@pytest.fixture(scope="module")
def hand_cylinder(hand):
    return built("mujoco", grasp_scene(hand, mu=0.8))


def test_mjcf_keeps_every_urdf_link_as_a_body_with_the_urdf_hinges(hand, hand_cylinder):
    m = hand_cylinder.model
    assert m.nbody == 19  # world + 17 hand links (orifices kept) + the cylinder
    root = ET.parse(hand.urdf_path).getroot()
    urdf_joints = tuple(el.get("name") for el in root.findall("joint") if el.get("type") != "fixed")
    hinges = tuple(m.joint(j).name for j in range(m.njnt) if m.jnt_type[j] == 3)
    assert hinges == urdf_joints == hand.joint_names


def test_no_mujoco_warning_is_counted_while_closing(hand):
    a = built("mujoco", grasp_scene(hand))
    for _ in range(200):
        a.set_joint_torques(np.full(12, CLOSE_TORQUE_NM))
        a.step()
    assert all(w.number == 0 for w in a.data.warning)


@pytest.mark.parametrize("cone", ["elliptic", "pyramidal"])
def test_pair_mu_lives_in_explicit_contact_pairs_and_reset_restores_it(cone):
    a = built("mujoco", box_on_plate(mu=0.5), solver={"cone": cone})
    assert np.all(a.model.pair_friction[:, :2] == 0.5)  # both tangential directions
    assert np.all(a.model.pair_friction[:, 2:] == 0.0)  # no torsional or rolling friction
    a.set_pair_friction("plate", "box", 0.3)
    assert np.all(a.model.pair_friction[:, :2] == 0.3)
    a.reset()
    assert np.all(a.model.pair_friction[:, :2] == 0.5)


def test_diverged_on_nan_written_behind_the_adapters_back(hand_cylinder):
    a = hand_cylinder
    a.reset()
    assert not a.diverged()
    a.data.qpos[0] = np.nan  # no mj_step1, no MuJoCo warning: the adapter reads qpos itself
    assert a.diverged()
    a.reset()
    assert not a.diverged()
