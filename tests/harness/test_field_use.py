"""Every field a user writes reaches the trial records, or is rejected (issue 9).

For each kind of experiment, every field of the schema is changed in turn on a shipped
experiment: a field the kind uses must change the expanded trial records (or the scoring
parameters), a field it does not use must be rejected by validation, and a metadata field
must change nothing.
"""

from __future__ import annotations

import copy
from typing import Any

import pytest
import yaml

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand, experiment_params
from suctionbench.harness.runs.field_use import FIELD_USE, METADATA
from suctionbench.harness.runs.rounds import experiment_plan
from suctionbench.harness.runs.schema import Experiment, ExperimentError, load_experiment
from suctionbench.harness.trials.records import record_key

BASE = {
    "acquisition": "pvc_tube_grid",
    "friction": "friction_table",
    "pinch": "triangle_pinch",
    "suction_curve": "suction_force_curve",
    "pinch_map": "pinch_map",
    "contact_probe": "contact_compliance",
}

# One change per field, as a patch deep-merged into the experiment's YAML (None deletes a key).
CHANGES: dict[str, dict[str, Any]] = {
    "name": {"name": "renamed"},
    "description": {"description": "changed"},
    "paper": {"paper": "elsewhere"},
    "claims": {"claims": []},
    "tags": {"tags": ["other"]},
    "engines": {"engines": ["mujoco"]},
    "rig": {"rig": "hand"},
    "hand.skin": {"hand": {"skin": True}},
    "hand.args": {"hand": {"args": {"finger_length_m": 0.125}}},
    "hand.mechanics": {"hand": {"mechanics": {"preload_nm": [0.011, 0.015, 0.02]}}},
    "object.mass_kg": {"object": {"mass_kg": 0.2}},
    "object.material": {"object": {"material": "sandpaper"}},
    "object.buoyancy": {"object": {"buoyancy": "none"}},
    "object.length_m": {"object": {"length_m": 0.08}},
    "medium.name": {"medium": {"name": "air"}},
    "medium.density_kgm3": {"medium": {"density_kgm3": 1025.0}},
    "medium.drag_coefficient": {"medium": {"drag_coefficient": 3.0}},
    "pump.max_flow_lpm": {"pump": {"max_flow_lpm": 3.0}},
    "pump.max_force_n": {"pump": {"max_force_n": 1.5}},
    "orifice.area_mm2": {"orifice": {"area_mm2": 25.0}},
    "orifice.pad_width_m": {"orifice": {"pad_width_m": 0.018}},
    "friction_state": {"friction_state": "dynamic"},
    "friction_under_suction": {"friction_under_suction": True},
    "finger_hydrodynamics": {"finger_hydrodynamics": True},
    "timing.timestep_s": {"timing": {"timestep_s": 0.0005}},
    "timing.close_time_s": {"timing": {"close_time_s": 1.2}},
    "timing.hold_time_s": {"timing": {"hold_time_s": 0.6}},
    "timing.end_when_settled": {"timing": {"end_when_settled": False}},
    "timing.normal_force_n": {"timing": {"normal_force_n": 2.0}},
    "timing.ramp_rate_ns": {"timing": {"ramp_rate_ns": 3.0}},
    "timing.max_squeeze_n": {"timing": {"max_squeeze_n": 5.0}},
    "sweep.grid": {"sweep": {"grid": {"x_m": {"start": 0.0, "stop": 0.12, "step": 0.04}}}},
    "sweep.mass_kg": {"sweep": {"mass_kg": [0.2]}},
    "sweep.pump_scale": {"sweep": {"pump_scale": [2.0]}},
    "sweep.tilt_deg": {"sweep": {"tilt_deg": [3.0]}},
    "sweep.vertex_angle_deg": {"sweep": {"vertex_angle_deg": [33.0]}},
    "sweep.materials": {"sweep": {"materials": ["sandpaper"]}},
    "sweep.media": {"sweep": {"media": ["air"]}},
    "sweep.friction_states": {"sweep": {"friction_states": ["static"]}},
    "sweep.gap_m": {"sweep": {"gap_m": {"start": 0.001, "stop": 0.002, "step": 0.001}}},
    "sweep.mu": {"sweep": {"mu": [0.7]}},
    "sweep.rays": {"sweep": {"rays": {"angles_deg": [20.0]}}},
    "sweep.seeds": {"sweep": {"seeds": [1]}},
    "conditions": {"conditions": ["drag"]},
    "solver": {"solver": {"mujoco": {"iterations": 50}}},
    "contact": {"contact": "matched"},
    "sweep.solver": {"sweep": {"solver": {"mujoco": {"iterations": [50]}}}},
    "sweep.normal_force_n": {"sweep": {"normal_force_n": [3.0]}},
    "sweep.surfaces": {"sweep": {"surfaces": ["tube"]}},
    "sweep.skin_stiffness_n_per_m": {"sweep": {"skin_stiffness_n_per_m": [2e4]}},
}

