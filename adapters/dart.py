"""DART (dartpy 6.20) behind the `EngineAdapter` Protocol.

Quirks corrected, one line each, at the conversion that handles them:
    * no `UrdfParser` in 6.20: `dart.utils.DartLoader`, root joint FIXED (palm welded at identity);
    * a link without `<inertial>` gets 1 kg: the loader's default inertia is set tiny (1e-9 kg);
    * inertia comes from the URDF (the loader never recomputes it from shapes); fixed links kept;
    * DART has no default motors (actuator type FORCE, zero command): nothing to switch off;
    * joint damping, spring stiffness and Coulomb friction are zeroed (URDF `<dynamics>` ignored);
    * joint position limits are not enforced by default: `setLimitEnforcement(True)` per joint;
    * URDF velocity limits would be enforced too once enforcement is on (no other engine does):
      they are set to ±inf so that only the position limits act;
    * DART sorts DOFs by joint name: every joint is mapped by name to `scene.hand.joint_names`;
    * world deactivation (sleeping) is on by default, and a sleeping body reports zero contact
      force: `DeactivationOptions.mEnabled = False`;
    * FCL gives one contact for cylinder–box (the cylinder sinks 5–7 mm): ODE detector by default;
    * friction combines by the min of the two shapes' μ: every collision shape carries its pair's
      μ itself, and a group (the hand or a body) with several partners gets one welded copy of its
      shapes per extra partner (1e-9 kg, taken off its parent), paired by the collision blacklist;
    * neutral buoyancy: `BodyNode.setGravityMode(False)` on each hand link and buoyant body (exact);
    * hand links never collide with each other: the hand's self-collision check is off;
    * restitution is 0 on every shape; DART has no rolling or spinning friction;
    * `addExtForce(f, p, False, False)` takes a world force at a world point; `world.step()` clears
      external forces and joint forces after the step;
    * contact normals point from object 2 to object 1: reversed to point from `body_a` to `body_b`;
      the normal force is |force · normal|.

Defaults (`DEFAULT_SOLVER`), one line each:
    * `collision_detector = "ode"`: boxes and cylinders with several contact points (see above);
    * `lcp_solver = "dantzig"`: DART's default boxed LCP, exact static friction along the two
      friction directions (a pyramid: 0.500 at 0°, 0.707 at 45° for μ = 0.5; PGS is its built-in
      fallback); `"nsgs"` gives the circular cone at ~15× the cost (dartpy binds no PGS
      constructor, so PGS cannot be chosen alone);
    * `split_impulse = False`: DART's default (penetration corrected by velocity bias, ERP);
    * `nsgs_max_sweeps = None`, `nsgs_tolerance_ms = None`: NSGS's own cap (100 Gauss-Seidel
      sweeps) and stopping tolerance (1e-5 m/s law violation); set only with `lcp_solver="nsgs"`,
      recorded in `solver_settings()` only when set (so runs at the defaults record what they
      did before these keys existed);
    * the time step is the scene's (`solver_settings()["timestep_s"]`).

NSGS cost (measured, dartpy 6.20.0, 2 shared cores, CPU time of `world.step()` over the last
0.5 s of the centred 48 mm PVC tube, drag_suction, quick-profile trial; bench/dart_solver_cost.py):
in a held grasp (17-20 contacts) every NSGS solve stops at the sweep cap, its law violation
plateaued at ~1 mm/s (median 1.0, p95 1.3 mm/s at 100 sweeps; 0.4 / 0.6 at 30), so the cost is
the cap times ~55 µs a sweep: 6100 µs/step at 100 sweeps, 1400 at 30, 1100 at 20, Dantzig 200;
collision detection is 25 µs of it. `nsgs_max_sweeps=30` keeps the friction the set μ in the
harness's fidelity checks (box breakaway F/(μN) 1.014 at 0°, 1.015 at 45°; pinch ejection
+0.9 % / +0.6 % of eq. 7, pads / ground; tests/adapters/test_dart.py) at 4.3x less cost.
"""

from __future__ import annotations

import math
from typing import Any, ClassVar

import dartpy as dart
import numpy as np

from suctionbench.adapters.base import AdapterBase, lookup, unknown_name
from suctionbench.harness.model.geometry import quat_to_matrix
from suctionbench.harness.model.scene import BodyState, Capabilities, Contact, Scene, StepState

