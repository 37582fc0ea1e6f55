"""The grasp-acquisition trial of Sec. IV, identical in every engine.

Hand fixed; a neutrally buoyant object placed at (x, y) in the grasping plane (origin at the
palm centre with the object touching the palm, x across the palm, y away from it), optionally
tilted about +x (Sec. IV-D); the tendons close the hand in about 1 s, then hold; the outcome is
classified from contacts and object motion.

The outcome and the paper's success test ("the cylinder will be pulled into the palm",
Sec. IV-D) are `harness.trials.outcome`.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from suctionbench.harness.model.finger_water import FingerWater
from suctionbench.harness.model.geometry import make_body, quat_about_x, quat_to_matrix
from suctionbench.harness.model.hand import HandMechanics, TendonHand
from suctionbench.harness.model.hand_model import FINGERS, hand_spec
from suctionbench.harness.model.placement import start_penetration_m
from suctionbench.harness.model.scene import PairFriction, Scene
from suctionbench.harness.model.skin import Skin
from suctionbench.harness.model.water import WaterForces
from suctionbench.harness.physics import (
    CYLINDER_DRAG_COEFFICIENT,
    WATER_DENSITY_KGM3,
    Orifice,
    Pump,
    SuctionModel,
    friction_coefficient,
)
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.divergence import blew_up
from suctionbench.harness.trials.outcome import OUTCOMES, SUCCESS, classify, palm_face, palm_gap_m
from suctionbench.harness.trials.perturbation import perturbed
from suctionbench.harness.trials.settling import SettleWatch
from suctionbench.harness.trials.stepping import (
    RESUME,
    EndIn,
    Resume,
    Stepped,
    Stop,
    diverged_at,
    run_steps,
    steps_in,
)
from suctionbench.harness.trials.timestep import resolve_timestep

__all__ = ["CONDITIONS", "OUTCOMES", "SUCCESS", "AcquisitionTrial", "TrialResult", "classify"]

CONDITIONS = ("no_hydro", "drag", "drag_suction")
_CONTACT_SAMPLE_S = 0.010
_TIP_SPEED_INTERVAL_S = _CONTACT_SAMPLE_S  # the fingertip speed's finite difference: one sample
_FINAL_WINDOW_S = 0.1


@dataclass(frozen=True)
class ObjectParams:
    """The grasped object: shape, dimensions (SI, by name), mass and buoyancy."""

    shape: str = "cylinder"
    dims: tuple[tuple[str, Any], ...] = (("radius_m", 0.024), ("length_m", 0.1))
    mass_kg: float = 0.110
    neutrally_buoyant: bool = True
    material: str = "acrylic"

    def dims_dict(self) -> dict[str, Any]:
        """The dimensions as a dict."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.dims}

    def half_width_m(self, tilt_deg: float = 0.0) -> float:
        """Extent of the object along y from its centre when placed (touching the palm), with
        its axis (body z) tilted `tilt_deg` about x towards the palm (Sec. IV-D's 5 degrees):
        a tilted tube touches the palm with the rim of one end, r cos(tilt) + (L / 2) sin(tilt)
        from its centre, not with its side."""
        d = self.dims_dict()
        tilt = math.radians(tilt_deg)
        across, along = abs(math.cos(tilt)), abs(math.sin(tilt))
        if self.shape == "sphere":
            return d["radius_m"]
        if self.shape == "cylinder":
            return d["radius_m"] * across + 0.5 * d["length_m"] * along
        if self.shape == "box":
            return d["half_extents_m"][1] * across + d["half_extents_m"][2] * along
        raise ValueError(f"acquisition trials take cylinder, sphere or box, not {self.shape!r}")


