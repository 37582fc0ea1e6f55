"""Baselines: accepting a run's metrics and verdicts, reading them back, comparing a new run.

Baselines (`results/baselines/<profile>.json`, written by `write_baseline`, i.e.
``suctionbench check RUN --accept``) hold the accepted metrics of a run, the engine versions
that made them, the verdict of every claim × engine the profile scores (the ``ci`` claims at the
``ci`` profile, every claim otherwise), and its expected failures: each claim × engine that
does not pass (fails, or is not run) with its measured value and a one-line reason.

`compare_baseline` compares each metric like a benchmark regression: rows
``baseline.<experiment>.<metric>`` that pass when ``|new - old| <= max(tolerance_abs,
tolerance_rel |old|)``. `compare_verdicts` compares the verdicts: a claim × engine whose
verdict differs from the accepted one gives a failing ``baseline.verdict.<claim>`` row, in
either direction (a pass that now fails, or an expected failure that now passes, as a strict
xfail does); one whose verdict is the accepted expected failure is marked known
(`CheckRow.known`) and does not fail ``check``. An engine whose version differs from the
baseline's is not compared: one ``baseline.engine_version`` row per engine, which fails under
``--ci`` (with the re-accept command) and is not run otherwise.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from suctionbench.harness.paths import BASELINES_DIR
from suctionbench.harness.scoring import sensitivity
from suctionbench.harness.scoring.claims import PublishedResults, load_published
from suctionbench.harness.scoring.experiment_inputs import run_fingerprints
from suctionbench.harness.scoring.metrics import RESOLUTION_KEY, scalar_metrics
from suctionbench.harness.scoring.rows import CheckReport, CheckRow, score_run
from suctionbench.harness.scoring.run_data import RunData, load_run

__all__ = [
    "BASELINE_SCHEMA_VERSION",
    "DEFAULT_BASELINES_DIR",
    "DEFAULT_TOLERANCE_ABS",
    "DEFAULT_TOLERANCE_REL",
    "MissingReasonError",
    "accept_command",
    "baseline_path",
    "compare_baseline",
    "compare_rows",
    "compare_verdicts",
    "compare_inputs",
    "apply_noise_allowance",
    "machine_description",
    "metric_row",
    "expected_failure_rows",
    "held_out",
    "load_baseline",
    "version_mismatches",
    "write_baseline",
]

DEFAULT_BASELINES_DIR = BASELINES_DIR
BASELINE_SCHEMA_VERSION = 2
"""2: with ``verdicts`` and ``expected_failures`` (1 held metrics only); an optional
``sensitivity`` (`harness.scoring.sensitivity`) from the perturbed runs it was accepted with."""
DEFAULT_TOLERANCE_REL = 0.01
"""Default relative tolerance of a baseline: 1 % of the accepted value."""
DEFAULT_TOLERANCE_ABS = 1e-9
"""Default absolute floor of a baseline tolerance, for metrics whose accepted value is 0."""


class MissingReasonError(ValueError):
    """Accepting a run whose failures lack a one-line reason; ``str`` is one line."""


def accept_command(run_dir: str | Path) -> str:
    """The command that re-accepts a run as its profile's baseline."""
    return f"suctionbench check {run_dir} --accept"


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


def _encode(value: float | None) -> float | str | None:
    if value is None:
        return None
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


def _key(claim: str, engine: str) -> str:
    return f"{claim}@{engine}"


def expected_failure_rows(report: CheckReport) -> list[CheckRow]:
    """The claim rows a baseline of this report records as expected failures: every row that
    does not pass (fails, or is not run), each of which then needs a one-line reason."""
    return [r for r in report.claim_rows() if r.verdict != "pass"]


