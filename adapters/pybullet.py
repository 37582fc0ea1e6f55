"""PyBullet adapter: the hand from its URDF plus the scene's bodies, behind `EngineAdapter`.

One physics client per adapter (`pybullet.connect(pybullet.DIRECT)`, every call passes its
`physicsClientId`), so several adapters coexist in one process and nothing opens a window.

Quirks corrected, one line each (ENGINE_NOTES, checked on pybullet 3.2.7):
    * inertia: `URDF_USE_INERTIA_FROM_FILE`, else Bullet recomputes it from the collision boxes;
    * cylinders: `URDF_USE_IMPLICIT_CYLINDER`, else they become hulls with a 1 mm margin;
    * fixed links: kept (no `URDF_MERGE_FIXED_LINKS`), so each `<finger>_orifice` is a link;
    * link order: `URDF_MAINTAIN_LINK_ORDER`, so link indices follow the file;
    * default motors: every revolute and prismatic joint has a velocity motor (target 0):
      forces set to 0;
    * damping: Bullet's default linear/angular damping (0.04, ~7.5 %/s) set to 0 on every link;
    * URDF joint damping: set to 0 (`jointDamping`); damping lives in the harness law;
    * joint speed clamp: Bullet clamps joint speeds at 100 rad/s; raised to
      `max_joint_velocity_rads` so a runaway shows in `diverged()`;
    * sleeping: multibodies may deactivate when still: disabled on every body;
    * joint limits: enforced by Bullet's URDF loader, position-triggered (active once past
      the limit), so a joint arriving at v rad/s overshoots by up to v·dt before returning;
    * time step: the default is 1/240 s with substeps: set to `scene.timestep_s`, 0 substeps;
    * link frames: `getLinkState(...)[0]/[1]` is the link's COM and [4]/[5], the link frame, is
      rounded to float32 (3.5e-9 m, 2.8e-7 in rotation): the frame is computed in float64
      from the COM pose (`computeForwardKinematics=True`) and the URDF inertial offset, and
      the base (`palm`) likewise from its COM pose;
    * body inertia: `createMultiBody` computes it from the shapes: replaced by
      `inertia_diag_kgm2` with `changeDynamics(localInertiaDiagonal=...)`;
    * self-collision: off (no `URDF_USE_SELF_COLLISION`): the fingers slip past each other and
      the palm never touches the proximal links;
    * friction: Bullet multiplies the two bodies' lateral μ (per-body μ solved by
      `adapters.friction_rules`); rolling and spinning friction 0, restitution 0 (set explicitly);
    * neutral buoyancy: world gravity is 0 in Bullet and m·g is applied at the COM of every
      free body with `neutrally_buoyant=False` each step (hand links and buoyant bodies feel
      no weight, exactly, at no per-step cost);
    * quaternions: Bullet is (x, y, z, w), the harness (w, x, y, z);
    * contact normals: Bullet's `contactNormalOnB` points from B to A: negated.

Defaults (`DEFAULT_SOLVER`; the time step always comes from the scene):
    * `num_solver_iterations` 50: Bullet's default; enough for the 1 ms grasp contacts;
    * `enable_cone_friction` True: the breakaway F/N is μ in every push direction
      (the pyramid reads μ·√2 at 45°);
    * `solver_residual_threshold` 1e-12: Bullet's default 1e-7 ends the iterations before
      static friction converges at 1 ms steps (a 5 cm box at F/N = 0.49, μ 0.5, crept
      0.58 mm and yawed; 2.4 µm at 1e-12);
    * `deterministic_overlapping_pairs` True: contact order sorted, runs repeat bit for bit;
    * `use_split_impulse` False: Bullet drops the split position correction for multibodies,
      so a joint driven more than 0.04 rad past its limit stayed there (1.67 rad for a
      1.6 rad limit); without it the limit's ERP brings it back within ~20 steps;
    * `max_joint_velocity_rads` 1e6: Bullet's joint speed clamp, effectively off;
    * `contact_stiffness_n_per_m`, `contact_damping_ns_per_m` None: Bullet's rigid contacts
      (ERP correction); set together, a spring-damper contact on every hand link and free body
      (`_apply_contact_compliance`; docs/contact_compliance.md).
"""

from __future__ import annotations

from functools import partial
from typing import Any, ClassVar

import numpy as np

