"""The pinch done by the hand: two straight, tendon-driven fingers squeeze a prism out (Sec. V-B).

Stuart et al., T-RO 2019, Sec. V-B, eqs. (7)-(8), Figs. 13-15: "Straight-finger pinching"; a
neutrally buoyant triangular prism of vertex angle alpha between two opposing fingers with
flat fingertip contact; "the grasp force is incrementally increased until either maximum
actuator torque is reached or the grasp fails" (the inset of Fig. 15: close, a gentle ~1 N
pinch, then the squeeze raised). Unlike the fixture pinch (`harness.trials.pinch`, pads pressed
by a commanded force), the squeeze here is whatever the tendon, the finger and the contact make
of the tension; it is read from the engine's contacts, never copied from an input.

Fingers. The rear pair of the RSRX hand (`left_rear`, `right_rear`), which oppose each other
(Fig. 2f). Their phalanges are locked straight by compiling the hand with one rigid phalanx per
finger (`joints_per_finger=1`, the finger's full 120 mm, the orifice moved to where the
three-phalanx hand has it, 8 mm past the distal joint). Locked, not held by stiff joint limits:
the tendon pulls the distal joints against their stops at up to ~90 N of tension (0.4-0.5 N m),
and each engine's stops are a different soft constraint (PyBullet's are position-triggered and
overshoot by v dt, Klamp't's and DART's have their own compliance), so the "straight" finger
would flex differently in each engine and move the pad off the face; a rigid phalanx is the
straight finger of the paper in every engine alike. The pair is lined up laterally
(`finger_stagger_m=0`; the hand staggers it by 20 mm): the model's rigid fingers cannot twist
as the real flexures do (Fig. 2), so two pads 20 mm apart along the prism's extrusion would
make a couple of the squeeze times 20 mm about the pinch axis that no friction on 16 mm pads
can hold, and the prism would spin out of flush (Sec. V-B assumes "that fingers align flush
with the surface"). The other two fingers stay open on their springs (no tension).

Geometry (why the apex points away from the palm). A straight finger touches a flat face flush
only along its own inner line. The finger bases are 90 mm apart (`palm_span_m`), so the two
inner lines meet in front of the palm only when the fingers converge (base joint angle +alpha,
curled towards each other): the faces flush with the pads then meet at an apex pointing away
from the palm (+y), and the squeeze (eq. 7's -N sin(alpha)) drives the prism towards the palm,
wide end first. With the apex towards the palm (the fixture's orientation), the pads' lines
meet behind the palm, so no straight-fingered pinch exists. Eq. (7) holds along the prism's
axis either way: there is no external load, the ejection is by the squeeze alone. The prism's
faces reach from the distal pad's proximal end (90 mm along the finger) to the apex, so each
pad's orifice is covered and no more proximal part of the finger touches; its side length and
mass (neutrally buoyant, water density) follow from alpha. The apex must lie past the
fingertips (alpha <= `max_vertex_angle_deg`, 19.13 deg for this hand): beyond, the tips reach
the narrow apex, and past it they would cross. The extrusion (`length_m`, 30 mm) spans the
16 mm pads. The prism's collision is one box inside each pinched face (`side_face_boxes`),
thicker than the fixture's (4 mm against 2 mm) so that a fingertip pressed into the face, as
the finger turns in while the prism slips, cannot reach through it; the base face, which
nothing touches, has none.

Tendon. A tension-controlled motor (the paper measured the tendon tension to compute the pinch
force, Sec. V-B): the tension is set so that the ideal squeeze (below) is `initial_squeeze_n`
for `initial_hold_s`, then rises at `ramp_rate_ns` until the motor's cap T_max, held for
`final_hold_s`. T_max is `harness.model.hand.max_tension_n` of the locked finger: the tension
giving `actuator_limit_n` (5.5 N, Sec. II-A) at the straight finger's orifice, springs at their
preload. Joint torque tau = r T - spring(q) - c qd, the hand's own springs and damping
(`harness.model.hand`). The ideal squeeze is (r T - spring(q)) / s_o, the moment balance on the
base joint with the whole normal force at the orifice (s_o = 98 mm from the base joint) and no
suction: what the tension alone gives. At the cap, at the pinch pose, it is below 5.5 N (the
spring has wound up by alpha + 1.35 rad): "maximum pinch force changes with finger pose".

Suction: `harness.model.water.WaterForces` on the prism from the two pinching orifices, the
reaction on each finger (its one, distal, link), as in the acquisition trial; no drag
(quasi-static). The reaction presses the pad on the face, so the contact carries N = F_a +
F_sc with F_sc up to F_s (eq. 8), and eq. (7) ejects the prism when the measured N exceeds
`pinch_squeeze_limit(alpha, mu, F_s)` (`predicted_limit_n`). Friction: Table I's mean for the
contact's medium, the `suction` row with suction (`friction_under_suction`), as in the fixture.

Readout, every step: each pad's squeeze is the sum of the normal forces of its contacts with the
prism (`adapter.contacts()`); `squeeze_n` is the mean of the two pads. The prism is ejected
when it has moved 5 mm towards the palm or neither pad has touched it for 10 ms. The
ejection squeeze is the measured squeeze at the last step at which the prism moved towards the
palm at most 1 mm/s (the start of the final excursion); the held squeeze is the mean measured
squeeze over the final hold. Outcomes: `held`, `ejected`, `ejected_initial` (the excursion
began in the initial hold), `diverged`.

Engines (ci profile of `experiments/triangle_pinch_hand.yaml`, dynamic mu, acrylic; 2026-12-15):
MuJoCo (contact time constant 2 ms, the experiment's setting; at MuJoCo's default 20 ms the light
fingertip sinks ~1 mm into the face and the prism leaves early), PyBullet and DART (NSGS) hold
11 deg and eject 12 deg without suction (alpha_c = 11.31 deg) and hold 16 deg, eject 18 deg with
it; MuJoCo and PyBullet measure 4.106 and 4.103 N at the 18 deg ejection where eq. (7) says
4.108 N, DART 3.836 N. Klamp't ejects 11 deg without suction during the ramp (at 2.2 N) and 16
deg with it at 2.1 N measured (eq. 7: 6.06 N): it holds less than the set mu in this two-sided
pinch.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import asdict, dataclass
from functools import lru_cache
from typing import Any

import numpy as np

from suctionbench.harness.model.geometry import make_body, prism_vertices_2d, quat_to_matrix
from suctionbench.harness.model.hand import HandMechanics, TendonHand
from suctionbench.harness.model.hand_model import FINGERS, hand_spec, xacro_defaults
from suctionbench.harness.model.scene import PairFriction, Primitive, Scene
from suctionbench.harness.model.water import WaterForces
from suctionbench.harness.physics import (
    FRICTION_MATERIALS,
    FRICTION_MEDIA,
    FRICTION_STATES,
    WATER_DENSITY_KGM3,
    Orifice,
    Pump,
    critical_angle,
    pinch_squeeze_limit,
)
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.perturbation import perturbed
from suctionbench.harness.trials.pinch_contact import PrismContact
from suctionbench.harness.trials.stepping import Stop, run_steps, steps_in
from suctionbench.harness.trials.timestep import resolve_timestep

CONDITIONS = ("no_suction", "suction")
OUTCOMES = ("held", "ejected", "ejected_initial", "diverged")
PINCH_FINGERS = ("left_rear", "right_rear")
DISTAL_START_FRACTION = 0.4583 + 0.2917
"""Where the three-phalanx hand's distal phalanx begins, as a fraction of the finger's length
(the xacro's 46 % / 29 % / 25 % split)."""
EJECTION_DISPLACEMENT_M = 0.005
RELEASE_SPEED_MS = 1e-3
LOST_CONTACT_S = 0.010
"""Contact lost for this long (every step untouched) ejects the prism."""
FACE_THICKNESS_M = 0.004
"""Thickness of the collision boxes that make the prism's two pinched faces (module docstring)."""
APEX_CLEARANCE_M = 0.002
"""How far inside a face the other face's box must stay (`side_face_boxes`)."""
_PRISM = "prism"


@dataclass(frozen=True)
class FingerGeometry:
    """The straight finger in the grasping plane, from the hand's xacro defaults [m]."""

    base_x_m: float
    half_thickness_m: float
    distal_start_m: float
    orifice_m: float
    length_m: float
    pad_half_width_m: float
    base_z_m: tuple[float, float]

    @property
    def lateral_centre_m(self) -> float:
        """z midway between the two pinching fingers."""
        return 0.5 * sum(self.base_z_m)

    def apex_distance_m(self, alpha_rad: float) -> float:
        """Distance along a finger from its base joint to where its inner line meets the axis."""
        return (self.base_x_m - self.half_thickness_m * math.cos(alpha_rad)) / math.sin(alpha_rad)

    def side_length_m(self, alpha_rad: float) -> float:
        """The prism's side faces: from the distal pad's proximal end to the apex."""
        return self.apex_distance_m(alpha_rad) - self.distal_start_m


@lru_cache(maxsize=1)
def finger_geometry() -> FingerGeometry:
    """The pinching fingers' geometry, from `hand_description/rsrx_hand.urdf.xacro`."""
    d = {k: float(v) for k, v in xacro_defaults().items() if k != "skin"}
    length = d["finger_length_m"]
    distal = DISTAL_START_FRACTION * length
    return FingerGeometry(
        base_x_m=0.5 * d["palm_span_m"],
        half_thickness_m=0.5 * d["phalanx_thickness_m"],
        distal_start_m=distal,
        orifice_m=distal + d["orifice_offset_m"],
        length_m=length,
        pad_half_width_m=0.5 * d["pad_width_m"],
        base_z_m=(-0.020, -0.020),  # left_rear, right_rear with `finger_stagger_m=0`
    )


def max_vertex_angle_deg() -> float:
    """Largest alpha whose apex lies past the fingertips (module docstring)."""
    g = finger_geometry()
    reach = g.length_m
    lo, hi = 1.0, 89.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g.apex_distance_m(math.radians(mid)) >= reach else (lo, mid)
    return lo


@dataclass(frozen=True)
class HandPinchTrial(PrismContact):
    """One hand pinch (vertex angle x condition x friction state x engine): a hashable record.

    Attributes:
        engine: engine name (`adapters.ENGINES`).
        vertex_angle_deg: alpha [deg], at most `max_vertex_angle_deg()`.
        condition: `no_suction` or `suction`.
        friction_state: `static` or `dynamic` (Table I column, fixed for the trial).
        material, medium: Table I's material and the medium without suction.
        initial_squeeze_n: ideal squeeze of the initial hold [N] (Fig. 15 inset: ~1 N).
        actuator_limit_n: the straight finger's maximum pinch that sizes T_max [N] (Sec. II-A).
        ramp_rate_ns: rate of the ideal squeeze after the initial hold [N/s].
        length_m: the prism's extrusion [m].
        max_flow_m3s, max_force_n, pump_scale, orifice_diameter_m, pad_width_m, density_kgm3:
            the suction law (eq. 5, Fig. 5).
        friction_under_suction: with suction, Table I's `suction` row.
        initial_hold_s, final_hold_s: the holds [s].
        timestep_s: time step [s].
        seed: 0 for the nominal trial; another seed starts the free body 1 µm off
            (`harness.trials.perturbation`).
        solver: engine solver overrides, as (key, value) pairs.
    """

    engine: str
    vertex_angle_deg: float
    condition: str
    friction_state: str
    material: str = "acrylic"
    medium: str = "water"
    initial_squeeze_n: float = 1.0
    actuator_limit_n: float = 5.5
    ramp_rate_ns: float = 2.0
    length_m: float = 0.03
    max_flow_m3s: float = Pump().max_flow_m3s
    max_force_n: float = Pump().max_force_n
    pump_scale: float = 1.0
    orifice_diameter_m: float = Orifice().diameter_m
    pad_width_m: float = Orifice().pad_width_m
    density_kgm3: float = WATER_DENSITY_KGM3
    friction_under_suction: bool = True
    initial_hold_s: float = 0.3
    final_hold_s: float = 0.2
    timestep_s: float | None = None
    seed: int = 0
    solver: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self):
        resolve_timestep(self)
        for kind, value, valid in (
            ("condition", self.condition, CONDITIONS),
            ("friction_state", self.friction_state, FRICTION_STATES),
            ("material", self.material, FRICTION_MATERIALS),
            ("medium", self.medium, FRICTION_MEDIA),
        ):
            if value not in valid:
                raise ValueError(f"unknown {kind} {value!r}; valid: {', '.join(valid)}")
        top = max_vertex_angle_deg()
        if not 0.0 < self.vertex_angle_deg <= top:
            raise ValueError(
                f"vertex_angle_deg must be in (0, {top:.2f}]: beyond it the fingertips reach "
                "past the prism's apex"
            )

    def hand_args(self) -> dict[str, str]:
        """Xacro arguments of the locked hand: one rigid phalanx, the orifice where it was."""
        g = finger_geometry()
        return {
            "joints_per_finger": "1",
            "finger_stagger_m": "0",
            "orifice_offset_m": f"{g.orifice_m:.6f}",
            "pad_width_m": f"{self.pad_width_m:.6f}",
            "orifice_diameter_m": f"{self.orifice_diameter_m:.9f}",
        }

    def mechanics(self) -> HandMechanics:
        """The base joint's tendon, spring and damping, T_max sized on `actuator_limit_n`."""
        m = HandMechanics.load()
        return HandMechanics.load(
            moment_arms_m=m.moment_arms_m[:1],
            preload_nm=m.preload_nm[:1],
            stiffness_nm_per_rad=m.stiffness_nm_per_rad[:1],
            damping_nms_per_rad=m.damping_nms_per_rad[:1],
            max_pinch_force_n=self.actuator_limit_n,
        )


