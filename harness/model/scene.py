"""Engine-independent description of a simulated scene, handed to every adapter.

A scene is a fixed hand (optional) plus free or fixed rigid bodies built from primitives. All
quantities are SI and expressed in the world frame, which is the grasp frame of Sec. IV: origin
at the palm centre, x across the palm between opposing fingers, y away from the palm, z lateral.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, NamedTuple

import numpy as np

PrimitiveKind = Literal["box", "cylinder", "sphere"]
ShapeKind = Literal["cylinder", "box", "sphere", "prism"]

IDENTITY_QUAT_WXYZ = (1.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Primitive:
    """One collision primitive of a body, posed in the body frame (origin at the body's COM).

    Cylinders have their axis along the primitive's local z (as in URDF, MuJoCo, PyBullet, DART).
    """

    kind: PrimitiveKind
    half_extents_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius_m: float = 0.0
    length_m: float = 0.0
    position_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat_wxyz: tuple[float, float, float, float] = IDENTITY_QUAT_WXYZ


@dataclass(frozen=True)
class BodySpec:
    """A rigid body of the scene: the grasped object, a plate, a pad.

    Attributes:
        name: unique name, used by every adapter call (`body_state("object")`).
        shape: what the body is, for the analytic distance (`harness.model.geometry`).
        primitives: its collision geometry, built by `harness.model.geometry.primitives_for`.
        mass_kg: mass.
        inertia_diag_kgm2: principal inertia about the COM, in the body frame.
        position_m: initial COM position in the world.
        quat_wxyz: initial orientation.
        fixed: welded to the world (a plate) instead of free.
        neutrally_buoyant: buoyancy cancels weight exactly (Sec. IV: "neutrally buoyant").
        dims: the shape's dimensions by name (`radius_m`, `length_m`, ...), for the distance.
    """

    name: str
    shape: ShapeKind
    primitives: tuple[Primitive, ...]
    mass_kg: float
    inertia_diag_kgm2: tuple[float, float, float]
    position_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat_wxyz: tuple[float, float, float, float] = IDENTITY_QUAT_WXYZ
    fixed: bool = False
    neutrally_buoyant: bool = True
    dims: tuple[tuple[str, float], ...] = ()

    def dim(self, key: str) -> float:
        """One named dimension of the shape (e.g. `radius_m`)."""
        return dict(self.dims)[key]


@dataclass(frozen=True)
class HandSpec:
    """The hand compiled from the one xacro, welded to the world at the origin.

    The hand is neutrally buoyant (its links carry no weight): the paper neglects the fingers'
    own hydrodynamics (Sec. III), and its springs are characterised in water.
    """

    urdf_path: str
    joint_names: tuple[str, ...]
    link_names: tuple[str, ...]
    frame_names: tuple[str, ...]
    distal_link_names: tuple[str, ...]
    joint_lower_rad: tuple[float, ...] = ()
    joint_upper_rad: tuple[float, ...] = ()
    skin_joint_names: tuple[str, ...] = ()
    """The pads' prismatic skin joints (m), a subset of `joint_names`; empty without the skin.
    Their limits in `joint_lower_rad` / `joint_upper_rad` are in metres."""

    def open_pose(self) -> np.ndarray:
        """The hand at rest, open: every finger joint on its lower stop, every skin relaxed."""
        skin = set(self.skin_joint_names)
        return np.array(
            [
                0.0 if name in skin else lower
                for name, lower in zip(self.joint_names, self.joint_lower_rad, strict=True)
            ]
        )


@dataclass(frozen=True)
class PairFriction:
    """Coulomb μ for contacts between two bodies (`"hand"` means every hand link)."""

    body_a: str
    body_b: str
    mu: float


@dataclass(frozen=True)
class Scene:
    """Everything an adapter needs to build one simulation."""

    bodies: tuple[BodySpec, ...]
    hand: HandSpec | None = None
    timestep_s: float = 1e-3
    gravity_ms2: tuple[float, float, float] = (0.0, 0.0, -9.81)
    friction: tuple[PairFriction, ...] = field(default_factory=tuple)

    def body(self, name: str) -> BodySpec:
        """The body called `name`; `KeyError` naming the known bodies otherwise."""
        for body in self.bodies:
            if body.name == name:
                return body
        raise KeyError(f"no body {name!r}; bodies: {[b.name for b in self.bodies]}")

    def pair_mu(self, a: str, b: str, default: float = 1.0) -> float:
        """The μ of the pair (a, b) in either order, `default` when none is given."""
        for pair in self.friction:
            if {pair.body_a, pair.body_b} == {a, b}:
                return pair.mu
        return default


@dataclass(frozen=True)
class BodyState:
    """Pose and twist of a body's COM in the world frame."""

    position_m: np.ndarray
    quat_wxyz: np.ndarray
    linear_velocity_ms: np.ndarray
    angular_velocity_rads: np.ndarray


class StepState(NamedTuple):
    """What the harness reads of an engine at every step, in one adapter call (`read_state`).

    Attributes:
        q: joint positions (rad), `hand.joint_names` order.
        qd: joint velocities (rad/s), same order.
        body: the state of the one body the step's forces act on.
        frame_positions_m: world positions (F, 3) of `hand.frame_names` (None: not read).
        frame_normals: the z axis of each of those frames, the orifice's pad normal, as
            float triples (None: not read); the third column of `frame_poses`' rotations.
    """

    q: np.ndarray
    qd: np.ndarray
    body: BodyState
    frame_positions_m: np.ndarray | None
    frame_normals: list | None


@dataclass(frozen=True)
class Contact:
    """One contact point; `normal` points from `body_a` to `body_b`, force is its magnitude."""

    body_a: str
    body_b: str
    position_m: np.ndarray
    normal: np.ndarray
    normal_force_n: float


@dataclass(frozen=True)
class Capabilities:
    """What an engine does natively, recorded with results so differences can be explained."""

    friction_combination: str
    friction_cone: str
    float64_kinematics: bool
    native_tendons: bool = False
