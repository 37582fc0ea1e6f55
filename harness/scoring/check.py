"""`suctionbench check RUN_DIR`: every published claim scored for every engine, and baselines.

A run directory is either

- a *reproduce* run: ``run.json`` with ``schema_version``, ``kind: reproduce``, ``profile`` and
  ``experiments`` (name -> sub-directory, or a list of names), each sub-directory holding the
  ``trials.parquet`` and ``run.json`` of one experiment; every experiment of
  ``results/published/stuart2019.yaml`` is scored, and one the run lacks is ``not_run``;
- a *single-experiment* run (``suctionbench run``): ``trials.parquet`` and a ``run.json`` with
  ``schema_version`` and ``experiment``; only that experiment's claims are scored.

Anything else is not a run directory (`RunDirError`: exit 2, one line).

Each claim gives one row per engine (`CheckRow`): published value, simulated value, error
(value claims) or signed margin (the other kinds, `harness.scoring.claims.evaluate_claim`),
tolerance,
verdict (pass, fail, not_run), whether a model parameter was calibrated on the claim, whether
it is required. The exit code is 1 when a required row fails, else 0; ``not_run`` does not
fail (a profile whose sweep cannot resolve a claim says so in the rows).

What the metrics need beyond the tables (grid step, mirroring, pump) comes from the
experiment's ``run.json`` (``params``, or ``metadata.params``) when the run recorded it, else
from ``experiments/<name>.yaml`` at the run's profile (`resolve_params`).

Baselines (`results/baselines/<profile>.json`, written by `write_baseline`) hold the accepted
metrics of a run with the engine versions that made them. `check_run` compares each metric
with them like a benchmark regression: rows ``baseline.<experiment>.<metric>`` that pass when
``|new - old| <= max(tolerance_abs, tolerance_rel |old|)``; a baseline made with other engine
versions gives ``not_run`` rows with a note. Baseline rows are required: a regression fails
``check``.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, TextIO

import pandas as pd

from suctionbench.harness.paths import BASELINES_DIR, EXPERIMENTS_DIR
from suctionbench.harness.scoring import truncation
from suctionbench.harness.scoring.claims import (
    EXPERIMENTS,
    Claim,
    PublishedResults,
    evaluate_claim,
    load_published,
)
from suctionbench.harness.scoring.metrics import (
    claim_conditions,
    experiment_metrics,
    metric_key,
    reduce_series,
    scalar_metrics,
)

__all__ = [
    "BASELINE_SCHEMA_VERSION",
    "DEFAULT_BASELINES_DIR",
    "DEFAULT_TOLERANCE_ABS",
    "DEFAULT_TOLERANCE_REL",
    "CheckReport",
    "CheckRow",
    "ExperimentData",
    "RunData",
    "RunDirError",
    "baseline_path",
    "check_run",
    "compare_baseline",
    "format_table",
    "load_baseline",
    "load_run",
    "main",
    "resolve_params",
    "run_check",
    "write_baseline",
]

DEFAULT_BASELINES_DIR = BASELINES_DIR
RUN_FILE = "run.json"
TRIALS_FILE = "trials.parquet"
SCHEMA_VERSION = 1
BASELINE_SCHEMA_VERSION = 1
DEFAULT_TOLERANCE_REL = 0.01
"""Default relative tolerance of a baseline: 1 % of the accepted value."""
DEFAULT_TOLERANCE_ABS = 1e-9
"""Default absolute floor of a baseline tolerance, for metrics whose accepted value is 0."""
_GRID_KEYS = frozenset({"grid_step_m", "grid_step_y_m", "mirror_x"})


class RunDirError(ValueError):
    """The directory is missing or is not a suctionbench run directory; ``str`` is one line."""


# ----------------------------------------------------------------------------- loading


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
    override it; the grid (``grid_step_m``, ``grid_step_y_m``, ``mirror_x``)
    is taken whole from ``params`` when it names any of them, never mixed with the YAML's.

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


# ----------------------------------------------------------------------------- scoring


@dataclass(frozen=True)
class CheckRow:
    """One claim (or baseline metric) scored for one engine.

    Attributes:
        claim: The claim id, or ``baseline.<experiment>.<metric>``.
        engine: The engine (``analytic`` for the pinch map).
        experiment: The claim's experiment.
        metric: The metric scored (with its condition, `harness.scoring.metrics.metric_key`).
        published: The published reference (value, bound, or the other metric of an
            ordering; the accepted value of a baseline row); None for trends and ranges.
        simulated: The engine's value, None when not run.
        error: ``simulated - published`` for value claims and baselines, else the signed
            margin (> 0 holds with room, < 0 violated).
        tolerance: The claim's tolerance (a baseline row: the allowed change).
        verdict: ``pass``, ``fail`` or ``not_run``.
        calibrated: Whether a model parameter was fitted on this claim (not validation).
        required: Whether a fail makes ``check`` fail.
        source: Where in the paper (a baseline row: the baseline file).
        expected: The claim in words, e.g. ``34 ± 20``, ``<= 10``, ``> other_metric``.
        note: Why not run, or what else to know.
    """

    claim: str
    engine: str
    experiment: str
    metric: str
    published: float | None
    simulated: float | None
    error: float | None
    tolerance: float | None
    verdict: str
    calibrated: bool
    required: bool
    source: str
    expected: str = ""
    note: str = ""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict; non-finite numbers become None (the note says so)."""
        out = asdict(self)
        for key in ("published", "simulated", "error", "tolerance"):
            value = out[key]
            if isinstance(value, float) and not math.isfinite(value):
                out[key] = None
                extra = f"{key} is {value}"
                out["note"] = f"{out['note']}; {extra}" if out["note"] else extra
        return out


