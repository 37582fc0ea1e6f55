"""MuJoCo adapter: the hand from its URDF plus the scene bodies, in one `MjModel`.

Quirks corrected, one line each, where they are converted below:
    * fixed links: `compiler.fusestatic = False`, else the orifice links are fused (18 → 13 bodies);
    * inertia: `compiler.inertiafromgeom = FALSE`; links keep the URDF inertials, bodies get
      `mass_kg` and `inertia_diag_kgm2` as explicit inertials (COM at the body origin);
    * damping: joint damping, armature and frictionloss are zeroed (URDF `<dynamics>` included);
      the harness's hand law owns every damping term;
    * limits: every revolute joint is `limited` (URDF ranges), enforced by soft limit constraints;
    * no default motors: the URDF importer creates no actuators; torques go into `qfrc_applied`;
    * buoyancy: `gravcomp = 1` on every hand link and on every `neutrally_buoyant` body (exact);
    * friction combination: MuJoCo takes the max of two geoms' μ, so every collision is an explicit
      `<pair>` carrying the scene's pair μ (condim 3: no torsional or rolling friction), and every
      geom has contype = conaffinity = 0 (no default collisions: hand links never touch each other
      or the palm, whose parent filter is off because the palm is welded to the world);
    * restitution: none (MuJoCo contacts are inelastic with the default damping ratio 1);
    * persistence: `qfrc_applied` keeps its value across steps: it is cleared after every step;
    * stale kinematics: `mj_step` leaves positions one step behind, so `step()` runs `mj_step2`
      (forces, integration) then `mj_step1` (kinematics, collision) and every query is fresh;
    * contact forces: `efc_force` is rebuilt by `mj_step1`, so the contacts that acted during a
      step are copied between `mj_step2` and `mj_step1` (their positions are the pre-step ones);
    * free-joint twist: qvel's angular part is in the body frame; it is rotated to the world;
    * divergence: `mjDSBL_AUTORESET` is set, so a NaN state stays visible to `diverged()`
      instead of being silently reset to the initial state (MuJoCo still prints its warning).

Defaults (`DEFAULT_SOLVER`), one line each:
    * integrator `implicitfast`: MuJoCo's recommended integrator; with no damping it is
      semi-implicit Euler, the scheme the other engines use;
    * cone `elliptic`: the pyramidal cone breaks away at 0.84 μ (ENGINE_NOTES), elliptic at μ;
    * impratio 10 and noslip_iterations 10: soft contacts creep below breakaway; a box pushed
      at 0.9 μ creeps 1.6 mm/s (impratio 1), 160 µm/s (impratio 10), 0.4 µm/s (+ noslip 10,
      ~20 % more step time; noslip converges in under 5 iterations here);
    * solver `newton`, iterations 100, ls_iterations 50, tolerance 1e-10: converged forces;
    * contact_solref (0.02, 1.0), contact_solimp (0.9, 0.95, 0.001, 0.5, 2.0): MuJoCo's defaults;
    * limit_solref (0.002, 1.0), limit_solimp (0.99, 0.999, ...): under a steady 0.02 N m the
      light phalanges sit 6e-4 rad past their stops, 0.86 rad with MuJoCo's default (0.02 s,
      0.9-0.95); MuJoCo clamps the time constant to 2 dt (refsafe) for larger time steps;
    * time step: `scene.timestep_s`, not a solver setting.
"""

from __future__ import annotations

from typing import Any, ClassVar

import mujoco
import numpy as np

from suctionbench.adapters.base import AdapterBase, lookup, unknown_name
from suctionbench.harness.model.scene import BodyState, Capabilities, Contact, Scene, StepState

_MAX_LINEAR_SPEED_MS = 100.0
_MAX_ANGULAR_SPEED_RADS = 1e4

_INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
}
_CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}
_SOLVERS = {
    "newton": mujoco.mjtSolver.mjSOL_NEWTON,
    "cg": mujoco.mjtSolver.mjSOL_CG,
    "pgs": mujoco.mjtSolver.mjSOL_PGS,
}
_GEOM_TYPES = {
    "box": mujoco.mjtGeom.mjGEOM_BOX,
    "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
    "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
}
_BAD_STATE_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQACC,
)
_HAND = "hand"


