"""Pinch-ejection trial: squeezing a triangular prism until it is pushed out (Sec. V-B).

Stuart et al., T-RO 2019, Sec. V-B, eqs. (7)-(8), Figs. 13-15: two straight fingers pinch a
neutrally buoyant triangular object of vertex angle alpha on flat fingertip pads. Above the
critical angle alpha_c = atan(mu) the normal force pushes the object out of the pinch (the
normal force's component -N sin(alpha) of eq. (7) ejects it) and only suction can hold it, up to
the squeeze of `harness.physics.pinch_squeeze_limit`. The experiment (inset of Fig. 15): (1)
close on the object, (2) a gentle ~1 N pinch, (3) the grasp force raised until failure.

Scene (no hand): the prism, its apex towards the palm (-y: the prism of `harness.model.geometry`
rotated by pi about z), centroid at the origin; two free, neutrally buoyant flat pads (boxes
`pad_width_m` x `pad_width_m` x 6 mm, 50 g) flush on the two faces adjacent to the apex, at
mid-face. Gravity is on; every body is neutrally buoyant. Each pad is a fingertip: the harness
presses it with the squeeze F_a along its inward normal at its COM and holds its tangential
position (along the face and along z) and its orientation with a stiff, critically damped PD,
so the pad moves only along its normal, like a finger pressing. The PD is explicit (forces
through `apply_force`), so its gains are set from the time step to keep it well inside the
stability region of the engines' semi-implicit Euler: k dt^2 / m = 0.1 and c = 2 sqrt(k m)
(c dt / m = 0.63); at dt = 1 ms, k = 5000 N/m, c = 31.6 N s/m. The PD force acts at the pad's
face centre, on the contact plane, so that it balances the contact friction without a moment;
the rotational PD uses the same ratios on a pad inertia of 1e-5 kg m^2 (a finger's, not a bare
pad's: k_r = 1 N m/rad, c_r = 6.3e-3 N m s/rad at 1 ms). The tangential compliance that
results (0.2 mm per N) is the finger's; the pad face stays flush.

Friction (decided here): the pad-prism μ is Table I's mean for `material`, `friction_state`
and the medium the contact is in. Without suction that is the trial's `medium` (water: Sec. V-B
compares "with the model predictions using the friction coefficient mean values in Table I").
With suction the contact is under suction flow with the orifice sealed, the condition of Table
I's `suction` row ("in water with suction flow", "mostly blocked flow"), so that row applies
(`friction_under_suction=True`, the default); set it False to keep the water row with suction.
The μ is fixed for the whole trial (static or dynamic, as in the two predictions of Fig. 15).

Suction: `harness.model.water.WaterForces` on the prism, with one orifice frame at each pad's face
centre (z = the pad's outward normal, towards the prism) and no drag (the test is
quasi-static). Where the suction's reaction goes is a modelling choice the paper leaves open,
and it decides which end of eq. (8)'s range F_sc in [0, F_s] the contact sees:
    `suction_reaction="pads"` (default): the reaction acts on the pads (`distal_links` = the
        pad names, as in the acquisition trials), so each pad presses with F_a + F_s and the
        contact normal force is N = F_a + F_s (F_sc = F_s). Eq. (7) then ejects the prism above
        F_a = F_s mu cos(alpha) / (sin(alpha) - mu cos(alpha)) =
        `pinch_squeeze_limit` - F_s (`predicted_limit_full_fsc_n`);
    `suction_reaction="ground"`: the reaction is carried by the hand and arm (the tube), not
        the pad; N = F_a (F_sc = 0), the case Sec. V-B's failure analysis assumes ("failure will
        occur after F_sc reaches 0 N"): eq. (7) gives `pinch_squeeze_limit` itself
        (`predicted_limit_n`).

Sequence: `initial_hold_s` (0.3 s) at `initial_squeeze_n` (the inset's step 2), then F_a ramps
at `ramp_rate_ns` up to `max_squeeze_n` (5.5 N, Sec. II-A), then `final_hold_s` (0.2 s) at the
max. The prism is ejected when it has moved more than 5 mm along +y, or when neither pad has
touched it for two contact samples (10 ms apart). `max_squeeze_n` in the row is the F_a at
the start of the final excursion (the last step before ejection at which the prism's +y speed
was at most 1 mm/s, the slip speed of the friction trial), 0 when that excursion began during
the initial hold, `max_squeeze_n` when never ejected. Before slip the prism creeps at ~0.2 mm/s
while F_a ramps: the pads' tangential compliance taking up the growing friction.

Outcomes: `held`, `ejected` (the excursion began during the ramp or the final hold),
`ejected_initial`, `diverged`.

Engines (defaults, dt = 1 ms, acrylic): MuJoCo and PyBullet follow eq. (7) within the ramp's
resolution; DART's default boxed LCP (`lcp_solver="dantzig"`) gives 0.8-0.9 of the set μ
in this two-sided pinch (alpha_c between 10 and 10.5 deg for μ = 0.20), its `nsgs` solver the
set μ.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from suctionbench.harness.model.geometry import (
    make_body,
    matrix_to_quat,
    prism_vertices_2d,
    quat_to_matrix,
)
from suctionbench.harness.model.scene import PairFriction, Scene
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
SUCTION_REACTIONS = ("pads", "ground")
OUTCOMES = ("held", "ejected", "ejected_initial", "diverged")

PAD_THICKNESS_M = 0.006
PAD_MASS_KG = 0.05
PAD_INERTIA_KGM2 = 1e-5
PD_STIFFNESS_RATIO = 0.1
"""k dt^2 / m of the pads' explicit PD (and k_r dt^2 / I); damping is critical."""
EJECTION_DISPLACEMENT_M = 0.005
RELEASE_SPEED_MS = 1e-3
_CONTACT_SAMPLE_S = 0.010
_PRISM = "prism"
PADS = ("pad_left", "pad_right")