@dataclass(frozen=True)
class AcquisitionTrial:
    """One acquisition trial: a pure, hashable record (engine × condition × sweep point)."""

    engine: str
    condition: str = "drag_suction"
    object: ObjectParams = field(default_factory=ObjectParams)
    x_m: float = 0.0
    y_m: float = 0.0
    tilt_deg: float = 0.0
    max_flow_m3s: float = Pump().max_flow_m3s
    max_force_n: float = Pump().max_force_n
    pump_scale: float = 1.0
    orifice_diameter_m: float = Orifice().diameter_m
    pad_width_m: float = Orifice().pad_width_m
    medium: str = "water"
    density_kgm3: float = WATER_DENSITY_KGM3
    drag_coefficient: float = CYLINDER_DRAG_COEFFICIENT
    finger_hydrodynamics: bool = False
    friction_state: str = "static"
    friction_under_suction: bool = False
    timestep_s: float | None = None
    close_time_s: float = 1.0
    hold_time_s: float = 0.5
    end_when_settled: bool = True
    hand_args: tuple[tuple[str, str], ...] = ()
    mechanics: tuple[tuple[str, Any], ...] = ()
    solver: tuple[tuple[str, Any], ...] = ()
    seed: int = 0

    def __post_init__(self):
        resolve_timestep(self)
        if self.condition not in CONDITIONS:
            raise ValueError(
                f"unknown condition {self.condition!r}; valid: {', '.join(CONDITIONS)}"
            )

    def suction_model(self) -> SuctionModel | None:
        """The fingertip suction law of this trial, None without suction."""
        return rig.suction_model(self) if self.condition == "drag_suction" else None


@dataclass
class TrialResult:
    """What one trial produced; flat fields become the columns of `trials.parquet`."""

    outcome: str
    success: bool
    sim_time_s: float
    steps: int
    wall_time_s: float
    final_position_m: list[float]
    finger_contacts: dict[str, int]
    palm_contact: bool
    final_palm_gap_m: float
    final_angular_speed_rads: float
    peak_suction_n: float
    peak_drag_n: float
    engine_version: str
    solver_settings: dict[str, Any]
    closing_time_s: float = math.nan
    peak_fingertip_speed_ms: float = 0.0
    peak_fingertip_speed_time_s: float = math.nan
    max_tension_n: float = math.nan
    settled_at_s: float = math.nan
    start_penetration_m: float = 0.0
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return asdict(self)


def build_scene(trial: AcquisitionTrial) -> tuple[Scene, Any]:
    """The scene of an acquisition trial and the hand description."""
    hand = hand_spec(dict(trial.hand_args))
    obj = trial.object
    centre = perturbed((trial.x_m, obj.half_width_m(trial.tilt_deg) + trial.y_m, 0.0), trial)
    body = make_body(
        "object",
        obj.shape,
        obj.dims_dict(),
        obj.mass_kg,
        position_m=centre,
        quat_wxyz=quat_about_x(math.radians(trial.tilt_deg)),
        neutrally_buoyant=obj.neutrally_buoyant,
    )
    mu = friction_coefficient(obj.material, trial.medium, trial.friction_state)
    scene = Scene(
        bodies=(body,),
        hand=hand,
        timestep_s=trial.timestep_s,
        friction=(PairFriction("hand", "object", mu),),
    )
    return scene, hand


def start_penetration(trial: AcquisitionTrial) -> tuple[float, str | None]:
    """How deep [m] the trial's object starts inside the open hand, and in which link
    (`harness.model.placement` at the pose `build_scene` places it; 0.0 and None when it
    starts clear)."""
    scene, hand = build_scene(trial)
    body = scene.body("object")
    q_open = dict(zip(hand.joint_names, hand.open_pose(), strict=True))
    return start_penetration_m(
        hand.urdf_path, q_open, body.shape, dict(body.dims), body.position_m, body.quat_wxyz
    )


def skin_of(hand, trial: AcquisitionTrial) -> Skin | None:
    """The hand's skin (`harness.model.skin`) under the trial's mechanics; None without one."""
    if not hand.skin_joint_names:
        return None
    return Skin(hand, HandMechanics.load(**dict(trial.mechanics)))


def _finger_of(link: str) -> str | None:
    for finger in FINGERS:
        if link.startswith(finger + "_"):
            return finger
    return None


