"""Loading a run directory: its ``run.json`` files, trial tables and experiment params.

A run directory is either

- a *reproduce* run: ``run.json`` with ``schema_version``, ``kind: reproduce``, ``profile`` and
  ``experiments`` (name -> sub-directory, or a list of names), each sub-directory holding the
  ``trials.parquet`` and ``run.json`` of one experiment; every experiment of
  ``results/published/stuart2019.yaml`` is loaded, and one the run lacks is ``not run``;
- a *single-experiment* run (``suctionbench run``): ``trials.parquet`` and a ``run.json`` with
  ``schema_version`` and ``experiment``; only that experiment is loaded.

Anything else is not a run directory (`RunDirError`, one line).

What the metrics need beyond the tables (grid step, mirroring, pump) comes from the
experiment's ``run.json`` (``params``, or ``metadata.params``) when the run recorded it, else
from ``experiments/<name>.yaml`` at the run's profile (`resolve_params`).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.scoring.claims import EXPERIMENTS

__all__ = [
    "RUN_FILE",
    "SCHEMA_VERSION",
    "TRIALS_FILE",
    "ExperimentData",
    "RunData",
    "RunDirError",
    "load_run",
    "resolve_params",
]

RUN_FILE = "run.json"
TRIALS_FILE = "trials.parquet"
SCHEMA_VERSION = 1
_GRID_KEYS = frozenset(
    {"grid_step_m", "grid_step_y_m", "mirror_x", "refine_coarse_step_m", "grid_x0_m", "grid_y0_m"}
)


class RunDirError(ValueError):
    """The directory is missing or is not a suctionbench run directory; ``str`` is one line."""


@dataclass
class ExperimentData:
    """One experiment of a run: its table, its ``run.json``, and what the metrics need.

    Attributes:
        name: The experiment.
        path: The directory of its ``trials.parquet``.
        info: Its ``run.json`` (empty if absent).
        table: The trials, or None when the experiment was not run (no ``trials.parquet``).
        params: What the metrics need beyond the table (`resolve_params`).
        engines: The engines expected to have run it (the table's, plus the experiment's).
        note: Why it was not run or where the params came from.
    """

    name: str
    path: Path
    info: dict[str, Any]
    table: pd.DataFrame | None
    params: dict[str, Any]
    engines: list[str]
    note: str = ""


@dataclass
class RunData:
    """A loaded run directory.

    Attributes:
        path: The run directory.
        kind: ``reproduce`` or ``single``.
        info: Its top-level ``run.json``.
        profile: The run's profile (``quick``, ``paper``, ``ci``) if recorded.
        experiments: Experiment name -> `ExperimentData`, for every experiment of the run
            (a reproduce run: every paper experiment with claims as well).
    """

    path: Path
    kind: str
    info: dict[str, Any]
    profile: str | None
    experiments: dict[str, ExperimentData]


def _read_info(path: Path, run_dir: Path) -> dict[str, Any]:
    try:
        info = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        raise RunDirError(
            f"{run_dir}: not a suctionbench run directory (run.json is not valid JSON)"
        ) from None
    if not isinstance(info, dict):
        raise RunDirError(
            f"{run_dir}: not a suctionbench run directory (run.json is not a JSON object)"
        )
    return info


def _profile(info: Mapping[str, Any]) -> str | None:
    meta = info.get("metadata") if isinstance(info.get("metadata"), dict) else {}
    profile = info.get("profile", meta.get("profile"))
    return str(profile) if profile is not None else None


def _explicit_params(info: Mapping[str, Any]) -> dict[str, Any] | None:
    for holder in (info, info.get("metadata")):
        if isinstance(holder, dict) and isinstance(holder.get("params"), dict):
            return dict(holder["params"])
    return None


def resolve_params(
    name: str, info: Mapping[str, Any], profile: str | None
) -> tuple[dict[str, Any], str]:
    """What the metrics of one experiment need beyond its table, and where it came from.

    The experiment as the run recorded it (``metadata.experiment`` of its ``run.json``), else
    its YAML (``experiments/<name>.yaml`` at ``profile``), gives the grid step, mirroring,
    pump, orifice, object and engines (`harness.runs.experiments.experiment_params` plus those);
    ``params`` recorded in the experiment's ``run.json`` (top level or under ``metadata``)
    override it; the grid (``grid_step_m``, ``grid_step_y_m``, ``mirror_x`` and, for a refined
    grid, ``refine_coarse_step_m``, ``grid_x0_m``, ``grid_y0_m``) is taken whole from
    ``params`` when it names any of them, never mixed with the YAML's.

    Args:
        name: The experiment.
        info: The experiment's ``run.json``.
        profile: The run's profile, or None for the YAML's base.

    Returns:
        ``(params, source)``, source naming what was used ("" when nothing was found).
    """
    params: dict[str, Any] = {}
    sources: list[str] = []
    path = EXPERIMENTS_DIR / f"{name}.yaml"
    meta = info.get("metadata") if isinstance(info.get("metadata"), dict) else {}
    spec = meta.get("experiment")
    if isinstance(spec, dict):
        try:
            from suctionbench.harness.runs.schema import Experiment

            params.update(_params_from_experiment(Experiment.model_validate(spec)))
            sources.append("run.json experiment")
        except Exception:  # another schema version: fall back to the YAML on disk
            spec = None
    if not isinstance(spec, dict) and path.is_file():
        try:
            from suctionbench.harness.runs.schema import load_experiment

            exp = load_experiment(path, profile)
            params.update(_params_from_experiment(exp))
            sources.append(f"experiments/{name}.yaml" + (f" ({profile})" if profile else ""))
        except Exception as exc:  # a broken YAML must not stop the scoring of the others
            sources.append(f"experiments/{name}.yaml unreadable: {str(exc).splitlines()[0]}")
    explicit = _explicit_params(info)
    if explicit is not None:
        if _GRID_KEYS & set(explicit):  # the grid is taken whole from one source, never mixed
            for key in _GRID_KEYS:
                params.pop(key, None)
        params.update(explicit)
        sources.append("run.json params")
    return params, "; ".join(sources)


def _params_from_experiment(exp: Any) -> dict[str, Any]:
    """The metric params of a validated `harness.runs.schema.Experiment`."""
    params: dict[str, Any] = {}
    try:
        from suctionbench.harness.runs.experiments import experiment_params

        params.update(experiment_params(exp))
    except ImportError:  # pragma: no cover - the module is part of the harness
        pass
    grid = exp.sweep.grid
    if grid is not None:
        params.setdefault("grid_step_m", grid.x_m.step)
        params.setdefault("grid_step_y_m", grid.y_m.step)
        params.setdefault("mirror_x", grid.mirror_x)
    params.setdefault("engines", list(exp.engines))
    params.setdefault("max_flow_lpm", exp.pump.max_flow_lpm)
    params.setdefault("max_force_n", exp.pump.max_force_n)
    params.setdefault("orifice_area_mm2", exp.orifice.area_mm2)
    params.setdefault("pad_width_m", exp.orifice.pad_width_m)
    params.setdefault("density_kgm3", exp.medium.density_kgm3)
    params.setdefault("drag_coefficient", exp.medium.drag_coefficient)
    params.setdefault("max_squeeze_n", exp.timing.max_squeeze_n)
    if exp.object is not None:
        params.setdefault("material", exp.object.material)
        if exp.object.diameter_m is not None:
            params.setdefault("object_diameter_m", exp.object.diameter_m)
        if exp.object.length_m is not None:
            params.setdefault("object_length_m", exp.object.length_m)
    return params


def _requested_engines(info: Mapping[str, Any]) -> list[str] | None:
    for holder in (info, info.get("metadata")):
        if isinstance(holder, dict) and isinstance(holder.get("engines"), list):
            return [str(e) for e in holder["engines"]]
    return None


def _load_experiment(
    name: str, path: Path, profile: str | None, requested: list[str] | None, run_dir: Path
) -> ExperimentData:
    info = _read_info(path / RUN_FILE, run_dir) if (path / RUN_FILE).is_file() else {}
    params, source = resolve_params(name, info, profile)
    table = None
    note = source
    trials = path / TRIALS_FILE
    if trials.is_file():
        try:
            table = pd.read_parquet(trials)
        except Exception as exc:
            raise RunDirError(f"{trials}: unreadable trials table ({type(exc).__name__})") from None
    else:
        note = "not run" if not path.is_dir() else f"not run (no {TRIALS_FILE})"
    engines: set[str] = set()
    if table is not None and "engine" in table.columns:
        engines |= {str(e) for e in table["engine"].dropna()}
    if name == "pinch_map":
        engines.add("analytic")
    else:
        declared = [e for e in params.get("engines", []) if e != "analytic"]
        if requested is not None:
            declared = [e for e in declared if e in requested]
        engines |= set(declared)
    return ExperimentData(name, path, info, table, params, sorted(engines), note)


def load_run(run_dir: str | Path) -> RunData:
    """Reads a run directory (module docstring) and every experiment table in it.

    Args:
        run_dir: A reproduce run or a single-experiment run.

    Returns:
        The loaded run.

    Raises:
        RunDirError: The directory is missing, is not a run directory, has another schema
            version, or holds an unreadable table. Its message is one line.
    """
    path = Path(run_dir)
    if not path.exists():
        raise RunDirError(f"{path}: no such directory")
    if not path.is_dir():
        raise RunDirError(f"{path}: not a directory")
    if not (path / RUN_FILE).is_file():
        raise RunDirError(f"{path}: not a suctionbench run directory (no {RUN_FILE})")
    info = _read_info(path / RUN_FILE, path)
    if "schema_version" not in info:
        raise RunDirError(
            f"{path}: not a suctionbench run directory ({RUN_FILE} has no schema_version)"
        )
    if info["schema_version"] != SCHEMA_VERSION:
        raise RunDirError(
            f"{path}: {RUN_FILE} schema version {info['schema_version']!r}, this suctionbench "
            f"reads version {SCHEMA_VERSION}"
        )
    profile = _profile(info)
    requested = _requested_engines(info)
    experiments: dict[str, ExperimentData] = {}
    if info.get("kind") == "reproduce" or "experiments" in info:
        listed = info.get("experiments")
        if isinstance(listed, list) and all(isinstance(n, str) for n in listed):
            listed = {n: n for n in listed}
        if not isinstance(listed, dict) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in listed.items()
        ):
            raise RunDirError(
                f"{path}: not a suctionbench run directory ({RUN_FILE} experiments is not a "
                "mapping of names to directories)"
            )
        names = list(listed) + [
            n for n in EXPERIMENTS if n not in listed and n != "pulloff"
        ]  # the optional pulloff experiment is listed only when run
        for name in names:
            sub = path / listed.get(name, name)
            experiments[name] = _load_experiment(name, sub, profile, requested, path)
            if name not in listed:
                experiments[name].table = None
                experiments[name].note = "not run"
        return RunData(path, "reproduce", info, profile, experiments)
    name = info.get("experiment")
    if not isinstance(name, str) or not name:
        raise RunDirError(
            f"{path}: not a suctionbench run directory ({RUN_FILE} names no experiment)"
        )
    experiments[name] = _load_experiment(name, path, profile, requested, path)
    return RunData(path, "single", info, profile, experiments)
