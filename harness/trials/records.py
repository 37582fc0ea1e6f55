"""Stable keys and flat table columns for trial records and their results.

A trial record is any frozen dataclass (`harness.trials.acquisition.AcquisitionTrial` or another
kind): pure data, hashable, the same on every machine. This module turns one into

* a key (`record_key`): sha256 of its canonical JSON and its class name, so that the store can
  tell which trials are done whatever the order, executor or machine;
* input columns (`record_columns`) and result columns (`result_columns`): flat dicts of JSON
  scalars, the columns of `trials.parquet`.

Flattening rules (generic, any dataclass):

* a nested dataclass's fields get its field name as prefix: `object.mass_kg` -> `object_mass_kg`;
* a tuple of (key, value) pairs at the top level gets its field name as prefix:
  `solver=(("iterations", 50),)` -> `solver_iterations`; inside a nested dataclass it shares
  that dataclass's prefix, since its keys already say what they are:
  `object.dims=(("radius_m", 0.024),)` -> `object_radius_m` (on a name collision, the full path
  `object_dims_radius_m` is used instead);
* a dict gets `<name>_<key>`: `finger_contacts["left_rear"]` -> `finger_contacts_left_rear`;
* a short sequence of numbers gets one column per element: a 3-vector with a unit gets the
  axis before the unit, `final_position_m` -> `final_x_m`, `final_y_m`, `final_z_m`
  (`position` is dropped, the axis says it), `half_extents_m` -> `half_extents_x_m`, ...;
  a name ending in its axes spells them, `quat_wxyz` -> `quat_w`, ... `quat_z`; others are
  numbered before the unit, if any (`contact_solref` -> `contact_solref_0`, `_1`);
* `solver_settings` (a result's dict of engine settings) is kept whole as the JSON string
  column `solver_settings_json`; any other value that is not a scalar becomes `<name>_json`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from typing import Any

KEY_HEX_CHARS = 32
"""Length of `record_key` (hex characters of the sha256)."""

_UNITS = frozenset(
    {
        "m", "kg", "s", "n", "nm", "rad", "deg", "ms", "rads", "ms2", "m2", "m3", "m3s", "pa",
        "kgm2", "kgm3", "hz",
    }
)  # fmt: skip
_AXES = ("x", "y", "z")
_JSON_KEYS = frozenset({"solver_settings"})


def _canonical(value: Any) -> Any:
    """A JSON-ready form of a value in which every float is exact (its repr)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            "__class__": type(value).__name__,
            **{f.name: _canonical(getattr(value, f.name)) for f in dataclasses.fields(value)},
        }
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return {"__float__": repr(float(value))}
    if isinstance(value, dict):
        return {str(k): _canonical(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_canonical(v) for v in value]
    if hasattr(value, "tolist"):  # numpy scalar or array
        return _canonical(value.tolist())
    raise TypeError(f"cannot key a value of type {type(value).__name__}: {value!r}")


def canonical_json(record: Any) -> str:
    """The canonical JSON of a dataclass record: sorted keys, floats as their exact repr."""
    if not (dataclasses.is_dataclass(record) and not isinstance(record, type)):
        raise TypeError(f"a trial record is a dataclass instance, not {type(record).__name__}")
    body = {"class": type(record).__name__, "fields": _canonical(dataclasses.asdict(record))}
    return json.dumps(body, sort_keys=True, separators=(",", ":"), allow_nan=False)


def record_key(record: Any) -> str:
    """A stable key of a trial record: the first 32 hex characters of a sha256.

    The hash covers the record's class name and the canonical JSON of `dataclasses.asdict`
    (sorted keys, floats via repr, so 0.1 and 0.1000000000000001 differ and 1 and 1.0 differ).
    It does not depend on the process, the machine or the Python hash seed.
    """
    return hashlib.sha256(canonical_json(record).encode()).hexdigest()[:KEY_HEX_CHARS]


def _scalar(value: Any) -> Any:
    """A plain Python scalar (numpy scalars unwrapped), or the value unchanged."""
    if hasattr(value, "item") and getattr(value, "shape", None) == ():
        return value.item()
    return value


def _is_scalar(value: Any) -> bool:
    return value is None or isinstance(value, (bool, int, float, str))


def _is_pairs(value: Any) -> bool:
    return (
        isinstance(value, tuple)
        and len(value) > 0
        and all(isinstance(p, tuple) and len(p) == 2 and isinstance(p[0], str) for p in value)
    )


def _split_unit(name: str) -> tuple[str, str]:
    """(`stem`, `_unit`) of a column name, `_unit` empty when the name carries none."""
    stem, sep, last = name.rpartition("_")
    if sep and stem and last in _UNITS:
        return stem, "_" + last
    return name, ""


def _sequence_columns(name: str, values: list[Any]) -> dict[str, Any] | None:
    """One column per element of a short numeric sequence; None when it is not one."""
    if not (0 < len(values) <= 9 and all(isinstance(v, (int, float)) for v in values)):
        return None
    if any(isinstance(v, bool) for v in values):
        return None
    stem, sep, last = name.rpartition("_")
    if sep and stem and len(last) == len(values) and set(last) <= set("wxyz"):
        return {f"{stem}_{axis}": v for axis, v in zip(last, values, strict=True)}
    stem, unit = _split_unit(name)
    if len(values) == 3 and unit:
        if stem.endswith("_position"):
            stem = stem[: -len("_position")]
        return {f"{stem}_{axis}{unit}": v for axis, v in zip(_AXES, values, strict=True)}
    return {f"{stem}_{i}{unit}": v for i, v in enumerate(values)}


def _json_text(value: Any) -> str:
    return json.dumps(to_jsonable(value), sort_keys=True, allow_nan=True)


def _put(out: dict[str, Any], name: str, value: Any) -> None:
    if name in out:
        raise ValueError(f"two values flatten to the column {name!r}")
    out[name] = value


def _flatten_value(out: dict[str, Any], name: str, value: Any) -> None:
    """Add the columns of one named value (not a dataclass, not pairs) to `out`."""
    value = _scalar(value)
    if _is_scalar(value):
        _put(out, name, value)
        return
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, dict):
        for key, item in value.items():
            _flatten_value(out, f"{name}_{key}", item)
        return
    if isinstance(value, (list, tuple)):
        items = [_scalar(v) for v in value]
        cols = _sequence_columns(name, items)
        if cols is not None:
            for col, item in cols.items():
                _put(out, col, item)
            return
    _put(out, f"{name}_json", _json_text(value))