@dataclass(frozen=True)
class PinchTrial(PrismContact):
    """One pinch test (vertex angle x condition x friction state x engine): a hashable record.

    Attributes:
        engine: engine name (`adapters.ENGINES`).
        vertex_angle_deg: alpha, the angle between each side face and the symmetry axis [deg].
        condition: `no_suction` or `suction`.
        friction_state: `static` or `dynamic` (Table I column, fixed for the trial).
        material: `acrylic` or `sandpaper`.
        medium: Table I row without suction (`water`; `air` for a dry check).
        initial_squeeze_n: F_a of the initial hold [N] (Fig. 15 inset: ~1 N).
        actuator_limit_n: largest F_a [N] (Sec. II-A: ~5.5 N pinch).
        ramp_rate_ns: F_a ramp rate after the initial hold [N/s].
        side_length_m: length of the two faces adjacent to the apex [m].
        length_m: extrusion length of the prism [m].
        mass_kg: prism mass [kg] (neutrally buoyant).
        max_flow_m3s, max_force_n, pump_scale, orifice_diameter_m, pad_width_m: the suction
            law (RSRX defaults, Fig. 5); `pad_width_m` is also the pads' width.
        density_kgm3: the water's density rho in the suction law (eqs. 2, 6).
        friction_under_suction: with suction, use Table I's `suction` row (module docstring).
        suction_reaction: `pads` or `ground`, where the suction's reaction acts.
        initial_hold_s: duration of the initial hold [s].
        final_hold_s: duration of the hold at `actuator_limit_n` [s].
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
    side_length_m: float = 0.06
    length_m: float = 0.03
    mass_kg: float = 0.03
    max_flow_m3s: float = Pump().max_flow_m3s
    max_force_n: float = Pump().max_force_n
    pump_scale: float = 1.0
    orifice_diameter_m: float = Orifice().diameter_m
    pad_width_m: float = Orifice().pad_width_m
    density_kgm3: float = WATER_DENSITY_KGM3
    friction_under_suction: bool = True
    suction_reaction: str = "pads"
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
            ("suction_reaction", self.suction_reaction, SUCTION_REACTIONS),
        ):
            if value not in valid:
                raise ValueError(f"unknown {kind} {value!r}; valid: {', '.join(valid)}")
        if not 0.0 < self.vertex_angle_deg < 90.0:
            raise ValueError("vertex_angle_deg must be in (0, 90)")


@dataclass
class PinchResult:
    """One row: the squeeze the pinch held, the outcome and eq. (7)'s predictions."""

    vertex_angle_deg: float
    condition: str
    friction_state: str
    material: str
    contact_medium: str
    mu: float
    critical_angle_deg: float
    suction_reaction: str
    suction_force_n: float
    max_squeeze_n: float
    ejected: bool
    outcome: str
    predicted_limit_n: float
    predicted_limit_full_fsc_n: float
    ejection_time_s: float
    prism_displacement_m: float
    mean_suction_n: float
    pad_tangential_error_m: float
    sim_time_s: float
    steps: int
    wall_time_s: float
    engine_version: str
    solver_settings: dict[str, Any]
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return asdict(self)


