"""The experiment schema: one typed, strict model of an experiment YAML (pydantic v2).

Units are in key names (`mass_kg`, `diameter_m`, `timestep_s`); unknown keys are errors.
`load_experiment(path, profile)` reads YAML safely and within bounds (no tags that run code, no
anchors or aliases, a bounded size and depth: `harness.runs.yaml_input`), applies the named
profile (a partial experiment deep-merged over the base) and validates; every problem is an
`ExperimentError` carrying `file:line: field: what is wrong`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from suctionbench.adapters import ENGINES
from suctionbench.harness._text import an as _an
from suctionbench.harness.runs.catalogue import published_claim_ids
from suctionbench.harness.runs.yaml_input import ExperimentError, format_problem, read_document
from suctionbench.harness.trials.timestep import default_timestep_s

SCHEMA_VERSION = 1
PROFILES = ("quick", "paper", "ci")
TRIAL_KINDS = ("acquisition", "friction", "pinch", "suction_curve", "pinch_map", "contact_probe")
CONTACT_PROFILES = ("default", "matched", "stiff")
"""The named contact settings: the adapters' defaults, or `adapters.contact_profiles.MATCHED`."""
ACQUISITION_CONDITIONS = ("no_hydro", "drag", "drag_suction")
PINCH_CONDITIONS = ("no_suction", "suction")
SCORED_PER_ENGINE = ("acquisition", "friction", "pinch", "suction_curve")
"""Kinds whose metrics pool all of an engine's trials (regions, fits, curves): a solver sweep
would mix its points into one value, so `sweep.solver` takes one point there."""
PUBLISHED_NAME = "results/published/stuart2019.yaml"
MAX_RANGE_POINTS = 10_000
"""The most points of one `Range` (the paper's 5 mm grid has 29 x 25)."""
MAX_TRIALS = 120_000
"""The most trials one experiment may expand to, at any profile (the largest paper profile,
`pump_sweep`, has 60480 on its widened grid in four engines), checked before anything is
expanded: about twice the largest shipped sweep, so a typo that multiplies a sweep (a 1 mm step,
fifty seeds) is refused, while `run` still reaches its first trial within about a second."""
ACQUISITION_SHAPES = ("cylinder", "sphere", "box")

PositiveFloat = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class Range(_Strict):
    """Inclusive range `start, start + step, ..., <= stop` (metres or degrees)."""

    start: FiniteFloat
    stop: FiniteFloat
    step: PositiveFloat

    @model_validator(mode="after")
    def _ordered(self):
        if self.stop < self.start:
            raise ValueError("stop must be >= start")
        if (self.stop - self.start) / self.step >= MAX_RANGE_POINTS:  # inf when it overflows
            raise ValueError(f"more than {MAX_RANGE_POINTS} points from start to stop by step")
        return self

    def count(self) -> int:
        """The number of points, `len(self.values())`."""
        return int(math.floor((self.stop - self.start) / self.step + 1e-9)) + 1

    def values(self) -> list[float]:
        """The points, rounded to 1e-9 so that grids are exact and hashable."""
        n = int(math.floor((self.stop - self.start) / self.step + 1e-9))
        return [round(self.start + i * self.step, 9) for i in range(n + 1)]


class Refine(_Strict):
    """Adaptive region sampling: the region by boundary search (`harness.runs.sampling`).

    The grid's step is the resolution (the same in x and y). Round 0 samples a lattice of
    `coarse_step_m` (a power of two times the step) over the grid's range; each next round
    subdivides the cells whose corners disagree, down to the step, and grows the lattice by
    a coarse cell wherever success touches its edge: past `stop` in x and y, and below the x
    `start` unless the grid is mirrored (x = 0 is then the mirror axis; y = 0 is the palm),
    never farther than `grow_limit_m` from the origin. The area counts the refined lattice's
    points, those not sampled classified by the corners of their smallest sampled cell.
    """

    coarse_step_m: PositiveFloat = Field(description="step of round 0's lattice [m]")
    grow_limit_m: PositiveFloat = Field(
        default=0.3, description="the lattice never grows past |x| or y of this [m]"
    )