_DETECTORS = {
    "ode": dart.collision.OdeCollisionDetector,
    "fcl": dart.collision.FCLCollisionDetector,
    "bullet": dart.collision.BulletCollisionDetector,
    "dart": dart.collision.DARTCollisionDetector,
}
# None: keep the world's own Dantzig solver (dartpy binds no constructor for it).
_LCP_SOLVERS = {
    "dantzig": None,
    "nsgs": dart.constraint.NsgsFrictionSolver,
}
_HAND = "hand"
# Mass (kg) and moment (kg m^2) of each welded shape copy, moved from its parent (not added).
_COPY_MASS_KG = 1e-9
_COPY_MOMENT_KGM2 = 1e-15
_MAX_SPEED_MS = 100.0
_MAX_SPIN_RADS = 1e4


def _isometry(position, quat_wxyz) -> dart.math.Isometry3:
    tf = dart.math.Isometry3()
    tf.set_rotation(quat_to_matrix(np.asarray(quat_wxyz, dtype=float)))
    tf.set_translation(np.asarray(position, dtype=float))
    return tf


def _shape(prim) -> dart.dynamics.Shape:
    if prim.kind == "box":
        return dart.dynamics.BoxShape(2.0 * np.asarray(prim.half_extents_m, dtype=float))
    if prim.kind == "cylinder":
        return dart.dynamics.CylinderShape(prim.radius_m, prim.length_m)
    if prim.kind == "sphere":
        return dart.dynamics.SphereShape(prim.radius_m)
    raise ValueError(f"unknown primitive {prim.kind!r}; valid: box, cylinder, sphere")


def _collision_shape_nodes(node) -> list:
    return [sn for sn in node.getShapeNodes() if sn.hasCollisionAspect()]


def _add_shape(node, shape, name: str, tf: dart.math.Isometry3):
    sn = node.createShapeNode(shape, name)
    sn.setRelativeTransform(tf)
    sn.createCollisionAspect()
    sn.createDynamicsAspect()
    sn.getDynamicsAspect().setRestitutionCoeff(0.0)
    return sn