@dataclass
class CheckReport:
    """Everything `check_run` found.

    Attributes:
        run: The loaded run.
        rows: Claim rows (published order, then engine), then baseline rows.
        metrics: Experiment -> engine -> metric -> value
        (`harness.scoring.metrics.experiment_metrics`).
        errors: Experiment -> why its metrics could not be computed.
        baseline: The baseline file compared with, or None.
        notes: Run-level notes (baseline missing, another version, ...).
    """

    run: RunData
    rows: list[CheckRow]
    metrics: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    errors: dict[str, str] = field(default_factory=dict)
    baseline: Path | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        """1 when a required row fails, else 0."""
        return 1 if any(r.required and r.verdict == "fail" for r in self.rows) else 0

    def counts(self) -> dict[str, int]:
        """Number of rows per verdict, plus ``required_fail``."""
        out = {"pass": 0, "fail": 0, "not_run": 0, "required_fail": 0}
        for r in self.rows:
            out[r.verdict] += 1
            out["required_fail"] += int(r.required and r.verdict == "fail")
        return out

    def to_json(self) -> dict[str, Any]:
        """``{"claims": [row, ...]}``, the documented ``--json`` output."""
        return {"claims": [r.to_dict() for r in self.rows]}


def _expected(claim: Claim) -> str:
    tol = f" (tol {claim.tolerance:g})" if claim.tolerance else ""
    if claim.kind == "value":
        return f"{claim.value:g} ± {claim.tolerance:g}"
    if claim.kind == "threshold":
        return f"{claim.op} {claim.bound:g}{tol}"
    if claim.kind == "ordering":
        return f"{claim.op} {claim.other_metric}{tol}"
    if claim.kind == "range":
        return f"[{claim.low:g}, {claim.high:g}]{tol}"
    return f"{claim.direction}{tol}"


def _resolve(value: Any, claim: Claim) -> tuple[float | None, str]:
    """A metric's value as the claim scores it (series reduced), and a note."""
    if value is None:
        return None, "metric not computed from this run's table"
    if isinstance(value, list):
        if claim.kind != "trend" or claim.direction is None:
            return None, "a series metric needs a trend claim"
        reduced = reduce_series(value, claim.direction)
        if reduced is None:
            return None, "series has too few points"
        return reduced, f"worst step of {len(value)} points"
    return float(value), ""


