"""DART-only checks: FreeJoint coordinates, DOF names, shape copies and the LCP solver choice.

These tests check what only DART has, through the adapter's skeletons: `body_state` reads
dartpy's FreeJoint coordinates directly (checked against DART's own frame queries), the hand's
DOFs carry the URDF joint names, the welded shape copies that make the min rule exact per pair
take their mass from the parent, and the boxed-LCP / NSGS choice sets the friction cone.
Everything every engine must do is in the contract suite (`test_contract*.py`).
"""

from __future__ import annotations

import numpy as np
import pytest
from adapter_scenes import built, cylinder, grasp_scene, two_cubes_on_plate

from suctionbench.harness.model.geometry import quat_to_matrix
from suctionbench.harness.model.scene import BodyState, Scene

pytest.importorskip("dartpy")


def test_dart_dofs_carry_the_urdf_joint_names(hand):
    adapter = built("dart", grasp_scene(hand))
    skel = adapter._hand
    dart_joints = {skel.getDof(i).getName() for i in range(skel.getNumDofs())}
    assert dart_joints == set(hand.joint_names)


def test_free_joint_coordinates_agree_with_darts_frame_queries_after_tumbling():
    # Guards dartpy's FreeJoint convention: positions [rotvec, p], velocities [ω, v] in world.
    adapter = built("dart", Scene(bodies=(cylinder(),)))
    q = np.array([0.8, 0.2, -0.4, 0.4])
    q /= np.linalg.norm(q)
    state = BodyState(
        np.array([0.01, 0.05, -0.02]), q, np.array([0.1, -0.2, 0.3]), np.array([1.0, 2.0, -3.0])
    )
    adapter.set_body_state("object", state)
    for _ in range(777):
        adapter.step()
    s = adapter.body_state("object")
    node = adapter._body_nodes["object"]
    rotation = node.getTransform().rotation()
    np.testing.assert_allclose(quat_to_matrix(s.quat_wxyz), rotation, atol=1e-12)
    np.testing.assert_allclose(s.position_m, node.getCOM(), atol=1e-15)
    np.testing.assert_allclose(s.angular_velocity_rads, node.getAngularVelocity(), atol=1e-12)
    np.testing.assert_allclose(s.linear_velocity_ms, node.getCOMLinearVelocity(), atol=1e-12)


def test_shape_copies_take_their_mass_from_the_parent():
    """The plate gets one welded shape copy per partner μ; its skeleton still weighs 1 kg."""
    adapter = built("dart", two_cubes_on_plate(mu_a=0.3, mu_b=0.7))
    total_mass = adapter._body_nodes["plate"].getSkeleton().getMass()
    assert total_mass == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize(
    "lcp_solver,cone", [("dantzig", "pyramid (boxed LCP)"), ("nsgs", "cone (NSGS)")]
)
def test_lcp_solver_choice_sets_the_friction_cone(lcp_solver, cone):
    adapter = built("dart", Scene(bodies=(cylinder(),)), solver={"lcp_solver": lcp_solver})
    assert adapter.solver_settings()["lcp_solver"] == lcp_solver
    assert adapter.capabilities().friction_cone == cone