@dataclass
class HandPinchResult:
    """One row: squeezes measured from the contacts, the tension's ideal one, the outcome."""

    vertex_angle_deg: float
    condition: str
    friction_state: str
    material: str
    contact_medium: str
    mu: float
    critical_angle_deg: float
    suction_force_n: float
    side_length_m: float
    prism_mass_kg: float
    outcome: str
    ejected: bool
    ejection_squeeze_n: float
    ideal_ejection_squeeze_n: float
    held_squeeze_n: float
    ideal_held_squeeze_n: float
    max_squeeze_n: float
    max_tension_n: float
    tension_at_release_n: float
    predicted_limit_n: float
    ejection_time_s: float
    prism_displacement_m: float
    mean_suction_n: float
    pad_squeeze_imbalance_n: float
    sim_time_s: float
    steps: int
    wall_time_s: float
    engine_version: str
    solver_settings: dict[str, Any]
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return asdict(self)


def pad_squeezes_n(contacts, links: tuple[str, ...], body: str = _PRISM) -> np.ndarray:
    """Each link's squeeze on `body`: the sum of the normal forces of their contacts [N]."""
    out = np.zeros(len(links))
    index = {name: i for i, name in enumerate(links)}
    for c in contacts:
        if c.body_a == body:
            other = c.body_b
        elif c.body_b == body:
            other = c.body_a
        else:
            continue
        i = index.get(other)
        if i is not None:
            out[i] += c.normal_force_n
    return out