class HarnessHooks:
    """Everything the harness does in one step before `adapter.step()`, for every engine.

    One read of the engine (`read_state`: joints, object, orifice frames when suction is on);
    joint state -> tendon and spring torques (`harness.model.hand`); object state -> drag and
    suction (`harness.model.water`); optionally the Table I friction rise while an orifice is
    blocked. `bench/step_overhead.py` times exactly this against bare stepping.
    """

    def __init__(self, trial: AcquisitionTrial, adapter, scene: Scene, hand):
        self.adapter = adapter
        self.scene = scene
        mechanics = HandMechanics.load(**dict(trial.mechanics))
        self.tendon = TendonHand(
            hand,
            mechanics,
            closing_time_s=trial.close_time_s,
            timestep_s=trial.timestep_s,
        )

        self.skin = skin_of(hand, trial)
        self.q_open = np.asarray(hand.joint_lower_rad)
        self.water = None
        self.finger_water = None
        if trial.condition != "no_hydro":
            self.water = WaterForces(
                scene.body("object"),
                hand.distal_link_names,
                trial.suction_model(),
                drag=True,
                density_kgm3=trial.density_kgm3,
                drag_coefficient=trial.drag_coefficient,
            )
            if trial.finger_hydrodynamics:
                self.finger_water = FingerWater(hand, density_kgm3=trial.density_kgm3)
        self.suction = self.water is not None and self.water.suction is not None
        self.switch_friction = self.suction and trial.friction_under_suction
        self.mu_water = scene.pair_mu("hand", "object")
        self.mu_suction = friction_coefficient(
            trial.object.material, "suction", trial.friction_state
        )
        self.peak_suction_n = 0.0
        self.peak_drag_n = 0.0
        self._engaged = False

    def __call__(self, t_s: float):
        """Set this step's torques and forces; returns the object state and joint angles."""
        adapter = self.adapter
        q, qd, state, positions, normals = adapter.read_state("object", self.suction)
        tau = self.tendon.torques(t_s, q, qd)
        if self.skin is not None:
            self.skin.add_to(tau, q, qd)
        if self.finger_water is not None:
            links, rotations = adapter.link_poses(self.finger_water.links)
            tau = tau + self.finger_water.torques(links, rotations, qd)
        adapter.set_joint_torques(tau)
        water = self.water
        if water is not None:
            water.apply_at(adapter, state, quat_to_matrix(state.quat_wxyz), positions, normals)
            if water.drag_n > self.peak_drag_n:
                self.peak_drag_n = water.drag_n
            if self.suction:
                peak = water.step_peak_suction_n  # max of this step's `water.suction_n`
                if peak > self.peak_suction_n:
                    self.peak_suction_n = peak
                if self.switch_friction:
                    engaged = water.blocked  # any of this step's `water.gap_m` <= 0
                    if engaged != self._engaged:
                        mu = self.mu_suction if engaged else self.mu_water
                        adapter.set_pair_friction("hand", "object", mu)
                        self._engaged = engaged
        return state, q


def prepare(trial: AcquisitionTrial):
    """Build the engine for a trial, open the hand, and make its per-step hooks."""
    scene, hand = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    adapter.set_joint_state(hand.open_pose(), np.zeros(len(hand.joint_names)))
    return adapter, HarnessHooks(trial, adapter, scene, hand)