class Grid(_Strict):
    """Object placements in the grasping plane (Sec. IV: origin at the palm centre)."""

    x_m: Range
    y_m: Range
    mirror_x: bool = Field(
        default=False,
        description="Simulate x >= 0 only and mirror the region (the hand is symmetric; Fig. 7).",
    )
    refine: Refine | None = Field(
        default=None,
        description="Search the region's boundary instead of sampling every grid point.",
    )

    @model_validator(mode="after")
    def _refinable(self):
        if self.refine is None:
            return self
        step = self.x_m.step
        if not math.isclose(step, self.y_m.step, rel_tol=1e-9):
            raise ValueError("refine needs the same step in x_m and y_m (the resolution)")
        ratio = self.refine.coarse_step_m / step
        cells = round(ratio)
        if abs(ratio - cells) > 1e-6 * ratio or cells < 2 or cells & (cells - 1):
            raise ValueError(
                f"refine.coarse_step_m must be a power of two (>= 2) times the step {step!r} m, "
                f"got {self.refine.coarse_step_m!r} m"
            )
        if self.mirror_x and abs(self.x_m.start) > 1e-12:
            raise ValueError("a mirrored grid refined from its axis needs x_m.start = 0")
        reach = max(abs(self.x_m.start), abs(self.x_m.stop), abs(self.y_m.stop))
        if self.refine.grow_limit_m < reach:
            raise ValueError("refine.grow_limit_m must cover the grid's range")
        return self


class Rays(_Strict):
    """Reach of the region along rays from the palm centre, by bisection (Sec. IV-A, Fig. 7).

    Each ray (engine x condition x swept point x angle) is bisected on ``[0, max_reach_m]``
    until the bracket is at most `resolution_m` wide (about 7 trials for 2 mm in 16 cm),
    one trial per ray and round (`harness.runs.sampling.RaySearch`).
    """

    angles_deg: list[Annotated[float, Field(gt=0.0, lt=180.0)]] = Field(
        min_length=1, description="anticlockwise from the palm plane (+x) [deg]"
    )
    resolution_m: PositiveFloat = 0.002
    max_reach_m: PositiveFloat = 0.16
    limit_m: PositiveFloat = Field(
        default=0.3, description="a bracket whose top succeeds grows, never past this [m]"
    )
    mass_kg: list[PositiveFloat] | None = Field(
        default=None, description="the masses the rays are measured at (default: every one)"
    )

    @model_validator(mode="after")
    def _bracket(self):
        if self.resolution_m >= self.max_reach_m:
            raise ValueError("resolution_m must be smaller than max_reach_m")
        if self.limit_m < self.max_reach_m:
            raise ValueError("limit_m must be at least max_reach_m")
        return self


class Sweep(_Strict):
    """The axes of the sweep; the trials are the product of every axis given."""

    grid: Grid | None = None
    rays: Rays | None = None
    mass_kg: list[PositiveFloat] | None = None
    pump_scale: list[NonNegativeFloat] | None = None
    tilt_deg: list[FiniteFloat] | None = None
    vertex_angle_deg: list[Annotated[float, Field(gt=0.0, lt=90.0)]] | None = None
    materials: list[Literal["acrylic", "sandpaper"]] | None = None
    media: list[Literal["air", "water", "suction"]] | None = None
    friction_states: list[Literal["static", "dynamic"]] | None = None
    gap_m: Range | None = None
    mu: list[PositiveFloat] | None = None
    normal_force_n: list[PositiveFloat] | None = Field(
        default=None, description="contact_probe: the presses [N]"
    )
    surfaces: list[Literal["plate", "tube"]] | None = Field(
        default=None, description="contact_probe: what the pad is pressed on"
    )
    skin_stiffness_n_per_m: list[PositiveFloat] | None = Field(
        default=None,
        description="contact_probe with hand.skin: the skin stiffnesses pressed [N/m], each "
        "in place of hand.mechanics.skin_stiffness_n_per_m (harness.model.skin)",
    )
    solver: dict[str, dict[str, list[Any]]] | None = Field(
        default=None,
        description="engine -> setting -> values: each engine's trials are the product of its "
        "settings' values (over the experiment's `solver:`); other engines get one point",
    )
    seeds: list[Annotated[int, Field(ge=0)]] = [0]

    @field_validator("solver")
    @classmethod
    def _known_settings(cls, solver):
        if solver is None:
            return solver
        check_solver_settings(solver)
        for engine, settings in solver.items():
            for key, values in settings.items():
                if not values:
                    raise ValueError(f"{engine} {key}: at least one value is needed")
        return solver

    def solver_points(self, engine: str) -> int:
        """How many solver points `engine`'s trials are swept over (1 without a sweep)."""
        points = 1
        for values in ((self.solver or {}).get(engine) or {}).values():
            points *= len(values)
        return points


