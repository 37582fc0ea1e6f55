"""Fingertip friction trial: what each engine makes of Table I's static and dynamic μ (Sec. V-A).

Stuart et al., T-RO 2019, Sec. V-A and Table I: a flat fingertip pad pressed on a flat plate of
acrylic or 1500-grit sandpaper, in air, water or water with suction flow, pulled tangentially
until it slips; the static μ is the tangential-to-normal force ratio at breakaway, the dynamic μ
the ratio while sliding. Here the same test is replayed in each engine with the μ set to Table
I's values, so that the rows show what the engine's contact model gives back.

Scene: a fixed plate (box 0.2 x 0.2 x 0.01 m, top face at z = 0) and the fingertip pad as a free
box (16 x 30 x 10 mm, 7 g), resting on it (COM at z = 5 mm). Gravity is on and the pad is
neutrally buoyant, so the only normal load is the harness's press, N = `normal_force_n` along
-z at the pad's COM. In the `suction` medium the orifice is taken as sealed (Sec. V-A: "mostly
blocked flow"), so the suction pulls the pad onto the plate with the blocked-orifice F_max; N is
the total normal load and includes it: the rig presses with N - F_max (negative when N < F_max:
the rig then holds back part of the suction) and the suction adds F_max, both along -z at the
COM, so the engine sees N in every medium and the rows record `press_force_n` and
`suction_force_n` separately.

Friction: the pad-plate pair μ is held at Table I's static value until slip, then switched to
the dynamic value with `set_pair_friction`. Slip: tangential COM speed above 1 mm/s or
tangential displacement above 0.2 mm. The tangential force F_t ramps along +x at the COM from 0
at `ramp_rate_ns`. Measured:
    breakaway_ratio  F_t / N at the slip time, the threshold crossing interpolated within the
                     step (the ramp value at that time);
    sliding_ratio    mean of (F_t - m a_x) / N over a window after slip (`window_start_s` to
                     `window_end_s` after breakaway, a_x from finite differences of the pad's
                     velocity): the friction force the engine produced while sliding. With the
                     force ramp the pad accelerates at ((μ_s - μ_d) N + F_t') / m after slip and
                     reaches 5 cm in about 0.07 s at 1 N, so the window is cut by the travel.
The trial stops at `breakaway_expected + extra_time_s` (breakaway_expected = μ_s N /
ramp_rate_ns) without slip, or at 5 cm of travel, or at the end of the window.

Outcomes: `slid`, `no_slip` (time limit without slip), `diverged` (NaN or runaway state).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from suctionbench.harness.model.geometry import make_body
from suctionbench.harness.model.scene import PairFriction, Scene
from suctionbench.harness.physics import (
    FRICTION_MATERIALS,
    FRICTION_MEDIA,
    Pump,
    friction_coefficient,
)
from suctionbench.harness.trials import rig
from suctionbench.harness.trials.perturbation import perturbed
from suctionbench.harness.trials.stepping import Stop, run_steps
from suctionbench.harness.trials.timestep import resolve_timestep

OUTCOMES = ("slid", "no_slip", "diverged")

PLATE_HALF_EXTENTS_M = (0.1, 0.1, 0.005)
PAD_HALF_EXTENTS_M = (0.008, 0.015, 0.005)
PAD_MASS_KG = 0.007
SLIP_SPEED_MS = 1e-3
SLIP_DISPLACEMENT_M = 2e-4
TRAVEL_LIMIT_M = 0.05
_PAD = "pad"
_PLATE = "plate"


@dataclass(frozen=True)
class FrictionTrial:
    """One friction test (Table I cell x engine): a pure, hashable record.

    Attributes:
        engine: engine name (`adapters.ENGINES`).
        material: `acrylic` or `sandpaper` (Table I columns).
        medium: `air`, `water` or `suction` (Table I rows).
        normal_force_n: total normal load N on the pad [N] (suction included, module docstring).
        ramp_rate_ns: rate of the tangential force ramp [N/s].
        timestep_s: time step [s].
        seed: 0 for the nominal trial; another seed starts the free body 1 µm off
            (`harness.trials.perturbation`).
        solver: engine solver overrides, as (key, value) pairs.
        max_force_n: blocked-orifice suction F_max [N] in the `suction` medium (RSRX: 1.2 N).
        window_start_s: start of the sliding window after breakaway [s].
        window_end_s: end of the sliding window after breakaway [s].
        extra_time_s: time allowed past the expected breakaway before `no_slip` [s].
    """

    engine: str
    material: str
    medium: str
    normal_force_n: float = 1.0
    ramp_rate_ns: float = 1.0
    timestep_s: float | None = None
    seed: int = 0
    solver: tuple[tuple[str, Any], ...] = ()
    max_force_n: float = Pump().max_force_n
    window_start_s: float = 0.01
    window_end_s: float = 0.3
    extra_time_s: float = 0.5

    def __post_init__(self):
        resolve_timestep(self)
        if self.material not in FRICTION_MATERIALS:
            raise ValueError(
                f"unknown material {self.material!r}; valid: {', '.join(FRICTION_MATERIALS)}"
            )
        if self.medium not in FRICTION_MEDIA:
            raise ValueError(f"unknown medium {self.medium!r}; valid: {', '.join(FRICTION_MEDIA)}")
        if not self.normal_force_n > 0.0 or not self.ramp_rate_ns > 0.0:
            raise ValueError("normal_force_n and ramp_rate_ns must be > 0")

    @property
    def mu_static(self) -> float:
        """Table I static μ of this cell."""
        return friction_coefficient(self.material, self.medium, "static")

    @property
    def mu_dynamic(self) -> float:
        """Table I dynamic μ of this cell."""
        return friction_coefficient(self.material, self.medium, "dynamic")

    @property
    def suction_force_n(self) -> float:
        """The sealed-orifice suction on the pad: F_max in the `suction` medium, else 0."""
        return self.max_force_n if self.medium == "suction" else 0.0


@dataclass
class FrictionResult:
    """One row: the μ set and the ratios the engine produced."""

    material: str
    medium: str
    normal_force_n: float
    press_force_n: float
    suction_force_n: float
    mu_static_set: float
    mu_dynamic_set: float
    breakaway_ratio: float
    sliding_ratio: float
    slip_time_s: float
    outcome: str
    sliding_samples: int
    travel_m: float
    sim_time_s: float
    steps: int
    wall_time_s: float
    engine_version: str
    solver_settings: dict[str, Any]
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return asdict(self)


def build_scene(trial: FrictionTrial) -> Scene:
    """Fixed plate with its top face at z = 0 and the free pad resting on it."""
    plate = make_body(
        _PLATE,
        "box",
        {"half_extents_m": PLATE_HALF_EXTENTS_M},
        1.0,
        position_m=(0.0, 0.0, -PLATE_HALF_EXTENTS_M[2]),
        fixed=True,
    )
    pad = make_body(
        _PAD,
        "box",
        {"half_extents_m": PAD_HALF_EXTENTS_M},
        PAD_MASS_KG,
        position_m=perturbed((0.0, 0.0, PAD_HALF_EXTENTS_M[2]), trial, plane_normal=(0, 0, 1)),
        neutrally_buoyant=True,
    )
    return Scene(
        bodies=(plate, pad),
        timestep_s=trial.timestep_s,
        friction=(PairFriction(_PAD, _PLATE, trial.mu_static),),
    )


def _crossing(prev: float, cur: float, threshold: float) -> float:
    """Fraction of the step at which a quantity going from `prev` to `cur` crosses `threshold`."""
    if cur <= prev:
        return 1.0
    return float(np.clip((threshold - prev) / (cur - prev), 0.0, 1.0))


class _Pull:
    """The per-step hooks of a friction test: the press and the pull F_t at the pad's COM, then
    the pad's read-back, the slip detection and the switch to the dynamic μ (module docstring)."""

    def __init__(self, trial: FrictionTrial, adapter, scene: Scene):
        self.trial = trial
        self.adapter = adapter
        self.dt_s = trial.timestep_s
        self.start_m = np.asarray(scene.body(_PAD).position_m, dtype=float)
        self.force = np.zeros(3)
        self.force[2] = -trial.normal_force_n  # the rig's press plus the sealed orifice's suction
        self.times: list[float] = []  # start of each step
        self.pulls: list[float] = []  # F_t applied during the step
        self.vx: list[float] = [0.0]  # pad x velocity at each step's start (and after the last)
        self.slip_time_s = math.nan
        self.slip_step = -1
        self.travel_m = 0.0
        self._prev_speed = self._prev_disp = 0.0

    def before(self, t: float) -> float:
        """Press and pull the pad at its COM; returns the pull F_t [N]."""
        f_t = self.trial.ramp_rate_ns * t
        state = self.adapter.body_state(_PAD)
        self.force[0] = f_t
        self.adapter.apply_force(_PAD, self.force, state.position_m)
        return f_t

    def after(self, step: int, t: float, f_t: float, pad) -> Stop | None:
        """Record the step and detect slip; stops at the travel limit or the window's end."""
        dt, trial = self.dt_s, self.trial
        p = np.asarray(pad.position_m) - self.start_m
        v = np.asarray(pad.linear_velocity_ms)
        self.times.append(t)
        self.pulls.append(f_t)
        self.vx.append(float(v[0]))
        speed = math.hypot(v[0], v[1])
        travel = self.travel_m = math.hypot(p[0], p[1])
        if self.slip_step < 0 and (speed > SLIP_SPEED_MS or travel > SLIP_DISPLACEMENT_M):
            frac = min(
                _crossing(self._prev_speed, speed, SLIP_SPEED_MS) if speed > SLIP_SPEED_MS else 1.0,
                _crossing(self._prev_disp, travel, SLIP_DISPLACEMENT_M)
                if travel > SLIP_DISPLACEMENT_M
                else 1.0,
            )
            self.slip_time_s = t + frac * dt
            self.slip_step = step
            self.adapter.set_pair_friction(_PAD, _PLATE, trial.mu_dynamic)
        self._prev_speed, self._prev_disp = speed, travel
        if self.slip_step >= 0 and (
            travel >= TRAVEL_LIMIT_M or t + dt >= self.slip_time_s + trial.window_end_s
        ):
            return Stop("slid")
        return None


