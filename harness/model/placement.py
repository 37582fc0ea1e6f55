"""Whether an acquisition trial's object starts clear of the open hand, the same in every engine.

Sec. IV places the object at "each possible starting location" around the open hand and asks
whether it "will be pulled into the palm". A grid point whose object overlaps an open finger is
no starting location a hand could have been given: each engine resolves the overlap its own way
before any grasp starts (MuJoCo pushes the 48 mm tube at x 4 cm, y 0 out at 0.1 m/s under its
default contact and at 8 m/s under `contact: stiff`; Klamp't throws such tubes faster than 20 m/s,
docs/engine_findings.md), so its outcome measures the engine's penetration recovery, not the grasp.

`start_penetration_m` is the depth of the deepest overlap between the object at its start pose
and the hand's collision boxes at the open pose (`HandSpec.open_pose`): the kinematics from
Pinocchio (the reference every engine's kinematics is checked against) and the signed distance
from coal (Pinocchio's collision library), the same numbers whichever engine runs the trial.
"""

from __future__ import annotations

from functools import lru_cache

import coal
import numpy as np
import pinocchio as pin

from suctionbench.harness.model.geometry import prism_vertices_2d, quat_to_matrix

OVERLAP_TOLERANCE_M = 1e-6
"""A start deeper in the hand than this overlaps it; an object placed touching the palm (the
grid's y = 0, `harness.trials.acquisition.build_scene`) is at zero distance, to rounding."""


@lru_cache(maxsize=8)
def _hand_geometry(urdf_path: str):
    model = pin.buildModelFromUrdf(urdf_path)
    geometry = pin.buildGeomFromUrdf(model, urdf_path, pin.GeometryType.COLLISION)
    return model, geometry


def _object_shape(shape: str, dims: dict):
    """The object's primitive in coal, in the body frame `harness.model.geometry` uses."""
    if shape == "cylinder":
        return coal.Cylinder(dims["radius_m"], dims["length_m"])  # axis along body z
    if shape == "sphere":
        return coal.Sphere(dims["radius_m"])
    if shape == "box":
        return coal.Box(*(2.0 * np.asarray(dims["half_extents_m"], dtype=float)))
    if shape == "prism":
        corners = prism_vertices_2d(dims["vertex_angle_rad"], dims["side_length_m"])
        half = 0.5 * dims["length_m"]
        points = [np.array([x, y, z]) for z in (-half, half) for x, y in corners]
        hull = coal.StdVec_Vec3s()
        for p in points:
            hull.append(p)
        return coal.Convex.convexHull(hull, False, None)
    raise ValueError(f"unknown shape {shape!r}")


def start_penetration_m(
    urdf_path: str,
    q_by_name: dict[str, float],
    shape: str,
    dims: dict,
    position_m,
    quat_wxyz,
) -> tuple[float, str | None]:
    """Depth [m] of the deepest overlap of the object with a hand link, and that link.

    Args:
        urdf_path: the compiled hand.
        q_by_name: the hand's joint angles (its open pose for a trial's start).
        shape, dims: the object's shape and dimensions (`harness.model.geometry`).
        position_m, quat_wxyz: the object's start pose in the hand's (the world) frame.

    Returns:
        (depth, link): depth 0.0 and link None when the object is clear of every link or only
        touches one.
    """
    model, geometry = _hand_geometry(str(urdf_path))
    data, geometry_data = model.createData(), pin.GeometryData(geometry)
    q = pin.neutral(model)
    for name, value in q_by_name.items():
        if model.existJointName(name):
            q[model.joints[model.getJointId(name)].idx_q] = value
    pin.updateGeometryPlacements(model, data, geometry, geometry_data, q)
    obj = _object_shape(shape, dims)
    obj_pose = coal.Transform3s(
        quat_to_matrix(np.asarray(quat_wxyz, dtype=float)), np.asarray(position_m, dtype=float)
    )
    request, deepest, link = coal.DistanceRequest(), 0.0, None
    for i, item in enumerate(geometry.geometryObjects):
        placement = geometry_data.oMg[i]
        result = coal.DistanceResult()
        link_pose = coal.Transform3s(placement.rotation, placement.translation)
        distance = coal.distance(item.geometry, link_pose, obj, obj_pose, request, result)
        if -distance > max(deepest, OVERLAP_TOLERANCE_M):
            deepest, link = -distance, model.frames[item.parentFrame].name
    return float(deepest), link