def _flatten_record(out: dict[str, Any], prefix: str, record: Any) -> None:
    for f in dataclasses.fields(record):
        value = getattr(record, f.name)
        name = f"{prefix}{f.name}"
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            _flatten_record(out, f"{name}_", value)
        elif _is_pairs(value):
            shared = prefix if prefix else f"{name}_"
            keys = [f"{shared}{k}" for k, _ in value]
            if prefix and any(k in out for k in keys):
                shared = f"{name}_"
            for k, item in value:
                _flatten_value(out, f"{shared}{k}", item)
        elif isinstance(value, tuple) and len(value) == 0:
            continue  # an empty tuple of pairs (no overrides): no column
        else:
            _flatten_value(out, name, value)


def record_columns(record: Any) -> dict[str, Any]:
    """The inputs of a trial record as flat table columns of JSON scalars (module docstring)."""
    if not (dataclasses.is_dataclass(record) and not isinstance(record, type)):
        raise TypeError(f"a trial record is a dataclass instance, not {type(record).__name__}")
    out: dict[str, Any] = {}
    _flatten_record(out, "", record)
    return out


def result_columns(result: dict[str, Any]) -> dict[str, Any]:
    """A result dict (`TrialResult.to_dict()`) as flat table columns of JSON scalars.

    Lists become one column per element (`final_position_m` -> `final_x_m`, `final_y_m`,
    `final_z_m`), dicts `<name>_<key>`, `solver_settings` the JSON string `solver_settings_json`.
    """
    out: dict[str, Any] = {}
    for name, value in result.items():
        if name in _JSON_KEYS:
            _put(out, f"{name}_json", _json_text(value))
        else:
            _flatten_value(out, name, value)
    return out


def to_jsonable(value: Any) -> Any:
    """Plain JSON types: tuples to lists, numpy to Python, non-finite floats to None."""
    value = _scalar(value)
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if _is_scalar(value):
        return value
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return to_jsonable(dataclasses.asdict(value))
    if hasattr(value, "tolist"):
        return to_jsonable(value.tolist())
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        return [to_jsonable(v) for v in value]
    return str(value)
