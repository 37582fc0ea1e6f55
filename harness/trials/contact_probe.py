"""Contact probe: the fingertip pad pressed on a plate or on the 48 mm tube with a set force.

A diagnostic of each engine's contact compliance, not a result of the paper. Where
the pad rests decides the gap of eq. (5) (Stuart et al., T-RO 2019, Sec. III-B, Fig. 4): with
the orifice sealed (gap <= 0) the suction is the blocked F_max, at 0.2 mm it is already lower,
so a contact that rests a fraction of a millimetre off, or in, the surface changes the suction
an engine's grasp feels. This trial measures that resting gap and the pad's contact stiffness.

Scene: the friction trial's pad (`harness.trials.friction`: a free box 16 x 30 x 10 mm, 7 g,
neutrally buoyant) with its orifice at the centre of its bottom face, outward normal the pad's
-z, resting on
    * `plate`: the friction trial's fixed plate, top face at z = 0 (`friction.build_scene`);
    * `tube`: a fixed 48 mm PVC tube (Sec. IV-A's tube; radius 24 mm, 0.2 m long) with its
      axis along x and its top line at z = R, under the pad's 16 mm width (the pad's 30 mm
      length runs round the tube, as a fingertip's does).
The pad starts touching (gap 0). Gravity is felt by no body (the pad is neutrally buoyant, the
plate and tube fixed), so the only load is the press `normal_force_n` along -z at the pad's COM.
The rig is a guide that keeps the pad level, as a probe on a linear stage is: a critically
damped angular spring-damper torque (20 Hz for the pad's roll inertia) about the level pose. A
flat pad on the tube's crown is a board on a cylinder: stable, but free to rock without damping
(DART and Klamp't were still rocking at 0.04-0.09 m/s after 0.3 s without the guide; with it,
DART's line contact on the tube still pitched at 0.6 mm/s after 0.3 s and was still by 1 s, so
each phase lasts 0.6 s). At rest
the guide's torque is zero, so it adds nothing to the normal load.

Phases: the press N is held for `hold_time_s` (settled: the row's `settle_speed_ms` is the
pad's speed at its end), then N (1 + `perturbation`) for another `hold_time_s`. Measured at the
end of each phase, from the pad's pose as the engine reports it (`body_state`), against the
analytic surfaces (no engine contact depth is used; Klamp't's padding and MuJoCo's margins are
thus seen through where the true surfaces end up):
    resting_gap_m             the signed distance from the orifice to the surface (plate: z of
                              the orifice; tube: distance to the axis minus R): eq. (5)'s gap;
    penetration_m             the depth of the pad's deepest bottom-face point below the surface
                              (positive when in it; plate: the lowest of the face's corners;
                              tube: the face's lowest point over the line x = x_orifice, sampled);
    normal_stiffness_n_per_m  N perturbation / (penetration after - penetration before): the
                              pad's effective stiffness dF/d(penetration) at N (inf when the
                              penetration did not change by a nanometre: a rigid contact);
    suction_at_rest_n         eq. (5) at `resting_gap_m` (F_max at a gap <= 0);
    contact_force_n           the sum of the engine's reported normal contact forces on the pad
                              (a check: equals N when the pad is static).
Outcomes: `static` (speed under `STATIC_SPEED_MS` at the end of the first phase), `moving`,
`diverged` (NaN, runaway or an engine failure).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from suctionbench.harness.model.geometry import make_body, quat_to_matrix
from suctionbench.harness.model.scene import PairFriction, Scene
from suctionbench.harness.physics import WATER_DENSITY_KGM3, Orifice, Pump, SuctionModel
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.divergence import blew_up
from suctionbench.harness.trials.friction import (
    PAD_HALF_EXTENTS_M,
    PAD_MASS_KG,
    PLATE_HALF_EXTENTS_M,
)
from suctionbench.harness.trials.stepping import DIVERGED, ENGINE_FAILURES
from suctionbench.harness.trials.timestep import resolve_timestep

OUTCOMES = ("static", "moving", "diverged")
SURFACES = ("plate", "tube")
TUBE_RADIUS_M = 0.024
"""The 48 mm PVC tube of Sec. IV-A."""
TUBE_LENGTH_M = 0.2
PAD_TUBE_MU = 0.5
"""The pad-surface μ: it only keeps the pad from sliding off the tube's crown (a pure press
feels no tangential force at rest); not a Table I value."""
STATIC_SPEED_MS = 1e-4
_GUIDE_RATE_RADS = 2.0 * math.pi * 20.0
_PAD_INERTIA_X_KGM2 = PAD_MASS_KG * (PAD_HALF_EXTENTS_M[1] ** 2 + PAD_HALF_EXTENTS_M[2] ** 2) / 3
GUIDE_STIFFNESS_NM_PER_RAD = _PAD_INERTIA_X_KGM2 * _GUIDE_RATE_RADS**2
"""The guide's angular stiffness: the pad rocks at 20 Hz about x (its long axis's roll), well
below 1 / dt, and is critically damped (`GUIDE_DAMPING_NMS_PER_RAD`)."""
GUIDE_DAMPING_NMS_PER_RAD = 2.0 * _PAD_INERTIA_X_KGM2 * _GUIDE_RATE_RADS
_FACE_SAMPLES = 61
_PAD = "pad"
_SURFACE = "surface"


@dataclass(frozen=True)
class ContactProbeTrial:
    """One press of the pad on one surface in one engine: a pure, hashable record.

    Attributes:
        engine: engine name (`adapters.ENGINES`).
        surface: `plate` or `tube` (module docstring).
        normal_force_n: the press N along -z at the pad's COM [N].
        perturbation: the relative step of N for the stiffness (N (1 + perturbation)).
        hold_time_s: duration of each phase [s].
        max_flow_m3s, max_force_n, orifice_diameter_m, pad_width_m, density_kgm3: eq. (5)'s
            pump, orifice and medium, for `suction_at_rest_n` (Sec. III-B values by default).
        timestep_s: time step [s].
        seed: kept for the record schema; the trial draws no random numbers.
        solver: engine solver overrides, as (key, value) pairs.
    """

    engine: str
    surface: str
    normal_force_n: float = 1.0
    perturbation: float = 0.1
    hold_time_s: float = 0.6
    max_flow_m3s: float = Pump().max_flow_m3s
    max_force_n: float = Pump().max_force_n
    orifice_diameter_m: float = Orifice().diameter_m
    pad_width_m: float = Orifice().pad_width_m
    density_kgm3: float = WATER_DENSITY_KGM3
    timestep_s: float | None = None
    seed: int = 0
    solver: tuple[tuple[str, Any], ...] = ()
    skin_stiffness_n_per_m: float | None = None
    skin_damping_ratio: float | None = None

    def __post_init__(self):
        resolve_timestep(self)
        if (self.skin_stiffness_n_per_m is None) != (self.skin_damping_ratio is None):
            raise ValueError("a skin needs both its stiffness and its damping ratio")
        if self.surface not in SURFACES:
            raise ValueError(f"unknown surface {self.surface!r}; valid: {', '.join(SURFACES)}")
        if not (self.normal_force_n > 0.0 and self.perturbation > 0.0 and self.hold_time_s > 0.0):
            raise ValueError("normal_force_n, perturbation and hold_time_s must be > 0")

    def suction_model(self) -> SuctionModel:
        """Eq. (5) for this trial's pump and orifice (no pump scaling)."""
        pump = Pump(self.max_flow_m3s, self.max_force_n)
        orifice = Orifice(self.orifice_diameter_m, self.pad_width_m)
        return SuctionModel(pump, orifice, density_kgm3=self.density_kgm3)