class _ContactSamples:
    """The `after` hook of an acquisition trial: one contact sample (module docstring).

    Taken every 10 ms and at every step of the final 0.1 s: the object's state before the
    step is checked for a blow-up, then the tendon excursions (for the closing time), the
    fingertip speed (over 10 ms throughout, `_tip_speed`), and the links touching the object
    (those of the final window decide the outcome). The intervals are in seconds: the steps
    they span follow the trial's time step.

    With `settle`, a grasp at rest (`harness.trials.settling`) starts the final window at once:
    the sample returns `EndIn(final_window_steps)`; one that moves during that window returns
    `RESUME`, and the trial runs its full hold.
    """

    def __init__(
        self,
        adapter,
        hooks: HarnessHooks,
        dt_s: float,
        final_from_step: int,
        settle: SettleWatch | None = None,
        final_window_steps: int = 0,
    ):
        self.adapter = adapter
        self.hooks = hooks
        self.dt_s = dt_s
        self.final_from_step = final_from_step
        self._full_final_from_step = final_from_step
        self._early = False
        self.settle = settle
        self.final_window_steps = final_window_steps
        self.start_m = np.asarray(hooks.scene.body("object").position_m)
        self.ever_touched = False
        self.touching: dict[str, set[str]] = {}
        self.palm = False
        self.excursions: list[tuple[float, np.ndarray]] = []
        self.peak_tip_speed_ms = 0.0
        self.peak_tip_time_s = math.nan
        self.tip_speed_steps = steps_in(_TIP_SPEED_INTERVAL_S, dt_s)
        self._last_tips, self._last_tip_step = None, 0

    def __call__(self, step: int, t: float, inputs, _after) -> Stop | EndIn | Resume | None:
        adapter, hooks = self.adapter, self.hooks
        state, q = inputs  # the hooks' reading, before the step (the loop watches no body)
        if blew_up(adapter, state, self.start_m):
            return diverged_at(t)
        self.excursions.append((t, hooks.tendon.routing @ (q - hooks.q_open)))
        tip_speed = None
        if self._last_tips is None or step - self._last_tip_step >= self.tip_speed_steps:
            tip_speed = self._tip_speed(step, t)
        contacts = _object_contacts(adapter.contacts())
        if contacts:
            self.ever_touched = self.ever_touched or any(_finger_of(c) for c in contacts)
        if step >= self.final_from_step:
            for link in contacts:
                finger = _finger_of(link)
                if finger is not None:
                    self.touching.setdefault(finger, set()).add(link)
                elif link == "palm":
                    self.palm = True
            if self._early:
                return self._still_settled(state, tip_speed, contacts)
        elif self.settle is not None and tip_speed is not None:
            return self._settled(step, state, tip_speed, contacts)
        return None

    @staticmethod
    def _grip_and_motion(state, contacts: set[str]) -> tuple[frozenset[str], bool, float, float]:
        """The fingers (and "palm") touching, whether both sides do, the object's speeds."""
        fingers = {f for f in map(_finger_of, contacts) if f is not None}
        grip = frozenset(fingers | ({"palm"} & contacts))
        both_sides = len({f.split("_")[0] for f in fingers}) == 2
        speed = float(np.linalg.norm(state.linear_velocity_ms))
        spin = float(np.linalg.norm(state.angular_velocity_rads))
        return grip, both_sides, speed, spin

    def _settled(self, step: int, state, tip_speed_ms: float, contacts: set[str]) -> EndIn | None:
        """One sample of the settle test; `EndIn` when the grasp is at rest (its docstring)."""
        grip, both_sides, speed, spin = self._grip_and_motion(state, contacts)
        tensions = self.hooks.tendon.tension_n.tolist()
        if self.settle.sample(speed, spin, tip_speed_ms, grip, both_sides, tensions):
            self.final_from_step, self._early = step + 1, True
            return EndIn(self.final_window_steps)
        return None

    def _still_settled(self, state, tip_speed_ms: float | None, contacts: set[str]):
        """A step of an early final window: None while the grasp stays settled, else `RESUME`
        with the full hold's final window restored and no further early end."""
        grip, _, speed, spin = self._grip_and_motion(state, contacts)
        if self.settle.still(speed, spin, tip_speed_ms, grip):
            return None
        self.touching, self.palm = {}, False
        self.final_from_step, self._early, self.settle = self._full_final_from_step, False, None
        return RESUME

    def _tip_speed(self, step: int, t: float) -> float:
        """The fastest fingertip's speed over the last `tip_speed_steps` steps (10 ms).

        Always over the same interval, in the final window too, where
        contacts are sampled every step: a one-step difference there measures a contact's
        one-step pop (DART: a fingertip jumping 1.5 mm in one step of a held grasp reads
        1.5 m/s), not the fingers' motion (docs/faithful_acquisition.md, sec. 1).
        """
        tips = self.adapter.frame_poses()[0]
        if self._last_tips is not None:
            speed = float(np.sqrt(((tips - self._last_tips) ** 2).sum(axis=1).max()))
            speed /= (step - self._last_tip_step) * self.dt_s
            if speed > self.peak_tip_speed_ms:
                self.peak_tip_speed_ms, self.peak_tip_time_s = speed, t
        else:
            speed = math.inf  # no interval yet: not known to be at rest
        self._last_tips, self._last_tip_step = tips.copy(), step
        return speed


def _recorded(hooks: HarnessHooks, recorder):
    """The hooks followed by the recorder's sample of the step (`harness.logs.mcap`)."""
    adapter, water = hooks.adapter, hooks.water

    def before(t: float):
        state, q = inputs = hooks(t)
        recorder.record(t, adapter, state, water)
        return inputs

    return before