from suctionbench.adapters.base import AdapterBase, lookup, read_state_from_parts, unknown_name
from suctionbench.adapters.friction_rules import per_body_mu_for_product_rule
from suctionbench.adapters.pybullet_scene import (
    as_list,
    create_body,
    frames_from_com,
    inertial_offsets,
    pybullet,
    rotations_xyzw,
    xyzw,
)
from suctionbench.harness.model.scene import BodyState, Capabilities, Contact, Scene, StepState

_HAND = "hand"
_MAX_SPEED_MS = 100.0
_MAX_SPIN_RADS = 1e4
# Bullet clamps a pair's combined friction (the product) to this value (MAX_FRICTION).
_BULLET_MAX_FRICTION = 10.0

# Harness key -> setPhysicsEngineParameter keyword (None: applied elsewhere).
_ENGINE_KEYS = {
    "num_solver_iterations": "numSolverIterations",
    "enable_cone_friction": "enableConeFriction",
    "solver_residual_threshold": "solverResidualThreshold",
    "deterministic_overlapping_pairs": "deterministicOverlappingPairs",
    "use_split_impulse": "useSplitImpulse",
    "max_joint_velocity_rads": None,
    "contact_stiffness_n_per_m": None,
    "contact_damping_ns_per_m": None,
}