def predicted_limits(trial: PinchTrial) -> tuple[float, float]:
    """Eq. (7)'s squeeze limits, clipped to `max_squeeze_n`: F_sc = 0 and F_sc = F_s.

    Returns:
        (`pinch_squeeze_limit(alpha, mu, F_s)`, the same with the contact pressed by the full
        suction, F_s mu cos(alpha) / (sin(alpha) - mu cos(alpha))), both clipped to
        [0, max_squeeze_n]; below alpha_c both are `max_squeeze_n` (any squeeze holds).
    """
    f_s = trial.suction_force_n
    limit = float(pinch_squeeze_limit(trial.alpha_rad, trial.mu, f_s))
    full = limit - f_s if math.isfinite(limit) else limit
    return (
        float(np.clip(limit, 0.0, trial.actuator_limit_n)),
        float(np.clip(full, 0.0, trial.actuator_limit_n)),
    )


def _pad_frames(trial: PinchTrial) -> list[tuple[np.ndarray, np.ndarray]]:
    """World (COM, rotation) of each pad, flush at mid-face; rotation z = inward face normal."""
    corners = prism_vertices_2d(trial.alpha_rad, trial.side_length_m)
    flip = np.diag([-1.0, -1.0])  # the prism rotated by pi about z: apex towards -y
    apex, right, left = (flip @ c for c in corners)
    out = []
    for base in (left, right):  # world -x side first: pad_left
        mid = 0.5 * (apex + base)
        tangent = (base - apex) / np.linalg.norm(base - apex)
        outward = np.array([tangent[1], -tangent[0]])
        if outward @ mid < 0.0:
            outward = -outward
        z_axis = np.array([-outward[0], -outward[1], 0.0])
        x_axis = np.array([tangent[0], tangent[1], 0.0])
        y_axis = np.cross(z_axis, x_axis)
        rotation = np.column_stack([x_axis, y_axis, z_axis])
        com = np.array([mid[0], mid[1], 0.0]) - 0.5 * PAD_THICKNESS_M * z_axis
        out.append((com, rotation))
    return out


def build_scene(trial: PinchTrial) -> Scene:
    """The prism (apex towards -y) and the two pads flush on the faces adjacent to the apex."""
    prism = make_body(
        _PRISM,
        "prism",
        {
            "vertex_angle_rad": trial.alpha_rad,
            "side_length_m": trial.side_length_m,
            "length_m": trial.length_m,
        },
        trial.mass_kg,
        position_m=perturbed((0.0, 0.0, 0.0), trial),
        quat_wxyz=(0.0, 0.0, 0.0, 1.0),
        neutrally_buoyant=True,
    )
    half = 0.5 * trial.pad_width_m
    bodies = []
    for name, (com, rotation) in zip(PADS, _pad_frames(trial), strict=True):
        pad = make_body(
            name,
            "box",
            {"half_extents_m": (half, half, 0.5 * PAD_THICKNESS_M)},
            PAD_MASS_KG,
            position_m=com,
            quat_wxyz=matrix_to_quat(rotation),
            neutrally_buoyant=True,
        )
        bodies.append(dataclasses.replace(pad, inertia_diag_kgm2=(PAD_INERTIA_KGM2,) * 3))
    mu = trial.mu
    return Scene(
        bodies=(*bodies, prism),
        timestep_s=trial.timestep_s,
        friction=(
            PairFriction(PADS[0], _PRISM, mu),
            PairFriction(PADS[1], _PRISM, mu),
            PairFriction(PADS[0], PADS[1], 1.0),
        ),
    )