@dataclass
class ContactProbeResult:
    """One row: where the pad rests under N and how stiff its contact is."""

    surface: str
    normal_force_n: float
    resting_gap_m: float
    penetration_m: float
    normal_stiffness_n_per_m: float
    suction_at_rest_n: float
    contact_force_n: float
    perturbed_penetration_m: float
    settle_speed_ms: float
    pad_position_m: list[float]
    pad_quat_wxyz: list[float]
    outcome: str
    sim_time_s: float
    steps: int
    wall_time_s: float
    engine_version: str
    solver_settings: dict[str, Any]
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return asdict(self)


def build_scene(trial: ContactProbeTrial) -> Scene:
    """The fixed surface (plate top at z = 0, or the tube's top line at z = R) and the pad
    resting on it, touching, its bottom face level."""
    hz = PAD_HALF_EXTENTS_M[2]
    if trial.surface == "plate":
        surface = make_body(
            _SURFACE,
            "box",
            {"half_extents_m": PLATE_HALF_EXTENTS_M},
            1.0,
            position_m=(0.0, 0.0, -PLATE_HALF_EXTENTS_M[2]),
            fixed=True,
        )
        top_m = 0.0
    else:
        half = math.sqrt(0.5)
        surface = make_body(
            _SURFACE,
            "cylinder",
            {"radius_m": TUBE_RADIUS_M, "length_m": TUBE_LENGTH_M},
            1.0,
            quat_wxyz=(half, 0.0, half, 0.0),  # local z (the axis) along world x
            fixed=True,
        )
        top_m = TUBE_RADIUS_M
    pad = make_body(
        _PAD,
        "box",
        {"half_extents_m": PAD_HALF_EXTENTS_M},
        PAD_MASS_KG,
        position_m=(0.0, 0.0, top_m + hz),
        neutrally_buoyant=True,
    )
    return Scene(
        bodies=(surface, pad),
        timestep_s=trial.timestep_s,
        friction=(PairFriction(_PAD, _SURFACE, PAD_TUBE_MU),),
    )


