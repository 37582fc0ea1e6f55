"""The contact probe with the orifice's skin: the fingertip on a linear stage, its pad on the
skin, pressed on the plate or on the 48 mm tube (`harness.trials.contact_probe`, docs/skin.md).

The probe without the skin presses a free 7 g pad whose compliance is the engine's contact
alone. With the skin the pad is part of a rig, `hand_description/skin_probe.urdf.xacro`: a
block on a vertical stage joint, the 2 mm skin pad under it on a prismatic joint with the
harness's spring-damper (`harness.model.skin`), the orifice at the centre of the pad's face.
The stage keeps the fingertip level, so no guide torque is needed. The press N acts on the
stage joint; each phase is held for `hold_time_s`, N then N (1 + `perturbation`).

Measured at the end of each phase, as in the probe without the skin:
    resting_gap_m             the orifice's signed distance to the analytic surface (eq. 5);
    penetration_m             the depth of the pad face's deepest point in the surface;
    normal_stiffness_n_per_m  N perturbation / (the stage's descent between the phases): the
                              fingertip's stiffness, skin and contact in series;
    contact_force_n           the engine's normal contact forces on the pad and block;
    settle_speed_ms           the stage's speed at the end of the first phase.
"""

from __future__ import annotations

import math
import time

import numpy as np

from suctionbench.harness.model.geometry import make_body, matrix_to_quat
from suctionbench.harness.model.hand import HandMechanics
from suctionbench.harness.model.hand_model import SKIN_PROBE_STAGE, skin_probe_spec
from suctionbench.harness.model.scene import PairFriction, Scene
from suctionbench.harness.model.skin import Skin
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.contact_probe import (
    _FACE_SAMPLES,
    _SURFACE,
    PAD_HALF_EXTENTS_M,
    PAD_TUBE_MU,
    PLATE_HALF_EXTENTS_M,
    STATIC_SPEED_MS,
    TUBE_LENGTH_M,
    TUBE_RADIUS_M,
    ContactProbeResult,
    surface_distance,
)
from suctionbench.harness.trials.stepping import DIVERGED, ENGINE_FAILURES

_RUNAWAY_M = 0.05


def build_scene(trial) -> tuple[Scene, object]:
    """The fixed surface (as the probe without the skin places it) and the rig touching it."""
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
            quat_wxyz=(half, 0.0, half, 0.0),
            fixed=True,
        )
        top_m = TUBE_RADIUS_M
    hand = skin_probe_spec(top_m)
    scene = Scene(
        bodies=(surface,),
        hand=hand,
        timestep_s=trial.timestep_s,
        friction=(PairFriction("hand", _SURFACE, PAD_TUBE_MU),),
    )
    return scene, hand


def _face_points(position_m: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """World points of the pad's face: its corners (plate) and its line across the tube."""
    hx, hy = PAD_HALF_EXTENTS_M[0], PAD_HALF_EXTENTS_M[1]
    corners = [[sx * hx, sy * hy, 0.0] for sx in (-1, 1) for sy in (-1, 1)]
    ys = np.linspace(-hy, hy, _FACE_SAMPLES)
    line = np.column_stack([np.zeros_like(ys), ys, np.zeros_like(ys)])
    local = np.vstack([corners, line])
    return position_m + local @ rotation.T


def run_skin_probe(trial) -> ContactProbeResult:
    """One press of the skinned fingertip (two phases); never raises for a blow-up."""
    wall_start = time.perf_counter()
    scene, hand = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    n_joints = len(hand.joint_names)
    adapter.set_joint_state(np.zeros(n_joints), np.zeros(n_joints))  # touching, relaxed
    mechanics = HandMechanics.load(
        skin_stiffness_n_per_m=trial.skin_stiffness_n_per_m,
        skin_damping_ratio=trial.skin_damping_ratio,
    )
    skin = Skin(hand, mechanics)
    stage = hand.joint_names.index(SKIN_PROBE_STAGE)
    n_steps = int(math.ceil(trial.hold_time_s / trial.timestep_s))
    steps = 0
    nan = math.nan

    def hold(force_n: float) -> str | None:
        nonlocal steps
        for _ in range(n_steps):
            q, qd = adapter.joint_state()
            tau = np.zeros(n_joints)
            tau[stage] = -force_n
            skin.add_to(tau, q, qd)
            adapter.set_joint_torques(tau)
            adapter.step()
            steps += 1
            q, _ = adapter.joint_state()
            if not np.all(np.isfinite(q)) or abs(q[stage]) > _RUNAWAY_M:
                return "non-finite or runaway stage"
        return None

    def measure():
        q, qd = adapter.joint_state()
        positions, rotations = adapter.frame_poses()
        orifice = positions[0]
        gap = float(surface_distance(trial.surface, orifice[None, :])[0])
        face = _face_points(orifice, rotations[0])
        depth = float(-np.min(surface_distance(trial.surface, face)))
        return q, qd, gap, depth, orifice, rotations[0]

    gap = depth = stiffness = contact = speed = depth_1 = nan
    pose = ([nan] * 3, [nan] * 4)
    outcome, message = DIVERGED, ""
    try:
        message = hold(trial.normal_force_n)
        if message is None:
            q0, qd0, gap, depth, orifice, rotation = measure()
            speed = abs(float(qd0[stage]))
            contact = float(
                sum(
                    c.normal_force_n for c in adapter.contacts() if _SURFACE in (c.body_a, c.body_b)
                )
            )
            pose = (list(map(float, orifice)), list(matrix_to_quat(rotation)))
            step_n = trial.normal_force_n * trial.perturbation
            message = hold(trial.normal_force_n + step_n)
        if message is None:
            q1, _, _, depth_1, _, _ = measure()
            descent = float(q0[stage] - q1[stage])
            stiffness = step_n / descent if abs(descent) > 1e-9 else math.inf
            outcome, message = ("static", "") if speed < STATIC_SPEED_MS else ("moving", "")
    except ENGINE_FAILURES as exc:
        outcome, message = DIVERGED, f"engine failure: {exc}"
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
        steps=steps,
        wall_time_s=time.perf_counter() - wall_start,
        engine_version=adapter.engine_version(),
        solver_settings=adapter.solver_settings(),
        message=message or "",
    )