class PybulletAdapter(AdapterBase):
    """PyBullet 3.x seen through harness types (see the module docstring for the quirks)."""

    name: ClassVar[str] = "pybullet"
    DEFAULT_SOLVER: ClassVar[dict[str, Any]] = {
        "num_solver_iterations": 50,
        "enable_cone_friction": True,
        "solver_residual_threshold": 1e-12,
        "deterministic_overlapping_pairs": True,
        "use_split_impulse": False,
        "max_joint_velocity_rads": 1e6,
        "contact_stiffness_n_per_m": None,
        "contact_damping_ns_per_m": None,
    }

    def __init__(self, solver: dict[str, Any] | None = None):
        super().__init__(solver)
        stiffness = self._solver["contact_stiffness_n_per_m"]
        damping = self._solver["contact_damping_ns_per_m"]
        if (stiffness is None) != (damping is None):
            raise ValueError(
                "contact_stiffness_n_per_m and contact_damping_ns_per_m are set together "
                "(Bullet uses neither without the other)"
            )
        if stiffness is not None and not (float(stiffness) > 0.0 and float(damping) >= 0.0):
            raise ValueError("contact_stiffness_n_per_m must be > 0, contact_damping_ns_per_m >= 0")
        self._cid = pybullet.connect(pybullet.DIRECT)
        self._steps = 0
        self._dt = 0.0

    # -- lifecycle -------------------------------------------------------------------------

    def close(self) -> None:
        """Disconnect this adapter's physics client (also done when it is garbage-collected)."""
        if getattr(self, "_cid", -1) >= 0:
            try:
                pybullet.disconnect(physicsClientId=self._cid)
            except Exception:  # already gone (interpreter shutdown, server lost)
                pass
            self._cid = -1

    def __del__(self):
        self.close()

    def build(self, scene: Scene) -> None:
        """Create the world: the hand from its URDF, the bodies, friction, time step, gravity."""
        self._scene = scene
        names = [b.name for b in scene.bodies]
        if len(set(names)) != len(names) or _HAND in names:
            raise ValueError(f"body names must be unique and not {_HAND!r}: {names}")
        self._pair_mu = {frozenset((p.body_a, p.body_b)): float(p.mu) for p in scene.friction}
        self._populate()

    def reset(self) -> None:
        """Rebuild the world from the scene (time 0, no contact cache, the scene's friction).

        A fresh world (~2 ms) rather than `restoreState`: a restore leaves the `changeDynamics`
        friction, pending forces and torques as they are; a rebuild is the build, by construction.
        """
        if self._scene is None:
            raise RuntimeError("reset() before build()")
        self.build(self._scene)

    def _populate(self) -> None:
        scene = self._scene
        cid = self._cid
        pb = pybullet
        pb.resetSimulation(physicsClientId=cid)
        params = {
            key: (int(v) if isinstance(v, bool) else v)
            for k, v in self._solver.items()
            if (key := _ENGINE_KEYS[k]) is not None
        }
        pb.setPhysicsEngineParameter(
            fixedTimeStep=scene.timestep_s, numSubSteps=0, physicsClientId=cid, **params
        )
        # Neutral buoyancy: no gravity in Bullet; weight is applied to non-buoyant free bodies.
        pb.setGravity(0.0, 0.0, 0.0, physicsClientId=cid)
        self._dt = float(scene.timestep_s)
        self._steps = 0

        self._hand = -1
        self._link_index: dict[str, int] = {}
        self._link_by_index: dict[int, str] = {}
        self._link_names: tuple[str, ...] = ()
        self._joint_index: list[int] = []
        self._frame_index: list[int] = []
        self._frame_offsets = None
        if scene.hand is not None:
            self._load_hand(scene)

        self._body_uid: dict[str, int] = {}
        self._uid_name: dict[int, str] = {}
        weights = []
        for body in scene.bodies:
            uid = create_body(self._cid, body)
            self._body_uid[body.name] = uid
            self._uid_name[uid] = body.name
            if not body.fixed and not body.neutrally_buoyant:
                weight = tuple(body.mass_kg * float(g) for g in scene.gravity_ms2)
                weights.append((uid, weight))
        self._weights = tuple(weights)
        self._body_fixed = {b.name: b.fixed for b in scene.bodies}

        self._entity_mu: dict[str, float] = {}
        self._apply_friction()
        self._apply_contact_compliance(scene)
        self._bind_calls()

    def _apply_contact_compliance(self, scene: Scene) -> None:
        """Bullet's spring-damper contact (`changeDynamics(contactStiffness, contactDamping)`)
        on every hand link and free body; fixed bodies keep Bullet's rigid default, so a contact
        with a fixed body has exactly this stiffness (two compliant bodies combine in series:
        1 / (1/k_a + 1/k_b); their damping adds)."""
        stiffness = self._solver["contact_stiffness_n_per_m"]
        if stiffness is None:
            return  # Bullet's default: rigid contacts corrected by the ERP
        damping = float(self._solver["contact_damping_ns_per_m"])
        targets = [(self._body_uid[b.name], -1) for b in scene.bodies if not b.fixed]
        if self._hand >= 0:
            targets += [(self._hand, link) for link in self._link_index.values()]
        for uid, link in targets:
            pybullet.changeDynamics(
                uid,
                link,
                contactStiffness=float(stiffness),
                contactDamping=damping,
                physicsClientId=self._cid,
            )

    def _load_hand(self, scene: Scene) -> None:
        pb, cid = pybullet, self._cid
        hand = scene.hand
        flags = (
            pb.URDF_USE_INERTIA_FROM_FILE
            | pb.URDF_USE_IMPLICIT_CYLINDER
            | pb.URDF_MAINTAIN_LINK_ORDER
        )
        h = pb.loadURDF(
            hand.urdf_path,
            basePosition=(0.0, 0.0, 0.0),
            baseOrientation=(0.0, 0.0, 0.0, 1.0),
            useFixedBase=True,
            flags=flags,
            physicsClientId=cid,
        )
        self._hand = h
        base_name = pb.getBodyInfo(h, physicsClientId=cid)[0].decode()
        link_index = {base_name: -1}
        joint_index = {}
        movable = []
        for j in range(pb.getNumJoints(h, physicsClientId=cid)):
            info = pb.getJointInfo(h, j, physicsClientId=cid)
            link_index[info[12].decode()] = j
            joint_index[info[1].decode()] = j
            if info[2] in (pb.JOINT_REVOLUTE, pb.JOINT_PRISMATIC):  # fingers, skins
                movable.append(j)
        missing = [n for n in hand.joint_names if n not in joint_index]
        missing += [n for n in hand.link_names if n not in link_index]
        if missing:
            raise ValueError(f"PyBullet did not keep {missing} from {hand.urdf_path}")
        self._link_index = link_index
        self._link_by_index = {i: n for n, i in link_index.items()}
        self._link_names = tuple(n for n in hand.link_names if n in link_index)
        self._joint_index = [joint_index[n] for n in hand.joint_names]
        self._frame_index = [link_index[n] for n in hand.frame_names]
        # Default velocity motors (target speed 0) would brake every joint: zero their force.
        pb.setJointMotorControlArray(
            h,
            movable,
            pb.VELOCITY_CONTROL,
            forces=[0.0] * len(movable),
            physicsClientId=cid,
        )
        for link in [-1, *range(pb.getNumJoints(h, physicsClientId=cid))]:
            pb.changeDynamics(
                h,
                link,
                linearDamping=0.0,
                angularDamping=0.0,
                jointDamping=0.0,
                restitution=0.0,
                rollingFriction=0.0,
                spinningFriction=0.0,
                maxJointVelocity=float(self._solver["max_joint_velocity_rads"]),
                activationState=pb.ACTIVATION_STATE_DISABLE_SLEEPING,
                physicsClientId=cid,
            )
        # Bullet's link poses are COM (inertial) frames: keep each link's URDF inertial offset
        # (double precision, from getDynamicsInfo) to recover the link frame in float64.
        self._inertial = {}
        for link in [-1, *range(pb.getNumJoints(h, physicsClientId=cid))]:
            info = pb.getDynamicsInfo(h, link, physicsClientId=cid)
            self._inertial[link] = (np.array(info[3]), rotations_xyzw([info[4]])[0])
        com_pos, com_orn = pb.getBasePositionAndOrientation(h, physicsClientId=cid)
        pos, rot = self._com_to_frame(np.array([com_pos]), rotations_xyzw([com_orn]), [-1])
        self._base_pose = (pos[0], rot[0])
        self._frame_offsets = inertial_offsets(self._inertial, self._frame_index)

    def _com_to_frame(self, com_pos, com_rot, links, offsets=False):
        """Link frames (float64) from COM poses, with the offsets of `links` unless given."""
        off = inertial_offsets(self._inertial, links) if offsets is False else offsets
        return frames_from_com(com_pos, com_rot, off)

    def _bind_calls(self) -> None:
        """Pre-bind the per-step engine calls to this client (no keyword building per call)."""
        cid = self._cid
        pb = pybullet
        self._step_call = partial(pb.stepSimulation, physicsClientId=cid)
        self._force_call = partial(pb.applyExternalForce, physicsClientId=cid)
        self._torque_call = partial(pb.applyExternalTorque, physicsClientId=cid)
        self._base_pose_call = partial(pb.getBasePositionAndOrientation, physicsClientId=cid)
        self._base_vel_call = partial(pb.getBaseVelocity, physicsClientId=cid)
        if self._hand >= 0:
            h = self._hand
            jidx = self._joint_index
            self._joint_states_call = partial(pb.getJointStates, h, jidx, physicsClientId=cid)
            self._torque_ctrl_call = partial(
                pb.setJointMotorControlArray, h, jidx, pb.TORQUE_CONTROL, physicsClientId=cid
            )
            self._frames_call = partial(
                pb.getLinkStates,
                h,
                self._frame_index,
                computeForwardKinematics=1,
                physicsClientId=cid,
            )

    # -- friction --------------------------------------------------------------------------

    def _entities(self) -> list[str]:
        return ([_HAND] if self._hand >= 0 else []) + [b.name for b in self._scene.bodies]

    def _solve_friction(self) -> dict[str, float]:
        """Per-body lateral μ whose products are the pair μ (Bullet multiplies the two values):
        `adapters.friction_rules.per_body_mu_for_product_rule`, anchored at the hand if any."""
        return per_body_mu_for_product_rule(
            self._entities(),
            self._pair_mu,
            self._body_fixed,
            _HAND if self._hand >= 0 else None,
            _BULLET_MAX_FRICTION,
            engine="PyBullet",
        )

    def _apply_friction(self) -> None:
        values = self._solve_friction()
        pb, cid = pybullet, self._cid
        for name, mu in values.items():
            if self._entity_mu.get(name) == mu:
                continue
            if name == _HAND:
                targets = [(self._hand, link) for link in self._link_index.values()]
            else:
                targets = [(self._body_uid[name], -1)]
            for uid, link in targets:
                pb.changeDynamics(uid, link, lateralFriction=mu, physicsClientId=cid)
            self._entity_mu[name] = mu

    def set_pair_friction(self, body_a: str, body_b: str, mu: float) -> None:
        """Set the Coulomb μ of a pair (`"hand"` for every hand link) from now on."""
        ents = self._entities()
        for n in (body_a, body_b):
            if n not in ents:
                raise ValueError(f"unknown friction partner {n!r}; valid: {', '.join(ents)}")
        key = frozenset((body_a, body_b))
        old = self._pair_mu.get(key)
        self._pair_mu[key] = float(mu)
        try:
            self._apply_friction()
        except ValueError:
            if old is None:
                del self._pair_mu[key]
            else:
                self._pair_mu[key] = old
            raise

    def pair_friction(self, body_a: str, body_b: str) -> float:
        """The μ Bullet uses for a pair now: the product of the two per-body values."""
        return self._entity_mu[body_a] * self._entity_mu[body_b]

    # -- stepping --------------------------------------------------------------------------

    def step(self) -> None:
        """Advance one time step with the torques and forces set since the last step."""
        force = self._force_call
        pose = self._base_pose_call
        frame = pybullet.WORLD_FRAME
        for uid, weight in self._weights:
            force(uid, -1, weight, pose(uid)[0], frame)
        self._step_call()
        self._steps += 1

    @property
    def time_s(self) -> float:
        """Simulated time since `build` or `reset` (steps × dt, no accumulated rounding)."""
        return self._steps * self._dt

    # -- description -----------------------------------------------------------------------

    def engine_version(self) -> str:
        """The installed pybullet distribution's version (the module carries none)."""
        from importlib.metadata import version

        return f"pybullet {version('pybullet')} (API {pybullet.getAPIVersion()})"

    def solver_settings(self) -> dict[str, Any]:
        """The solver settings in use (defaults merged with overrides) and the time step."""
        dt = self._scene.timestep_s if self._scene is not None else None
        return {**self._solver, "timestep_s": dt, "num_sub_steps": 0}

    def capabilities(self) -> Capabilities:
        """What PyBullet does natively."""
        return Capabilities(
            friction_combination="product (per-body μ solved so each pair's product is its μ)",
            friction_cone="cone" if self._solver["enable_cone_friction"] else "pyramid",
            float64_kinematics=True,
            native_tendons=False,
        )

    def link_names(self) -> tuple[str, ...]:
        """Every hand link PyBullet kept (fixed orifice links included), in URDF order."""
        return self._link_names if self._hand >= 0 else ()

    # -- hand ------------------------------------------------------------------------------

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions (rad) and velocities (rad/s) in `scene.hand.joint_names` order."""
        if self._hand < 0:
            return np.zeros(0), np.zeros(0)
        states = self._joint_states_call()
        return (
            np.array([s[0] for s in states]),
            np.array([s[1] for s in states]),
        )

    def set_joint_state(self, q: np.ndarray, qd: np.ndarray) -> None:
        """Set joint positions and velocities (same order), updating kinematics."""
        if len(q) != len(self._joint_index) or len(qd) != len(self._joint_index):
            raise ValueError(f"expected {len(self._joint_index)} joint values")
        pybullet.resetJointStatesMultiDof(
            self._hand,
            self._joint_index,
            [[float(v)] for v in q],
            [[float(v)] for v in qd],
            physicsClientId=self._cid,
        )

    def set_joint_torques(self, tau: np.ndarray) -> None:
        """Joint torques (N m) for the next step (Bullet clears them after each step)."""
        if self._hand >= 0:
            self._torque_ctrl_call(forces=as_list(tau))

    def frame_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (F, 3) and rotations (F, 3, 3) of `scene.hand.frame_names`."""
        if self._hand < 0:
            return np.zeros((0, 3)), np.zeros((0, 3, 3))
        states = self._frames_call()
        pos = np.array([s[0] for s in states])
        rot = rotations_xyzw([s[1] for s in states])
        return self._com_to_frame(pos, rot, self._frame_index, self._frame_offsets)

    def link_poses(self, names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """World positions (N, 3) and rotations (N, 3, 3) of hand link frames (not COMs)."""
        try:
            idx = [self._link_index[n] for n in names]
        except KeyError as exc:
            raise unknown_name("hand link", exc.args[0], self.link_names()) from None
        pos = np.empty((len(idx), 3))
        rot = np.empty((len(idx), 3, 3))
        moving = [k for k, i in enumerate(idx) if i >= 0]
        if moving:
            links = [idx[k] for k in moving]
            states = pybullet.getLinkStates(
                self._hand, links, computeForwardKinematics=1, physicsClientId=self._cid
            )
            pos[moving], rot[moving] = self._com_to_frame(
                np.array([s[0] for s in states]),
                rotations_xyzw([s[1] for s in states]),
                links,
            )
        for k, i in enumerate(idx):
            if i < 0:
                pos[k], rot[k] = self._base_pose
        return pos, rot

    # -- bodies ----------------------------------------------------------------------------

    def body_state(self, name: str) -> BodyState:
        """Pose and COM twist of a scene body (angular velocity in the world frame)."""
        uid = lookup(self._body_uid, name)
        pos, orn = self._base_pose_call(uid)
        lin, ang = self._base_vel_call(uid)
        return BodyState(
            position_m=np.array(pos),
            quat_wxyz=np.array((orn[3], orn[0], orn[1], orn[2])),
            linear_velocity_ms=np.array(lin),
            angular_velocity_rads=np.array(ang),
        )

    def read_state(self, body: str, frames: bool = True) -> StepState:
        """Joint state, `body`'s state and the orifice positions and z axes, in one call.

        The z axes are columns of Bullet's own quaternion-to-matrix conversion, as in
        `frame_poses`, without building the rotations (frames at their links' COMs; a hand
        with inertial offsets takes `frame_poses`).
        """
        if self._hand < 0 or (frames and self._frame_offsets is not None):
            return read_state_from_parts(self, body, frames)
        states = self._joint_states_call()
        q = np.array([s[0] for s in states])
        qd = np.array([s[1] for s in states])
        state = self.body_state(body)
        if not frames:
            return StepState(q, qd, state, None, None)
        links = self._frames_call()
        matrix = pybullet.getMatrixFromQuaternion
        normals = [(r[2], r[5], r[8]) for r in [matrix(s[1]) for s in links]]
        return StepState(q, qd, state, np.array([s[0] for s in links]), normals)

    def set_body_state(self, name: str, state: BodyState) -> None:
        """Teleport a body (pose and twist); a fixed body keeps zero velocity."""
        uid = lookup(self._body_uid, name)
        cid = self._cid
        pybullet.resetBasePositionAndOrientation(
            uid,
            np.asarray(state.position_m, dtype=float).tolist(),
            xyzw(state.quat_wxyz),
            physicsClientId=cid,
        )
        if not self._body_fixed[name]:
            pybullet.resetBaseVelocity(
                uid,
                np.asarray(state.linear_velocity_ms, dtype=float).tolist(),
                np.asarray(state.angular_velocity_rads, dtype=float).tolist(),
                physicsClientId=cid,
            )

    def apply_force(
        self,
        target: str,
        force_n: np.ndarray,
        point_m: np.ndarray,
        torque_nm: np.ndarray | None = None,
    ) -> None:
        """Add a world force at a world point (and a free torque) for the next step only.

        `target` is a body name or a hand link name. Bullet turns the point into a torque about
        the link's COM, (p − com) × F, and clears both after the step.
        """
        uid = self._body_uid.get(target)
        if uid is not None:
            link = -1
        else:
            link = self._link_index.get(target)
            if link is None:
                known = [*self._body_uid, *self.link_names()]
                raise unknown_name("body or hand link", target, known)
            uid = self._hand
        frame = pybullet.WORLD_FRAME
        self._force_call(uid, link, as_list(force_n), as_list(point_m), frame)
        if torque_nm is not None:
            self._torque_call(uid, link, as_list(torque_nm), frame)

    def contacts(self) -> list[Contact]:
        """Hand-body and body-body contacts of the last step with a positive normal force."""
        hand = self._hand
        link_name = self._link_by_index
        out = []
        for c in pybullet.getContactPoints(physicsClientId=self._cid):
            force = c[9]
            if force <= 0.0:
                continue
            a, b = c[1], c[2]
            name_a = link_name[c[3]] if a == hand else self._uid_name[a]
            name_b = link_name[c[4]] if b == hand else self._uid_name[b]
            # Bullet's normal points from B to A; the harness's from A to B.
            normal = -np.array(c[7])
            out.append(
                Contact(
                    body_a=name_a,
                    body_b=name_b,
                    position_m=0.5 * (np.array(c[5]) + np.array(c[6])),
                    normal=normal,
                    normal_force_n=float(force),
                )
            )
        return out

    def diverged(self) -> bool:
        """True when a joint or body state is NaN/inf, or a speed exceeds 100 m/s / 1e4 rad/s."""
        values = []
        if self._hand >= 0:
            q, qd = self.joint_state()
            if not (np.all(np.isfinite(q)) and np.all(np.abs(qd) <= _MAX_SPIN_RADS)):
                return True
        for uid in self._body_uid.values():
            pos, orn = self._base_pose_call(uid)
            lin, ang = self._base_vel_call(uid)
            values.append((pos, orn, lin, ang))
        for pos, orn, lin, ang in values:
            if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(orn))):
                return True
            if not np.linalg.norm(lin) <= _MAX_SPEED_MS:
                return True
            if not np.linalg.norm(ang) <= _MAX_SPIN_RADS:
                return True
        return False
