"""Klamp't (klampt 0.10.1, the engine under SimGrasp) behind the `EngineAdapter` Protocol.

The paper's simulations ran in SimGrasp on Klamp't's ODE-based simulator (Sec. I, ref. [23]).
Quirks corrected, one line each, at the conversion that handles them (ENGINE_NOTES, Klamp't):
    * fixed base, virtual orifice links, no `<dynamics>`: the URDF copy of `klampt_model`
      (a `world` root link welded to the palm; orifice inertials folded into the pads);
    * boxes, cylinders and prisms become closed triangle meshes (`klampt_model.body_mesh`):
      Klamp't has no cylinder primitive and its box primitive gets no or rocking contacts;
    * a fixed body is a terrain (terrains never move), made rigid (kStiffness, kDamping inf;
      Klamp't's default terrain contact is an 8e5 N/m spring) and unpadded (Klamp't's 0);
    * names: drivers are named after their child link, configs are per link (17), torques per
      driver (12): each URDF joint is mapped by name to its child link's index and driver;
    * the default drivers are PID loops (kP 100, kD 10) holding the start pose, unstable on
      these light links: replaced by pure torque control (`setTorque`, zero at build);
    * a torque command persists until replaced: zeros are sent before a step that got none
      (the Protocol's torques last one step); Klamp't clamps them to the URDF effort;
    * gravity is global (the hand's links included) and the hand and buoyant bodies are
      weightless: world gravity 0, and each non-buoyant free body gets m·g at its COM by
      `applyWrench` every step (exact; a buoyant tube costs nothing);
    * `applyForceAtPoint`/`applyWrench` are hooks for one `simulate()` call (on each substep):
      forces are set again every step; a force on a virtual link goes to its parent;
    * friction combines as 0.707 × the harmonic mean of the two bodies' μ: the bodies' μ are
      solved (`friction_rules.per_body_mu_for_harmonic_rule`) so that every pair gets the
      harness's μ; ODE's pyramid (`dContactApprox1`) then breaks away at μ along its axes, √2 μ
      between them;
    * restitution 0 on every body (Klamp't: links and terrains 0.1);
    * the instability correction (velocities scaled down when m·v² jumps) is off: thresholds
      1e300 ("inf" is silently not parsed);
    * a process-global C++ RNG is drawn in contact processing: `klampt.set_random_seed` before
      the first step of each episode (after build, reset or a state change) makes a trial
      bit-identical whatever ran before it in the process;
    * console: Klamp't logs to stdout (it would corrupt `--json`): log level FATAL (its
      warnings and errors are read from `getStatus()` instead, `diverged()`), and the printf
      lines of loading and preshrink go to /dev/null at the file-descriptor level (`_quiet`);
    * no API writes a state into a running Simulator: `set_joint_state`, `set_body_state` and
      `reset` write the WorldModel and rebuild the Simulator (~0.3 ms, contact history
      restarts); a new Simulator starts objects at rest and `SimBody.setVelocity` sets
      ω = (w_y, w_y, w_z), so a twist with ω_x != ω_y goes through the serialised state;
    * `getContacts` normals point into a for link-object pairs, along the force on a for
      terrain pairs: each is oriented along the force on b (a to b); normal force |f·n|;
    * a virtual link has no ODE body: an orifice pose is its pad's ODE pose times the fixed
      joint (the simulated body, not the FK of the joint angles: they differ by <= 53 µm).

Defaults (`DEFAULT_SOLVER`), one line each:
    * `collision_padding_m` 0.0025: Klamp't's default on links and rigid objects. Contacts act
      where the padded shapes meet: without preshrink, bodies rest padding(a) + padding(b)
      apart (a fingertip 5 mm from the object, where eq. (5) gives 0.007 N, not F_max), and
      bodies the scene places touching (the tube on the palm, the pad on its plate) start
      5 mm deep in the layer and are thrown apart at ~0.95 × depth / dt (the centred tube at
      4.7 m/s: `missed`). The harness's suction gap stays the analytic distance between the
      true surfaces (`harness.model.water`), the same in every engine;
    * `preshrink` True: the padded surfaces are the true ones (`klampt_model`: link boxes by
      Klamp't's `setCollisionPreshrink`, object meshes inset by the padding), so the scenes
      mean what they say and the orifice can seal; False is Klamp't's shipping default, kept
      as the boundary-layer setting (docs/engine_findings.md);
    * `adaptive_time_stepping` False: Klamp't's default re-simulates the *previous* step at the
      start of a call when a contact margin halved, replacing a state the harness already
      computed its forces from; off, the reported states are the trajectory (same cost);
    * `max_contacts` 20, `error_reduction_parameter` 0.95: Klamp't's defaults (contacts per
      step after k-means clustering, per object pair and summed over the robot; ERP);
    * `random_seed` 0: the seed set before each episode;
    * `contact_stiffness_n_per_m`, `contact_damping_ns_per_m` inf: rigid contacts (ODE's
      ERP/CFM from Klamp't's kStiffness/kDamping); finite values make every link and free
      body's surface a spring-damper (terrains stay rigid, so a contact with a fixed body has
      exactly these values; docs/contact_compliance.md);
    * the time step is the scene's, one ODE step per `simulate(dt)` (`setSimStep(dt)`).
"""