def score_claim(claim: Claim, engine: str, metrics: Mapping[str, Any] | None) -> CheckRow:
    """Scores one claim for one engine from that engine's metrics.

    Args:
        claim: The claim.
        engine: The engine.
        metrics: The engine's metrics (`harness.scoring.metrics.experiment_metrics`), or None when
        the
            engine has no trials.

    Returns:
        The row.
    """
    key = metric_key(claim.metric, claim.condition)
    note = ""
    if metrics is None:
        simulated, note = None, "engine has no trials in this run"
    else:
        simulated, note = _resolve(metrics.get(key), claim)
        if simulated is None:
            note = truncation.note(claim.experiment, claim.metric, metrics) or note
    others: dict[str, float | None] = {}
    if claim.kind == "ordering" and claim.other_metric is not None and metrics is not None:
        other, other_note = _resolve(
            metrics.get(metric_key(claim.other_metric, claim.condition)), claim
        )
        if claim.other_metric != claim.metric:
            others[claim.other_metric] = other
        if other is None and simulated is not None:
            cut = truncation.note(claim.experiment, claim.other_metric, metrics)
            note = f"{claim.other_metric}: {cut or other_note}"
    verdict = evaluate_claim(claim, simulated, others)
    if verdict.verdict != "not_run" and note.startswith("metric not"):
        note = ""
    return CheckRow(
        claim=claim.id,
        engine=engine,
        experiment=claim.experiment,
        metric=key,
        published=verdict.published,
        simulated=verdict.simulated,
        error=verdict.error,
        tolerance=verdict.tolerance,
        verdict=verdict.verdict,
        calibrated=claim.calibrated,
        required=claim.required,
        source=claim.source,
        expected=_expected(claim),
        note=note,
    )


def _experiment_metrics(
    data: ExperimentData, published: PublishedResults
) -> tuple[dict[str, dict[str, Any]], str]:
    if data.table is None:
        return {}, data.note or "not run"
    conditions = claim_conditions(published.claims).get(data.name, [])
    try:
        metrics = experiment_metrics(data.name, data.table, data.params, conditions or None)
    except KeyError as exc:
        return {}, f"cannot score: {exc.args[0] if exc.args else exc} unknown (params: " + (
            f"{data.note})" if data.note else "none found)"
        )
    except ValueError as exc:
        return {}, f"cannot score: {exc}"
    return metrics, ""


def check_run(
    run_dir: str | Path,
    ci_only: bool = False,
    baselines_dir: str | Path | None = None,
    published: PublishedResults | None = None,
) -> CheckReport:
    """Scores every claim of the run's experiments for every engine (module docstring).

    Args:
        run_dir: A reproduce run or a single-experiment run.
        ci_only: Score only the claims marked ``ci`` (the coarse CI profile).
        baselines_dir: Compare with ``<baselines_dir>/<profile>.json`` when it exists; None
            compares with nothing.
        published: The claims; default ``results/published/stuart2019.yaml``.

    Returns:
        The report; its ``exit_code`` is the ``check`` exit code.

    Raises:
        RunDirError: The directory is not a run directory (one-line message).
    """
    run = load_run(run_dir)
    published = published or load_published()
    report = CheckReport(run=run, rows=[])
    for name, data in run.experiments.items():
        metrics, error = _experiment_metrics(data, published)
        report.metrics[name] = metrics
        if error:
            report.errors[name] = error
        claims = published.for_experiment(name) if name in EXPERIMENTS else []
        for claim in claims:
            if ci_only and not claim.ci:
                continue
            engines = data.engines or ["-"]
            for engine in engines:
                if data.table is None or error:
                    row = score_claim(claim, engine, None)
                    row = _with_note(row, error or "not run")
                else:
                    row = score_claim(claim, engine, metrics.get(engine))
                report.rows.append(row)
    if baselines_dir is not None:
        path = baseline_path(baselines_dir, run.profile)
        if path.is_file():
            report.baseline = path
            try:
                baseline = load_baseline(path)
            except (OSError, ValueError) as exc:  # json.JSONDecodeError is a ValueError
                report.notes.append(f"baseline {path} unreadable: {exc}")
                report.rows.append(
                    _baseline_row(
                        "*",
                        "*",
                        "-",
                        None,
                        None,
                        None,
                        "not_run",
                        str(path),
                        f"unreadable baseline: {exc}",
                    )
                )
            else:
                report.rows += compare_baseline(baseline, report, path)
        else:
            report.notes.append(f"no baseline {path} for profile {run.profile or 'default'}")
    return report


def _with_note(row: CheckRow, note: str) -> CheckRow:
    return CheckRow(**{**asdict(row), "note": note})