def orifice_pose(position_m, quat_wxyz) -> tuple[np.ndarray, np.ndarray]:
    """The orifice's world position (bottom-face centre) and outward normal (the pad's -z)."""
    rotation = quat_to_matrix(np.asarray(quat_wxyz, dtype=float))
    normal = -rotation[:, 2]
    return np.asarray(position_m, dtype=float) + PAD_HALF_EXTENTS_M[2] * normal, normal


def surface_distance(surface: str, points_m: np.ndarray) -> np.ndarray:
    """Signed distance of world points to the surface (negative inside it)."""
    p = np.atleast_2d(np.asarray(points_m, dtype=float))
    if surface == "plate":
        return p[:, 2]
    return np.hypot(p[:, 1], p[:, 2]) - TUBE_RADIUS_M  # axis: the world x axis


def orifice_gap_m(surface: str, position_m, quat_wxyz) -> float:
    """The analytic gap at the orifice: its signed distance to the surface (eq. 5's delta)."""
    point, _ = orifice_pose(position_m, quat_wxyz)
    return float(surface_distance(surface, point)[0])


def penetration_depth_m(surface: str, position_m, quat_wxyz) -> float:
    """Depth of the pad's deepest bottom-face point in the surface (module docstring)."""
    rotation = quat_to_matrix(np.asarray(quat_wxyz, dtype=float))
    hx, hy, hz = PAD_HALF_EXTENTS_M
    if surface == "plate":
        local = np.array([[sx * hx, sy * hy, -hz] for sx in (-1, 1) for sy in (-1, 1)])
    else:  # the face's line across the tube, through the orifice (the contact line's section)
        ys = np.linspace(-hy, hy, _FACE_SAMPLES)
        local = np.column_stack([np.zeros_like(ys), ys, np.full_like(ys, -hz)])
    world = np.asarray(position_m, dtype=float) + local @ rotation.T
    return float(-np.min(surface_distance(surface, world)))


def _level_torque_nm(quat_wxyz, angular_velocity_rads) -> np.ndarray:
    """The rig's guide: a spring-damper torque that holds the pad level (module docstring)."""
    w, x, y, z = (float(c) for c in quat_wxyz)
    if w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    vec = np.array([x, y, z])
    sin_half = float(np.linalg.norm(vec))
    angle = 2.0 * math.atan2(sin_half, w)
    rotvec = vec * (angle / sin_half) if sin_half > 1e-15 else 2.0 * vec
    return -GUIDE_STIFFNESS_NM_PER_RAD * rotvec - GUIDE_DAMPING_NMS_PER_RAD * np.asarray(
        angular_velocity_rads, dtype=float
    )