def predicted_limit_n(trial: HandPinchTrial) -> float:
    """Eq. (7)'s contact normal force at ejection, `pinch_squeeze_limit(alpha, mu, F_s)`.

    With the reaction of suction on the fingers the contact carries N = F_a + F_s (eq. 8), so
    the prism is ejected once the measured N passes F_s sin(alpha) / (sin(alpha) - mu
    cos(alpha)); inf below alpha_c (never).
    """
    return float(pinch_squeeze_limit(trial.alpha_rad, trial.mu, trial.suction_force_n))


def side_face_boxes(alpha_rad: float, side_m: float, length_m: float) -> tuple[Primitive, ...]:
    """The prism's collision: a `FACE_THICKNESS_M` box inside each face adjacent to the apex.

    Body frame, centroid at the origin, apex towards +y. Each box's outer face is the prism's
    face, from the base vertex to (t cos 2 alpha + `APEX_CLEARANCE_M`) / sin 2 alpha short of
    the apex: there the other box's inner edge is that clearance inside this face (nearer the
    apex it would come out through it, and a fingertip pressed into the face would catch it);
    the base face carries none (nothing touches it).
    """
    apex, right, left = prism_vertices_2d(alpha_rad, side_m)
    t = FACE_THICKNESS_M
    two = 2.0 * alpha_rad
    short = min((t * math.cos(two) + APEX_CLEARANCE_M) / math.sin(two), 0.5 * side_m)
    boxes = []
    for base in (right, left):
        edge = base - apex
        outward = np.array([edge[1], -edge[0]]) / side_m
        if outward @ (0.5 * (apex + base)) < 0.0:
            outward = -outward
        start = apex + edge * (short / side_m)
        length = side_m - short
        centre = 0.5 * (start + base) - 0.5 * t * outward
        angle = math.atan2(edge[1], edge[0])
        boxes.append(
            Primitive(
                "box",
                half_extents_m=(0.5 * length, 0.5 * t, 0.5 * length_m),
                position_m=(float(centre[0]), float(centre[1]), 0.0),
                quat_wxyz=(math.cos(0.5 * angle), 0.0, 0.0, math.sin(0.5 * angle)),
            )
        )
    return tuple(boxes)