# ----------------------------------------------------------------------------- baselines


def baseline_path(baselines_dir: str | Path, profile: str | None) -> Path:
    """``<baselines_dir>/<profile>.json`` (``default.json`` for a run without a profile)."""
    return Path(baselines_dir) / f"{profile or 'default'}.json"


def _engine_versions(table: pd.DataFrame | None) -> dict[str, str]:
    if table is None or "engine" not in table.columns or "engine_version" not in table.columns:
        return {}
    out: dict[str, str] = {}
    for engine, group in table.groupby("engine", sort=True):
        versions = sorted({str(v) for v in group["engine_version"].dropna()})
        if versions:
            out[str(engine)] = versions[0] if len(versions) == 1 else ", ".join(versions)
    return out


def _encode(value: float) -> float | str:
    return value if math.isfinite(value) else repr(value)


def _decode(value: Any) -> float | None:
    if value is None:
        return None
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return None
    return float(value)


def write_baseline(
    run_dir: str | Path,
    path: str | Path | None = None,
    tolerance_rel: float = DEFAULT_TOLERANCE_REL,
    tolerance_abs: float = DEFAULT_TOLERANCE_ABS,
    published: PublishedResults | None = None,
) -> Path:
    """Accepts a run's numbers as the new baseline of its profile.

    Args:
        run_dir: A finished run directory.
        path: Where to write; default ``results/baselines/<profile>.json``.
        tolerance_rel: Allowed relative change of a metric before ``check`` flags it.
        tolerance_abs: Absolute floor of the allowed change (metrics whose value is 0).
        published: The claims (for the conditions of conditioned metrics).

    Returns:
        The file written.

    Raises:
        RunDirError: The directory is not a run directory.
        ValueError: A tolerance is negative or not finite.
    """
    for name, tol in (("tolerance_rel", tolerance_rel), ("tolerance_abs", tolerance_abs)):
        if not (math.isfinite(tol) and tol >= 0.0):
            raise ValueError(f"{name} must be finite and >= 0, got {tol!r}")
    run = load_run(run_dir)
    published = published or load_published()
    out_path = Path(path) if path is not None else baseline_path(DEFAULT_BASELINES_DIR, run.profile)
    versions: dict[str, dict[str, str]] = {}
    metrics: dict[str, dict[str, dict[str, float | str]]] = {}
    for name, data in run.experiments.items():
        if data.table is None:
            continue
        values, _ = _experiment_metrics(data, published)
        if not values:
            continue
        versions[name] = _engine_versions(data.table)
        metrics[name] = {
            engine: {k: _encode(v) for k, v in sorted(scalar_metrics(m).items())}
            for engine, m in sorted(values.items())
        }
    engines: dict[str, str] = {}
    for per_engine in versions.values():
        for engine, version in per_engine.items():
            engines.setdefault(engine, version)
    body = {
        "schema_version": BASELINE_SCHEMA_VERSION,
        "profile": run.profile,
        "source_run": str(run.path),
        "tolerance_rel": tolerance_rel,
        "tolerance_abs": tolerance_abs,
        "engine_versions": engines,
        "experiment_engine_versions": versions,
        "metrics": metrics,
    }
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(json.dumps(body, indent=1, sort_keys=False, allow_nan=False) + "\n")
    return out_path


def load_baseline(path: str | Path) -> dict[str, Any]:
    """Reads a baseline file.

    Raises:
        ValueError: It is not a baseline of this schema version.
    """
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or data.get("schema_version") != BASELINE_SCHEMA_VERSION:
        raise ValueError(f"{path}: not a suctionbench baseline (schema {BASELINE_SCHEMA_VERSION})")
    return data


def _baseline_row(
    experiment: str,
    metric: str,
    engine: str,
    old: float | None,
    new: float | None,
    tolerance: float | None,
    verdict: str,
    source: str,
    note: str = "",
) -> CheckRow:
    error = None
    if old is not None and new is not None and math.isfinite(old) and math.isfinite(new):
        error = new - old
    return CheckRow(
        claim=f"baseline.{experiment}.{metric}",
        engine=engine,
        experiment=experiment,
        metric=metric,
        published=old,
        simulated=new,
        error=error,
        tolerance=tolerance,
        verdict=verdict,
        calibrated=False,
        required=True,
        source=source,
        expected="= baseline" + (f" ± {tolerance:.3g}" if tolerance is not None else ""),
        note=note,
    )


