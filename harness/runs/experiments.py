"""From a validated experiment to pure, hashable trial records, and back to one runner.

`expand(experiment)` gives the records in a fixed order: engine × condition × sweep point ×
seed (the product of every sweep axis the experiment gives). `run_record(record, want_frames)`
runs any record in a worker and returns its row (and recorded frames for the MCAP log).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any

from suctionbench.harness.runs.schema import Experiment


@dataclass(frozen=True)
class PinchMapPoint:
    """One (alpha, mu) point of Fig. 14, computed from eqs. (7)-(8) (no engine)."""

    vertex_angle_deg: float
    mu: float
    suction_force_n: float
    max_squeeze_n: float
    engine: str = "analytic"
    seed: int = 0


def run_pinch_map_point(point: PinchMapPoint) -> dict[str, Any]:
    """Max pull-out with and without suction at one point of the map (Fig. 14)."""
    from suctionbench.harness.physics import critical_angle, pinch_max_pullout

    alpha = math.radians(point.vertex_angle_deg)
    return {
        "outcome": "analytic",
        "success": True,
        "pullout_no_suction_n": float(pinch_max_pullout(alpha, point.mu, 0.0, point.max_squeeze_n)),
        "pullout_suction_n": float(
            pinch_max_pullout(alpha, point.mu, point.suction_force_n, point.max_squeeze_n)
        ),
        "critical_angle_deg": math.degrees(float(critical_angle(point.mu))),
        "engine_version": "eqs. 7-8",
        "solver_settings": {},
    }


def _frozen(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


def _solvers(exp: Experiment, engine: str) -> list[tuple[tuple[str, Any], ...]]:
    """The solver overrides of `engine`'s trials: for a grasp (acquisition, pinch) the
    harness's grasp defaults (`adapters.contact_profiles.GRASP_SOLVER_DEFAULTS`), then the
    contact profile's (`exp.contact`), then the experiment's `solver:` over them, then one
    point per combination of `sweep.solver`."""
    from suctionbench.adapters.contact_profiles import contact_settings, grasp_solver_defaults

    grasp = grasp_solver_defaults(engine) if exp.kind in ("acquisition", "pinch") else {}
    base = {**grasp, **contact_settings(exp.contact, engine), **exp.solver.get(engine, {})}
    swept = (exp.sweep.solver or {}).get(engine, {})
    keys = sorted(swept)
    points = []
    for values in itertools.product(*(swept[k] for k in keys)):
        settings = {**base, **dict(zip(keys, values, strict=True))}
        points.append(tuple(sorted((k, _frozen(v)) for k, v in settings.items())))
    return points


def _object_params(exp: Experiment):
    from suctionbench.harness.trials.acquisition import ObjectParams

    o = exp.object
    if o.shape == "cylinder":
        dims = (("radius_m", 0.5 * o.diameter_m), ("length_m", o.length_m))
    elif o.shape == "sphere":
        dims = (("radius_m", 0.5 * o.diameter_m),)
    elif o.shape == "box":
        dims = (("half_extents_m", tuple(0.5 * s for s in o.size_m)),)
    else:
        raise ValueError(f"an acquisition object must be a cylinder, sphere or box, not {o.shape}")
    return ObjectParams(
        shape=o.shape,
        dims=dims,
        mass_kg=o.mass_kg,
        neutrally_buoyant=o.buoyancy == "neutral",
        material=o.material,
    )


def _suction_fields(exp: Experiment) -> dict[str, float]:
    """The pump and orifice of eq. (5) and the medium's density, as a trial record takes them:
    Q_max [m^3/s], F_max [N], d1 and d2 [m] (the orifice from its area, Sec. II-B), rho."""
    from suctionbench.harness.physics import Orifice

    orifice = Orifice.from_area(exp.orifice.area_mm2 * 1e-6, exp.orifice.pad_width_m)
    return {
        "max_flow_m3s": exp.pump.max_flow_lpm * 1e-3 / 60.0,
        "max_force_n": exp.pump.max_force_n,
        "orifice_diameter_m": orifice.diameter_m,
        "pad_width_m": orifice.pad_width_m,
        "density_kgm3": exp.medium.density_kgm3,
    }


def _axis(values, default):
    return list(values) if values else [default]


def _skin_hand(exp: Experiment, skin_stiffness_n_per_m: float | None = None):
    """The compiled hand and mechanics of an experiment with the skin (None without it), at
    `skin_stiffness_n_per_m` when given (a point of `sweep.skin_stiffness_n_per_m`)."""
    if not exp.hand.skin:
        return None
    from suctionbench.harness.model.hand_model import hand_spec

    args = {k: str(v) for k, v in exp.hand.args.items()} | {"skin": "true"}
    return hand_spec(args), _hand_mechanics(exp, skin_stiffness_n_per_m)


def _hand_mechanics(exp: Experiment, skin_stiffness_n_per_m: float | None = None):
    """`hand_description/mechanics.yaml` with the experiment's overrides, the skin's stiffness
    at `skin_stiffness_n_per_m` when given."""
    from suctionbench.harness.model.hand import HandMechanics

    overrides = dict(exp.hand.mechanics)
    if skin_stiffness_n_per_m is not None:
        overrides["skin_stiffness_n_per_m"] = skin_stiffness_n_per_m
    return HandMechanics.load(**overrides)


def _skin_stiffnesses(exp: Experiment) -> list[float | None]:
    """The skin stiffnesses an experiment's trials run at [N/m]: the swept ones, else [None]
    (the hand's own, or no skin)."""
    return list(exp.sweep.skin_stiffness_n_per_m or [None])


def trial_timestep_s(
    exp: Experiment, engine: str, skin_stiffness_n_per_m: float | None = None
) -> float:
    """The step a trial of `engine` runs at [s]: the experiment's, else the engine's
    converged default, shortened to what the skin (at `skin_stiffness_n_per_m` when given)
    holds in that engine (`harness.model.skin.skin_timestep_s`) when the hand has it."""
    given = exp.timing.timestep_s
    if isinstance(given, dict):
        given = given.get(engine)
    if given is not None:
        return float(given)
    step = exp.timing.timestep_for(engine)
    skin = _skin_hand(exp, skin_stiffness_n_per_m)
    if skin is None:
        return step
    from suctionbench.harness.model.skin import skin_timestep_s

    return min(step, skin_timestep_s(*skin))


def skin_problems(exp: Experiment) -> list[tuple[str, str]]:
    """(field, message) for what the skin cannot run with: an engine's own soft contact in
    series with it, or a stated step it does not hold at."""
    skin = _skin_hand(exp)
    if skin is None:
        return []
    problems = []
    if exp.kind == "contact_probe":
        for name in exp.hand.mechanics:
            if not name.startswith("skin_"):
                problems.append(
                    (
                        f"hand.mechanics.{name}",
                        "has no effect on a contact probe: its rig takes the skin's stiffness "
                        "and damping only",
                    )
                )
    if exp.contact != "stiff":
        problems.append(
            (
                "contact",
                "the skin needs the engines' stiff contacts under it (contact: stiff), so "
                "that the compliance a grasp feels is the skin's",
            )
        )
    if exp.timing.timestep_s is None:
        return problems
    from suctionbench.harness.model.skin import pad_masses_kg, stable_timestep_s

    hand, mechanics = skin
    stiffness_n_per_m = max(exp.sweep.skin_stiffness_n_per_m or [mechanics.skin_stiffness_n_per_m])
    for engine in exp.engines:
        given = exp.timing.timestep_s
        if isinstance(given, dict):
            given = given.get(engine)
        if given is None:
            continue
        limit = stable_timestep_s(
            stiffness_n_per_m, mechanics.skin_damping_ratio, min(pad_masses_kg(hand))
        )
        if given >= limit:
            problems.append(
                (
                    "timing.timestep_s",
                    f"the skin ({stiffness_n_per_m:g} N/m) holds only at steps "
                    f"below {limit:.3g} s (harness.model.skin); {engine} is given {given:g}",
                )
            )
    return problems


def acquisition_slices(exp: Experiment, engines: list[str]) -> list:
    """One template record per slice of an acquisition sweep (engine x condition x mass x
    pump scale x tilt, in that order), at ``x_m = y_m = 0`` and seed 0; a sweep point is
    `dataclasses.replace(template, x_m=..., y_m=..., seed=...)`."""
    from dataclasses import replace

    from suctionbench.harness.trials.acquisition import AcquisitionTrial

    obj = _object_params(exp)
    masses = _axis(exp.sweep.mass_kg, obj.mass_kg)
    scales = _axis(exp.sweep.pump_scale, 1.0)
    tilts = _axis(exp.sweep.tilt_deg, 0.0)
    suction = _suction_fields(exp)
    hand_args = dict(exp.hand.args)
    if exp.hand.skin:  # absent when off, so that a hand without it keeps its trial keys
        hand_args["skin"] = "true"
    hand_args.setdefault("pad_width_m", exp.orifice.pad_width_m)
    hand_args.setdefault("orifice_diameter_m", round(suction["orifice_diameter_m"], 9))
    hand_args_items = tuple(sorted((k, str(v)) for k, v in hand_args.items()))
    mechanics = tuple(
        sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in exp.hand.mechanics.items())
    )
    templates = []
    for engine, condition in itertools.product(engines, exp.conditions):
        # Without suction the pump is irrelevant: one pump scale only (the baseline of all).
        cond_scales = scales if condition == "drag_suction" else [1.0]
        for solver, mass, scale, tilt in itertools.product(
            _solvers(exp, engine), masses, cond_scales, tilts
        ):
            templates.append(
                AcquisitionTrial(
                    engine=engine,
                    condition=condition,
                    object=replace(obj, mass_kg=mass),
                    x_m=0.0,
                    y_m=0.0,
                    tilt_deg=tilt,
                    pump_scale=scale,
                    medium=exp.medium.name,
                    **suction,
                    drag_coefficient=exp.medium.drag_coefficient,
                    finger_hydrodynamics=exp.finger_hydrodynamics,
                    friction_state=exp.friction_state,
                    friction_under_suction=exp.friction_under_suction,
                    timestep_s=trial_timestep_s(exp, engine),
                    close_time_s=exp.timing.close_time_s,
                    hold_time_s=exp.timing.hold_time_s,
                    end_when_settled=exp.timing.end_when_settled,
                    hand_args=hand_args_items,
                    mechanics=mechanics,
                    solver=solver,
                    seed=0,
                )
            )
    return templates