def build_scene(trial: HandPinchTrial):
    """The locked hand and the prism flush on the pinching pads at the pose alpha."""
    g = finger_geometry()
    alpha = trial.alpha_rad
    hand = hand_spec(trial.hand_args())
    side = g.side_length_m(alpha)
    s_apex = g.apex_distance_m(alpha)
    y_apex = s_apex * math.cos(alpha) - g.half_thickness_m * math.sin(alpha)
    apex_local = prism_vertices_2d(alpha, side)[0]
    centre = perturbed((0.0, y_apex - apex_local[1], g.lateral_centre_m), trial)
    dims = {"vertex_angle_rad": alpha, "side_length_m": side, "length_m": trial.length_m}
    area = side * side * math.sin(alpha) * math.cos(alpha)
    mass = trial.density_kgm3 * area * trial.length_m
    prism = make_body(_PRISM, "prism", dims, mass, position_m=centre, neutrally_buoyant=True)
    prism = dataclasses.replace(prism, primitives=side_face_boxes(alpha, side, trial.length_m))
    scene = Scene(
        bodies=(prism,),
        hand=hand,
        timestep_s=trial.timestep_s,
        friction=(PairFriction("hand", _PRISM, trial.mu),),
    )
    return scene, hand


class _HandPinch:
    """The per-step hooks: tendon torques and suction, then the contacts' squeeze and the
    ejection rule (module docstring)."""

    def __init__(self, trial: HandPinchTrial, adapter, scene: Scene, hand):
        self.trial = trial
        self.adapter = adapter
        g = finger_geometry()
        self.orifice_m = g.orifice_m
        self.tendon = TendonHand(hand, trial.mechanics(), timestep_s=trial.timestep_s)
        self.r1 = float(self.tendon.mechanics.moment_arms_m[0])
        self.fingers = [FINGERS.index(f) for f in PINCH_FINGERS]
        self.links = tuple(hand.distal_link_names[i] for i in self.fingers)
        self.joints = [hand.joint_names.index(f"{f}_j1") for f in PINCH_FINGERS]
        q = np.asarray(hand.joint_lower_rad, dtype=float).copy()
        q[self.joints] = trial.alpha_rad
        self.q_pose = q
        spring = float(self.tendon.spring_torque(q)[self.joints[0]])
        self.tension_0 = (trial.initial_squeeze_n * self.orifice_m + spring) / self.r1
        self.tension_rate = trial.ramp_rate_ns * self.orifice_m / self.r1
        self.tension_max = float(self.tendon.max_tension_n)
        self._tensions = np.zeros(len(FINGERS))
        model = trial.suction_model()
        self.water = None
        if model is not None:
            self.water = WaterForces(scene.body(_PRISM), self.links, model, drag=False)
        self.start_m = np.asarray(scene.body(_PRISM).position_m, dtype=float)
        self.squeezes: list[float] = []
        self.ideals: list[float] = []
        self.tension_log: list[float] = []
        self.imbalance: list[float] = []
        self.speeds: list[float] = []
        self.displacement_m = 0.0
        self.suction_sum_n = 0.0
        self._untouched = 0
        self._lost_contact_steps = steps_in(LOST_CONTACT_S, trial.timestep_s)

    @property
    def ramp_end_s(self) -> float:
        """When the tension reaches the motor's cap [s]."""
        rise = max(self.tension_max - self.tension_0, 0.0) / self.tension_rate
        return self.trial.initial_hold_s + rise

    def tension_at(self, t: float) -> float:
        """The commanded tension [N] (module docstring)."""
        ramp = max(t - self.trial.initial_hold_s, 0.0)
        return min(self.tension_0 + self.tension_rate * ramp, self.tension_max)

    def before(self, t: float):
        adapter = self.adapter
        q, qd = adapter.joint_state()
        tension = self.tension_at(t)
        self._tensions[self.fingers] = tension
        tau = self._tensions @ self.tendon.routing - self.tendon.spring_torque(q)
        tau -= self.tendon.damping * qd
        adapter.set_joint_torques(tau)
        springs = self.tendon.spring_torque(q)[self.joints]
        ideal = float(np.mean((self.r1 * tension - springs) / self.orifice_m))
        if self.water is not None:
            prism = adapter.body_state(_PRISM)
            positions, rotations = adapter.frame_poses()
            frames = (positions[self.fingers], rotations[self.fingers])
            self.water.apply(adapter, prism, quat_to_matrix(prism.quat_wxyz), frames)
            self.suction_sum_n += float(self.water.suction_n.mean())
        return tension, ideal

    def after(self, step: int, t: float, inputs, prism) -> Stop | None:
        tension, ideal = inputs
        pads = pad_squeezes_n(self.adapter.contacts(), self.links)
        p = np.asarray(prism.position_m) - self.start_m
        self.squeezes.append(float(pads.mean()))
        self.imbalance.append(float(abs(pads[0] - pads[1])))
        self.ideals.append(ideal)
        self.tension_log.append(tension)
        self.speeds.append(-float(prism.linear_velocity_ms[1]))  # towards the palm
        self.displacement_m = -float(p[1])
        self._untouched = 0 if pads.max() > 0.0 else self._untouched + 1
        lost = self._untouched >= self._lost_contact_steps
        if self.displacement_m > EJECTION_DISPLACEMENT_M or lost:
            return Stop(
                "ejected",
                "lost contact" if lost else "prism displaced 5 mm towards the palm",
            )
        return None