def compare_baseline(
    baseline: Mapping[str, Any], report: CheckReport, source: str | Path = "baseline"
) -> list[CheckRow]:
    """Rows comparing the report's metrics with an accepted baseline (module docstring).

    Args:
        baseline: A baseline (`load_baseline`).
        report: The report whose ``metrics`` and run tables are compared.
        source: The baseline's name, for the rows.

    Returns:
        One row per baseline metric of the run's experiments; a metric missing from the run
        fails; an engine whose version differs gives one ``not_run`` row
        ``baseline.<experiment>.*``; an experiment the run lacks gives one ``not_run`` row.
    """
    source = str(source)
    tol_rel = float(baseline.get("tolerance_rel", DEFAULT_TOLERANCE_REL))
    tol_abs = float(baseline.get("tolerance_abs", DEFAULT_TOLERANCE_ABS))
    accepted = baseline.get("metrics", {})
    versions_then = baseline.get("experiment_engine_versions", {})
    rows: list[CheckRow] = []
    for experiment, per_engine in accepted.items():
        data = report.run.experiments.get(experiment)
        if data is None:
            continue  # a single-experiment run compares its own experiment only
        if data.table is None:
            rows.append(
                _baseline_row(
                    experiment,
                    "*",
                    "-",
                    None,
                    None,
                    None,
                    "not_run",
                    source,
                    "experiment not in this run",
                )
            )
            continue
        versions_now = _engine_versions(data.table)
        then = versions_then.get(experiment, baseline.get("engine_versions", {}))
        new_metrics = report.metrics.get(experiment, {})
        for engine, values in per_engine.items():
            if engine not in new_metrics:
                rows.append(
                    _baseline_row(
                        experiment,
                        "*",
                        engine,
                        None,
                        None,
                        None,
                        "fail",
                        source,
                        "engine has no metrics in this run",
                    )
                )
                continue
            if then.get(engine) != versions_now.get(engine):
                rows.append(
                    _baseline_row(
                        experiment,
                        "*",
                        engine,
                        None,
                        None,
                        None,
                        "not_run",
                        source,
                        f"baseline made with {engine} {then.get(engine)}, this run has "
                        f"{versions_now.get(engine)}: accept new numbers with write_baseline",
                    )
                )
                continue
            now = scalar_metrics(new_metrics[engine])
            for metric, raw in values.items():
                old = _decode(raw)
                new = now.get(metric)
                if new is None:
                    rows.append(
                        _baseline_row(
                            experiment,
                            metric,
                            engine,
                            old,
                            None,
                            None,
                            "fail",
                            source,
                            "metric missing from this run",
                        )
                    )
                    continue
                if old is None or not math.isfinite(old) or not math.isfinite(new):
                    same = old is not None and (old == new or (math.isnan(old) and math.isnan(new)))
                    rows.append(
                        _baseline_row(
                            experiment,
                            metric,
                            engine,
                            old,
                            new,
                            None,
                            "pass" if same else "fail",
                            source,
                        )
                    )
                    continue
                allowed = max(tol_abs, tol_rel * abs(old))
                verdict = "pass" if abs(new - old) <= allowed * (1 + 1e-12) else "fail"
                rows.append(
                    _baseline_row(experiment, metric, engine, old, new, allowed, verdict, source)
                )
    return rows


# ----------------------------------------------------------------------------- output


def _num(value: float | None) -> str:
    if value is None:
        return "-"
    if not math.isfinite(value):
        return str(value)
    return f"{value:.4g}"