def _acquisition(exp: Experiment, engines: list[str]) -> list:
    """Every grid point of every slice (x outer, y inner, seed innermost)."""
    from dataclasses import replace

    grid = exp.sweep.grid
    xs = [x for x in grid.x_m.values() if not (grid.mirror_x and x < 0.0)]
    ys = grid.y_m.values()
    return [
        replace(template, x_m=x, y_m=y, seed=seed)
        for template in acquisition_slices(exp, engines)
        for x, y, seed in itertools.product(xs, ys, exp.sweep.seeds)
    ]


def _suction_curve(exp: Experiment, engines: list[str]) -> list:
    from suctionbench.harness.trials.suction_curve import SuctionCurveTrial

    return [
        SuctionCurveTrial(
            engine=engine,
            gap_m=gap,
            **_suction_fields(exp),
            timestep_s=exp.timing.timestep_for(engine),
            seed=seed,
            solver=solver,
        )
        for engine in engines
        for solver, gap, seed in itertools.product(
            _solvers(exp, engine), exp.sweep.gap_m.values(), exp.sweep.seeds
        )
    ]


def _friction(exp: Experiment, engines: list[str]) -> list:
    from suctionbench.harness.trials.friction import FrictionTrial

    return [
        FrictionTrial(
            engine=engine,
            material=material,
            medium=medium,
            normal_force_n=exp.timing.normal_force_n,
            ramp_rate_ns=exp.timing.ramp_rate_ns,
            timestep_s=exp.timing.timestep_for(engine),
            seed=seed,
            solver=solver,
            max_force_n=exp.pump.max_force_n,
        )
        for engine in engines
        for solver, material, medium, seed in itertools.product(
            _solvers(exp, engine),
            _axis(exp.sweep.materials, "acrylic"),
            _axis(exp.sweep.media, "water"),
            exp.sweep.seeds,
        )
    ]


