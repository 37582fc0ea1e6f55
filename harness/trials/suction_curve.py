"""Suction-curve trial: every engine applies the suction force the harness computes (Fig. 5).

Stuart et al., T-RO 2019, Sec. III-B and Fig. 5: the fingertip suction force of eq. (5) as a
function of the gap between the orifice and a flat object. The harness computes that force once
(`harness.model.water.WaterForces`, the same code as the acquisition trials of Sec. IV) and hands
it to
the engine through `apply_force`; this trial checks that the engine really applies it.

Scene: the RSRX hand with straight fingers (every joint at 0, set with `set_joint_state`) and a
free, neutrally buoyant flat plate (40 x 40 x 5 mm, 20 g) whose face lies `gap_m` from the
`left_rear_orifice` along that orifice's outward normal, centred on it. Gravity is on (the plate
is neutrally buoyant, so it feels none), drag is off, nothing touches. One step is run with the
suction of all four orifices applied: the left rear one at `gap_m` (the Fig. 5 curve) and the
other three at their far-field gaps of a few centimetres. The force the engine applied to the
plate is measured as m dv/dt from the plate's COM velocity before and after the step, and
compared with the total force vector the harness handed to `apply_force` for the plate.

Columns: `model_force_n` is eq. (5) at `gap_m` for one orifice (the black dashes of Fig. 5);
`intended_force_n` the norm of the harness's total force on the plate (four orifices);
`applied_force_n` the norm of the engine's m dv/dt; `rel_error` the norm of their vector
difference over `intended_force_n` (a vector check: it bounds the difference of the norms).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from suctionbench.harness.model.geometry import make_body, matrix_to_quat, quat_to_matrix
from suctionbench.harness.model.hand_model import hand_spec
from suctionbench.harness.model.scene import PairFriction, Scene
from suctionbench.harness.model.water import WaterForces
from suctionbench.harness.physics import (
    WATER_DENSITY_KGM3,
    Orifice,
    Pump,
    SuctionModel,
    bernoulli_force,
)
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.perturbation import perturbed
from suctionbench.harness.trials.stepping import DIVERGED, ENGINE_FAILURES
from suctionbench.harness.trials.timestep import resolve_timestep

OUTCOMES = ("ok", "diverged")
MEASURED_FRAME = "left_rear_orifice"
"""The orifice whose gap is swept (Fig. 5 is one fingertip against a flat plate)."""

PLATE_HALF_EXTENTS_M = (0.02, 0.02, 0.0025)
"""Half extents of the plate (40 x 40 x 5 mm); its local z is the orifice normal."""
PLATE_MASS_KG = 0.020
_PLATE = "plate"


@dataclass(frozen=True)
class SuctionCurveTrial:
    """One point of the Fig. 5 curve in one engine: a pure, hashable record.

    Attributes:
        engine: engine name (`adapters.ENGINES`).
        gap_m: distance delta from the orifice centre to the plate face [m] (Fig. 4).
        max_flow_m3s: free-flow pump rate Q_max [m^3/s] (Fig. 5 caption: 2.6 L/min).
        max_force_n: blocked-orifice pull-off force F_max [N] (Fig. 5 caption: 1.2 N).
        pump_scale: factor on both Q_max and F_max (the pump sweep of Fig. 10).
        orifice_diameter_m: orifice diameter d1 [m] (21 mm^2, Sec. III-B).
        pad_width_m: fingertip width d2 [m] (not given by the paper; 16 mm).
        density_kgm3: the water's density rho (eqs. 2, 6).
        timestep_s: time step [s].
        seed: 0 for the nominal trial; another seed starts the free body 1 µm off
            (`harness.trials.perturbation`).
        solver: engine solver overrides, as (key, value) pairs.
    """

    engine: str
    gap_m: float
    max_flow_m3s: float = Pump().max_flow_m3s
    max_force_n: float = Pump().max_force_n
    pump_scale: float = 1.0
    orifice_diameter_m: float = Orifice().diameter_m
    pad_width_m: float = Orifice().pad_width_m
    density_kgm3: float = WATER_DENSITY_KGM3
    timestep_s: float | None = None
    seed: int = 0
    solver: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self):
        resolve_timestep(self)

    def suction_model(self) -> SuctionModel:
        """The fingertip suction law of eq. (5) for this trial's pump and orifice."""
        return rig.suction_model(self)


@dataclass
class SuctionCurveResult:
    """One row: model, harness-intended and engine-applied force at one gap."""

    gap_m: float
    model_force_n: float
    intended_force_n: float
    applied_force_n: float
    rel_error: float
    outcome: str
    harness_gap_m: float
    orifice_force_n: float
    intended_force_vec_n: list[float]
    applied_force_vec_n: list[float]
    engine_version: str
    solver_settings: dict[str, Any]
    wall_time_s: float
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return asdict(self)


@dataclass(frozen=True)
class AnalyticCurve:
    """The model curves of Fig. 5 for plotting, all in N against `gap_m`.

    Attributes:
        gap_m: the gaps [m].
        bernoulli_force_n: eq. (2) at Q_max (inf at gaps <= 0, where it diverges).
        simplified_force_n: eq. (5), F_s,alt (black dashes of Fig. 5).
        transition_distance_m: delta_t of eq. (6), where eq. (5) switches branch.
        max_force_n: F_max, the blocked-orifice value of eq. (5).
    """

    gap_m: np.ndarray
    bernoulli_force_n: np.ndarray
    simplified_force_n: np.ndarray
    transition_distance_m: float
    max_force_n: float