def run_hand_pinch(trial: HandPinchTrial) -> HandPinchResult:
    """Run one hand pinch; never raises for a simulation that blows up (`diverged`)."""
    wall_start = time.perf_counter()
    scene, hand = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    pinch = _HandPinch(trial, adapter, scene, hand)
    adapter.set_joint_state(pinch.q_pose, np.zeros(len(hand.joint_names)))
    dt = trial.timestep_s
    n_steps = int(round((pinch.ramp_end_s + trial.final_hold_s) / dt))
    run = run_steps(
        adapter, n_steps, dt, pinch.before, pinch.after, watch=_PRISM, start_m=pinch.start_m
    )
    outcome = run.outcome("held")
    nan = math.nan
    ejection = ideal_ejection = held = ideal_held = tension_release = nan
    squeezes = np.asarray(pinch.squeezes)
    if outcome == "held":
        final = max(int(round(trial.final_hold_s / dt)), 1)
        held = float(squeezes[-final:].mean())
        ideal_held = float(np.mean(pinch.ideals[-final:]))
        tension_release = pinch.tension_log[-1]
    elif outcome == "ejected":
        calm = np.flatnonzero(np.asarray(pinch.speeds) <= RELEASE_SPEED_MS)
        release = int(calm[-1]) if calm.size else 0
        if (release + 1) * dt <= trial.initial_hold_s + 1e-12:
            outcome = "ejected_initial"
        ejection = float(squeezes[release])
        ideal_ejection = float(pinch.ideals[release])
        tension_release = pinch.tension_log[release]
    ejected = outcome in ("ejected", "ejected_initial")
    g = finger_geometry()
    prism = scene.body(_PRISM)
    return HandPinchResult(
        vertex_angle_deg=float(trial.vertex_angle_deg),
        condition=trial.condition,
        friction_state=trial.friction_state,
        material=trial.material,
        contact_medium=trial.contact_medium,
        mu=trial.mu,
        critical_angle_deg=math.degrees(float(critical_angle(trial.mu))),
        suction_force_n=trial.suction_force_n,
        side_length_m=g.side_length_m(trial.alpha_rad),
        prism_mass_kg=prism.mass_kg,
        outcome=outcome,
        ejected=ejected,
        ejection_squeeze_n=ejection,
        ideal_ejection_squeeze_n=ideal_ejection,
        held_squeeze_n=held,
        ideal_held_squeeze_n=ideal_held,
        max_squeeze_n=held if outcome == "held" else ejection,
        max_tension_n=pinch.tension_max,
        tension_at_release_n=tension_release,
        predicted_limit_n=predicted_limit_n(trial),
        ejection_time_s=run.steps * dt if ejected else nan,
        prism_displacement_m=pinch.displacement_m,
        mean_suction_n=pinch.suction_sum_n / max(run.steps, 1),
        pad_squeeze_imbalance_n=float(np.max(pinch.imbalance)) if pinch.imbalance else nan,
        **run.columns(adapter, wall_start),
    )
