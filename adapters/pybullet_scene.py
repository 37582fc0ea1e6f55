"""PyBullet scene pieces the adapter builds on: the silent engine import, the harness <-> Bullet
conversions (quaternions, COM poses to link frames), and the scene's bodies as multibodies.

Pure functions of a physics client id (`cid`), arrays and harness types; the adapter
(`adapters.pybullet`) keeps all state. Quaternions: Bullet is (x, y, z, w), the harness
(w, x, y, z). Bullet reports a link's COM (inertial) frame; its link frame is recovered in
float64 from the URDF inertial offset. A scene body is one base link built from its
`Primitive`s; mass 0 makes it static in Bullet (a welded plate), and its inertia is
`inertia_diag_kgm2`, not Bullet's from the shapes.
"""

from __future__ import annotations

import os
import sys

import numpy as np

from suctionbench.harness.model.scene import BodySpec, Primitive


def import_pybullet():
    """Import pybullet without its "pybullet build time: ..." line, which it writes to stderr
    at import, once in every worker process of a sweep."""
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), 2)
            import pybullet as module
    finally:
        os.dup2(saved, 2)
        os.close(saved)
    return module


pybullet = import_pybullet()


def xyzw(quat_wxyz) -> tuple[float, float, float, float]:
    """A harness (w, x, y, z) quaternion in Bullet's (x, y, z, w) order."""
    w, x, y, z = quat_wxyz
    return (float(x), float(y), float(z), float(w))


def as_list(v) -> list[float]:
    """A 3-vector as the list pybullet parses fastest (an ndarray costs it ~2 µs more)."""
    return v.tolist() if isinstance(v, np.ndarray) else [float(x) for x in v]


def rotations_xyzw(quats) -> np.ndarray:
    """Rotation matrices (N, 3, 3) of quaternions in Bullet's (x, y, z, w) order.

    Bullet's own double-precision conversion: one call per quaternion costs less than the
    dozen small numpy operations of the formula.
    """
    m = pybullet.getMatrixFromQuaternion
    return np.array([m(q) for q in quats]).reshape(-1, 3, 3)


def inertial_offsets(inertial: dict[int, tuple[np.ndarray, np.ndarray]], links: list[int]):
    """URDF inertial offsets (p_loc (N, 3), R_loc (N, 3, 3)) of `links` from `inertial`
    (link index -> (position, rotation)), or None where all are zero (frame = COM frame)."""
    p_loc = np.array([inertial[i][0] for i in links]).reshape(-1, 3)
    r_loc = np.array([inertial[i][1] for i in links]).reshape(-1, 3, 3)
    if not p_loc.any() and np.array_equal(r_loc, np.broadcast_to(np.eye(3), r_loc.shape)):
        return None
    return p_loc, r_loc


def frames_from_com(com_pos, com_rot, offsets):
    """Link frames from COM poses: R = R_com R_locᵀ, p = p_com − R p_loc (float64), with
    `offsets` from `inertial_offsets` (None: the COM frame is the link frame)."""
    if offsets is None:
        return com_pos, com_rot
    p_loc, r_loc = offsets
    rot = np.matmul(com_rot, np.transpose(r_loc, (0, 2, 1)))
    pos = com_pos - np.einsum("nij,nj->ni", rot, p_loc)
    return pos, rot


def collision_shape(cid: int, primitives: tuple[Primitive, ...]) -> int:
    """One collision shape (an array for several primitives) in client `cid`, in body frame."""
    pb = pybullet
    kinds = {"box": pb.GEOM_BOX, "cylinder": pb.GEOM_CYLINDER, "sphere": pb.GEOM_SPHERE}
    args = []
    for p in primitives:
        if p.kind not in kinds:
            raise ValueError(f"unknown primitive {p.kind!r}; valid: {', '.join(kinds)}")
        args.append(
            dict(
                shapeType=kinds[p.kind],
                halfExtents=list(p.half_extents_m),
                radius=float(p.radius_m),
                length=float(p.length_m),
                frame_pos=list(p.position_m),
                frame_orn=list(xyzw(p.quat_wxyz)),
            )
        )
    if len(args) == 1:
        a = args[0]
        kw = {"height": a["length"]} if a["shapeType"] == pb.GEOM_CYLINDER else {}
        return pb.createCollisionShape(
            a["shapeType"],
            radius=a["radius"],
            halfExtents=a["halfExtents"],
            collisionFramePosition=a["frame_pos"],
            collisionFrameOrientation=a["frame_orn"],
            physicsClientId=cid,
            **kw,
        )
    return pb.createCollisionShapeArray(
        shapeTypes=[a["shapeType"] for a in args],
        radii=[a["radius"] for a in args],
        halfExtents=[a["halfExtents"] for a in args],
        lengths=[a["length"] for a in args],
        collisionFramePositions=[a["frame_pos"] for a in args],
        collisionFrameOrientations=[a["frame_orn"] for a in args],
        physicsClientId=cid,
    )


def create_body(cid: int, body: BodySpec) -> int:
    """A scene body in client `cid`: its shape, mass, inertia, no damping, restitution 0,
    no rolling or spinning friction, never asleep (lateral μ is set by the adapter)."""
    pb = pybullet
    shape = collision_shape(cid, body.primitives)
    # Mass 0 makes a static body in Bullet: a welded plate.
    uid = pb.createMultiBody(
        baseMass=0.0 if body.fixed else float(body.mass_kg),
        baseCollisionShapeIndex=shape,
        basePosition=list(body.position_m),
        baseOrientation=list(xyzw(body.quat_wxyz)),
        baseInertialFramePosition=[0.0, 0.0, 0.0],
        baseInertialFrameOrientation=[0.0, 0.0, 0.0, 1.0],
        physicsClientId=cid,
    )
    extra = {}
    if not body.fixed:
        extra["localInertiaDiagonal"] = list(body.inertia_diag_kgm2)
    pb.changeDynamics(
        uid,
        -1,
        linearDamping=0.0,
        angularDamping=0.0,
        restitution=0.0,
        rollingFriction=0.0,
        spinningFriction=0.0,
        activationState=pb.ACTIVATION_STATE_DISABLE_SLEEPING,
        physicsClientId=cid,
        **extra,
    )
    return uid