def format_table(report: CheckReport, all_baseline_rows: bool = False) -> str:
    """The plain-text claims table and a summary line.

    Args:
        report: The check report.
        all_baseline_rows: Print every baseline row; by default only those that did not pass
            (a summary line counts the rest).

    Returns:
        The text, ending with a newline.
    """
    header = ("verdict", "claim", "engine", "simulated", "expected", "error", "flags", "note")
    lines: list[tuple[str, ...]] = []
    hidden = 0
    for r in report.rows:
        if r.claim.startswith("baseline.") and r.verdict == "pass" and not all_baseline_rows:
            hidden += 1
            continue
        flags = ",".join(f for f, on in (("req", r.required), ("cal", r.calibrated)) if on)
        lines.append(
            (
                r.verdict.upper().replace("NOT_RUN", "NOT RUN"),
                r.claim,
                r.engine,
                _num(r.simulated),
                r.expected,
                _num(r.error),
                flags,
                r.note,
            )
        )
    widths = [
        max(len(h), *(len(line[i]) for line in lines)) if lines else len(h)
        for i, h in enumerate(header)
    ]
    widths[-1] = 0

    def fmt(cells: Sequence[str]) -> str:
        return "  ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)).rstrip()

    out = [
        f"suctionbench check {report.run.path} ({report.run.kind} run, profile "
        f"{report.run.profile or '-'})",
        fmt(header),
        fmt(["-" * w for w in widths[:-1]] + [""]),
    ]
    out += [fmt(line) for line in lines]
    c = report.counts()
    if hidden:
        out.append(f"({hidden} baseline rows passed, not shown)")
    out += report.notes
    out.append(
        f"{len(report.rows)} rows: {c['pass']} pass, {c['fail']} fail "
        f"({c['required_fail']} required), {c['not_run']} not run -> "
        f"{'FAIL' if report.exit_code else 'OK'}"
    )
    return "\n".join(out) + "\n"


def run_check(
    run_dir: str | Path,
    as_json: bool = False,
    ci_only: bool = False,
    baselines_dir: str | Path | None = DEFAULT_BASELINES_DIR,
    stdout: TextIO | None = None,
    stderr: TextIO | None = None,
) -> int:
    """What ``suctionbench check RUN_DIR [--json]`` does; returns the exit code.

    Args:
        run_dir: The run directory.
        as_json: Print exactly ``{"claims": [...]}`` (`CheckRow` fields) instead of a table.
        ci_only: Score only the ``ci`` claims.
        baselines_dir: Where ``<profile>.json`` baselines are; None: no baseline check.
        stdout: Where the output goes (default ``sys.stdout``).
        stderr: Where the one-line error goes (default ``sys.stderr``).

    Returns:
        0 when every required claim passes, 1 when one fails, 2 for a bad run directory
        (one line ``suctionbench: error: ...`` on stderr).
    """
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    try:
        report = check_run(run_dir, ci_only=ci_only, baselines_dir=baselines_dir)
    except RunDirError as exc:
        print(f"suctionbench: error: {exc}", file=stderr)
        return 2
    if as_json:
        stdout.write(json.dumps(report.to_json(), indent=1, allow_nan=False) + "\n")
    else:
        stdout.write(format_table(report))
    return report.exit_code


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m suctionbench.harness.scoring.check RUN_DIR [--json] [--ci-only] [--no-baseline]
    [--accept]``.

    ``--accept`` writes the run's numbers as the baseline of its profile
    (``results/baselines/<profile>.json``, or ``--baseline-file``) instead of checking.
    """
    import argparse

    parser = argparse.ArgumentParser(
        prog="python -m suctionbench.harness.scoring.check", description=__doc__.split("\n")[0]
    )
    parser.add_argument("run_dir")
    parser.add_argument("--json", action="store_true", help='print {"claims": [...]}')
    parser.add_argument("--ci-only", action="store_true", help="score only the ci claims")
    parser.add_argument("--no-baseline", action="store_true", help="skip the baseline check")
    parser.add_argument("--accept", action="store_true", help="write the run as the baseline")
    parser.add_argument("--baseline-file", default=None, help="baseline to write (--accept)")
    parser.add_argument("--tolerance-rel", type=float, default=DEFAULT_TOLERANCE_REL)
    args = parser.parse_args(argv)
    if args.accept:
        try:
            path = write_baseline(args.run_dir, args.baseline_file, args.tolerance_rel)
        except (RunDirError, ValueError) as exc:
            print(f"suctionbench: error: {exc}", file=sys.stderr)
            return 2
        print(f"wrote {path}")
        return 0
    baselines = None if args.no_baseline else DEFAULT_BASELINES_DIR
    return run_check(args.run_dir, args.json, args.ci_only, baselines)


if __name__ == "__main__":
    sys.exit(main())