def run_friction(trial: FrictionTrial) -> FrictionResult:
    """Run one friction test; never raises for a simulation that blows up (`diverged`)."""
    wall_start = time.perf_counter()
    scene = build_scene(trial)
    adapter = rig.build_engine(trial, scene)
    dt = trial.timestep_s
    normal = trial.normal_force_n
    mass = scene.body(_PAD).mass_kg
    mu_s, mu_d = trial.mu_static, trial.mu_dynamic
    suction = trial.suction_force_n
    t_limit = mu_s * normal / trial.ramp_rate_ns + trial.extra_time_s
    n_steps = int(math.ceil(t_limit / dt))
    pull = _Pull(trial, adapter, scene)
    run = run_steps(adapter, n_steps, dt, pull.before, pull.after, watch=_PAD, start_m=pull.start_m)
    outcome = run.outcome("slid" if pull.slip_step >= 0 else "no_slip")
    slip_time = pull.slip_time_s
    breakaway = sliding = math.nan
    samples = 0
    if outcome == "slid":
        breakaway = trial.ramp_rate_ns * slip_time / normal
        t_arr = np.asarray(pull.times)
        f_arr = np.asarray(pull.pulls)
        accel = np.diff(np.asarray(pull.vx)) / dt
        lo = slip_time + trial.window_start_s
        hi = slip_time + trial.window_end_s
        window = (t_arr >= lo) & (t_arr + dt <= hi + 1e-12)
        samples = int(window.sum())
        if samples:
            sliding = float(np.mean(f_arr[window] - mass * accel[window]) / normal)
    return FrictionResult(
        material=trial.material,
        medium=trial.medium,
        normal_force_n=normal,
        press_force_n=normal - suction,
        suction_force_n=suction,
        mu_static_set=mu_s,
        mu_dynamic_set=mu_d,
        breakaway_ratio=breakaway,
        sliding_ratio=sliding,
        slip_time_s=slip_time,
        outcome=outcome,
        sliding_samples=samples,
        travel_m=pull.travel_m,
        **run.columns(adapter, wall_start),
    )