def _pinch(exp: Experiment, engines: list[str]) -> list:
    """The pinch trials of either rig: the fixture (`harness.trials.pinch`, pads pressed with
    the commanded squeeze) or the hand (`harness.trials.hand_pinch`: the tendon squeezes, the
    reaction of suction goes on the fingers, as in the acquisition trials)."""
    o = exp.object
    if exp.rig == "hand":
        from suctionbench.harness.trials.hand_pinch import HandPinchTrial as trial_type

        rig_fields = {}  # the prism is sized from the fingers
    else:
        from suctionbench.harness.trials.pinch import PinchTrial as trial_type

        rig_fields = {
            "side_length_m": o.side_length_m,
            "mass_kg": o.mass_kg,
            # Sec. V-B: "We assume that suction flow does not apply an adhesive contact
            # force": the suction pulls the prism, its reaction is carried by the hand, not
            # the pad.
            "suction_reaction": "ground",
        }
    states = _axis(exp.sweep.friction_states, exp.friction_state)
    return [
        trial_type(
            engine=engine,
            vertex_angle_deg=float(alpha),
            condition=condition,
            friction_state=state,
            material=o.material,
            medium=exp.medium.name,
            initial_squeeze_n=exp.timing.normal_force_n,
            actuator_limit_n=exp.timing.max_squeeze_n,
            ramp_rate_ns=exp.timing.ramp_rate_ns,
            length_m=o.length_m,
            **rig_fields,
            **_suction_fields(exp),
            friction_under_suction=exp.friction_under_suction,
            timestep_s=exp.timing.timestep_for(engine),
            seed=seed,
            solver=solver,
        )
        for engine in engines
        for solver, condition, state, alpha, seed in itertools.product(
            _solvers(exp, engine),
            exp.conditions,
            states,
            exp.sweep.vertex_angle_deg,
            exp.sweep.seeds,
        )
    ]