from __future__ import annotations

import ctypes
import math
import os
import sys
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from typing import Any, ClassVar

import klampt
import numpy as np

from suctionbench.adapters.base import AdapterBase
from suctionbench.adapters.friction_rules import per_body_mu_for_harmonic_rule
from suctionbench.adapters.klampt_model import (
    MIN_CORE_M,
    PAIR_FRICTION_FACTOR,
    body_mesh,
    colmajor,
    klampt_urdf,
    quat_from_colmajor,
    set_twist,
)
from suctionbench.harness.model.geometry import quat_to_matrix
from suctionbench.harness.model.scene import BodySpec, BodyState, Capabilities, Contact, Scene

_HAND = "hand"
_MAX_SPEED_MS = 100.0
_MAX_SPIN_RADS = 1e4
_OFF = "1e300"
_LOG_LEVEL = "FATAL"
_LIBC = ctypes.CDLL(None)


@contextmanager
def _quiet():
    """Send fds 1 and 2 to /dev/null (Klamp't prints with printf), flushing C stdio on exit."""
    sys.stdout.flush()
    sys.stderr.flush()
    _LIBC.fflush(None)
    saved = os.dup(1), os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        _LIBC.fflush(None)
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


class KlamptAdapter(AdapterBase):
    """Klamp't's `Simulator` over one `WorldModel`: the URDF hand, objects and terrains."""

    name: ClassVar[str] = "klampt"
    DEFAULT_SOLVER: ClassVar[dict[str, Any]] = {
        "collision_padding_m": 0.0025,
        "preshrink": True,
        "adaptive_time_stepping": False,
        "max_contacts": 20,
        "error_reduction_parameter": 0.95,
        "random_seed": 0,
        "contact_stiffness_n_per_m": math.inf,
        "contact_damping_ns_per_m": math.inf,
    }
    """Solver settings; `solver=` overrides any of these keys (module docstring: why each)."""

    def __init__(self, solver: dict[str, Any] | None = None):
        super().__init__(solver)
        if not float(self._solver["collision_padding_m"]) >= 0.0:
            raise ValueError("collision_padding_m must be >= 0")
        self._sim = None
        self._dt, self._steps = 0.0, 0  # time_s reads 0 before build

    # ------------------------------------------------------------------ build

    def build(self, scene: Scene) -> None:
        """Create the world: the hand from its URDF, the bodies, friction, time step, gravity."""
        names = [b.name for b in scene.bodies]
        if len(set(names)) != len(names) or _HAND in names:
            raise ValueError(f"body names must be unique and not {_HAND!r}: {names}")
        klampt.set_log_level(_LOG_LEVEL)  # Klamp't logs to stdout
        self._scene = scene
        self._inset_m = (
            float(self._solver["collision_padding_m"]) if self._solver["preshrink"] else 0.0
        )
        self._dt = float(scene.timestep_s)
        self._steps = 0
        self._world = klampt.WorldModel()
        self._robot = None
        self._link_names: tuple[str, ...] = ()
        self._physical: tuple[str, ...] = ()
        self._carrier: dict[str, tuple[str, np.ndarray, np.ndarray]] = {}
        if scene.hand is not None:
            self._load_hand(scene)
            if set(names) & set(self._link_names):
                raise ValueError(f"body names clash with hand links: {names}")
        self._objects: dict[str, Any] = {}
        self._terrains: dict[str, Any] = {}
        for body in scene.bodies:
            self._add_body(body)
        self._pair_mu = {frozenset((p.body_a, p.body_b)): float(p.mu) for p in scene.friction}
        self._entity_mu = self._solve_friction()
        self._initial = self._world_state()
        self._make_sim()

    def _load_hand(self, scene: Scene) -> None:
        hand = scene.hand
        path = klampt_urdf(hand)
        with _quiet():
            robot = self._world.loadRobot(str(path))
        if robot.index < 0:
            raise ValueError(f"Klamp't could not load the hand URDF {path}")
        self._robot = robot
        missing = [n for n in hand.link_names if robot.link(n).getIndex() < 0]
        if missing:
            raise ValueError(f"Klamp't dropped hand links {missing}")
        self._link_names = tuple(hand.link_names)
        children = {
            el.get("name"): el.find("child").get("link")
            for el in ET.parse(hand.urdf_path).getroot().findall("joint")
        }
        drivers = {robot.driver(k).getName(): k for k in range(robot.numDrivers())}
        try:
            self._q_index = np.array([robot.link(children[j]).getIndex() for j in hand.joint_names])
            driver_index = [drivers[children[j]] for j in hand.joint_names]
        except KeyError as exc:
            raise ValueError(f"no Klamp't link or driver for hand joint {exc.args[0]!r}") from None
        if sorted(driver_index) != list(range(robot.numDrivers())):
            raise ValueError(f"{robot.numDrivers()} Klamp't drivers, {len(driver_index)} joints")
        self._driver_index = np.array(driver_index, dtype=np.intp)
        self._tau = np.zeros(robot.numDrivers())
        # Each link's physical carrier (itself, or a virtual frame's parent) and the offset.
        frames = set(hand.frame_names)
        for name in hand.link_names:
            link = robot.link(name)
            if name in frames:
                r9, t = link.getParentTransform()
                rot = np.array(r9).reshape(3, 3).T
                self._carrier[name] = (link.getParentLink().getName(), np.array(t), rot)
            else:
                self._carrier[name] = (name, np.zeros(3), np.eye(3))
        self._physical = tuple(n for n in hand.link_names if n not in frames)

    def _add_body(self, body: BodySpec) -> None:
        rot = quat_to_matrix(np.asarray(body.quat_wxyz, dtype=float))
        if body.fixed:
            entity = self._world.makeTerrain(body.name)
            self._terrains[body.name] = (entity, np.asarray(body.position_m, dtype=float), rot)
        else:
            entity = self._world.makeRigidObject(body.name)
            mass = entity.getMass()
            mass.setMass(body.mass_kg)
            mass.setCom([0.0, 0.0, 0.0])  # the body frame is the COM frame
            ixx, iyy, izz = body.inertia_diag_kgm2
            mass.setInertia([ixx, 0.0, 0.0, 0.0, iyy, 0.0, 0.0, 0.0, izz])
            entity.setMass(mass)
            self._objects[body.name] = entity
        geometry = entity.geometry()
        if len(body.primitives) == 1 and body.primitives[0].kind == "sphere":
            sphere = body.primitives[0]
            radius = sphere.radius_m - (0.0 if body.fixed else self._inset_m)
            prim = klampt.GeometricPrimitive()
            prim.setSphere(list(sphere.position_m), max(radius, MIN_CORE_M))
            geometry.setGeometricPrimitive(prim)
        else:
            verts, tris = body_mesh(body, self._inset_m if not body.fixed else 0.0)
            mesh = klampt.TriangleMesh()
            mesh.setVertices(verts)
            mesh.setIndices(tris)
            geometry.setTriangleMesh(mesh)
        if body.fixed:
            geometry.transform(colmajor(rot), list(body.position_m))
        else:
            entity.setTransform(colmajor(rot), list(body.position_m))
            entity.setVelocity([0.0, 0.0, 0.0], [0.0, 0.0, 0.0])

    def _make_sim(self) -> None:
        """A Simulator over the WorldModel's current state, with every setting applied."""
        self._sim = None  # one Simulator per world at a time
        with _quiet():
            sim = klampt.Simulator(self._world)
        s = self._solver
        sim.setSimStep(self._dt)
        sim.setGravity([0.0, 0.0, 0.0])  # weight is applied per body (module docstring)
        sim.setSetting("adaptiveTimeStepping", "1" if s["adaptive_time_stepping"] else "0")
        sim.setSetting("maxContacts", str(int(s["max_contacts"])))
        sim.setSetting("errorReductionParameter", repr(float(s["error_reduction_parameter"])))
        sim.setSetting("instabilityConstantEnergyThreshold", _OFF)
        sim.setSetting("instabilityMaxEnergyThreshold", _OFF)
        self._sim = sim
        padding = float(s["collision_padding_m"])
        self._bodies: dict[str, Any] = {}
        self._surfaces: dict[str, list] = {}
        if self._robot is not None:
            self._controller = sim.controller(0)
            self._tau[:] = 0.0
            self._controller.setTorque(self._tau.tolist())  # replaces the PID drivers
            self._tau_pending = False
            for name in self._physical:
                self._bodies[name] = sim.body(self._robot.link(name))
        for name, obj in self._objects.items():
            self._bodies[name] = sim.body(obj)
        for name, (terrain, _, _) in self._terrains.items():
            self._bodies[name] = sim.body(terrain)
        with _quiet():
            for name, body in self._bodies.items():
                if name in self._terrains:
                    continue  # terrains keep Klamp't's padding 0
                body.setCollisionPadding(padding)
                if s["preshrink"] and name in self._link_names:
                    body.setCollisionPreshrink(False)  # link boxes: exact (objects: inset mesh)
        for name, body in self._bodies.items():
            entity = _HAND if name in self._link_names else name
            params = body.getSurface()
            params.kRestitution = 0.0
            if name in self._terrains:
                params.kStiffness = params.kDamping = math.inf
            else:
                params.kStiffness = float(s["contact_stiffness_n_per_m"])
                params.kDamping = float(s["contact_damping_ns_per_m"])
            self._surfaces.setdefault(entity, []).append((body, params))
        self._apply_friction()
        self._force_bodies = {n: self._bodies[self._carrier[n][0]] for n in self._link_names}
        self._force_bodies.update({n: self._bodies[n] for n in self._objects})
        self._weights = [
            (self._bodies[b.name], [b.mass_kg * float(g) for g in self._scene.gravity_ms2])
            for b in self._scene.bodies
            if not b.fixed and not b.neutrally_buoyant
        ]
        self._frame_carriers = None
        if self._robot is not None:
            self._frame_carriers = self._carriers(self._scene.hand.frame_names)
        sim.enableContactFeedbackAll()
        self._contact_pairs = self._pairs()
        self._fresh = True

    def _pairs(self) -> list[tuple[str, int, str, int]]:
        """Every pair that can touch, by name and world ID (IDs are final once all is added)."""
        robot = self._robot
        ids = {n: robot.link(n).getID() for n in self._physical} if robot is not None else {}
        ids.update({n: o.getID() for n, o in self._objects.items()})
        ids.update({n: t.getID() for n, (t, _, _) in self._terrains.items()})
        pairs = []
        objects, terrains = list(self._objects), list(self._terrains)
        for i, a in enumerate(objects):
            for b in objects[i + 1 :]:
                self._sim.enableContactFeedback(ids[a], ids[b])
                pairs.append((a, ids[a], b, ids[b]))
        for link in self._physical:
            for b in objects:
                pairs.append((link, ids[link], b, ids[b]))
            if self._robot.link(link).getParentIndex() >= 0:  # the root is in the terrain category
                for b in terrains:
                    pairs.append((link, ids[link], b, ids[b]))
        for a in objects:
            for b in terrains:
                pairs.append((a, ids[a], b, ids[b]))
        return pairs

    # ------------------------------------------------------------- friction

    def _entities(self) -> list[str]:
        return ([_HAND] if self._robot is not None else []) + [b.name for b in self._scene.bodies]

    def _solve_friction(self) -> dict[str, float]:
        fixed = {b.name for b in self._scene.bodies if b.fixed}
        return per_body_mu_for_harmonic_rule(
            self._entities(), fixed, self._pair_mu, PAIR_FRICTION_FACTOR, engine="Klamp't"
        )

    def _apply_friction(self) -> None:
        for entity, bodies in self._surfaces.items():
            for body, params in bodies:
                params.kFriction = self._entity_mu[entity]
                body.setSurface(params)

    def set_pair_friction(self, body_a: str, body_b: str, mu: float) -> None:
        """Set the Coulomb μ of a pair (`"hand"` for every hand link) from now on."""
        ents = self._entities()
        for n in (body_a, body_b):
            if n not in ents:
                raise ValueError(f"unknown friction partner {n!r}; valid: {', '.join(ents)}")
        key = frozenset((body_a, body_b))
        old = dict(self._pair_mu)
        self._pair_mu[key] = float(mu)
        try:
            self._entity_mu = self._solve_friction()
        except ValueError:
            self._pair_mu = old
            raise
        self._apply_friction()

    def pair_friction(self, body_a: str, body_b: str) -> float:
        """The pair μ Klamp't computes from the two per-body values now."""
        ua, ub = 1.0 / self._entity_mu[body_a], 1.0 / self._entity_mu[body_b]
        return PAIR_FRICTION_FACTOR * 2.0 / (ua + ub)

    # ------------------------------------------------------------- lifecycle

    def _world_state(self) -> dict[str, Any]:
        """The state the Simulator holds now (or the WorldModel's before the first one)."""
        state: dict[str, Any] = {}
        sim = self._sim
        if self._robot is not None:
            if sim is None:
                state[_HAND] = (self._robot.getConfig(), self._robot.getVelocity())
            else:
                state[_HAND] = (sim.getActualConfig(0), sim.getActualVelocity(0))
        for name, obj in self._objects.items():
            if sim is None:
                state[name] = (*obj.getTransform(), *obj.getVelocity())
            else:
                body = self._bodies[name]
                state[name] = (*body.getObjectTransform(), *body.getObjectVelocity())
        return state

    def _restore(self, state: dict[str, Any]) -> None:
        """Write a state into the WorldModel and rebuild the Simulator from it.

        A new Simulator reads the robot's velocity from the RobotModel but starts every object
        at rest: their twists are set on the ODE bodies afterwards.
        """
        if self._robot is not None:
            q, qd = state[_HAND]
            self._robot.setConfig(list(q))
            self._robot.setVelocity(list(qd))
        objects = [(n, s) for n, s in state.items() if n != _HAND]
        for name, (r9, t, w, v) in objects:
            obj = self._objects[name]
            obj.setTransform(list(r9), list(t))
            obj.setVelocity(list(w), list(v))
        self._make_sim()
        for name, (_, _, w, v) in objects:
            if any(w) or any(v):
                set_twist(self._sim, self._bodies[name], w, v)

    def reset(self) -> None:
        """Return to the state right after `build` (time 0, the scene's friction)."""
        if self._scene is None:
            raise RuntimeError("reset() before build()")
        self._pair_mu = {frozenset((p.body_a, p.body_b)): float(p.mu) for p in self._scene.friction}
        self._entity_mu = self._solve_friction()
        self._restore(self._initial)
        self._steps = 0

    def step(self) -> None:
        """Advance one time step with the torques and forces set since the last step."""
        if self._fresh:
            klampt.set_random_seed(int(self._solver["random_seed"]))
            self._fresh = False
        if self._robot is not None:
            if self._tau_pending:
                self._tau_pending = False
            elif self._tau.any():
                self._tau[:] = 0.0
                self._controller.setTorque(self._tau.tolist())
        for body, weight in self._weights:
            body.applyWrench(weight, [0.0, 0.0, 0.0])
        # A state that has run away makes ODE's quaternion normalisation abort the process
        # inside the next `simulate` (no exception to catch); the trials sample `diverged()`
        # every 10 ms, so check it before each step and raise what the stepping loop records
        # as `diverged`.
        if self._steps and self.diverged():
            raise FloatingPointError("Klamp't state non-finite or running away before the step")
        self._sim.simulate(self._dt)
        self._steps += 1

    @property
    def time_s(self) -> float:
        """Simulated time since `build` or `reset` (steps × dt, no accumulated rounding)."""
        return self._steps * self._dt

    def engine_version(self) -> str:
        """The installed klampt distribution's version."""
        from importlib.metadata import version

        return f"klampt {version('klampt')}"

    def capabilities(self) -> Capabilities:
        """What Klamp't does natively."""
        return Capabilities(
            friction_combination=(
                "0.707 x harmonic mean (per-body μ solved so each pair gets its μ)"
            ),
            friction_cone="pyramid (ODE dContactApprox1)",
            float64_kinematics=True,
        )

    # ------------------------------------------------------------------ hand

    def link_names(self) -> tuple[str, ...]:
        """Every hand link Klamp't kept (virtual orifice links included), in URDF order."""
        return self._link_names

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions (rad) and velocities (rad/s) in `scene.hand.joint_names` order."""
        if self._robot is None:
            return np.zeros(0), np.zeros(0)
        idx = self._q_index
        return (
            np.array(self._sim.getActualConfig(0))[idx],
            np.array(self._sim.getActualVelocity(0))[idx],
        )

    def set_joint_state(self, q: np.ndarray, qd: np.ndarray) -> None:
        """Set joint positions and velocities (same order); rebuilds the Simulator."""
        n = len(self._q_index)
        if len(q) != n or len(qd) != n:
            raise ValueError(f"expected {n} joint values")
        state = self._world_state()
        config, velocity = (np.array(v, dtype=float) for v in state[_HAND])
        config[self._q_index] = q
        velocity[self._q_index] = qd
        state[_HAND] = (config.tolist(), velocity.tolist())
        self._restore(state)

    def set_joint_torques(self, tau: np.ndarray) -> None:
        """Joint torques (N m) for the next step (harness order)."""
        if self._robot is not None:
            self._tau[self._driver_index] = tau
            self._controller.setTorque(self._tau.tolist())
            self._tau_pending = True

    def _carriers(self, names):
        """Bodies carrying `names` and their fixed offsets, stacked for `_poses`."""
        try:
            rows = [self._carrier[n] for n in names]
        except KeyError as exc:
            raise KeyError(f"no hand link {exc.args[0]!r}; links: {self._link_names}") from None
        bodies = [self._bodies[r[0]] for r in rows]
        offsets = np.array([r[1] for r in rows]).reshape(-1, 3)
        rotations = np.array([r[2] for r in rows]).reshape(-1, 3, 3)
        identity = not offsets.any() and np.array_equal(
            rotations, np.broadcast_to(np.eye(3), rotations.shape)
        )
        return bodies, None if identity else (offsets, rotations)

    @staticmethod
    def _poses(carriers) -> tuple[np.ndarray, np.ndarray]:
        bodies, offsets = carriers
        transforms = [b.getObjectTransform() for b in bodies]
        rot = np.array([r for r, _ in transforms]).reshape(-1, 3, 3).transpose(0, 2, 1)
        pos = np.array([t for _, t in transforms]).reshape(-1, 3)
        if offsets is None:
            return pos, rot
        p_off, r_off = offsets
        return pos + np.einsum("nij,nj->ni", rot, p_off), rot @ r_off

    def frame_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (F, 3) and rotations (F, 3, 3) of `scene.hand.frame_names`."""
        if self._frame_carriers is None:
            return np.zeros((0, 3)), np.zeros((0, 3, 3))
        return self._poses(self._frame_carriers)

    def link_poses(self, names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """World positions (N, 3) and rotations (N, 3, 3) of hand link frames (not COMs)."""
        return self._poses(self._carriers(names))

    # ---------------------------------------------------------------- bodies

    def body_state(self, name: str) -> BodyState:
        """Pose and COM twist of a scene body (the body frame is its COM frame)."""
        body = self._bodies.get(name)
        if name in self._terrains:
            _, position, rot = self._terrains[name]
            return BodyState(
                position.copy(),
                np.asarray(quat_from_colmajor(colmajor(rot))),
                np.zeros(3),
                np.zeros(3),
            )
        if body is None or name not in self._objects:
            raise KeyError(f"no body {name!r}; bodies: {[b.name for b in self._scene.bodies]}")
        r9, t = body.getObjectTransform()
        w, v = body.getObjectVelocity()
        return BodyState(np.array(t), quat_from_colmajor(r9), np.array(v), np.array(w))

    def set_body_state(self, name: str, state: BodyState) -> None:
        """Teleport a free body (pose and twist); rebuilds the Simulator."""
        if name in self._terrains:
            raise ValueError(f"body {name!r} is fixed; only free bodies can be set")
        if name not in self._objects:
            raise KeyError(f"no body {name!r}; bodies: {[b.name for b in self._scene.bodies]}")
        current = self._world_state()
        rot = quat_to_matrix(np.asarray(state.quat_wxyz, dtype=float))
        current[name] = (
            colmajor(rot),
            np.asarray(state.position_m, dtype=float).tolist(),
            np.asarray(state.angular_velocity_rads, dtype=float).tolist(),
            np.asarray(state.linear_velocity_ms, dtype=float).tolist(),
        )
        self._restore(current)

    def apply_force(
        self,
        target: str,
        force_n: np.ndarray,
        point_m: np.ndarray,
        torque_nm: np.ndarray | None = None,
    ) -> None:
        """Add a world force at a world point (and a free torque) for the next step only."""
        body = self._force_bodies.get(target)
        if body is None:
            if target in self._terrains:
                return  # a fixed body does not move
            raise KeyError(
                f"no body or hand link {target!r}; bodies: {list(self._objects)}, "
                f"links: {self._link_names}"
            )
        body.applyForceAtPoint(
            np.asarray(force_n, dtype=float).tolist(), np.asarray(point_m, dtype=float).tolist()
        )
        if torque_nm is not None:
            body.applyWrench([0.0, 0.0, 0.0], np.asarray(torque_nm, dtype=float).tolist())

    # -------------------------------------------------------------- contacts

    def contacts(self) -> list[Contact]:
        """Contacts of the last step with a positive normal force, named by body or hand link."""
        sim = self._sim
        out = []
        for a, ida, b, idb in self._contact_pairs:
            forces = sim.getContactForces(ida, idb)
            if len(forces) == 0:
                continue
            points = sim.getContacts(ida, idb)
            for f, c in zip(forces, points, strict=True):
                normal = c[3:6]
                fn = float(f @ normal)
                if fn == 0.0:
                    continue
                # The force is on b: orient the normal from a to b along it.
                out.append(Contact(a, b, np.array(c[:3]), normal if fn > 0 else -normal, abs(fn)))
        return out

    def diverged(self) -> bool:
        """Klamp't's error status, a NaN/inf state, or a speed above 100 m/s or 1e4 rad/s."""
        sim = self._sim
        if sim.getStatus() == klampt.Simulator.STATUS_ERROR:
            return True
        # Plain floats over Klamp't's lists: `step` calls this before every simulate. A NaN
        # fails every `<=`, so it counts as diverged.
        if self._robot is not None:
            if not all(map(math.isfinite, sim.getActualConfig(0))):
                return True
            if not all(abs(x) <= _MAX_SPIN_RADS for x in sim.getActualVelocity(0)):
                return True
        for name in self._objects:
            body = self._bodies[name]
            r9, t = body.getObjectTransform()
            w, v = body.getObjectVelocity()
            if not (all(map(math.isfinite, r9)) and all(map(math.isfinite, t))):
                return True
            if not (math.hypot(*v) <= _MAX_SPEED_MS and math.hypot(*w) <= _MAX_SPIN_RADS):
                return True
        return False