class MujocoAdapter(AdapterBase):
    """MuJoCo behind `adapters.base.EngineAdapter`."""

    name: ClassVar[str] = "mujoco"

    DEFAULT_SOLVER: ClassVar[dict[str, Any]] = {
        "integrator": "implicitfast",
        "cone": "elliptic",
        "impratio": 10.0,
        "solver": "newton",
        "iterations": 100,
        "ls_iterations": 50,
        "tolerance": 1e-10,
        "noslip_iterations": 10,
        "contact_solref": (0.02, 1.0),
        "contact_solimp": (0.9, 0.95, 0.001, 0.5, 2.0),
        "limit_solref": (0.002, 1.0),
        "limit_solimp": (0.99, 0.999, 0.001, 0.5, 2.0),
    }
    """Solver settings; `solver=` overrides any of these keys (module docstring: why each)."""
    SOLVER_CHOICES: ClassVar[dict[str, Any]] = {
        "integrator": _INTEGRATORS,
        "cone": _CONES,
        "solver": _SOLVERS,
    }

    def __init__(self, solver: dict[str, Any] | None = None):
        super().__init__(solver)
        self.model: mujoco.MjModel | None = None
        self.data: mujoco.MjData | None = None

    # ------------------------------------------------------------------ build

    def build(self, scene: Scene) -> None:
        """Compile the hand URDF and the bodies into one model, then run `mj_step1` once."""
        self._scene = scene
        hand = scene.hand
        if hand is not None:
            spec = mujoco.MjSpec.from_file(str(hand.urdf_path))
        else:
            spec = mujoco.MjSpec()
        spec.compiler.fusestatic = False
        spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
        spec.compiler.discardvisual = True

        hand_links = set(hand.link_names) if hand is not None else set()
        # Geoms that take part in collisions, by owner label ("hand" or a body name).
        hand_geoms: list[str] = []
        body_geoms: dict[str, list[str]] = {}
        static_owner: dict[str, bool] = {}
        geom_owner_name: dict[str, str] = {}

        if hand is not None:
            for body in spec.bodies:
                if body.name not in hand_links:
                    continue
                body.gravcomp = 1.0
                for k, geom in enumerate(body.geoms):
                    if geom.contype == 0 and geom.conaffinity == 0:
                        continue  # a visual geom kept by the importer
                    geom.name = f"{body.name}__c{k}"
                    geom.contype = 0
                    geom.conaffinity = 0
                    hand_geoms.append(geom.name)
                    geom_owner_name[geom.name] = body.name
            for joint in spec.joints:
                joint.damping = np.zeros_like(joint.damping)
                joint.armature = 0.0
                joint.frictionloss = 0.0
                joint.stiffness = np.zeros_like(joint.stiffness)
                if joint.range[0] < joint.range[1]:
                    joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
                    joint.solref_limit = list(self._solver["limit_solref"])
                    joint.solimp_limit = list(self._solver["limit_solimp"])
            static_hand = self._static_links(spec, hand_links)
        else:
            static_hand = set()

        for b in scene.bodies:
            if b.name in hand_links or b.name == _HAND or b.name in body_geoms:
                raise ValueError(f"body name {b.name!r} clashes with a hand link or another body")
            mb = spec.worldbody.add_body(
                name=b.name, pos=list(b.position_m), quat=list(b.quat_wxyz)
            )
            mb.explicitinertial = True
            mb.mass = b.mass_kg
            mb.inertia = list(b.inertia_diag_kgm2)
            mb.ipos = [0.0, 0.0, 0.0]
            mb.iquat = [1.0, 0.0, 0.0, 0.0]
            if not b.fixed:
                mb.add_freejoint(name=f"{b.name}__free")
                mb.gravcomp = 1.0 if b.neutrally_buoyant else 0.0
            names = []
            for k, prim in enumerate(b.primitives):
                if prim.kind == "box":
                    size = list(prim.half_extents_m)
                elif prim.kind == "cylinder":
                    size = [prim.radius_m, 0.5 * prim.length_m, 0.0]
                elif prim.kind == "sphere":
                    size = [prim.radius_m, 0.0, 0.0]
                else:
                    raise ValueError(f"unknown primitive {prim.kind!r}; valid: {list(_GEOM_TYPES)}")
                gname = f"{b.name}__c{k}"
                mb.add_geom(
                    name=gname,
                    type=_GEOM_TYPES[prim.kind],
                    size=size,
                    pos=list(prim.position_m),
                    quat=list(prim.quat_wxyz),
                    contype=0,
                    conaffinity=0,
                )
                names.append(gname)
                geom_owner_name[gname] = b.name
            body_geoms[b.name] = names
            static_owner[b.name] = b.fixed

        # Friction combination: MuJoCo would take max(μ_a, μ_b); explicit pairs carry the pair μ.
        sv = self._solver
        pair_keys: list[frozenset[str]] = []

        def add_pair(g1: str, g2: str, a: str, b: str) -> None:
            mu = scene.pair_mu(a, b)
            spec.add_pair(
                geomname1=g1,
                geomname2=g2,
                condim=3,
                friction=[mu, mu, 0.0, 0.0, 0.0],
                solref=list(sv["contact_solref"]),
                solimp=list(sv["contact_solimp"]),
                margin=0.0,
                gap=0.0,
            )
            pair_keys.append(frozenset((a, b)))

        names = list(body_geoms)
        for i, a in enumerate(names):
            for g_hand in hand_geoms:
                if static_owner[a] and geom_owner_name[g_hand] in static_hand:
                    continue  # two welded geoms: no dynamics to constrain
                for g in body_geoms[a]:
                    add_pair(g_hand, g, _HAND, a)
            for b in names[i + 1 :]:
                if static_owner[a] and static_owner[b]:
                    continue
                for ga in body_geoms[a]:
                    for gb in body_geoms[b]:
                        add_pair(ga, gb, a, b)

        opt = spec.option
        opt.timestep = scene.timestep_s
        opt.gravity = list(scene.gravity_ms2)
        opt.integrator = _INTEGRATORS[sv["integrator"]]
        opt.cone = _CONES[sv["cone"]]
        opt.solver = _SOLVERS[sv["solver"]]
        opt.impratio = float(sv["impratio"])
        opt.iterations = int(sv["iterations"])
        opt.ls_iterations = int(sv["ls_iterations"])
        opt.tolerance = float(sv["tolerance"])
        opt.noslip_iterations = int(sv["noslip_iterations"])
        opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_AUTORESET

        m = spec.compile()
        d = mujoco.MjData(m)
        self.model, self.data = m, d
        self._resolve_names(scene, pair_keys, geom_owner_name)
        mujoco.mj_step1(m, d)
        self._clear_step_buffers()

    @staticmethod
    def _static_links(spec: mujoco.MjSpec, hand_links: set[str]) -> set[str]:
        """Hand links with no joint between them and the world (the palm)."""
        static = set()
        stack = [(child, True) for child in spec.worldbody.bodies]
        while stack:
            body, parent_static = stack.pop()
            is_static = parent_static and len(body.joints) == 0
            if is_static and body.name in hand_links:
                static.add(body.name)
            stack.extend((child, is_static) for child in body.bodies)
        return static

    def _resolve_names(
        self, scene: Scene, pair_keys: list[frozenset[str]], geom_owner: dict[str, str]
    ) -> None:
        m, d = self.model, self.data
        hand = scene.hand
        body_id = {m.body(i).name: i for i in range(m.nbody)}
        kept = set(body_id)
        self._link_names = tuple(n for n in hand.link_names if n in kept) if hand else ()
        self._link_set = frozenset(self._link_names)
        # Targets of apply_force: scene bodies and hand links, by name.
        self._target_id = {n: body_id[n] for n in self._link_names}
        self._target_id.update({b.name: body_id[b.name] for b in scene.bodies})

        if hand is not None:
            jids = [m.joint(n).id for n in hand.joint_names]
            qadr = np.array([m.jnt_qposadr[j] for j in jids], dtype=np.intp)
            dadr = np.array([m.jnt_dofadr[j] for j in jids], dtype=np.intp)
            frame_ids = np.array([body_id[n] for n in hand.frame_names], dtype=np.intp)
        else:
            qadr = dadr = frame_ids = np.zeros(0, dtype=np.intp)
        self._frame_ids = self._as_slice(frame_ids)
        self._qadr = self._as_slice(qadr)
        self._dadr = self._as_slice(dadr)
        self._njoint = len(qadr)

        # Free bodies: (body id, qpos address, dof address); fixed ones: (body id, None, None).
        # `_body_views` holds views on MjData rows (COM, quat, rotation, linear and body-frame
        # angular qvel), so that `body_state` is four copies and one 3×3 product.
        self._body_index: dict[str, tuple[int, int | None, int | None]] = {}
        self._body_views: dict[str, tuple[np.ndarray, ...]] = {}
        xmat3 = d.xmat.reshape(-1, 3, 3)
        lin_dofs, ang_dofs = [], []
        for b in scene.bodies:
            bid = body_id[b.name]
            if b.fixed:
                self._body_index[b.name] = (bid, None, None)
                continue
            jid = m.body_jntadr[bid]
            qa, da = int(m.jnt_qposadr[jid]), int(m.jnt_dofadr[jid])
            self._body_index[b.name] = (bid, qa, da)
            self._body_views[b.name] = (
                d.xipos[bid],
                d.xquat[bid],
                d.qvel[da : da + 3],
                xmat3[bid],
                d.qvel[da + 3 : da + 6],
            )
            lin_dofs.extend(range(da, da + 3))
            ang_dofs.extend(range(da + 3, da + 6))
        ang_dofs.extend(int(x) for x in np.atleast_1d(np.arange(m.nv)[self._dadr]))
        self._lin_dofs = np.array(sorted(lin_dofs), dtype=np.intp)
        self._ang_dofs = np.array(sorted(ang_dofs), dtype=np.intp)

        # Contacts: geom id → owner name (hand link name or body name).
        self._geom_label = [""] * m.ngeom
        for g in range(m.ngeom):
            gname = m.geom(g).name
            if gname in geom_owner:
                self._geom_label[g] = geom_owner[gname]
        self._pair_index: dict[frozenset[str], np.ndarray] = {}
        for i, key in enumerate(pair_keys):
            self._pair_index.setdefault(key, [])
            self._pair_index[key].append(i)
        self._pair_index = {k: np.array(v, dtype=np.intp) for k, v in self._pair_index.items()}
        self._pair_friction0 = m.pair_friction.copy()

        # Cached views on MjData buffers (fixed-size: the views stay valid for d's life).
        self._qpos, self._qvel = d.qpos, d.qvel
        self._qfrc_applied = d.qfrc_applied
        self._xpos, self._xquat, self._xipos = d.xpos, d.xquat, d.xipos
        self._xmat3 = xmat3
        self._tau = np.zeros(self._njoint)
        self._tau_set = False
        self._zero3 = np.zeros(3)
        self._pyramidal = self._solver["cone"] == "pyramidal"
        self._contact_snapshot = None

    @staticmethod
    def _as_slice(idx: np.ndarray) -> slice | np.ndarray:
        """An evenly spaced ascending index array as a slice (3× cheaper than fancy indexing)."""
        if len(idx) == 0:
            return idx
        step = int(idx[1] - idx[0]) if len(idx) > 1 else 1
        start = int(idx[0])
        if step > 0 and np.array_equal(idx, np.arange(start, start + step * len(idx), step)):
            return slice(start, start + step * (len(idx) - 1) + 1, step)
        return idx

    def _clear_step_buffers(self) -> None:
        self._qfrc_applied[:] = 0.0
        self.data.xfrc_applied[:] = 0.0
        self._tau[:] = 0.0
        self._tau_set = False
        self._contact_snapshot = None

    # ---------------------------------------------------------------- stepping

    def reset(self) -> None:
        """`mj_resetData` (qpos0 holds the bodies' build poses), pair μ restored, `mj_step1`."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        m.pair_friction[:] = self._pair_friction0
        mujoco.mj_step1(m, d)
        self._clear_step_buffers()

    def step(self) -> None:
        """`mj_step2` with this step's torques and forces, copy the contacts, then `mj_step1`."""
        m, d = self.model, self.data
        if self._tau_set:
            self._qfrc_applied[self._dadr] += self._tau
        mujoco.mj_step2(m, d)
        self._snapshot_contacts()
        self._qfrc_applied[:] = 0.0
        self._tau_set = False
        mujoco.mj_step1(m, d)

    def _snapshot_contacts(self) -> None:
        d = self.data
        n = d.ncon
        if n == 0:
            self._contact_snapshot = None
            return
        con = d.contact
        addr = con.efc_address[:n]
        active = addr >= 0  # -1: touching within the gap, no constraint row
        fn = np.zeros(n)
        if self._pyramidal:
            # Pyramidal cone, condim 3: the normal force is the sum of the 4 edge forces.
            fn[active] = d.efc_force[addr[active, None] + np.arange(4)].sum(axis=1)
        else:
            fn[active] = d.efc_force[addr[active]]
        self._contact_snapshot = (
            con.geom[:n].copy(),
            con.pos[:n].copy(),
            con.frame[:n, :3].copy(),
            fn,
        )

    @property
    def time_s(self) -> float:
        """Simulated time since `build` or `reset`."""
        return float(self.data.time)

    # --------------------------------------------------------------- metadata

    def engine_version(self) -> str:
        """MuJoCo's version string."""
        return mujoco.__version__

    def capabilities(self) -> Capabilities:
        """MuJoCo: soft contacts, float64 kinematics, native tendons."""
        return Capabilities(
            friction_combination="max",  # converted: explicit contact pairs carry the pair μ
            friction_cone=self._solver["cone"],
            float64_kinematics=True,
            native_tendons=True,
        )

    def link_names(self) -> tuple[str, ...]:
        """Every hand link kept as a MuJoCo body (fixed orifice links included), URDF order."""
        return self._link_names

    # ------------------------------------------------------------------ joints

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions (rad) and velocities (rad/s), `scene.hand.joint_names` order."""
        return self._qpos[self._qadr].copy(), self._qvel[self._dadr].copy()

    def set_joint_state(self, q: np.ndarray, qd: np.ndarray) -> None:
        """Set joint positions and velocities, then refresh kinematics (`mj_step1`)."""
        self._qpos[self._qadr] = q
        self._qvel[self._dadr] = qd
        mujoco.mj_step1(self.model, self.data)

    def set_joint_torques(self, tau: np.ndarray) -> None:
        """Joint torques (N m) for the next step only (added to `qfrc_applied` at step time)."""
        self._tau[:] = tau
        self._tau_set = True

    # ------------------------------------------------------------------ frames

    def frame_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (F, 3) and rotations (F, 3, 3) of the orifice link frames."""
        ids = self._frame_ids
        return self._xpos[ids].copy(), self._xmat3[ids].copy()

    def link_poses(self, names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """World positions (N, 3) and rotations (N, 3, 3) of hand link frames (body frames)."""
        ids = [self._target_id[n] for n in names if n in self._link_set]
        if len(ids) != len(names):
            bad = [n for n in names if n not in self._link_set]
            raise KeyError(f"unknown hand links {bad}; valid: {', '.join(self._link_names)}")
        return self._xpos[ids], self._xmat3[ids]

    # ------------------------------------------------------------------ bodies

    def body_state(self, name: str) -> BodyState:
        """COM position, quaternion (w, x, y, z), COM velocity and world angular velocity."""
        views = self._body_views.get(name)
        if views is None:
            bid, _, _ = lookup(self._body_index, name)  # a fixed body (or KeyError: the bodies)
            zero = np.zeros(3)
            return BodyState(self._xipos[bid].copy(), self._xquat[bid].copy(), zero, zero.copy())
        com, quat, lin, rot, ang_local = views
        # Free joint: linear qvel is the world velocity of the body origin (= the COM here), the
        # angular part is in the body frame: rotate it to the world.
        return BodyState(com.copy(), quat.copy(), lin.copy(), rot @ ang_local)

    def read_state(self, body: str, frames: bool = True) -> StepState:
        """Joint state, `body`'s state and the orifice positions and z axes, in one call."""
        q, qd = self._qpos[self._qadr].copy(), self._qvel[self._dadr].copy()
        state = self.body_state(body)
        if not frames:
            return StepState(q, qd, state, None, None)
        ids = self._frame_ids
        return StepState(q, qd, state, self._xpos[ids].copy(), self._xmat3[ids, :, 2].tolist())

    def set_body_state(self, name: str, state: BodyState) -> None:
        """Teleport a free body: pose and twist (world angular velocity), then `mj_step1`."""
        bid, qa, da = lookup(self._body_index, name)
        if qa is None:
            raise ValueError(f"body {name!r} is fixed: it cannot be moved")
        quat = np.asarray(state.quat_wxyz, dtype=float)
        quat = quat / np.linalg.norm(quat)
        self._qpos[qa : qa + 3] = state.position_m
        self._qpos[qa + 3 : qa + 7] = quat
        rot = np.empty(9)
        mujoco.mju_quat2Mat(rot, quat)
        self._qvel[da : da + 3] = state.linear_velocity_ms
        self._qvel[da + 3 : da + 6] = rot.reshape(3, 3).T @ np.asarray(state.angular_velocity_rads)
        mujoco.mj_step1(self.model, self.data)

    def apply_force(
        self,
        target: str,
        force_n: np.ndarray,
        point_m: np.ndarray,
        torque_nm: np.ndarray | None = None,
    ) -> None:
        """World force at a world point (+ free torque) on a body or hand link, next step only.

        `mj_applyFT` maps the wrench through the body Jacobian at the point into `qfrc_applied`,
        which `step()` clears after use.
        """
        try:
            bid = self._target_id[target]
        except KeyError:
            raise unknown_name("body or hand link", target, self._target_id) from None
        # pybind converts lists and other dtypes itself: no np.asarray here (0.1 µs each).
        mujoco.mj_applyFT(
            self.model,
            self.data,
            force_n,
            self._zero3 if torque_nm is None else torque_nm,
            point_m,
            bid,
            self._qfrc_applied,
        )

    # ---------------------------------------------------------------- contacts

    def contacts(self) -> list[Contact]:
        """Contacts that acted during the last step, normal from geom 1's owner to geom 2's."""
        snap = self._contact_snapshot
        if snap is None:
            return []
        geoms, pos, normal, fn = snap
        label = self._geom_label
        return [
            Contact(label[geoms[i, 0]], label[geoms[i, 1]], pos[i], normal[i], float(fn[i]))
            for i in np.flatnonzero(fn > 0.0)
        ]

    def set_pair_friction(self, body_a: str, body_b: str, mu: float) -> None:
        """Set the pair's μ (both tangential directions) in every explicit pair it owns."""
        try:
            idx = self._pair_index[frozenset((body_a, body_b))]
        except KeyError:
            valid = sorted(tuple(sorted(k)) for k in self._pair_index)
            raise KeyError(f"no contact pair ({body_a!r}, {body_b!r}); pairs: {valid}") from None
        self.model.pair_friction[idx, 0:2] = mu

    # -------------------------------------------------------------- divergence

    def diverged(self) -> bool:
        """NaN/inf in qpos or qvel, a MuJoCo bad-state warning, or a runaway speed."""
        qpos, qvel = self._qpos, self._qvel
        if not (np.isfinite(qpos).all() and np.isfinite(qvel).all()):
            return True
        warn = self.data.warning
        if any(warn[w].number for w in _BAD_STATE_WARNINGS):
            return True
        if self._lin_dofs.size and np.abs(qvel[self._lin_dofs]).max() > _MAX_LINEAR_SPEED_MS:
            return True
        return bool(
            self._ang_dofs.size and np.abs(qvel[self._ang_dofs]).max() > _MAX_ANGULAR_SPEED_RADS
        )