def _not_a_start(trial: AcquisitionTrial, depth_m: float, link: str, wall_start: float):
    """The result of a trial whose object starts inside the open hand: `starts_inside_hand`,
    decided before any step (`harness.model.placement`), the same in every engine."""
    adapter, hooks = prepare(trial)  # for the engine's version and settings; nothing steps
    columns = Stepped(last_step=-1, dt_s=trial.timestep_s).columns(adapter, wall_start)
    columns["message"] = f"starts {depth_m * 1e3:.2f} mm inside {link}"
    start = hooks.scene.body("object").position_m
    return TrialResult(
        outcome="starts_inside_hand",
        success=False,
        final_position_m=[float(x) for x in start],
        finger_contacts={finger: 0 for finger in FINGERS},
        palm_contact=False,
        final_palm_gap_m=math.nan,
        final_angular_speed_rads=0.0,
        peak_suction_n=0.0,
        peak_drag_n=0.0,
        max_tension_n=hooks.tendon.max_tension_n,
        start_penetration_m=depth_m,
        **columns,
    )


def run_acquisition(trial: AcquisitionTrial, recorder=None) -> TrialResult:
    """Run one acquisition trial; never raises for a simulation that blows up. A trial whose
    object starts inside the open hand is not run (`starts_inside_hand`)."""
    wall_start = time.perf_counter()
    depth_m, link = start_penetration(trial)
    if link is not None:
        return _not_a_start(trial, depth_m, link, wall_start)
    adapter, hooks = prepare(trial)
    dt = trial.timestep_s
    n_steps = int(round((trial.close_time_s + trial.hold_time_s) / dt))
    final_window = steps_in(_FINAL_WINDOW_S, dt)
    sample_every = steps_in(_CONTACT_SAMPLE_S, dt)
    settle = None
    if trial.end_when_settled:
        settle = SettleWatch(sample_every * dt, hooks.tendon.max_tension_n)
    samples = _ContactSamples(adapter, hooks, dt, n_steps - final_window, settle, final_window)
    run = run_steps(
        adapter,
        n_steps,
        dt,
        hooks if recorder is None else _recorded(hooks, recorder),
        samples,
        sample_every=sample_every,
        final_steps=final_window,
    )
    if run.steps == 0:  # close + hold under half a step: no step ran, the row counts one
        run = dataclasses.replace(run, last_step=0)
    final = adapter.body_state("object")
    with np.errstate(over="ignore", invalid="ignore"):  # a blown-up state is an outcome
        speed = float(np.linalg.norm(final.linear_velocity_ms))
        spin = float(np.linalg.norm(final.angular_velocity_rads))
    diverged = run.diverged or not np.all(np.isfinite(final.position_m))
    touching = samples.touching
    gap = math.nan
    if not diverged:
        body = hooks.scene.body("object")
        gap = palm_gap_m(
            body.shape,
            dict(body.dims),
            final.position_m,
            quat_to_matrix(final.quat_wxyz),
            palm_face(hooks.scene.hand.urdf_path),
        )
    outcome = classify(diverged, speed, spin, touching, samples.palm, gap, samples.ever_touched)
    return TrialResult(
        outcome=outcome,
        success=outcome in SUCCESS,
        final_position_m=[float(x) for x in final.position_m],
        finger_contacts={finger: len(touching.get(finger, ())) for finger in FINGERS},
        palm_contact=samples.palm,
        final_palm_gap_m=gap,
        final_angular_speed_rads=spin,
        peak_suction_n=hooks.peak_suction_n,
        peak_drag_n=hooks.peak_drag_n,
        closing_time_s=_closing_time(samples.excursions),
        peak_fingertip_speed_ms=samples.peak_tip_speed_ms,
        peak_fingertip_speed_time_s=samples.peak_tip_time_s,
        max_tension_n=hooks.tendon.max_tension_n,
        settled_at_s=run.decided_at_s,
        **run.columns(adapter, wall_start),
    )


def _closing_time(excursions: list[tuple[float, np.ndarray]]) -> float:
    """Time (s) at which every tendon first reaches 95 % of its final excursion."""
    if len(excursions) < 2:
        return math.nan
    times = np.array([t for t, _ in excursions])
    s = np.array([e for _, e in excursions])
    final = s[-1]
    if np.any(final <= 0.0):
        return math.nan
    reached = s >= 0.95 * final
    first = [times[np.argmax(reached[:, f])] for f in range(s.shape[1])]
    return float(max(first))


def _object_contacts(contacts) -> set[str]:
    """Names of the hand links touching the object."""
    names = set()
    for c in contacts:
        if c.body_a == "object":
            names.add(c.body_b)
        elif c.body_b == "object":
            names.add(c.body_a)
    return names
