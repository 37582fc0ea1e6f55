"""Which experiment fields reach the trials of each kind: the rest is metadata or rejected.

Every field a user writes reaches the simulation and its record, or is rejected
(`unused_fields`, called by `harness.runs.schema.Experiment`'s validation). A field is named by
its dotted path (`medium.density_kgm3`); a field listed for a kind is one that
`harness.runs.experiments.expand` passes into that kind's trial records (or into the scoring
parameters, `experiment_params`); `tests/harness/test_field_use.py` changes each one and checks
that the records change.
"""

from __future__ import annotations

from typing import Any

from suctionbench.harness._text import an as _an

METADATA = frozenset({"schema_version", "name", "description", "paper", "claims", "tags"})
"""Fields that describe an experiment and reach no trial (`profiles` is an overlay of the
others, validated with them; `kind` selects which trials there are)."""

_GRID_SWEEP = {"sweep.grid", "sweep.seeds"}
_SUCTION = {"pump.max_flow_lpm", "pump.max_force_n", "orifice.area_mm2", "orifice.pad_width_m"}
_SOLVER = {"solver", "contact", "sweep.solver"}

FIELD_USE: dict[str, frozenset[str]] = {
    "acquisition": frozenset(
        {
            "engines",
            "hand.skin",
            "hand.args",
            "hand.mechanics",
            "object.shape",
            "object.diameter_m",
            "object.length_m",
            "object.size_m",
            "object.mass_kg",
            "object.buoyancy",
            "object.material",
            "medium.name",
            "medium.density_kgm3",
            "medium.drag_coefficient",
            "finger_hydrodynamics",
            "conditions",
            "friction_state",
            "friction_under_suction",
            "timing.timestep_s",
            "timing.close_time_s",
            "timing.hold_time_s",
            "timing.end_when_settled",
            "sweep.mass_kg",
            "sweep.pump_scale",
            "sweep.tilt_deg",
            "sweep.rays",
        }
        | _SOLVER
        | _SUCTION
        | _GRID_SWEEP
    ),
    "friction": frozenset(
        {
            "engines",
            "pump.max_force_n",
            "timing.timestep_s",
            "timing.normal_force_n",
            "timing.ramp_rate_ns",
            "sweep.materials",
            "sweep.media",
            "sweep.seeds",
        }
        | _SOLVER
    ),
    "pinch": frozenset(
        {
            "rig",
            "engines",
            "object.shape",
            "object.side_length_m",
            "object.length_m",
            "object.mass_kg",
            "object.material",
            "medium.name",
            "medium.density_kgm3",
            "conditions",
            "friction_state",
            "friction_under_suction",
            "timing.timestep_s",
            "timing.normal_force_n",
            "timing.ramp_rate_ns",
            "timing.max_squeeze_n",
            "sweep.vertex_angle_deg",
            "sweep.friction_states",
            "sweep.seeds",
        }
        | _SOLVER
        | _SUCTION
    ),
    "suction_curve": frozenset(
        {"engines", "medium.density_kgm3", "timing.timestep_s", "sweep.gap_m", "sweep.seeds"}
        | _SOLVER
        | _SUCTION
    ),
    "contact_probe": frozenset(
        {
            "engines",
            "hand.skin",
            "hand.mechanics",
            "medium.density_kgm3",
            "timing.timestep_s",
            "timing.normal_force_n",
            "sweep.normal_force_n",
            "sweep.surfaces",
            "sweep.skin_stiffness_n_per_m",
            "sweep.seeds",
        }
        | _SOLVER
        | _SUCTION
    ),
    "pinch_map": frozenset(
        {
            "engines",
            "pump.max_force_n",
            "timing.max_squeeze_n",
            "sweep.vertex_angle_deg",
            "sweep.mu",
            "sweep.seeds",
        }
    ),
}


def set_fields(experiment: Any) -> dict[str, Any]:
    """Dotted path -> value of every field the user wrote (pydantic `model_fields_set`): the
    top-level fields, and one level into the sections (`medium.density_kgm3`); a range or a
    grid counts as one field."""
    out: dict[str, Any] = {}
    for name in sorted(experiment.model_fields_set):
        value = getattr(experiment, name)
        if hasattr(value, "model_fields_set"):
            for sub in sorted(value.model_fields_set):
                out[f"{name}.{sub}"] = getattr(value, sub)
        else:
            out[name] = value
    return out


def unused_fields(experiment: Any) -> list[tuple[str, str]]:
    """(field, message) for each written field that would reach no trial of its kind.

    A field written with its default value passes (it changes nothing, so nothing is lost);
    `friction_state` does not reach a pinch whose sweep gives `friction_states`, nor
    `timing.normal_force_n` a contact probe whose sweep gives `normal_force_n`.
    """
    use = FIELD_USE[experiment.kind]
    problems = []
    for path, value in set_fields(experiment).items():
        if path in METADATA or path in ("kind", "profiles"):
            continue
        if path == "friction_state" and experiment.kind == "pinch":
            if experiment.sweep.friction_states:
                problems.append((path, "has no effect: sweep.friction_states sets the state"))
            continue
        if path == "timing.normal_force_n" and experiment.kind == "contact_probe":
            if experiment.sweep.normal_force_n:
                problems.append((path, "has no effect: sweep.normal_force_n sets the presses"))
            continue
        if path not in use and value != _default(experiment, path):
            problems.append((path, f"has no effect on an experiment of kind {experiment.kind}"))
    return problems


def _default(model: Any, path: str) -> Any:
    """The schema default of a dotted field."""
    head, _, rest = path.partition(".")
    info = type(model).model_fields[head]
    if not rest:
        return info.get_default(call_default_factory=True)
    return _default(getattr(model, head), rest)


HALF_TURN_SYMMETRIC_SHAPES = frozenset({"cylinder", "sphere", "box"})
"""Shapes that map onto themselves under a half turn about the palm's y axis, as placed (a
cylinder or box with its axes along the grasp frame's, a sphere)."""


def mirror_problems(experiment: Any) -> list[tuple[str, str]]:
    """`mirror_x` only where it holds (Fig. 2f: the fingers are staggered along z).

    The hand maps onto itself under a half turn about y, (x, y, z) -> (-x, y, -z), not under
    x -> -x; that half turn maps an object at -x onto one at +x only if the object is
    symmetric under it too. A tilt about +x becomes the opposite tilt, so a tilted sweep is
    never mirrored.
    """
    grid = experiment.sweep.grid
    if grid is None or not grid.mirror_x:
        return []
    tilts = [t for t in (experiment.sweep.tilt_deg or []) if t != 0.0]
    if tilts:
        return [
            (
                "sweep.grid.mirror_x",
                f"a tilt of {tilts[0]:g} deg at -x is a tilt of {-tilts[0]:g} deg at +x under "
                "the hand's half turn about y: sweep the full x range, mirror_x: false",
            )
        ]
    shape = experiment.object.shape if experiment.object is not None else None
    if shape not in HALF_TURN_SYMMETRIC_SHAPES:
        return [
            (
                "sweep.grid.mirror_x",
                f"{_an(shape)} is not symmetric under the hand's half turn about y: "
                "sweep the full x range, mirror_x: false",
            )
        ]
    return []
