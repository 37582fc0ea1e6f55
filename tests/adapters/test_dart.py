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
from adapter_scenes import (
    box_on_plate,
    breakaway_ratios,
    built,
    cylinder,
    grasp_scene,
    two_cubes_on_plate,
)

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


NSGS_30_SWEEPS = {"lcp_solver": "nsgs", "nsgs_max_sweeps": 30}


def test_nsgs_caps_reach_the_solver_and_are_recorded_only_when_set():
    capped = built(
        "dart",
        Scene(bodies=(cylinder(),)),
        solver={"lcp_solver": "nsgs", "nsgs_max_sweeps": 30, "nsgs_tolerance_ms": 1e-4},
    )
    options = capped._world.getConstraintSolver().getBoxedLcpSolver().getOptions()
    assert (options.maxSweeps, options.tolerance) == (30, 1e-4)
    settings = capped.solver_settings()
    assert (settings["nsgs_max_sweeps"], settings["nsgs_tolerance_ms"]) == (30, 1e-4)
    default = built("dart", Scene(bodies=(cylinder(),)), solver={"lcp_solver": "nsgs"})
    options = default._world.getConstraintSolver().getBoxedLcpSolver().getOptions()
    assert (options.maxSweeps, options.tolerance) == (100, 1e-5)  # dartpy 6.20's own
    assert not {"nsgs_max_sweeps", "nsgs_tolerance_ms"} & set(default.solver_settings())


@pytest.mark.parametrize(
    "solver,match",
    [
        ({"nsgs_max_sweeps": 30}, "need lcp_solver='nsgs'"),
        ({"lcp_solver": "dantzig", "nsgs_tolerance_ms": 1e-4}, "need lcp_solver='nsgs'"),
        ({"lcp_solver": "nsgs", "nsgs_max_sweeps": 0}, "integer >= 1"),
        ({"lcp_solver": "nsgs", "nsgs_max_sweeps": 30.0}, "integer >= 1"),
        ({"lcp_solver": "nsgs", "nsgs_tolerance_ms": -1e-5}, "number > 0"),
    ],
)
def test_bad_nsgs_caps_are_refused(solver, match):
    with pytest.raises(ValueError, match=match):
        built("dart", Scene(bodies=(cylinder(),)), solver=solver)


@pytest.mark.parametrize(
    "solver,ratio_at_45_deg",
    [
        pytest.param({"lcp_solver": "dantzig"}, 2**0.5, id="dantzig"),  # pyramid: 0.715 / 0.5
        pytest.param({"lcp_solver": "nsgs"}, 1.0, id="nsgs"),  # 0.508 / 0.5
        pytest.param(NSGS_30_SWEEPS, 1.0, id="nsgs_30_sweeps"),  # 0.508 / 0.5
    ],
)
def test_breakaway_at_0_and_45_deg_measures_the_friction_cone(solver, ratio_at_45_deg):
    """A box pushed along a friction direction and between the two breaks away at μ N (cone).

    DART's boxed LCP bounds each of its two friction directions by μ N, a pyramid: pushed at
    45° the box holds √2 μ N. NSGS projects onto the circular cone, at 100 sweeps or capped at
    30 (measured 0.1 mm ratios F/(μ N): 1.014 at 0°, 1.015 at 45°, both).
    """
    ratios = {}
    for direction_deg in (0.0, 45.0):
        adapter = built("dart", box_on_plate(mass_kg=0.1, mu=0.5), solver=solver)
        for _ in range(300):
            adapter.step()
        ratios[direction_deg] = breakaway_ratios(adapter, 0.1, direction_deg=direction_deg)
    for key in ("0.1 mm", "1 mm"):
        assert ratios[0.0][key] / 0.5 == pytest.approx(1.0, rel=0.05), ratios
        assert ratios[45.0][key] / 0.5 == pytest.approx(ratio_at_45_deg, rel=0.05), ratios