# Changes that need a companion change to stay valid, applied to both sides of the comparison.
COMPANIONS: dict[tuple[str, str], dict[str, Any]] = {
    ("acquisition", "sweep.tilt_deg"): {"sweep": {"grid": {"mirror_x": False}}},
    ("pinch", "friction_state"): {"sweep": {"friction_states": None}},
    ("contact_probe", "timing.normal_force_n"): {"sweep": {"normal_force_n": None}},
    # the skin runs on the stiff contact only (harness.model.skin)
    ("acquisition", "hand.skin"): {"contact": "stiff"},
    ("contact_probe", "hand.skin"): {"contact": "stiff"},
    ("contact_probe", "sweep.skin_stiffness_n_per_m"): {"hand": {"skin": True}, "contact": "stiff"},
    ("contact_probe", "hand.mechanics"): {"contact": "stiff", "hand": {"skin": True}},
}
# A different change for a kind whose experiment already holds the generic one.
OVERRIDE: dict[tuple[str, str], dict[str, Any]] = {
    ("pinch", "conditions"): {"conditions": ["suction"]},
    ("pinch", "object.length_m"): {"object": {"length_m": 0.02}},
    ("pinch", "friction_under_suction"): {"friction_under_suction": False},
    # a contact probe's rig takes the skin's mechanics only
    ("contact_probe", "hand.mechanics"): {
        "hand": {"skin": True, "mechanics": {"skin_stiffness_n_per_m": 2e4}}
    },
    # the hand pinch sizes its prism itself and takes angles up to 19.13 deg
    ("pinch", "rig"): {
        "rig": "hand",
        "object": {"side_length_m": None, "mass_kg": None},
        "sweep": {"vertex_angle_deg": [10.0]},
    },
}
FULL_OBJECT = {"shape": "cylinder", "diameter_m": 0.05, "length_m": 0.1, "mass_kg": 0.1}
# Fields that have one valid value for a kind: nothing to change (the schema says so).
FIXED = {("pinch_map", "engines"): "a pinch map is analytic: engines must be [analytic]"}
SECTIONS = ("hand", "object", "medium", "pump", "orifice", "timing", "sweep")
STRUCTURE = {"schema_version", "kind", "profiles", "object.shape", "object.diameter_m"}
STRUCTURE |= {"object.size_m", "object.side_length_m", "sweep.grid.mirror_x"}


def _schema_fields() -> set[str]:
    out = set()
    for name, info in Experiment.model_fields.items():
        if name in SECTIONS:
            model = info.annotation
            if name == "object":
                from suctionbench.harness.runs.schema import ObjectSpec as model
            out |= {f"{name}.{sub}" for sub in model.model_fields}
        else:
            out.add(name)
    return out


def _merge(base: dict, patch: dict) -> dict:
    out = copy.deepcopy(base)
    for key, value in patch.items():
        if value is None:
            out.pop(key, None)
        elif isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _load(tmp_path, data: dict):
    path = tmp_path / "exp.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return load_experiment(path)


def _footprint(exp) -> tuple:
    """The expanded records, the first round of the run's plan (where the ray and refined
    region searches start: `harness.runs.rounds`) and the scoring parameters."""
    records = expand(exp)
    first_round = experiment_plan(exp).next_round({})
    return (
        tuple(record_key(r) for r in records),
        tuple(record_key(r) for r in first_round),
        tuple(sorted(experiment_params(exp).items())),
    )


def test_every_schema_field_is_walked():
    fields = _schema_fields()
    assert fields - set(CHANGES) - STRUCTURE == set()
    for use in FIELD_USE.values():
        assert use <= fields


@pytest.mark.parametrize("kind", list(BASE))
def test_every_field_changes_the_records_or_is_rejected(kind, tmp_path):
    base = yaml.safe_load((EXPERIMENTS_DIR / f"{BASE[kind]}.yaml").read_text())
    base = _merge(base, base.pop("profiles", {}).get("ci", {}))  # the small grid, no overlay
    for field, change in CHANGES.items():
        if (kind, field) in FIXED:
            continue
        reference = _merge(base, COMPANIONS.get((kind, field), {}))
        patch = OVERRIDE.get((kind, field), change)
        if field.startswith("object.") and "object" not in base:
            patch = {"object": {**FULL_OBJECT, **patch["object"]}}
        data = _merge(reference, patch)
        if field in METADATA:
            assert _footprint(_load(tmp_path, data)) == _footprint(_load(tmp_path, reference))
        elif field in FIELD_USE[kind]:
            changed, unchanged = _footprint(_load(tmp_path, data)), _footprint(
                _load(tmp_path, reference)
            )
            assert changed != unchanged, f"{kind}: {field} does not reach the trials"
        else:
            with pytest.raises(ExperimentError, match=field.replace(".", r"\.")):
                _load(tmp_path, data)