def analytic_curve(gap_m: np.ndarray, model: SuctionModel) -> AnalyticCurve:
    """Eqs. (2), (5) and (6) of Sec. III-B over an array of gaps, for plotting Fig. 5.

    Args:
        gap_m: gaps delta [m] (any shape; <= 0 means the orifice is blocked).
        model: the suction law (pump, orifice, density).

    Returns:
        The curves, each of the shape of `gap_m`.
    """
    gap = np.asarray(gap_m, dtype=float)
    pump, orifice = model.pump, model.orifice
    safe = np.where(gap > 0.0, gap, 1.0)
    bernoulli = bernoulli_force(
        pump.max_flow_m3s, safe, orifice.diameter_m, orifice.pad_width_m, model.density_kgm3
    )
    return AnalyticCurve(
        gap_m=gap,
        bernoulli_force_n=np.where(gap > 0.0, bernoulli, np.inf),
        simplified_force_n=np.asarray(model.force(gap), dtype=float),
        transition_distance_m=model.transition_distance_m,
        max_force_n=pump.max_force_n,
    )


def build_scene(trial: SuctionCurveTrial) -> Scene:
    """The hand with straight fingers and the plate `gap_m` in front of the left rear orifice.

    The orifice pose at q = 0 comes from Pinocchio (`harness.model.kinematics.ReferenceKinematics`),
    the reference every adapter is tested against.
    """
    from suctionbench.harness.model.kinematics import ReferenceKinematics

    hand = hand_spec()
    frames = ReferenceKinematics(hand.urdf_path).frame_poses({}, (MEASURED_FRAME,))
    position, rotation = frames[0][0], frames[1][0]
    normal = rotation[:, 2]
    centre = position + (trial.gap_m + PLATE_HALF_EXTENTS_M[2]) * normal
    plate = make_body(
        _PLATE,
        "box",
        {"half_extents_m": PLATE_HALF_EXTENTS_M},
        PLATE_MASS_KG,
        position_m=perturbed(centre, trial, plane_normal=normal),
        quat_wxyz=matrix_to_quat(rotation),
        neutrally_buoyant=True,
    )
    return Scene(
        bodies=(plate,),
        hand=hand,
        timestep_s=trial.timestep_s,
        friction=(PairFriction("hand", _PLATE, 0.5),),
    )


class _RecordingAdapter:
    """Forwards `apply_force` to the adapter and sums what was handed over for one target."""

    def __init__(self, adapter, target: str):
        self._adapter = adapter
        self._target = target
        self.force_n = np.zeros(3)

    def apply_force(self, target, force_n, point_m, torque_nm=None) -> None:
        if target == self._target:
            self.force_n = self.force_n + np.asarray(force_n, dtype=float)
        self._adapter.apply_force(target, force_n, point_m, torque_nm)


def run_suction_curve(trial: SuctionCurveTrial) -> SuctionCurveResult:
    """Run one suction step on the plate and measure the engine's force (Fig. 5).

    One step, not the trials' stepping loop (`harness.trials.stepping`): the engine's force is
    measured across that step, and a blow-up is a non-finite m dv/dt. Never raises for a
    simulation that blows up: the outcome is then `diverged`.
    """
    wall_start = time.perf_counter()
    model = trial.suction_model()
    model_force = float(model.force(trial.gap_m))
    scene = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    hand = scene.hand
    zeros = np.zeros(len(hand.joint_names))
    adapter.set_joint_state(zeros, zeros.copy())
    body = scene.body(_PLATE)
    water = WaterForces(body, hand.distal_link_names, model, drag=False)
    recorder = _RecordingAdapter(adapter, _PLATE)
    nan3 = [math.nan] * 3
    outcome, message = "ok", ""
    applied = np.full(3, math.nan)
    try:
        before = adapter.body_state(_PLATE)
        frames = adapter.frame_poses()
        water.apply(recorder, before, quat_to_matrix(before.quat_wxyz), frames)
        adapter.step()
        after = adapter.body_state(_PLATE)
        applied = (
            body.mass_kg
            * (np.asarray(after.linear_velocity_ms) - np.asarray(before.linear_velocity_ms))
            / trial.timestep_s
        )
        if adapter.diverged() or not np.all(np.isfinite(applied)):
            outcome, message = DIVERGED, "non-finite plate state after the step"
    except ENGINE_FAILURES as exc:
        outcome, message = DIVERGED, f"engine failure: {exc}"
    intended = recorder.force_n
    intended_norm = float(np.linalg.norm(intended))
    ok = outcome == "ok"
    applied_norm = float(np.linalg.norm(applied)) if ok else math.nan
    rel_error = (
        float(np.linalg.norm(applied - intended)) / intended_norm
        if ok and intended_norm > 0.0
        else math.nan
    )
    return SuctionCurveResult(
        gap_m=float(trial.gap_m),
        model_force_n=model_force,
        intended_force_n=intended_norm,
        applied_force_n=applied_norm,
        rel_error=rel_error,
        outcome=outcome,
        harness_gap_m=float(water.gap_m[0]),
        orifice_force_n=float(water.suction_n[0]),
        intended_force_vec_n=[float(x) for x in intended],
        applied_force_vec_n=[float(x) for x in applied] if ok else nan3,
        engine_version=adapter.engine_version(),
        solver_settings=adapter.solver_settings(),
        wall_time_s=time.perf_counter() - wall_start,
        message=message,
    )


def suction_curve_rows(engine: str, gaps_m, **params) -> list[dict[str, Any]]:
    """Rows of `run_suction_curve` over several gaps (other record fields by keyword)."""
    return [
        run_suction_curve(SuctionCurveTrial(engine, float(g), **params)).to_dict() for g in gaps_m
    ]


__all__ = [
    "OUTCOMES",
    "AnalyticCurve",
    "SuctionCurveResult",
    "SuctionCurveTrial",
    "analytic_curve",
    "build_scene",
    "run_suction_curve",
    "suction_curve_rows",
]