class DartAdapter(AdapterBase):
    """DART world: the URDF hand (fixed base) plus one skeleton per scene body."""

    name: ClassVar[str] = "dart"
    DEFAULT_SOLVER: ClassVar[dict[str, Any]] = {
        "collision_detector": "ode",
        "lcp_solver": "dantzig",
        "split_impulse": False,
        "nsgs_max_sweeps": None,
        "nsgs_tolerance_ms": None,
    }
    # Settings whose default None means "the solver's own value": left out of solver_settings().
    _UNSET_WHEN_NONE: ClassVar[tuple[str, ...]] = ("nsgs_max_sweeps", "nsgs_tolerance_ms")
    SOLVER_CHOICES: ClassVar[dict[str, Any]] = {
        "collision_detector": _DETECTORS,
        "lcp_solver": _LCP_SOLVERS,
    }

    def __init__(self, solver: dict | None = None):
        super().__init__(solver)
        sweeps = self._solver["nsgs_max_sweeps"]
        tolerance = self._solver["nsgs_tolerance_ms"]
        if self._solver["lcp_solver"] != "nsgs" and (sweeps is not None or tolerance is not None):
            raise ValueError(
                "solver nsgs_max_sweeps / nsgs_tolerance_ms need lcp_solver='nsgs' "
                f"(lcp_solver={self._solver['lcp_solver']!r})"
            )
        if sweeps is not None and (
            isinstance(sweeps, bool) or not isinstance(sweeps, int) or sweeps < 1
        ):
            raise ValueError(f"solver nsgs_max_sweeps={sweeps!r}; valid: an integer >= 1")
        if tolerance is not None and not (
            isinstance(tolerance, int | float) and math.isfinite(tolerance) and tolerance > 0.0
        ):
            raise ValueError(f"solver nsgs_tolerance_ms={tolerance!r}; valid: a number > 0")
        self._world = None

    def solver_settings(self) -> dict[str, Any]:
        """The settings in use plus the time step; NSGS's caps only where set (not None)."""
        settings = super().solver_settings()
        for key in self._UNSET_WHEN_NONE:
            if settings[key] is None:
                del settings[key]
        return settings

    def _lcp_solver(self):
        """The boxed LCP solver to install, None to keep the world's own Dantzig."""
        if self._solver["lcp_solver"] == "dantzig":
            return None
        options = dart.constraint.NsgsFrictionSolver.Options()
        if self._solver["nsgs_max_sweeps"] is not None:
            options.maxSweeps = int(self._solver["nsgs_max_sweeps"])
        if self._solver["nsgs_tolerance_ms"] is not None:
            options.tolerance = float(self._solver["nsgs_tolerance_ms"])
        return dart.constraint.NsgsFrictionSolver(options)

    # ------------------------------------------------------------------ build

    def build(self, scene: Scene) -> None:
        """Create the world: the hand from its URDF, the bodies, friction, time step, gravity."""
        self._scene = scene
        world = dart.simulation.World()
        world.setTimeStep(scene.timestep_s)
        world.setGravity(np.asarray(scene.gravity_ms2, dtype=float))
        world.setCollisionDetector(_DETECTORS[self._solver["collision_detector"]]())
        # Sleeping bodies report zero contact force and ignore small forces: never sleep.
        options = world.getDeactivationOptions()
        options.mEnabled = False
        world.setDeactivationOptions(options)
        solver = world.getConstraintSolver()
        lcp_solver = self._lcp_solver()
        if lcp_solver is not None:
            solver.setBoxedLcpSolver(lcp_solver)
        solver.setSplitImpulseEnabled(bool(self._solver["split_impulse"]))

        # group name -> (primary collision BodyNodes, mobile?)
        groups: dict[str, tuple[list, bool]] = {}
        self._force_nodes: dict[str, Any] = {}
        self._hand = None
        self._skeletons: list = []
        if scene.hand is not None:
            groups[_HAND] = (self._build_hand(scene), True)
        self._body_nodes: dict[str, Any] = {}
        self._free_joints: dict[str, Any] = {}
        for body in scene.bodies:
            if body.name in groups or body.name in self._force_nodes:
                raise ValueError(f"body name {body.name!r} is already a hand link or body name")
            node = self._build_body(body)
            groups[body.name] = ([node], not body.fixed)
        self._build_friction(groups, solver)

        for skel in self._skeletons:
            world.addSkeleton(skel)
        self._world = world
        self._initial = [
            (s.getPositions().copy(), s.getVelocities().copy()) for s in self._skeletons
        ]

    def _build_hand(self, scene: Scene) -> list:
        """Load the URDF hand; returns its links that carry collision shapes."""
        hand = scene.hand
        loader = dart.utils.DartLoader()
        options = dart.utils.DartLoader.Options()
        options.mDefaultRootJointType = dart.utils.DartLoaderRootJointType.FIXED
        options.mDefaultInertia = dart.dynamics.Inertia(
            _COPY_MASS_KG, np.zeros(3), _COPY_MOMENT_KGM2 * np.eye(3)
        )
        loader.setOptions(options)
        skel = loader.parseSkeleton(dart.common.Uri("file://" + hand.urdf_path))
        if skel is None:
            raise ValueError(f"DART could not load the hand URDF {hand.urdf_path}")
        skel.setName(_HAND)
        skel.disableSelfCollisionCheck()  # the fingers slip past each other (Fig. 2f)
        missing = [n for n in hand.link_names if skel.getBodyNode(n) is None]
        if missing:
            raise ValueError(f"DART dropped hand links {missing}")
        self._link_names = tuple(hand.link_names)
        for link in hand.link_names:
            node = skel.getBodyNode(link)
            node.setGravityMode(False)  # neutrally buoyant hand
            self._force_nodes[link] = node
            for sn in _collision_shape_nodes(node):
                sn.getDynamicsAspect().setRestitutionCoeff(0.0)
        dof_index = []
        for name in hand.joint_names:
            joint = skel.getJoint(name)
            if joint is None or joint.getNumDofs() != 1:
                raise ValueError(f"hand joint {name!r} missing or not 1-DOF in DART")
            joint.setLimitEnforcement(True)
            joint.setDampingCoefficient(0, 0.0)
            joint.setSpringStiffness(0, 0.0)
            joint.setCoulombFriction(0, 0.0)
            joint.setVelocityLowerLimit(0, -math.inf)
            joint.setVelocityUpperLimit(0, math.inf)
            dof_index.append(joint.getIndexInSkeleton(0))
        if skel.getNumDofs() != len(dof_index):
            raise ValueError(f"hand has {skel.getNumDofs()} DOFs in DART, {len(dof_index)} named")
        self._dof = np.asarray(dof_index, dtype=np.intp)
        self._tau = np.zeros(len(dof_index))
        self._q_buf = np.zeros(len(dof_index))
        self._qd_buf = np.zeros(len(dof_index))
        self._frame_nodes = [skel.getBodyNode(n) for n in hand.frame_names]
        self._hand = skel
        self._skeletons.append(skel)
        return [
            skel.getBodyNode(n)
            for n in hand.link_names
            if _collision_shape_nodes(skel.getBodyNode(n))
        ]

    def _build_body(self, body) -> Any:
        skel = dart.dynamics.Skeleton(body.name)
        pose = _isometry(body.position_m, body.quat_wxyz)
        if body.fixed:
            joint, node = skel.createWeldJointAndBodyNodePair()
            joint.setTransformFromParentBodyNode(pose)
            skel.setMobile(False)
        else:
            joint, node = skel.createFreeJointAndBodyNodePair()
            joint.setTransform(pose)
            self._free_joints[body.name] = joint
        joint.setName(body.name + "_joint")
        node.setName(body.name)
        # Body frame origin = COM; inertia from the spec, never from the shapes.
        node.setInertia(
            dart.dynamics.Inertia(body.mass_kg, np.zeros(3), np.diag(body.inertia_diag_kgm2))
        )
        node.setGravityMode(not body.neutrally_buoyant)
        for k, prim in enumerate(body.primitives):
            _add_shape(
                node,
                _shape(prim),
                f"{body.name}__shape{k}",
                _isometry(prim.position_m, prim.quat_wxyz),
            )
        skel.disableSelfCollisionCheck()
        self._body_nodes[body.name] = node
        self._force_nodes[body.name] = node
        self._skeletons.append(skel)
        return node

    def _build_friction(self, groups: dict[str, tuple[list, bool]], solver) -> None:
        """Give every colliding pair of groups its own shapes carrying the pair μ (min rule)."""
        names = list(groups)
        partners = {
            g: [h for h in names if h != g and (groups[g][1] or groups[h][1])] for g in names
        }
        # (group, partner) -> BodyNodes whose collision shapes face that partner only.
        nodes: dict[tuple[str, str], list] = {}
        self._shape_owner: dict[str, str] = {}
        self._owner_cache: dict[int, tuple[Any, str | None]] = {}
        for g in names:
            for k, h in enumerate(partners[g]):
                nodes[g, h] = []
                for primary in groups[g][0]:
                    node = primary if k == 0 else self._shape_copy(primary, h)
                    nodes[g, h].append(node)
                    owner = primary.getName() if g == _HAND else g
                    for sn in _collision_shape_nodes(node):
                        self._shape_owner[sn.getName()] = owner
        # Only the matching copies of two groups may touch: blacklist every other combination.
        collision_filter = solver.getCollisionOption().collisionFilter
        for i, g in enumerate(names):
            for h in names[i + 1 :]:
                for x in partners[g]:
                    for y in partners[h]:
                        if x == h and y == g:
                            continue
                        for a in nodes[g, x]:
                            for b in nodes[h, y]:
                                collision_filter.addBodyNodePairToBlackList(a, b)
        self._pair_aspects: dict[frozenset, list] = {}
        for g in names:
            for h in partners[g]:
                aspects = self._pair_aspects.setdefault(frozenset((g, h)), [])
                for node in nodes[g, h]:
                    aspects.extend(sn.getDynamicsAspect() for sn in _collision_shape_nodes(node))
        self._groups = frozenset(names)
        self._initial_mu = []
        for pair, aspects in self._pair_aspects.items():
            a, b = sorted(pair)
            mu = self._scene.pair_mu(a, b)
            self._initial_mu.append((aspects, mu))
            for aspect in aspects:
                aspect.setFrictionCoeff(mu)

    def _shape_copy(self, parent, partner: str):
        """A welded child of `parent` with copies of its collision shapes, mass taken from it."""
        _, child = parent.createWeldJointAndBodyNodePair()
        child.setName(f"{parent.getName()}__vs__{partner}")
        com = parent.getLocalCOM()
        inertia = parent.getInertia()
        parent.setInertia(
            dart.dynamics.Inertia(
                inertia.getMass() - _COPY_MASS_KG,
                com,
                inertia.getMoment() - _COPY_MOMENT_KGM2 * np.eye(3),
            )
        )
        child.setInertia(dart.dynamics.Inertia(_COPY_MASS_KG, com, _COPY_MOMENT_KGM2 * np.eye(3)))
        child.setGravityMode(parent.getGravityMode())
        for k, sn in enumerate(_collision_shape_nodes(parent)):
            _add_shape(
                child, sn.getShape(), f"{child.getName()}__shape{k}", sn.getRelativeTransform()
            )
        return child

    # ------------------------------------------------------------- lifecycle

    def reset(self) -> None:
        """Return to the state right after `build` (time 0): state, forces and the pair μ table."""
        for skel, (q, qd) in zip(self._skeletons, self._initial, strict=True):
            skel.setPositions(q)
            skel.setVelocities(qd)
            skel.resetAccelerations()
            skel.clearExternalForces()
            skel.clearInternalForces()
            skel.clearConstraintImpulses()
        for aspects, mu in self._initial_mu:
            for aspect in aspects:
                aspect.setFrictionCoeff(mu)
        self._world.getConstraintSolver().clearLastCollisionResult()
        self._world.reset()

    def step(self) -> None:
        """Advance one time step; DART clears joint and external forces after it."""
        self._world.step()

    @property
    def time_s(self) -> float:
        """Simulated time since `build` or `reset`."""
        return self._world.getTime()

    def engine_version(self) -> str:
        """The dartpy version string."""
        return dart.__version__

    def capabilities(self) -> Capabilities:
        """What DART does natively."""
        cone = "cone (NSGS)" if self._solver["lcp_solver"] == "nsgs" else "pyramid (boxed LCP)"
        return Capabilities(friction_combination="min", friction_cone=cone, float64_kinematics=True)

    # ------------------------------------------------------------------ hand

    def link_names(self) -> tuple[str, ...]:
        """Every URDF link (fixed orifice links included), in URDF order."""
        return self._link_names if self._hand is not None else ()

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions (rad) and velocities (rad/s) in `scene.hand.joint_names` order."""
        return self._hand.getPositions()[self._dof], self._hand.getVelocities()[self._dof]

    def set_joint_state(self, q: np.ndarray, qd: np.ndarray) -> None:
        """Set joint positions and velocities (harness order); kinematics update lazily."""
        self._q_buf[self._dof] = q
        self._qd_buf[self._dof] = qd
        self._hand.setPositions(self._q_buf)
        self._hand.setVelocities(self._qd_buf)

    def set_joint_torques(self, tau: np.ndarray) -> None:
        """Joint torques (N m) for the next step (harness order); cleared by `world.step()`."""
        self._tau[self._dof] = tau
        self._hand.setForces(self._tau)

    def frame_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (F, 3) and rotations (F, 3, 3) of the orifice frames."""
        return self._poses(self._frame_nodes)

    def link_poses(self, names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """World positions (N, 3) and rotations (N, 3, 3) of hand link frames (not COMs)."""
        return self._poses([self._link_node(n) for n in names])

    def _link_node(self, name: str):
        if self._hand is None or name not in self._link_names:
            raise unknown_name("hand link", name, self.link_names())
        return self._force_nodes[name]

    @staticmethod
    def _poses(nodes) -> tuple[np.ndarray, np.ndarray]:
        # Frame.getTransform() (world) costs half of getWorldTransform() through dartpy.
        m = np.array([node.getTransform().matrix() for node in nodes]).reshape(-1, 4, 4)
        return m[:, :3, 3].copy(), m[:, :3, :3].copy()

    # ---------------------------------------------------------------- bodies

    def body_state(self, name: str) -> BodyState:
        """COM position, quaternion (w, x, y, z), COM velocity and world angular velocity."""
        joint = self._free_joints.get(name)
        if joint is None:
            node = lookup(self._body_nodes, name)  # fixed (or unknown): the frame, no twist
            tf = node.getTransform()
            return BodyState(tf.translation(), tf.quaternion().wxyz(), np.zeros(3), np.zeros(3))
        # FreeJoint coordinates in dartpy 6.20: positions [rotation vector, world position of the
        # body frame = COM], velocities [world ω, world COM velocity] (checked by the tests).
        p = joint.getPositions()
        v = joint.getVelocities()
        rx, ry, rz = p[:3].tolist()
        angle = math.sqrt(rx * rx + ry * ry + rz * rz)
        k = math.sin(0.5 * angle) / angle if angle > 1e-8 else 0.5 - angle * angle / 48.0
        quat = np.array([math.cos(0.5 * angle), k * rx, k * ry, k * rz])
        return BodyState(p[3:], quat, v[3:], v[:3])

    def read_state(self, body: str, frames: bool = True) -> StepState:
        """Joint state, `body`'s state and the orifice positions and z axes, in one call."""
        hand, dof = self._hand, self._dof
        q, qd = hand.getPositions()[dof], hand.getVelocities()[dof]
        state = self.body_state(body)
        if not frames:
            return StepState(q, qd, state, None, None)
        m = np.array([node.getTransform().matrix() for node in self._frame_nodes])
        return StepState(q, qd, state, m[:, :3, 3].copy(), m[:, :3, 2].tolist())

    def set_body_state(self, name: str, state: BodyState) -> None:
        """Teleport a free body: pose, COM velocity and world angular velocity."""
        lookup(self._body_nodes, name)
        joint = self._free_joints.get(name)
        if joint is None:
            raise ValueError(f"body {name!r} is fixed; only free bodies can be set")
        joint.setTransform(_isometry(state.position_m, state.quat_wxyz))
        # World-frame setters (the FreeJoint's own coordinates are left to DART).
        joint.setLinearVelocity(np.asarray(state.linear_velocity_ms, dtype=float))
        joint.setAngularVelocity(np.asarray(state.angular_velocity_rads, dtype=float))

    def apply_force(
        self,
        target: str,
        force_n: np.ndarray,
        point_m: np.ndarray,
        torque_nm: np.ndarray | None = None,
    ) -> None:
        """Add a world force at a world point (and a world free torque) for the next step."""
        try:
            node = self._force_nodes[target]
        except KeyError:
            raise unknown_name("body or hand link", target, self._force_nodes) from None
        node.addExtForce(force_n, point_m, False, False)
        if torque_nm is not None:
            node.addExtTorque(torque_nm, False)

    # -------------------------------------------------------------- contacts

    def contacts(self) -> list[Contact]:
        """Hand–body and body–body contacts with a positive normal force, from the last step."""
        out = []
        for c in self._world.getLastCollisionResult().getContacts():
            a = self._owner(c.collisionObject1.getShapeFrame())
            b = self._owner(c.collisionObject2.getShapeFrame())
            if a is None or b is None:
                continue
            normal = c.normal  # DART: from object 2 to object 1
            force = abs(float(c.force @ normal))
            if force > 0.0:
                out.append(Contact(a, b, c.point, -normal, force))
        return out

    def _owner(self, shape_frame) -> str | None:
        """Body or hand-link name of a shape; cached by wrapper identity (`getName` costs 4 µs).

        pybind11 hands back the same wrapper for the same C++ frame while one is alive, and the
        cache keeps it alive, so an `id` can never be reused by another frame.
        """
        hit = self._owner_cache.get(id(shape_frame))
        if hit is None:
            hit = (shape_frame, self._shape_owner.get(shape_frame.getName()))
            self._owner_cache[id(shape_frame)] = hit
        return hit[1]

    def set_pair_friction(self, body_a: str, body_b: str, mu: float) -> None:
        """Set the pair's μ on every shape that faces that pair (both sides: min rule exact)."""
        for name in (body_a, body_b):
            if name not in self._groups:
                raise unknown_name("body", name, sorted(self._groups))
        for aspect in self._pair_aspects.get(frozenset((body_a, body_b)), ()):
            aspect.setFrictionCoeff(float(mu))

    def diverged(self) -> bool:
        """NaN or inf in any state, or a speed above 100 m/s or 1e4 rad/s."""
        for skel in self._skeletons:
            q = skel.getPositions()
            qd = skel.getVelocities()
            if not (np.isfinite(q).all() and np.isfinite(qd).all()):
                return True
        if self._hand is not None and np.abs(self._hand.getVelocities()).max(initial=0.0) > (
            _MAX_SPIN_RADS
        ):
            return True
        for joint in self._free_joints.values():
            twist = joint.getVelocities()
            if (
                twist[:3] @ twist[:3] > _MAX_SPIN_RADS**2
                or twist[3:] @ twist[3:] > _MAX_SPEED_MS**2
            ):
                return True
        return False
