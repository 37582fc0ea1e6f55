"""Scoring rows: one claim for one engine (`CheckRow`), and the report that holds them.

`score_claim` turns an engine's metrics into a row (error for value claims, signed margin for
the other kinds, `harness.scoring.claims.evaluate_claim`); `score_run` scores every claim of a
run; `CheckReport` collects the rows of a run with its metrics, and gives the ``check`` exit
code: 1 when a required row fails or is not run, unless the accepted baseline records that
very verdict as an expected failure (`CheckRow.known`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from suctionbench.harness.scoring import truncation
from suctionbench.harness.scoring.claims import (
    EXPERIMENTS,
    Claim,
    PublishedResults,
    evaluate_claim,
)
from suctionbench.harness.scoring.metrics import (
    RESOLUTION_KEY,
    claim_conditions,
    experiment_metrics,
    metric_key,
    reduce_series,
)
from suctionbench.harness.scoring.run_data import ExperimentData, RunData

__all__ = ["EVIDENCE_TITLES", "CheckReport", "CheckRow", "control_cell", "score_claim", "score_run"]

EVIDENCE_TITLES: dict[str, str] = {
    "paper_result": "Paper results (what the paper found, reproduced by simulation)",
    "model_input": "Model inputs (numbers the harness takes from the paper)",
    "engine_fidelity": "Engine fidelity (an engine honouring an input the harness sets)",
}
"""The heading of each kind of evidence's table, in `EVIDENCE` order."""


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
        evidence: ``paper_result``, ``model_input`` or ``engine_fidelity`` (a baseline row:
            ``baseline``).
        known: The reason the accepted baseline gives when it records this very verdict as an
            expected failure; "" otherwise. A known failure does not fail ``check``.
        resolution: What the sampling resolves of the compared quantity (a claimed change
            must exceed it, a claimed absence of change holds within it), or None.
        control: The claim's control (`harness.scoring.controls`), "" for none.
        control_verdict: The claim's verdict under its control: ``pass``, ``fail``,
            ``not_run``; "" when it has no control or the control was not scored.
        control_simulated: The metric's value under the control, or None.
        unstable: Where the baseline's ensemble of runs 1 µm apart saw this verdict flip, its
            pass frequency (`harness.scoring.sensitivity.describe`); "" otherwise. Any
            verdict the ensemble gave is accepted: one run cannot tell a regression.
        noise: Where this baseline row (or the claim row of a changed verdict) fails, but
            the run has no more such rows than rounding alone gives (the baseline's noise
            allowance, `harness.scoring.sensitivity.noise_allowance`), why; "" otherwise.
            Such a row is listed and does not fail ``check``.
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
    evidence: str = ""
    known: str = ""
    resolution: float | None = None
    control: str = ""
    control_verdict: str = ""
    control_simulated: float | None = None
    unstable: str = ""
    noise: str = ""

    @property
    def discriminating(self) -> bool | None:
        """A pass that fails under its control (True), a pass that holds under it too (False);
        None when it did not pass or its control was not scored."""
        if self.verdict != "pass" or self.control_verdict in ("", "not_run"):
            return None
        return self.control_verdict == "fail"

    @property
    def status(self) -> str:
        """``verdict``; ``xfail`` for a failed or not-run row the baseline expects, ``noise``
        for one within the baseline's noise allowance."""
        if self.verdict == "pass":
            return self.verdict
        if self.known:
            return "xfail"
        return "noise" if self.noise else self.verdict

    @property
    def blocks(self) -> bool:
        """Whether this row makes ``check`` fail: required, failed or not run, neither
        expected nor within the noise allowance."""
        failed = self.verdict in ("fail", "not_run")
        return self.required and failed and not self.known and not self.noise

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict; non-finite numbers become None (the note says so)."""
        out = asdict(self)
        out["discriminating"] = self.discriminating
        for key in (
            "published",
            "simulated",
            "error",
            "tolerance",
            "resolution",
            "control_simulated",
        ):
            value = out[key]
            if isinstance(value, float) and not math.isfinite(value):
                out[key] = None
                extra = f"{key} is {value}"
                out["note"] = f"{out['note']}; {extra}" if out["note"] else extra
        return out


def control_cell(r: CheckRow) -> str:
    """``name: fails`` (a discriminating pass), ``name: HOLDS`` (a pass that is no evidence),
    ``name: not run``; "" for a claim without control."""
    if not r.control:
        return ""
    if r.discriminating is None:
        return f"{r.control}: {r.control_verdict.replace('_', ' ')}" if r.control_verdict else ""
    return f"{r.control}: {'fails' if r.discriminating else 'HOLDS'}"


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
        """1 when a required row fails or is not run and is no expected failure, else 0."""
        return 1 if any(r.blocks for r in self.rows) else 0

    def blocking(self) -> list[CheckRow]:
        """The rows that make ``check`` fail (`CheckRow.blocks`)."""
        return [r for r in self.rows if r.blocks]

    def counts(self, evidence: str | None = None) -> dict[str, int]:
        """Number of rows per verdict, of one kind of evidence or of all rows.

        Returns:
            ``pass``, ``fail``, ``not_run``; ``xfail`` (failed or not-run rows the baseline
            expects, counted in ``fail`` / ``not_run`` as well), ``noise`` (failed rows within
            the baseline's noise allowance, counted in ``fail``), ``required_fail`` (rows
            that make ``check`` fail), ``unstable`` (rows whose verdict the baseline's
            ensemble saw flip, `CheckRow.unstable`), and of the passes that are not unstable,
            ``discriminating`` (failed under their control) and ``non_discriminating`` (held
            under it too): an unstable pass is evidence of neither.
        """
        out = {"pass": 0, "fail": 0, "not_run": 0, "xfail": 0, "noise": 0, "required_fail": 0}
        out.update(discriminating=0, non_discriminating=0, unstable=0)
        for r in self.rows:
            if evidence is not None and r.evidence != evidence:
                continue
            out[r.verdict] += 1
            out["unstable"] += int(bool(r.unstable))
            if r.discriminating is not None and not r.unstable:
                out["discriminating" if r.discriminating else "non_discriminating"] += 1
            out["xfail"] += int(r.status == "xfail")
            out["noise"] += int(r.status == "noise")
            out["required_fail"] += int(r.blocks)
        return out

    def paper_counts_by_engine(self) -> dict[str, dict[str, int]]:
        """Engine -> `counts` of its ``paper_result`` rows (the headline's per-engine table)."""
        engines = sorted({r.engine for r in self.claim_rows("paper_result")})
        return {
            engine: CheckReport(
                run=self.run,
                rows=[r for r in self.claim_rows("paper_result") if r.engine == engine],
            ).counts()
            for engine in engines
        }

    def claim_rows(self, evidence: str | None = None) -> list[CheckRow]:
        """The claim rows (no baseline rows), of one kind of evidence or all."""
        return [
            r
            for r in self.rows
            if not r.claim.startswith("baseline.") and (evidence is None or r.evidence == evidence)
        ]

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
    resolution = None
    if metrics is not None:
        known = metrics.get(RESOLUTION_KEY, {})
        candidates = [known.get(key)]
        if claim.kind == "ordering" and claim.other_metric is not None:
            candidates.append(known.get(metric_key(claim.other_metric, claim.condition)))
        values = [float(v) for v in candidates if v is not None]
        resolution = max(values) if values else None
    verdict = evaluate_claim(claim, simulated, others, resolution)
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
        evidence=claim.evidence,
        resolution=resolution,
        control=claim.control or "",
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


def _with_note(row: CheckRow, note: str) -> CheckRow:
    return CheckRow(**{**asdict(row), "note": note})


def _control_metrics(
    data: ExperimentData, name: str, published: PublishedResults
) -> tuple[dict[str, dict[str, Any]] | None, str]:
    """The experiment's metrics under control ``name`` (`harness.scoring.controls`), or None
    and why not."""
    from suctionbench.harness.scoring.controls import (
        CONTROLS,
        control_run_dir,
        derived_table,
    )
    from suctionbench.harness.scoring.run_data import RunDirError, load_run

    if data.table is None:
        return None, "not run"
    if CONTROLS[name].runs:
        where = control_run_dir(data.path, name)
        try:
            control = load_run(where).experiments.get(data.name)
        except RunDirError:
            control = None
        if control is None or control.table is None:
            return None, f"control {name} not run ({where})"
    else:
        table = derived_table(name, data.table)
        if table is None:
            return None, f"control {name} changes nothing in this experiment"
        control = ExperimentData(data.name, data.path, data.info, table, data.params, data.engines)
    metrics, error = _experiment_metrics(control, published)
    return (None, error) if error else (metrics, "")


def _with_control(
    row: CheckRow, claim: Claim, metrics: dict[str, dict[str, Any]] | None, why: str
) -> CheckRow:
    fields: dict[str, Any] = {"control_verdict": "not_run", "control_simulated": None}
    if metrics is not None:
        control = score_claim(claim, row.engine, metrics.get(row.engine))
        fields = {"control_verdict": control.verdict, "control_simulated": control.simulated}
    elif row.verdict == "pass":
        fields["note"] = f"{row.note}; {why}" if row.note else why
    return CheckRow(**{**asdict(row), **fields})


def score_run(run: RunData, published: PublishedResults, ci_only: bool = False) -> CheckReport:
    """Scores every claim of a loaded run's experiments for every engine; no baseline.

    Args:
        run: The loaded run (`harness.scoring.run_data.load_run`).
        published: The claims.
        ci_only: Score only the claims marked ``ci``.

    Returns:
        The report: one row per claim and engine (an experiment without trials, or whose
        metrics cannot be computed, gives ``not_run`` rows with the reason).
    """
    report = CheckReport(run=run, rows=[])
    for name, data in run.experiments.items():
        metrics, error = _experiment_metrics(data, published)
        report.metrics[name] = metrics
        if error:
            report.errors[name] = error
        claims = published.for_experiment(name) if name in EXPERIMENTS else []
        controls: dict[str, tuple[dict[str, dict[str, Any]] | None, str]] = {}
        for claim in claims:
            if ci_only and not claim.ci:
                continue
            if claim.control and claim.control not in controls and not error:
                controls[claim.control] = _control_metrics(data, claim.control, published)
            for engine in data.engines or ["-"]:
                if data.table is None or error:
                    row = _with_note(score_claim(claim, engine, None), error or "not run")
                else:
                    row = score_claim(claim, engine, metrics.get(engine))
                    if claim.control:
                        row = _with_control(row, claim, *controls[claim.control])
                report.rows.append(row)
    return report