def check_solver_settings(solver: dict[str, dict[str, Any]]) -> None:
    """Every engine named is known and every setting is one its adapter has (`DEFAULT_SOLVER`);
    a `ValueError` naming the valid ones otherwise. The adapter class is imported only for an
    engine that is given settings."""
    from suctionbench.adapters.base import resolve

    for engine, settings in solver.items():
        if engine not in ENGINES:
            raise ValueError(f"solver settings for unknown engine {engine!r}")
        valid = resolve(ENGINES[engine]).DEFAULT_SOLVER
        unknown = sorted(set(settings) - set(valid))
        if unknown:
            raise ValueError(
                f"unknown {engine} solver setting(s) {', '.join(map(repr, unknown))}; "
                f"valid: {', '.join(valid)}"
            )


class ObjectSpec(_Strict):
    """The object: shape and size, mass, buoyancy, material (for Table I's μ)."""

    shape: Literal["cylinder", "sphere", "box", "prism", "plate"]
    diameter_m: PositiveFloat | None = None
    length_m: PositiveFloat | None = None
    size_m: list[PositiveFloat] | None = Field(default=None, description="box edge lengths x y z")
    side_length_m: PositiveFloat | None = Field(
        default=None,
        description="prism side face (the fixture pinch; the hand pinch sizes it from the fingers)",
    )
    mass_kg: PositiveFloat | None = Field(
        default=None,
        description="required, except for the hand pinch (a neutrally buoyant prism of its size)",
    )
    buoyancy: Literal["neutral", "none"] = "neutral"
    material: Literal["acrylic", "sandpaper"] = "acrylic"

    @model_validator(mode="after")
    def _dimensions(self):
        need = {
            "cylinder": ("diameter_m", "length_m"),
            "sphere": ("diameter_m",),
            "box": ("size_m",),
            "plate": ("size_m",),
            "prism": ("length_m",),
        }[self.shape]
        missing = [k for k in need if getattr(self, k) is None]
        if missing:
            raise ValueError(f"{_an(self.shape)} needs {', '.join(missing)}")
        dims = ("diameter_m", "length_m", "size_m", "side_length_m")
        optional = ("side_length_m",) if self.shape == "prism" else ()  # the rig decides
        extra = [k for k in dims if k not in need + optional and getattr(self, k) is not None]
        if extra:
            raise ValueError(f"{_an(self.shape)} takes no {', '.join(extra)} (it would be ignored)")
        if self.size_m is not None and len(self.size_m) != 3:
            raise ValueError("size_m needs three edge lengths")
        return self


class Medium(_Strict):
    """The fluid (Sec. III: water, rho = 1000 kg/m^3)."""

    name: Literal["water", "air"] = "water"
    density_kgm3: PositiveFloat = 1000.0
    drag_coefficient: PositiveFloat = 1.17


class PumpSpec(_Strict):
    """The pump of eq. (5): free flow and blocked pull-off (Sec. II-B: 2.6 L/min, 1.2 N)."""

    max_flow_lpm: NonNegativeFloat = 2.6
    max_force_n: NonNegativeFloat = 1.2


class OrificeSpec(_Strict):
    """The orifice (Sec. II-B: 21 mm^2) and the pad width d2 (this project: 16 mm)."""

    area_mm2: PositiveFloat = 21.0
    pad_width_m: PositiveFloat = 0.016

    @model_validator(mode="after")
    def _narrower_than_the_pad(self):
        diameter_m = math.sqrt(4.0 * self.area_mm2 * 1e-6 / math.pi)  # d1 of eq. (3)
        if not 0.0 < diameter_m < self.pad_width_m:
            raise ValueError(
                f"the orifice of area_mm2 {self.area_mm2:g} (diameter {diameter_m * 1e3:.3g} mm) "
                f"must be narrower than pad_width_m {self.pad_width_m:g} m (eq. 5 needs d1 < d2)"
            )
        return self