class _Press:
    """Holds the press for a number of steps; keeps the pad's last state."""

    def __init__(self, adapter):
        self.adapter = adapter
        self.steps = 0
        self.state = adapter.body_state(_PAD)

    def hold(self, force_n: float, n_steps: int, start_m: np.ndarray) -> str | None:
        """Press with `force_n` for `n_steps`; a message when the state blew up, else None."""
        force = np.array([0.0, 0.0, -force_n])
        for _ in range(n_steps):
            s = self.state
            torque = _level_torque_nm(s.quat_wxyz, s.angular_velocity_rads)
            self.adapter.apply_force(_PAD, force, np.asarray(s.position_m), torque)
            self.adapter.step()
            self.steps += 1
            self.state = self.adapter.body_state(_PAD)
            if blew_up(self.adapter, self.state, start_m):
                return "non-finite or runaway pad state"
        return None


def _contact_force_n(adapter) -> float:
    return float(sum(c.normal_force_n for c in adapter.contacts() if _PAD in (c.body_a, c.body_b)))


def run_contact_probe(trial: ContactProbeTrial) -> ContactProbeResult:
    """Run one press (two phases) and measure the resting gap and stiffness; never raises for
    a simulation that blows up (`diverged`)."""
    if trial.skin_stiffness_n_per_m is not None:
        from suctionbench.harness.trials.skin_probe import run_skin_probe

        return run_skin_probe(trial)
    wall_start = time.perf_counter()
    scene = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    n_steps = int(math.ceil(trial.hold_time_s / trial.timestep_s))
    start_m = np.asarray(scene.body(_PAD).position_m, dtype=float)
    press = _Press(adapter)
    nan = math.nan
    gap = depth = depth_1 = stiffness = contact = speed = nan
    outcome, message = DIVERGED, ""
    try:
        message = press.hold(trial.normal_force_n, n_steps, start_m)
        if message is None:
            s = press.state
            gap = orifice_gap_m(trial.surface, s.position_m, s.quat_wxyz)
            depth = penetration_depth_m(trial.surface, s.position_m, s.quat_wxyz)
            speed = float(np.linalg.norm(s.linear_velocity_ms))
            contact = _contact_force_n(adapter)
            pose = (list(map(float, s.position_m)), list(map(float, s.quat_wxyz)))
            step_n = trial.normal_force_n * trial.perturbation
            message = press.hold(trial.normal_force_n + step_n, n_steps, start_m)
        if message is None:
            s = press.state
            depth_1 = penetration_depth_m(trial.surface, s.position_m, s.quat_wxyz)
            moved = depth_1 - depth
            stiffness = step_n / moved if abs(moved) > 1e-9 else math.inf
            outcome, message = ("static", "") if speed < STATIC_SPEED_MS else ("moving", "")
    except ENGINE_FAILURES as exc:
        outcome, message = DIVERGED, f"engine failure: {exc}"
    if outcome == DIVERGED:
        s = press.state
        pose = (list(map(float, s.position_m)), list(map(float, s.quat_wxyz)))
    suction = float(trial.suction_model().force(gap)) if math.isfinite(gap) else nan
    return ContactProbeResult(
        surface=trial.surface,
        normal_force_n=float(trial.normal_force_n),
        resting_gap_m=gap,
        penetration_m=depth,
        normal_stiffness_n_per_m=stiffness,
        suction_at_rest_n=suction,
        contact_force_n=contact,
        perturbed_penetration_m=depth_1,
        settle_speed_ms=speed,
        pad_position_m=pose[0],
        pad_quat_wxyz=pose[1],
        outcome=outcome,
        sim_time_s=float(adapter.time_s),
        steps=press.steps,
        wall_time_s=time.perf_counter() - wall_start,
        engine_version=adapter.engine_version(),
        solver_settings=adapter.solver_settings(),
        message=message or "",
    )


__all__ = [
    "OUTCOMES",
    "SURFACES",
    "ContactProbeResult",
    "ContactProbeTrial",
    "build_scene",
    "orifice_gap_m",
    "penetration_depth_m",
    "run_contact_probe",
    "surface_distance",
]