def _contact_probe(exp: Experiment, engines: list[str]) -> list:
    from suctionbench.harness.trials.contact_probe import ContactProbeTrial

    # one hand and one step per stiffness and engine, not per trial (each compiles the hand)
    skins: dict[float | None, dict[str, float]] = {}
    for stiffness in _skin_stiffnesses(exp):
        skins[stiffness] = {}
        if exp.hand.skin:
            mechanics = _hand_mechanics(exp, stiffness)
            skins[stiffness] = {
                "skin_stiffness_n_per_m": mechanics.skin_stiffness_n_per_m,
                "skin_damping_ratio": mechanics.skin_damping_ratio,
            }
    steps = {(e, k): trial_timestep_s(exp, e, k) for e in engines for k in skins}
    return [
        ContactProbeTrial(
            engine=engine,
            surface=surface,
            normal_force_n=force,
            **_suction_fields(exp),
            timestep_s=steps[engine, stiffness],
            seed=seed,
            solver=solver,
            **skins[stiffness],
        )
        for engine in engines
        for stiffness, solver, surface, force, seed in itertools.product(
            skins,
            _solvers(exp, engine),
            _axis(exp.sweep.surfaces, "plate"),
            _axis(exp.sweep.normal_force_n, exp.timing.normal_force_n),
            exp.sweep.seeds,
        )
    ]


def _pinch_map(exp: Experiment, engines: list[str]) -> list:
    return [
        PinchMapPoint(
            vertex_angle_deg=float(alpha),
            mu=mu,
            suction_force_n=exp.pump.max_force_n,
            max_squeeze_n=exp.timing.max_squeeze_n,
            seed=seed,
        )
        for alpha, mu, seed in itertools.product(
            exp.sweep.vertex_angle_deg, exp.sweep.mu, exp.sweep.seeds
        )
    ]


_EXPANDERS = {
    "acquisition": _acquisition,
    "suction_curve": _suction_curve,
    "friction": _friction,
    "pinch": _pinch,
    "pinch_map": _pinch_map,
    "contact_probe": _contact_probe,
}


def expand(exp: Experiment, engines: list[str] | None = None) -> list:
    """The experiment's trial records, in a fixed order; `engines` narrows the experiment's."""
    chosen = [e for e in exp.engines if engines is None or e in engines or e == "analytic"]
    return _EXPANDERS[exp.kind](exp, chosen)


def run_record(record, want_frames: bool = False) -> tuple[dict[str, Any], Any]:
    """Run one record of any kind; returns (row, recorded frames or None)."""
    from suctionbench.harness.trials.acquisition import AcquisitionTrial

    if isinstance(record, AcquisitionTrial):
        from suctionbench.harness.runs.runner import acquisition_run_fn

        return acquisition_run_fn(record, want_frames)
    if isinstance(record, PinchMapPoint):
        return run_pinch_map_point(record), None
    kind = type(record).__name__
    if kind == "SuctionCurveTrial":
        from suctionbench.harness.trials.suction_curve import run_suction_curve

        return run_suction_curve(record).to_dict(), None
    if kind == "FrictionTrial":
        from suctionbench.harness.trials.friction import run_friction

        return run_friction(record).to_dict(), None
    if kind == "ContactProbeTrial":
        from suctionbench.harness.trials.contact_probe import run_contact_probe

        return run_contact_probe(record).to_dict(), None
    if kind == "PinchTrial":
        from suctionbench.harness.trials.pinch import run_pinch

        return run_pinch(record).to_dict(), None
    if kind == "HandPinchTrial":
        from suctionbench.harness.trials.hand_pinch import run_hand_pinch

        return run_hand_pinch(record).to_dict(), None
    raise TypeError(f"no runner for {kind}")


def experiment_params(exp: Experiment) -> dict[str, Any]:
    """What the metrics need to know of an experiment beyond its table."""
    params: dict[str, Any] = {"kind": exp.kind, "conditions": list(exp.conditions)}
    if exp.sweep.grid is not None:
        params["grid_step_m"] = exp.sweep.grid.x_m.step
        params["grid_step_y_m"] = exp.sweep.grid.y_m.step
        params["mirror_x"] = exp.sweep.grid.mirror_x
        refine = exp.sweep.grid.refine
        if refine is not None:  # the lattice the metrics fill in (harness.runs.sampling)
            params["refine_coarse_step_m"] = refine.coarse_step_m
            params["grid_x0_m"] = exp.sweep.grid.x_m.start
            params["grid_y0_m"] = exp.sweep.grid.y_m.start
    params["max_force_n"] = exp.pump.max_force_n
    params["max_squeeze_n"] = exp.timing.max_squeeze_n
    return params