class HandSpecIn(_Strict):
    """The hand: xacro arguments and overrides of `hand_description/mechanics.yaml`."""

    skin: bool = Field(
        default=False,
        description="the orifice's rubber skin: each distal pad on a spring-damper along its "
        "normal (hand_description/mechanics.yaml `skin`, harness.model.skin); its stiffness "
        "is hand.mechanics.skin_stiffness_n_per_m",
    )
    args: dict[str, str | float | int] = {}
    mechanics: dict[str, float | list[float]] = {}

    @model_validator(mode="after")
    def _skin_fields_need_the_skin(self):
        """The skin's own arguments and mechanics reach a trial only with the skin on."""
        if self.skin:
            for name in ("skin_stiffness_n_per_m", "skin_damping_ratio"):
                value = self.mechanics.get(name)
                if value is not None and not (
                    value > 0 or (name == "skin_damping_ratio" and value == 0)
                ):
                    raise ValueError(f"mechanics.{name} must be > 0, got {value!r}")
            return self
        for path, names in (("args", self.args), ("mechanics", self.mechanics)):
            for name in names:
                if name.startswith("skin_"):
                    raise ValueError(f"{path}.{name} has no effect without skin: true")
        return self

    @field_validator("args")
    @classmethod
    def _known_xacro_args(cls, args):
        """Only the xacro's own arguments, numbers where its default is a number."""
        from suctionbench.harness.model.hand_model import xacro_defaults

        defaults = xacro_defaults()
        for name, value in args.items():
            if name == "skin":
                raise ValueError("the skin is hand.skin (true or false), not a hand argument")
            if name not in defaults:
                raise ValueError(
                    f"unknown hand argument {name!r}; valid: {', '.join(sorted(defaults))}"
                )
            if _is_number(defaults[name]) and not (
                isinstance(value, int | float)
                and not isinstance(value, bool)
                and math.isfinite(value)
            ):
                raise ValueError(f"hand argument {name!r} must be a finite number, got {value!r}")
        return args

    @field_validator("mechanics")
    @classmethod
    def _known_mechanics(cls, mechanics, info: ValidationInfo):
        """Only fields of `hand_description/mechanics.yaml`, one number per finger joint for
        the per-joint lists, finite."""
        from suctionbench.harness.model.hand import HandMechanics
        from suctionbench.harness.model.hand_model import xacro_defaults

        defaults = HandMechanics.load()
        args = info.data.get("args") or {}
        n_joints = int(float(args.get("joints_per_finger", xacro_defaults()["joints_per_finger"])))
        for name, value in mechanics.items():
            if not hasattr(defaults, name):
                known = ", ".join(sorted(f.name for f in dataclasses.fields(HandMechanics)))
                raise ValueError(f"unknown hand mechanics field {name!r}; valid: {known}")
            default = getattr(defaults, name)
            if isinstance(default, tuple):
                if not isinstance(value, list) or len(value) != n_joints:
                    raise ValueError(
                        f"hand mechanics {name!r} takes a list of {n_joints} numbers "
                        f"(one per joint, proximal first), got {value!r}"
                    )
                values = value
            elif isinstance(value, list):
                raise ValueError(f"hand mechanics {name!r} takes one number, got {value!r}")
            else:
                values = [value]
            if not all(math.isfinite(v) for v in values):
                raise ValueError(f"hand mechanics {name!r} must be finite, got {value!r}")
        return mechanics


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


MAX_TIMESTEP_S = 0.01
_Timestep = Annotated[float, Field(gt=0.0, le=MAX_TIMESTEP_S)]


