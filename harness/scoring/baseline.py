"""Baselines: accepting a run's metrics, reading them back, comparing a new run with them.

Baselines (`results/baselines/<profile>.json`, written by `write_baseline`) hold the accepted
metrics of a run with the engine versions that made them. `compare_baseline` compares each
metric with them like a benchmark regression: rows ``baseline.<experiment>.<metric>`` that pass
when ``|new - old| <= max(tolerance_abs, tolerance_rel |old|)``; a baseline made with other
engine versions gives ``not_run`` rows with a note. Baseline rows are required: a regression
fails ``check``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from suctionbench.harness.paths import BASELINES_DIR
from suctionbench.harness.scoring.claims import PublishedResults, load_published
from suctionbench.harness.scoring.metrics import scalar_metrics
from suctionbench.harness.scoring.rows import CheckReport, CheckRow, _experiment_metrics
from suctionbench.harness.scoring.run_data import load_run

__all__ = [
    "BASELINE_SCHEMA_VERSION",
    "DEFAULT_BASELINES_DIR",
    "DEFAULT_TOLERANCE_ABS",
    "DEFAULT_TOLERANCE_REL",
    "baseline_path",
    "compare_baseline",
    "load_baseline",
    "write_baseline",
]

DEFAULT_BASELINES_DIR = BASELINES_DIR
BASELINE_SCHEMA_VERSION = 1
DEFAULT_TOLERANCE_REL = 0.01
"""Default relative tolerance of a baseline: 1 % of the accepted value."""
DEFAULT_TOLERANCE_ABS = 1e-9
"""Default absolute floor of a baseline tolerance, for metrics whose accepted value is 0."""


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