def rotation_vector(rotation: np.ndarray) -> np.ndarray:
    """Axis times angle (rad, in [0, pi]) of a rotation matrix (the log map), via its quaternion."""
    w, *v = matrix_to_quat(rotation)
    v = np.asarray(v)
    sin_half = float(np.linalg.norm(v))
    if sin_half < 1e-12:
        return 2.0 * v  # first order: the angle is 2 |v|
    return 2.0 * math.atan2(sin_half, w) / sin_half * v


class _PadDrive:
    """One fingertip: squeeze along the pad's normal, explicit PD on everything else."""

    def __init__(self, name: str, com: np.ndarray, rotation: np.ndarray, dt: float):
        self.name = name
        self.com0 = com
        self.rot0 = rotation
        self.normal = rotation[:, 2]
        self.face_offset = 0.5 * PAD_THICKNESS_M
        self.k = PD_STIFFNESS_RATIO * PAD_MASS_KG / (dt * dt)
        self.c = 2.0 * math.sqrt(self.k * PAD_MASS_KG)
        self.k_rot = PD_STIFFNESS_RATIO * PAD_INERTIA_KGM2 / (dt * dt)
        self.c_rot = 2.0 * math.sqrt(self.k_rot * PAD_INERTIA_KGM2)
        self.tangential_error_m = 0.0

    def apply(self, adapter, state, squeeze_n: float) -> np.ndarray:
        """Apply this step's squeeze and PD; returns the face centre (the orifice) and rotation."""
        n = self.normal
        p = np.asarray(state.position_m)
        v = np.asarray(state.linear_velocity_ms)
        err = p - self.com0
        err_t = err - (err @ n) * n
        v_t = v - (v @ n) * n
        self.tangential_error_m = float(np.linalg.norm(err_t))
        rotation = quat_to_matrix(state.quat_wxyz)
        face = p + self.face_offset * rotation[:, 2]
        hold = -self.k * err_t - self.c * v_t
        torque = -self.k_rot * rotation_vector(rotation @ self.rot0.T) - self.c_rot * np.asarray(
            state.angular_velocity_rads
        )
        adapter.apply_force(self.name, squeeze_n * n, p)
        adapter.apply_force(self.name, hold, face, torque)
        return face, rotation


class _PrismOnly:
    """Forwards only the prism's forces: the suction reaction is grounded (`ground`)."""

    def __init__(self, adapter):
        self._adapter = adapter

    def apply_force(self, target, force_n, point_m, torque_nm=None) -> None:
        if target == _PRISM:
            self._adapter.apply_force(target, force_n, point_m, torque_nm)


def _squeeze_at(trial: PinchTrial, t: float) -> float:
    if t < trial.initial_hold_s:
        return trial.initial_squeeze_n
    return min(
        trial.initial_squeeze_n + trial.ramp_rate_ns * (t - trial.initial_hold_s),
        trial.actuator_limit_n,
    )