def _step_s(value: Any, what: str) -> float:
    """A time step in (0, 0.01] s, else a one-line error saying which step and why."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(
            f"{what} must be a number of seconds, or one per engine ({{klampt: 0.00025}}); "
            f"got {value!r}"
        )
    if not (0.0 < value <= MAX_TIMESTEP_S):
        raise ValueError(f"{what} must be in (0, {MAX_TIMESTEP_S}] s, got {value!r}")
    return float(value)


class Timing(_Strict):
    """Time step and the phases of a trial."""

    timestep_s: _Timestep | dict[str, _Timestep] | None = Field(
        default=None,
        description="the step [s]: one number for every engine, or one per engine "
        "({klampt: 0.00025, mujoco: 0.001}); an engine not given runs at its converged "
        "default (harness.trials.timestep: 1 ms, Klamp't 0.25 ms)",
    )
    close_time_s: PositiveFloat = 1.0
    hold_time_s: NonNegativeFloat = 0.5
    end_when_settled: bool = Field(
        default=True,
        description="an acquisition trial whose grasp is at rest (harness.trials.settling) "
        "runs its final 0.1 s at once and ends; false runs every trial the full hold",
    )
    normal_force_n: PositiveFloat = 1.0
    ramp_rate_ns: PositiveFloat = 1.0
    max_squeeze_n: PositiveFloat = 5.5

    @field_validator("timestep_s", mode="before")
    @classmethod
    def _one_step_or_one_per_engine(cls, timestep_s):
        """One message for either form, naming the engine whose step is wrong."""
        if timestep_s is None:
            return None
        if isinstance(timestep_s, dict):
            unknown = sorted(set(timestep_s) - set(ENGINES))
            if unknown:
                raise ValueError(
                    f"timestep for unknown engine(s) {', '.join(map(repr, unknown))}; "
                    f"valid: {', '.join(ENGINES)}"
                )
            return {e: _step_s(step, f"the step of {e}") for e, step in timestep_s.items()}
        return _step_s(timestep_s, "the step")

    def timestep_for(self, engine: str) -> float:
        """The step `engine`'s trials run at [s]: the one given for it, or its default."""
        given = self.timestep_s
        if isinstance(given, dict):
            given = given.get(engine)
        return default_timestep_s(engine) if given is None else float(given)