def _replaced_baseline(path: Path) -> dict[str, Any]:
    """The baseline file about to be replaced, or {} when there is none (or it is unreadable)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _previous_reasons(data: Mapping[str, Any]) -> dict[str, str]:
    """``claim@engine`` -> reason of the expected failures in the replaced baseline."""
    out: dict[str, str] = {}
    for entry in data.get("expected_failures", []) or []:
        if isinstance(entry, dict) and entry.get("reason"):
            out[_key(str(entry.get("claim")), str(entry.get("engine")))] = str(entry["reason"])
    return out


def _reason(row: CheckRow, given: Mapping[str, str], previous: Mapping[str, str]) -> str:
    key = _key(row.claim, row.engine)
    for source in (given.get(key), given.get(row.claim), previous.get(key)):
        if source and source.strip():
            return " ".join(source.split())
    return ""


def write_baseline(
    run_dir: str | Path,
    path: str | Path | None = None,
    tolerance_rel: float = DEFAULT_TOLERANCE_REL,
    tolerance_abs: float = DEFAULT_TOLERANCE_ABS,
    published: PublishedResults | None = None,
    reasons: Mapping[str, str] | None = None,
    ensemble: Sequence[str | Path] = (),
    baselines_dir: str | Path = DEFAULT_BASELINES_DIR,
) -> Path:
    """Accepts a run's numbers and verdicts as the new baseline of its profile.

    Every claim × engine that does not pass (fails, or is not run) is recorded as an expected
    failure with its measured value and a one-line reason. The reason comes from ``reasons``
    (key ``claim@engine``, or ``claim`` for every engine of it), else from the expected
    failure of the same claim × engine in the file being replaced; a failure without one is
    refused, so that a disagreement is never accepted without saying why.

    Args:
        run_dir: A finished run directory.
        path: Where to write; default ``<baselines_dir>/<profile>.json``.
        tolerance_rel: Allowed relative change of a metric before ``check`` flags it.
        tolerance_abs: Absolute floor of the allowed change (metrics whose value is 0).
        published: The claims (default ``results/published/stuart2019.yaml``).
        reasons: One-line reasons of the expected failures.
        ensemble: The run's perturbed members (``reproduce --perturb K``): the baseline
            stores how far each metric and verdict moved among them
            (`harness.scoring.sensitivity`), from which ``check`` takes its tolerances.
        baselines_dir: The folder of baselines, when ``path`` is not given (default the
            shipped ``results/baselines``).

    Returns:
        The file written.

    Raises:
        RunDirError: The directory is not a run directory.
        ValueError: A tolerance is negative or not finite; a member is not a perturbed run of
            the same profile and engines (one line).
        MissingReasonError: A failure has no reason (nothing is written).
    """
    for name, tol in (("tolerance_rel", tolerance_rel), ("tolerance_abs", tolerance_abs)):
        if not (math.isfinite(tol) and tol >= 0.0):
            raise ValueError(f"{name} must be finite and >= 0, got {tol!r}")
    run = load_run(run_dir)
    published = published or load_published()
    out_path = Path(path) if path is not None else baseline_path(baselines_dir, run.profile)
    ci_only = run.profile == "ci"
    report = score_run(run, published, ci_only=ci_only)
    members = [_member(run, m) for m in ensemble]
    member_reports = [score_run(m, published, ci_only=ci_only) for m in members]
    replaced = _replaced_baseline(out_path)
    previous = _previous_reasons(replaced)
    given = dict(reasons or {})
    failures = []
    missing = []
    for row in expected_failure_rows(report):
        reason = _reason(row, given, previous)
        if not reason:
            missing.append(
                f"{_key(row.claim, row.engine)} ({row.verdict}, measured "
                f"{_num(row.simulated)}, expected {row.expected})"
            )
            continue
        failures.append(
            {
                "claim": row.claim,
                "engine": row.engine,
                "evidence": row.evidence,
                "verdict": row.verdict,
                "simulated": _encode(row.simulated),
                "expected": row.expected,
                "reason": reason,
            }
        )
    if missing:
        raise MissingReasonError(
            f"{len(missing)} failure(s) need a one-line reason (--reason CLAIM@ENGINE=TEXT or "
            f"--reasons FILE): " + "; ".join(missing)
        )
    versions: dict[str, dict[str, str]] = {}
    metrics: dict[str, dict[str, dict[str, float | str | None]]] = {}
    resolutions: dict[str, dict[str, dict[str, float]]] = {}
    for name, data in run.experiments.items():
        values = report.metrics.get(name)
        if data.table is None or not values:
            continue
        versions[name] = _engine_versions(data.table)
        metrics[name] = {
            engine: {k: _encode(v) for k, v in sorted(scalar_metrics(m).items())}
            for engine, m in sorted(values.items())
        }
        found = {
            engine: dict(sorted(m[RESOLUTION_KEY].items()))
            for engine, m in sorted(values.items())
            if m.get(RESOLUTION_KEY)
        }
        if found:
            resolutions[name] = found
    engines: dict[str, str] = {}
    for per_engine in versions.values():
        for engine, version in per_engine.items():
            engines.setdefault(engine, version)
    verdicts: dict[str, dict[str, str]] = {}
    discriminating: dict[str, dict[str, bool]] = {}
    for row in report.claim_rows():
        verdicts.setdefault(row.claim, {})[row.engine] = row.verdict
        if row.discriminating is not None:
            discriminating.setdefault(row.claim, {})[row.engine] = row.discriminating
    flags = _claim_flags(report, published)
    changes = _flag_changes(replaced, flags, verdicts, given)
    body = {
        "schema_version": BASELINE_SCHEMA_VERSION,
        "profile": run.profile,
        "source_run": _describe_run(run.path),
        "machine": machine_description(),
        "tolerance_rel": tolerance_rel,
        "tolerance_abs": tolerance_abs,
        "engine_versions": engines,
        "experiment_engine_versions": versions,
        "claims_scored": "ci" if ci_only else "all",
        "verdicts": verdicts,
        "claims": flags,
        "discriminating": discriminating,
        "flag_changes": changes,
        "expected_failures": failures,
        "experiment_inputs": run_fingerprints(run),
        "metrics": metrics,
        "resolutions": resolutions,
    }
    if members:
        names = [_describe_run(m.path) for m in members]
        body["sensitivity"] = sensitivity.measure(report, member_reports, names)
        body["sensitivity"]["held_out"] = held_out(body, report, member_reports, names, published)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text(json.dumps(body, indent=1, sort_keys=False, allow_nan=False) + "\n")
    return out_path


def held_out(
    body: Mapping[str, Any],
    report: CheckReport,
    member_reports: Sequence[CheckReport],
    names: Sequence[str],
    published: PublishedResults,
) -> dict[str, Any]:
    """How often the gate fails a run it never saw, measured on the ensemble itself.

    Each member in turn is left out: the baseline is accepted from the nominal run and the
    other members (`sensitivity.measure`), and the left-out member is checked against it as
    ``check --ci`` would (changed verdicts, missing rows and controls, metrics beyond their
    tolerance). A member that fails is a run 1 µm away, with nothing physical changed, that
    this ensemble size would have rejected: the fraction of them estimates the chance that a
    fresh runner meets a false failure with one member fewer than the baseline has.

    Returns:
        ``{"members": n, "failing_members": k, "failing_rows": {member: ["row@engine", ...]},
        "counts": [rows rounding can explain, per member], "rate": their mean,
        "rows_at_stake": the mean rows at stake per member, "allowance": a whole run's}``
        (``failing_rows`` lists only the members that failed).
    """
    failing: dict[str, list[str]] = {}
    counts: list[int] = []
    stakes: list[int] = []
    for i, (member, name) in enumerate(zip(member_reports, names, strict=True)):
        others = [m for j, m in enumerate(member_reports) if j != i]
        reduced = {**body, "sensitivity": sensitivity.measure(report, others, [])}
        copy = CheckReport(run=member.run, rows=list(member.rows), metrics=member.metrics)
        rows = compare_verdicts(reduced, copy)
        rows += compare_rows(reduced, copy, published)
        rows += compare_baseline(reduced, copy, strict=True)
        blocking = [r for r in rows if r.blocks]
        counts.append(sum(sensitivity.rounding_can_explain(r.claim, r.metric) for r in blocking))
        stakes.append(_rows_at_stake(reduced, CheckReport(run=copy.run, rows=copy.rows + rows)))
        if blocking:
            failing[name] = sorted({f"{r.claim}@{r.engine}" for r in blocking})
    rate = sum(counts) / len(counts) if counts else 0.0
    return {
        "members": len(member_reports),
        "failing_members": len(failing),
        "failing_rows": failing,
        "counts": counts,
        "rate": rate,
        "rows_at_stake": sum(stakes) / len(stakes) if stakes else 0.0,
        "allowance": sensitivity.noise_allowance(rate),
    }


def _rows_at_stake(baseline: Mapping[str, Any], report: CheckReport) -> int:
    """The rows of a checked report that rounding could make fail: its metric rows against
    the baseline and its claim rows with an accepted verdict."""
    accepted = _accepted(baseline)
    metrics = sum(
        1
        for r in report.rows
        if r.claim.startswith("baseline.")
        and not r.claim.startswith(("baseline.verdict.", "baseline.control."))
        and sensitivity.rounding_can_explain(r.claim, r.metric)
    )
    return metrics + sum(1 for r in report.claim_rows() if (r.claim, r.engine) in accepted)


def apply_noise_allowance(baseline: Mapping[str, Any], report: CheckReport) -> int | None:
    """Marks the failing rows that rounding can explain as ``noise`` when there are no more
    of them than rounding alone gives (`sensitivity.noise_allowance` at the held-out members'
    rate, scaled to the rows this run puts at stake: a run of one experiment gets that
    experiment's share); the claim row of a changed verdict goes with its
    ``baseline.verdict`` row. Returns the allowance, None when the baseline has no held-out
    measurement (every failing row then fails ``check``)."""
    held = (baseline.get("sensitivity") or {}).get("held_out") or {}
    rate, stake = held.get("rate"), held.get("rows_at_stake")
    if not isinstance(rate, int | float) or not isinstance(stake, int | float) or stake <= 0:
        return None
    at_stake = _rows_at_stake(baseline, report)
    allowance = sensitivity.noise_allowance(rate * at_stake / stake)
    noisy = [
        i
        for i, r in enumerate(report.rows)
        if r.blocks and sensitivity.rounding_can_explain(r.claim, r.metric)
    ]
    if not noisy or len(noisy) > allowance:
        if noisy:
            report.notes.append(
                f"{len(noisy)} rows beyond their tolerance or changed: more than the "
                f"{allowance} of {at_stake} that rounding alone gives (p < "
                f"{sensitivity.FREQUENCY_P_VALUE:g}), so each of them fails"
            )
        return allowance
    counts = held.get("counts") or []
    why = (
        f"one of {len(noisy)} of {at_stake} rows beyond tolerance; rounding alone gives up to "
        f"{allowance} (runs 1 um apart, each left out of the ensemble, failed "
        f"{', '.join(str(c) for c in counts)} of {stake:.0f})"
    )
    changed = set()
    for i in noisy:
        row = report.rows[i] = CheckRow(**{**asdict(report.rows[i]), "noise": why})
        if row.claim.startswith("baseline.verdict."):
            changed.add((row.claim.removeprefix("baseline.verdict."), row.engine))
    for i, r in enumerate(report.rows):
        if (r.claim, r.engine) in changed and r.blocks:
            report.rows[i] = CheckRow(**{**asdict(r), "noise": why})
    return allowance


def _seeds(run: RunData) -> set[int]:
    seeds: set[int] = set()
    for data in run.experiments.values():
        if data.table is not None and "seed" in data.table.columns:
            seeds.update(int(s) for s in data.table["seed"].dropna().unique())
    return seeds


def _member(nominal: RunData, path: str | Path) -> RunData:
    """A perturbed member of `nominal`'s ensemble, loaded; ValueError (one line) when it is
    not one: another profile or engines, or trials with the nominal run's seeds."""
    member = load_run(path)
    if member.profile != nominal.profile:
        raise ValueError(
            f"{path}: profile {member.profile} is not the accepted run's {nominal.profile}"
        )
    for name, data in nominal.experiments.items():
        other = member.experiments.get(name)
        if data.table is not None and (other is None or other.table is None):
            raise ValueError(f"{path}: has no {name}, which the accepted run has")
        if data.table is not None and sorted(other.engines) != sorted(data.engines):
            raise ValueError(f"{path}: {name} ran {other.engines}, the accepted run {data.engines}")
    shared = _seeds(member) & _seeds(nominal)
    if shared:
        raise ValueError(
            f"{path}: trials with seed {min(shared)} as in the accepted run: not a perturbed "
            f"member (make one with `suctionbench reproduce --perturb K`, K >= 1)"
        )
    return member


def machine_description() -> str:
    """The CPU model and core count of this machine, e.g. ``AMD EPYC, nproc 2``."""
    import os
    import platform

    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model or platform.processor() or platform.machine()}, nproc {os.cpu_count()}"


def _describe_run(path: Path) -> str:
    """A run directory as a baseline names it: relative to the working directory when it is
    below it, else its own name (never a machine's absolute path)."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return path.name


_FLAGS = ("required", "ci", "evidence")


def _claim_flags(report: CheckReport, published: PublishedResults) -> dict[str, dict[str, Any]]:
    """Claim -> its ``required``, ``ci`` and ``evidence`` as scored, for the claims the report
    has rows of."""
    scored = {r.claim for r in report.claim_rows()}
    return {
        c.id: {flag: getattr(c, flag) for flag in _FLAGS}
        for c in published.claims
        if c.id in scored
    }


def _flag_changes(
    previous: Mapping[str, Any],
    flags: Mapping[str, Mapping[str, Any]],
    verdicts: Mapping[str, Mapping[str, str]],
    given: Mapping[str, str],
) -> list[dict[str, Any]]:
    """What differs from the baseline being replaced (``previous``, {} for none) in which
    claims are scored and their flags, each with its reason; a change without one is refused."""
    old_flags = previous.get("claims") or {}
    old_verdicts = previous.get("verdicts") or {}
    changes: list[dict[str, Any]] = []
    missing: list[str] = []
    for claim in sorted(set(old_verdicts) | set(old_flags)):
        was = old_flags.get(claim)
        now = flags.get(claim)
        if claim not in verdicts:
            change = {"claim": claim, "was": was or "scored", "now": "not scored"}
        elif was is not None and now is not None and dict(was) != dict(now):
            change = {"claim": claim, "was": dict(was), "now": dict(now)}
        else:
            continue
        reason = (given.get(claim) or "").strip()
        if not reason:
            missing.append(f"{claim} ({change['was']} -> {change['now']})")
            continue
        changes.append({**change, "reason": " ".join(reason.split())})
    if missing:
        raise MissingReasonError(
            f"{len(missing)} claim(s) no longer scored or with other flags than the baseline "
            f"need a one-line reason (--reason CLAIM=TEXT): " + "; ".join(missing)
        )
    return changes


def load_baseline(path: str | Path) -> dict[str, Any]:
    """Reads a baseline file.

    Raises:
        ValueError: It is not a baseline of this schema version (the message says how to
            re-accept).
    """
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or "schema_version" not in data:
        raise ValueError(f"{path}: not a suctionbench baseline")
    if data["schema_version"] != BASELINE_SCHEMA_VERSION:
        raise ValueError(
            f"{path}: baseline schema {data['schema_version']!r}, this suctionbench reads "
            f"{BASELINE_SCHEMA_VERSION}: re-accept with `suctionbench check RUN --accept`"
        )
    return data


def _num(value: float | None) -> str:
    if value is None:
        return "-"
    return f"{value:.4g}" if math.isfinite(value) else str(value)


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
    required: bool = True,
    claim: str | None = None,
    expected: str | None = None,
) -> CheckRow:
    error = None
    if old is not None and new is not None and math.isfinite(old) and math.isfinite(new):
        error = new - old
    return CheckRow(
        claim=claim or f"baseline.{experiment}.{metric}",
        engine=engine,
        experiment=experiment,
        metric=metric,
        published=old,
        simulated=new,
        error=error,
        tolerance=tolerance,
        verdict=verdict,
        calibrated=False,
        required=required,
        source=source,
        expected=expected
        if expected is not None
        else "= baseline" + (f" ± {tolerance:.3g}" if tolerance is not None else ""),
        note=note,
        evidence="baseline",
    )


def version_mismatches(
    baseline: Mapping[str, Any], report: CheckReport
) -> dict[tuple[str, str], tuple[str | None, str | None]]:
    """``(experiment, engine) -> (version then, version now)`` where they differ."""
    versions_then = baseline.get("experiment_engine_versions", {})
    out: dict[tuple[str, str], tuple[str | None, str | None]] = {}
    for experiment, per_engine in baseline.get("metrics", {}).items():
        data = report.run.experiments.get(experiment)
        if data is None or data.table is None:
            continue
        now = _engine_versions(data.table)
        then = versions_then.get(experiment, baseline.get("engine_versions", {}))
        for engine in per_engine:
            if engine in report.metrics.get(experiment, {}) and then.get(engine) != now.get(engine):
                out[(experiment, engine)] = (then.get(engine), now.get(engine))
    return out


@dataclass(frozen=True)
class _Accepted:
    verdict: str
    reason: str


def _accepted(baseline: Mapping[str, Any]) -> dict[tuple[str, str], _Accepted]:
    reasons = {
        (str(e.get("claim")), str(e.get("engine"))): str(e.get("reason", ""))
        for e in baseline.get("expected_failures", []) or []
        if isinstance(e, dict)
    }
    out: dict[tuple[str, str], _Accepted] = {}
    for claim, per_engine in (baseline.get("verdicts", {}) or {}).items():
        for engine, verdict in (per_engine or {}).items():
            out[(claim, engine)] = _Accepted(str(verdict), reasons.get((claim, engine), ""))
    return out


def compare_verdicts(
    baseline: Mapping[str, Any],
    report: CheckReport,
    source: str | Path = "baseline",
    skip: Mapping[tuple[str, str], Any] | None = None,
) -> list[CheckRow]:
    """Marks the report's expected failures known; rows for every changed verdict.

    Args:
        baseline: A baseline (`load_baseline`).
        report: The report whose claim rows are compared (known rows are replaced in it).
        source: The baseline's name, for the rows.
        skip: ``(experiment, engine)`` pairs not compared (another engine version).

    Returns:
        One failing, required ``baseline.verdict.<claim>`` row per claim × engine whose
        verdict differs from the accepted one.
    """
    source = str(source)
    skip = skip or {}
    accepted = _accepted(baseline)
    unstable = sensitivity.unstable_verdicts(baseline)
    command = accept_command(report.run.path)
    rows: list[CheckRow] = []
    for i, row in enumerate(report.rows):
        if row.claim.startswith("baseline.") or (row.experiment, row.engine) in skip:
            continue
        then = accepted.get((row.claim, row.engine))
        if then is None:
            continue
        seen = unstable.get((row.claim, row.engine))
        if seen and seen.get(row.verdict, 0) > 0:
            label = sensitivity.describe(seen)
            known = "" if row.verdict == "pass" else (then.reason or label)
            report.rows[i] = CheckRow(**{**asdict(row), "known": known, "unstable": label})
            continue
        if then.verdict == row.verdict:
            if row.verdict != "pass" and then.reason:
                report.rows[i] = CheckRow(**{**asdict(row), "known": then.reason})
            continue
        if then.verdict != "pass" and row.verdict == "pass":
            note = (
                f"an expected failure now passes (was {then.verdict}: {then.reason}); "
                f"record it with `{command}`"
            )
        else:
            note = f"{then.verdict} in the accepted baseline, {row.verdict} now"
        if seen:
            note += f" ({sensitivity.describe(seen)}, none {row.verdict})"
        rows.append(
            _baseline_row(
                row.experiment,
                row.metric,
                row.engine,
                None,
                row.simulated,
                None,
                "fail",
                source,
                note,
                claim=f"baseline.verdict.{row.claim}",
                expected=f"verdict {then.verdict}",
            )
        )
    return rows


def compare_rows(
    baseline: Mapping[str, Any],
    report: CheckReport,
    published: PublishedResults,
    source: str | Path = "baseline",
    skip: Mapping[tuple[str, str], Any] | None = None,
) -> list[CheckRow]:
    """Rows for what the accepted baseline scored that this run does not score the same way.

    - ``baseline.missing.<claim>``: a claim × engine with an accepted verdict and no row in
      this run (its ``ci`` flag switched off, the claim removed, the engine's rows gone);
    - ``baseline.flags.<claim>``: the claim's ``required``, ``ci`` or ``evidence`` differ from
      the accepted ones;
    - ``baseline.control.<claim>``: a required claim that discriminated in the baseline (held,
      and failed under its control) no longer does.

    Each fails and is required, until the run is re-accepted with a reason. Experiments the run
    lacks entirely, and ``skip`` pairs (another engine version), are left to the other rows.
    """
    source = str(source)
    skip = skip or {}
    command = accept_command(report.run.path)
    rows_by_key = {(r.claim, r.engine): r for r in report.claim_rows()}
    flipping = {**sensitivity.unstable_verdicts(baseline)}
    flipping.update(sensitivity.unstable_discrimination(baseline))
    by_id = {c.id: c for c in published.claims}
    present = {n for n, d in report.run.experiments.items() if d.table is not None}
    out: list[CheckRow] = []

    def row(kind: str, claim: str, engine: str, expected: str, note: str) -> CheckRow:
        experiment = claim.split(".", 1)[0]
        return _baseline_row(
            experiment, "*", engine, None, None, None, "fail", source,
            f"{note}; re-accept with a reason: `{command} --reason {claim}=WHY`",
            claim=f"baseline.{kind}.{claim}", expected=expected,
        )  # fmt: skip

    for claim, per_engine in (baseline.get("verdicts") or {}).items():
        experiment = claim.split(".", 1)[0]
        if experiment not in present:
            continue
        for engine in per_engine or {}:
            if (experiment, engine) in skip or (claim, engine) in rows_by_key:
                continue
            engines = report.run.experiments[experiment].engines
            if engine not in engines:
                continue  # the run did not ask for this engine
            why = "no such claim any more" if claim not in by_id else "not scored in this run"
            if claim in by_id and report.run.profile == "ci" and not by_id[claim].ci:
                why = "its ci flag is off"
            out.append(row("missing", claim, engine, "a row as in the baseline", why))
    for claim, was in (baseline.get("claims") or {}).items():
        now = by_id.get(claim)
        if now is None or not any((claim, e) in rows_by_key for e in ("-", *_engines(report))):
            continue
        diff = {f: (was.get(f), getattr(now, f)) for f in _FLAGS if was.get(f) != getattr(now, f)}
        if diff:
            text = ", ".join(f"{f} {a} -> {b}" for f, (a, b) in diff.items())
            out.append(row("flags", claim, "-", "flags as in the baseline", text))
    for claim, per_engine in (baseline.get("discriminating") or {}).items():
        for engine, then in (per_engine or {}).items():
            current = rows_by_key.get((claim, engine))
            if not then or current is None or not current.required:
                continue
            if (current.experiment, engine) in skip or current.verdict != "pass":
                continue  # a changed verdict has its own row
            if (claim, engine) in flipping:
                continue  # its control's verdict flips in the ensemble: one run cannot tell
            if current.discriminating is not True:
                what = (
                    "holds under its control too"
                    if current.discriminating is False
                    else f"its control {current.control} was not scored"
                )
                out.append(
                    row(
                        "control",
                        claim,
                        engine,
                        f"fails under {current.control}",
                        f"discriminated in the baseline, {what} now",
                    )
                )
    return out


def compare_inputs(
    baseline: Mapping[str, Any], report: CheckReport, source: str | Path = "baseline"
) -> list[CheckRow]:
    """``baseline.inputs.<experiment>`` rows: an experiment of the run sampled other inputs
    than the one the baseline was accepted from (`harness.scoring.experiment_inputs`), so its
    numbers are not comparable. Each fails and is required until the run is re-accepted; an
    experiment the baseline has no fingerprint of is not compared."""
    accepted = baseline.get("experiment_inputs") or {}
    command = accept_command(report.run.path)
    out = []
    for name, now in sorted(run_fingerprints(report.run).items()):
        then = accepted.get(name)
        if then is None or then == now:
            continue
        out.append(
            _baseline_row(
                name, "*", "-", None, None, None, "fail", str(source),
                f"the experiment's inputs (grid, masses, timing, hand, ...) differ from those "
                f"the baseline was accepted from ({then} -> {now}): its numbers are not "
                f"comparable; re-accept: `{command}`",
                claim=f"baseline.inputs.{name}", expected="the accepted experiment",
            )
        )  # fmt: skip
    return out


def _engines(report: CheckReport) -> set[str]:
    return {r.engine for r in report.claim_rows()}


def compare_baseline(
    baseline: Mapping[str, Any],
    report: CheckReport,
    source: str | Path = "baseline",
    strict: bool = False,
) -> list[CheckRow]:
    """Rows comparing the report's metrics with an accepted baseline (module docstring).

    Args:
        baseline: A baseline (`load_baseline`).
        report: The report whose ``metrics`` and run tables are compared.
        source: The baseline's name, for the rows.
        strict: ``check --ci``: an engine version that differs from the baseline's fails.

    Returns:
        One row per baseline metric of the run's experiments; a metric missing from the run
        fails; an engine whose version differs gives one ``baseline.engine_version`` row
        (``fail`` when strict, else ``not_run`` and not required) and no metric rows; an
        experiment the run lacks gives one ``not_run`` row.
    """
    source = str(source)
    accepted = baseline.get("metrics", {})
    mismatches = version_mismatches(baseline, report)
    rows: list[CheckRow] = []
    per_engine_change: dict[str, set[tuple[str | None, str | None]]] = {}
    for (_, engine), change in mismatches.items():
        per_engine_change.setdefault(engine, set()).add(change)
    command = accept_command(report.run.path)
    for engine, changes in sorted(per_engine_change.items()):
        text = ", ".join(f"{engine} {then} -> {now}" for then, now in sorted(changes, key=str))
        rows.append(
            _baseline_row(
                "*",
                "engine_version",
                engine,
                None,
                None,
                None,
                "fail" if strict else "not_run",
                source,
                f"baseline made with another version ({text}); nothing compared for {engine}: "
                f"re-accept with `{command}`",
                required=strict,
                claim="baseline.engine_version",
                expected="same engine version",
            )
        )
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
            if (experiment, engine) in mismatches:
                continue
            now = scalar_metrics(new_metrics[engine])
            for metric in values:
                rows.append(
                    metric_row(baseline, experiment, engine, metric, now.get(metric), source)
                )
    return rows


def metric_row(
    baseline: Mapping[str, Any],
    experiment: str,
    engine: str,
    metric: str,
    new: float | None,
    source: str = "baseline",
) -> CheckRow:
    """One ``baseline.<experiment>.<metric>`` row: `new` against the accepted value, within
    ``max(tolerance_abs, tolerance_rel |old|, the ensemble's spread tolerance)``."""
    raw = baseline.get("metrics", {}).get(experiment, {}).get(engine, {}).get(metric)
    absent = sensitivity.absent_in(baseline, experiment, engine, metric)
    if new is None and absent:
        runs = int((baseline.get("sensitivity") or {}).get("runs", 1))
        return _baseline_row(
            experiment, metric, engine, _decode(raw), None, None, "pass", str(source),
            f"not computed in this run, nor in {absent} of the {runs} runs 1 um apart",
        )  # fmt: skip
    spread_tol, spread = sensitivity.metric_tolerance(baseline, experiment, engine, metric)
    resolution = _resolution_of(baseline, experiment, engine, metric)
    return _metric_row(
        experiment,
        metric,
        engine,
        _decode(raw),
        new,
        float(baseline.get("tolerance_rel", DEFAULT_TOLERANCE_REL)),
        float(baseline.get("tolerance_abs", DEFAULT_TOLERANCE_ABS)),
        str(source),
        spread_tol=spread_tol,
        spread=spread,
        runs=int((baseline.get("sensitivity") or {}).get("runs", 1)),
        resolution=resolution,
    )


def _resolution_of(baseline: Mapping[str, Any], experiment: str, engine: str, metric: str) -> float:
    """What the sampling resolves of a baseline metric (one cell pair of an area, the gain one
    cell pair makes, one bisection step of a ray), 0 when it records none. A series point
    ``name{condition}@x`` takes its series' resolution."""
    per = ((baseline.get("resolutions") or {}).get(experiment) or {}).get(engine) or {}
    for name in (
        metric,
        metric.split("@", 1)[0],
        re.sub(r"\{[^}]*\}", "", metric.split("@", 1)[0]),
    ):
        value = per.get(name)
        if isinstance(value, int | float) and math.isfinite(value):
            return float(value)
    return 0.0


def _metric_row(
    experiment: str,
    metric: str,
    engine: str,
    old: float | None,
    new: float | None,
    tol_rel: float,
    tol_abs: float,
    source: str,
    spread_tol: float = 0.0,
    spread: float = 0.0,
    runs: int = 1,
    resolution: float = 0.0,
) -> CheckRow:
    if new is None:
        return _baseline_row(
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
    if old is None or not math.isfinite(old) or not math.isfinite(new):
        same = old is not None and (old == new or (math.isnan(old) and math.isnan(new)))
        return _baseline_row(
            experiment, metric, engine, old, new, None, "pass" if same else "fail", source
        )
    allowed = max(tol_abs, tol_rel * abs(old))
    note = ""
    if spread_tol > allowed:
        allowed = spread_tol
        note = (
            f"tolerance {sensitivity.SPREAD_FACTOR:g} x the largest deviation {spread:.3g} of "
            f"{runs} runs 1 um apart"
        )
    if resolution > allowed:
        allowed = resolution
        note = f"tolerance one step of what the sampling resolves ({resolution:.3g})"
    verdict = "pass" if abs(new - old) <= allowed * (1 + 1e-12) else "fail"
    return _baseline_row(experiment, metric, engine, old, new, allowed, verdict, source, note)