class _Pinch:
    """The per-step hooks of a pinch test: the pads' squeeze and the prism's suction, then the
    prism's read-back and the ejection rule (module docstring)."""

    def __init__(self, trial: PinchTrial, adapter, scene: Scene):
        dt = trial.timestep_s
        self.trial = trial
        self.adapter = adapter
        self.drives = [
            _PadDrive(name, com, rotation, dt)
            for name, (com, rotation) in zip(PADS, _pad_frames(trial), strict=True)
        ]
        model = trial.suction_model()
        self.water = None
        self.target = adapter
        if model is not None:
            self.water = WaterForces(scene.body(_PRISM), PADS, model, drag=False)
            if trial.suction_reaction == "ground":
                self.target = _PrismOnly(adapter)
        self.start_m = np.asarray(scene.body(_PRISM).position_m, dtype=float)
        self.positions = np.zeros((2, 3))
        self.rotations = np.zeros((2, 3, 3))
        self.suction_sum_n = 0.0
        self.squeezes: list[float] = []
        self.speeds_y: list[float] = []
        self.displacement_m = 0.0
        self._untouched_samples = 0
        self._contact_sample_steps = steps_in(_CONTACT_SAMPLE_S, trial.timestep_s)

    def before(self, t: float) -> float:
        """Squeeze and hold the pads, suction on the prism; returns the squeeze F_a [N]."""
        adapter = self.adapter
        f_a = _squeeze_at(self.trial, t)
        for i, drive in enumerate(self.drives):
            face, rotation = drive.apply(adapter, adapter.body_state(drive.name), f_a)
            self.positions[i] = face
            self.rotations[i] = rotation
        prism = adapter.body_state(_PRISM)
        water = self.water
        if water is not None:
            frames = (self.positions, self.rotations)
            water.apply(self.target, prism, quat_to_matrix(prism.quat_wxyz), frames)
            self.suction_sum_n += float(water.suction_n.mean())
        return f_a

    def after(self, step: int, t: float, f_a: float, prism) -> Stop | None:
        """Record the step; an ejection (5 mm along +y, or contact lost) stops the test."""
        p = np.asarray(prism.position_m) - self.start_m
        v = np.asarray(prism.linear_velocity_ms)
        self.squeezes.append(f_a)
        self.speeds_y.append(float(v[1]))
        self.displacement_m = float(p[1])
        lost = False
        every = self._contact_sample_steps
        if step % every == every - 1:
            touching = any(_PRISM in (c.body_a, c.body_b) for c in self.adapter.contacts())
            self._untouched_samples = 0 if touching else self._untouched_samples + 1
            lost = self._untouched_samples >= 2
        if self.displacement_m > EJECTION_DISPLACEMENT_M or lost:
            in_initial = t + self.trial.timestep_s <= self.trial.initial_hold_s + 1e-12
            return Stop(
                "ejected_initial" if in_initial else "ejected",
                "prism displaced 5 mm along +y" if not lost else "lost contact",
            )
        return None


def run_pinch(trial: PinchTrial) -> PinchResult:
    """Run one pinch test; never raises for a simulation that blows up (`diverged`)."""
    wall_start = time.perf_counter()
    scene = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    dt = trial.timestep_s
    pinch = _Pinch(trial, adapter, scene)
    ramp_s = max(trial.actuator_limit_n - trial.initial_squeeze_n, 0.0) / trial.ramp_rate_ns
    t_end = trial.initial_hold_s + ramp_s + trial.final_hold_s
    n_steps = int(round(t_end / dt))
    run = run_steps(
        adapter, n_steps, dt, pinch.before, pinch.after, watch=_PRISM, start_m=pinch.start_m
    )
    outcome = run.outcome("held")
    held = math.nan
    if outcome == "held":
        held = trial.actuator_limit_n
    elif outcome == "ejected":
        # The runaway began after the last calm step; began during the initial hold: initial.
        calm = np.flatnonzero(np.asarray(pinch.speeds_y) <= RELEASE_SPEED_MS)
        release = int(calm[-1]) + 1 if calm.size else 0
        if release * dt < trial.initial_hold_s:
            outcome = "ejected_initial"
        else:
            held = float(pinch.squeezes[release - 1])
    if outcome == "ejected_initial":
        held = 0.0
    ejected = outcome in ("ejected", "ejected_initial")
    limit, limit_full = predicted_limits(trial)
    return PinchResult(
        vertex_angle_deg=float(trial.vertex_angle_deg),
        condition=trial.condition,
        friction_state=trial.friction_state,
        material=trial.material,
        contact_medium=trial.contact_medium,
        mu=trial.mu,
        critical_angle_deg=math.degrees(float(critical_angle(trial.mu))),
        suction_reaction=trial.suction_reaction,
        suction_force_n=trial.suction_force_n,
        max_squeeze_n=held,
        ejected=ejected,
        outcome=outcome,
        predicted_limit_n=limit,
        predicted_limit_full_fsc_n=limit_full,
        ejection_time_s=run.steps * dt if ejected else math.nan,
        prism_displacement_m=pinch.displacement_m,
        mean_suction_n=pinch.suction_sum_n / max(run.steps, 1),
        pad_tangential_error_m=max(d.tangential_error_m for d in pinch.drives),
        **run.columns(adapter, wall_start),
    )