class Experiment(_Strict):
    """One experiment: what is simulated, in which engines, over which sweep."""

    schema_version: Literal[1]
    name: Annotated[str, Field(pattern=r"^[a-z0-9_]+$")]
    description: str
    paper: str = Field(description="where in the paper, e.g. 'Sec. IV-A, Figs. 6-7'")
    kind: Literal["acquisition", "friction", "pinch", "suction_curve", "pinch_map", "contact_probe"]
    rig: Literal["fixture", "hand"] = Field(
        default="fixture",
        description="a pinch's rig: `fixture` (pads pressed with the commanded squeeze, the eq. 7 "
        "check, harness.trials.pinch) or `hand` (two straight fingers of the hand closed by the "
        "tendon, harness.trials.hand_pinch)",
    )
    engines: list[str]
    hand: HandSpecIn = HandSpecIn()
    object: ObjectSpec | None = None
    medium: Medium = Medium()
    pump: PumpSpec = PumpSpec()
    orifice: OrificeSpec = OrificeSpec()
    conditions: list[str] = []
    friction_state: Literal["static", "dynamic"] = "static"
    friction_under_suction: bool = False
    finger_hydrodynamics: bool = Field(
        default=False,
        description="Drag on every phalanx (harness.model.finger_water); the paper puts drag "
        "on the object only (Sec. IV-A), so off by default.",
    )
    timing: Timing = Timing()
    sweep: Sweep = Sweep()
    solver: dict[str, dict[str, Any]] = {}
    contact: Literal["default", "matched", "stiff"] = Field(
        default="default",
        description="contact settings under `solver:`: the adapters' defaults, the matched "
        "profile (docs/contact_compliance.md), or the stiff one the skin needs (docs/skin.md; "
        "adapters.contact_profiles)",
    )
    claims: list[str] = []
    tags: list[str] = []
    profiles: dict[str, dict[str, Any]] = {}

    @field_validator("engines")
    @classmethod
    def _known_engines(cls, engines: list[str]) -> list[str]:
        for engine in engines:
            if engine not in ENGINES and engine != "analytic":
                raise ValueError(
                    f"unknown engine {engine!r}; valid: {', '.join(ENGINES)}, analytic"
                )
        if not engines:
            raise ValueError("at least one engine is needed")
        return engines

    @field_validator("solver")
    @classmethod
    def _known_solver_settings(cls, solver: dict[str, dict[str, Any]]):
        check_solver_settings(solver)
        return solver

    @field_validator("profiles")
    @classmethod
    def _known_profiles(cls, profiles: dict[str, dict[str, Any]]) -> dict[str, dict[str, Any]]:
        for name in profiles:
            if name not in PROFILES:
                raise ValueError(f"unknown profile {name!r}; valid: {', '.join(PROFILES)}")
        return profiles

    @model_validator(mode="after")
    def _consistent(self):
        valid = {
            "acquisition": ACQUISITION_CONDITIONS,
            "pinch": PINCH_CONDITIONS,
        }.get(self.kind)
        for condition in self.conditions:
            if valid is not None and condition not in valid:
                raise ValueError(
                    f"unknown condition {condition!r} for a {self.kind} experiment; "
                    f"valid: {', '.join(valid)}"
                )
        if self.kind == "acquisition" and (self.object is None or self.sweep.grid is None):
            raise ValueError("an acquisition experiment needs an object and a sweep.grid")
        if self.sweep.rays is not None:
            if self.kind != "acquisition":
                raise ValueError("sweep.rays belongs to an acquisition experiment")
            masses = self.sweep.mass_kg or [self.object.mass_kg]
            if self.sweep.grid.mirror_x and max(self.sweep.rays.angles_deg) > 90.0:
                raise ValueError("a mirrored grid takes rays of at most 90 degrees (x >= 0)")
            for mass in self.sweep.rays.mass_kg or []:
                if not any(math.isclose(mass, m, rel_tol=1e-9) for m in masses):
                    raise ValueError(f"sweep.rays.mass_kg: {mass!r} kg is not a swept mass")
        if self.sweep.skin_stiffness_n_per_m is not None:
            self._skin_sweep()
        if self.kind == "pinch_map" and self.engines != ["analytic"]:
            raise ValueError("a pinch_map experiment is analytic: engines must be [analytic]")
        if self.kind in SCORED_PER_ENGINE:
            for engine in self.engines:
                points = self.sweep.solver_points(engine)
                if points > 1:
                    raise ValueError(
                        f"sweep.solver: the metrics of {self.kind} experiments pool each "
                        f"engine's trials, so it takes one solver point per engine ({points} "
                        f"for {engine}): write one experiment per setting (or use --contact)"
                    )
        if self.kind in ("acquisition", "pinch") and not self.conditions:
            raise ValueError(f"{_an(self.kind)} experiment needs at least one condition")
        self._expandable()
        return self

    def _skin_sweep(self) -> None:
        """A skin-stiffness axis presses a skinned fingertip at each value; the kinds whose
        metrics pool an engine's trials take one stiffness per experiment."""
        if self.kind != "contact_probe":
            raise ValueError(
                f"sweep.skin_stiffness_n_per_m belongs to a contact_probe experiment: "
                f"{_an(self.kind)} experiment's metrics pool each engine's trials, so it takes "
                "one stiffness (hand.mechanics.skin_stiffness_n_per_m); `suctionbench "
                "skin-study` runs the PVC tube grid at each of several"
            )
        if not self.hand.skin:
            raise ValueError("sweep.skin_stiffness_n_per_m needs hand.skin: true")
        if "skin_stiffness_n_per_m" in self.hand.mechanics:
            raise ValueError(
                "sweep.skin_stiffness_n_per_m replaces hand.mechanics.skin_stiffness_n_per_m: "
                "give one of them"
            )

    def _expandable(self) -> None:
        """What `harness.runs.experiments.expand` needs of each kind, and the trial bound."""
        sweep = self.sweep
        if self.kind == "acquisition" and self.object.shape not in ACQUISITION_SHAPES:
            raise ValueError(
                f"an acquisition object must be one of {', '.join(ACQUISITION_SHAPES)}, "
                f"not a {self.object.shape}"
            )
        if self.kind == "pinch" and (
            self.object is None or self.object.shape != "prism" or sweep.vertex_angle_deg is None
        ):
            raise ValueError("a pinch experiment needs a prism object and sweep.vertex_angle_deg")
        self._rig_object()
        if self.kind == "suction_curve" and sweep.gap_m is None:
            raise ValueError("a suction_curve experiment needs sweep.gap_m")
        if self.kind == "pinch_map" and (sweep.vertex_angle_deg is None or sweep.mu is None):
            raise ValueError("a pinch_map experiment needs sweep.vertex_angle_deg and sweep.mu")
        points = max([sweep.solver_points(engine) for engine in self.engines] or [1])
        trials = len(self.engines) * max(1, len(self.conditions)) * len(sweep.seeds) * points
        if sweep.grid is not None:
            trials *= sweep.grid.x_m.count() * sweep.grid.y_m.count()
        if sweep.gap_m is not None:
            trials *= sweep.gap_m.count()
        for axis in ("mass_kg", "pump_scale", "tilt_deg", "vertex_angle_deg", "materials",
                     "media", "friction_states", "mu", "normal_force_n",
                     "surfaces", "skin_stiffness_n_per_m"):  # fmt: skip
            trials *= max(1, len(getattr(sweep, axis) or ()))
        if trials > MAX_TRIALS:
            raise ValueError(
                f"the sweep gives up to {trials} trials, more than the {MAX_TRIALS} one "
                "experiment may have; split it into several experiments"
            )

    @field_validator("claims")
    @classmethod
    def _known_claims(cls, claims: list[str]) -> list[str]:
        known = published_claim_ids()
        for claim in claims:
            if claim not in known:
                raise ValueError(f"unknown claim {claim!r} (not in {PUBLISHED_NAME})")
        return claims

    def _rig_object(self) -> None:
        """The object fields each rig takes: the hand pinch sizes its prism from the fingers."""
        hand_pinch = self.kind == "pinch" and self.rig == "hand"
        obj = self.object
        if hand_pinch:
            from suctionbench.harness.trials.hand_pinch import max_vertex_angle_deg

            for key in ("side_length_m", "mass_kg"):
                if getattr(obj, key) is not None:
                    raise ValueError(
                        f"object.{key}: the hand pinch sizes its prism from the vertex angle and "
                        "the fingers (harness.trials.hand_pinch); remove it"
                    )
            top = max_vertex_angle_deg()
            wide = [a for a in self.sweep.vertex_angle_deg if not 0.0 < a <= top]
            if wide:
                raise ValueError(
                    f"sweep.vertex_angle_deg: the hand pinch takes angles in (0, {top:.2f}] deg "
                    f"(beyond, the fingertips reach past the apex), not {wide}"
                )
            return
        if obj is not None and obj.mass_kg is None:
            raise ValueError("object.mass_kg is required")
        if self.kind == "pinch" and obj.side_length_m is None:
            raise ValueError("object.side_length_m: the fixture pinch needs the prism's side")

    def content_hash(self) -> str:
        """Hash of the experiment's resolved content (changes when anything changes)."""
        data = self.model_dump(mode="json")
        # The adaptive options, when not used, leave the hash of every experiment written
        # before they existed unchanged (and its stored trials resumable).
        if data["sweep"].get("rays") is None:
            data["sweep"].pop("rays", None)
        if data["sweep"].get("grid") is not None and data["sweep"]["grid"].get("refine") is None:
            data["sweep"]["grid"].pop("refine", None)
        # So do the contact options when unused.
        for key in ("solver", "normal_force_n", "surfaces"):
            if data["sweep"].get(key) is None:
                data["sweep"].pop(key, None)
        if data.get("contact") == "default":
            data.pop("contact", None)
        # So does the default pinch `rig` (the fixture).
        if data.get("rig") == "fixture":
            del data["rig"]
        drop_default_skin(data)
        text = json.dumps(data, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def drop_default_skin(data: dict[str, Any]) -> dict[str, Any]:
    """An experiment's dump without `hand.skin` when it is off, nor
    `sweep.skin_stiffness_n_per_m` when unset: an experiment without them keeps the hash and
    the inputs fingerprint it had before the options existed (its stored trials resume, its
    baselines compare)."""
    hand = data.get("hand")
    if isinstance(hand, dict) and hand.get("skin") is False:
        hand.pop("skin")
    sweep = data.get("sweep")
    if isinstance(sweep, dict) and sweep.get("skin_stiffness_n_per_m") is None:
        sweep.pop("skin_stiffness_n_per_m", None)
    return data


def json_schema() -> dict[str, Any]:
    """The JSON Schema of an experiment file."""
    return Experiment.model_json_schema()


def _deep_merge(base: dict, override: dict) -> dict:
    merged = dict(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _deep_merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def read_yaml(path: Path) -> tuple[dict, dict[tuple, int]]:
    """Safely parse an experiment file (`harness.runs.yaml_input`); it must be a mapping."""
    data, lines = read_document(path)
    if not isinstance(data, dict):
        kind = type(data).__name__
        raise ExperimentError([(str(path), 1, "<file>", f"expected a mapping of keys, got {kind}")])
    return data, lines


def load_experiment(path: str | Path, profile: str | None = None) -> Experiment:
    """Read, merge the profile, and validate an experiment file."""
    path = Path(path)
    data, lines = read_yaml(path)
    problems = _validate(path, data, lines, None)
    if problems:
        raise ExperimentError(problems)
    if profile is not None:
        if profile not in PROFILES:
            raise ExperimentError(
                [
                    (
                        str(path),
                        None,
                        "profile",
                        f"unknown profile {profile!r}; valid: " + ", ".join(PROFILES),
                    )
                ]
            )
        override = data.get("profiles", {}).get(profile, {})
        merged = _deep_merge(data, override)
        problems = _validate(path, merged, lines, profile)
        if problems:
            raise ExperimentError(problems)
        return Experiment.model_validate(merged)
    return Experiment.model_validate(data)


def validate_file(path: str | Path) -> list[str]:
    """Every problem of a file (base and each profile), as `file:line: field: message` lines."""
    path = Path(path)
    try:
        data, lines = read_yaml(path)
    except ExperimentError as exc:
        return [format_problem(*p) for p in exc.problems]
    problems = _validate(path, data, lines, None)
    if not problems:
        for profile, override in (data.get("profiles") or {}).items():
            if isinstance(override, dict):
                problems += _validate(path, _deep_merge(data, override), lines, profile)
    return [format_problem(*p) for p in problems]


def _semantic(path: Path, exp: Experiment, lines: dict[tuple, int], profile: str | None):
    """Problems a valid document can still have: fields that would reach no trial of its kind,
    and a mirrored grid where the hand's symmetry does not hold (`harness.runs.field_use`)."""
    from suctionbench.harness.runs.experiments import skin_problems
    from suctionbench.harness.runs.field_use import mirror_problems, unused_fields

    problems = []
    for field, message in unused_fields(exp) + mirror_problems(exp) + skin_problems(exp):
        loc = tuple(field.split("."))
        line = None
        for n in range(len(loc), -1, -1):
            if profile is not None and ("profiles", profile) + loc[:n] in lines:
                line = lines[("profiles", profile) + loc[:n]]
                break
            if loc[:n] in lines:
                line = lines[loc[:n]]
                break
        shown = f"profiles.{profile} -> {field}" if profile is not None else field
        problems.append((str(path), line, shown, message))
    return problems


def _validate(path: Path, data: dict, lines: dict[tuple, int], profile: str | None):
    try:
        exp = Experiment.model_validate(data)
    except ValidationError as exc:
        problems = []
        for err in exc.errors():
            loc = tuple(err["loc"])
            loc = tuple(p for p in loc if not (isinstance(p, str) and p[:1].isupper()))
            field = ".".join(str(p) for p in loc) or "<experiment>"
            if profile is not None:
                field = f"profiles.{profile} -> {field}"
            line = None
            for n in range(len(loc), -1, -1):
                key = loc[:n]
                if profile is not None and ("profiles", profile) + key in lines:
                    line = lines[("profiles", profile) + key]
                    break
                if key in lines:
                    line = lines[key]
                    break
            problems.append((str(path), line, field, _message(err)))
        return problems
    return _semantic(path, exp, lines, profile)


def _message(err: dict) -> str:
    kind = err["type"]
    if kind == "extra_forbidden":
        return "unknown key"
    if kind == "missing":
        return "required key is missing"
    if kind in ("float_type", "int_type", "string_type", "bool_type", "list_type", "dict_type"):
        got = type(err.get("input")).__name__
        return f"{err['msg'].lower()}, got {got} {err.get('input')!r}"
    msg = err["msg"]
    return msg[len("Value error, ") :] if msg.startswith("Value error, ") else msg
