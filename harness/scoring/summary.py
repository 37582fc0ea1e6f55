"""The one-screen summary that ends ``reproduce``, and its exit code.

``reproduce`` answers one question: did any verdict change against the profile's accepted
baseline? It exits 1 when one did (a claim × engine whose verdict differs, a baselined row
gone, its flags changed, a discriminating claim that no longer discriminates, an experiment
sampled from other inputs than the accepted one) and 0 otherwise.
A verdict that changed within the baseline's noise allowance (no more rows than
rounding alone gives, `harness.scoring.sensitivity`) does not fail it either; nor does a
metric that drifted within a verdict that held: ``check`` reports the
drift, and ``check --ci`` gates it. Per engine, the summary counts the paper results that hold
and fail under their control (the evidence), those that hold otherwise, fail, are not run, and
are unstable (`harness.scoring.sensitivity`).
"""

from __future__ import annotations

from suctionbench.harness.scoring.rows import CheckReport, CheckRow

__all__ = ["VERDICT_ROW_KINDS", "changed_verdicts", "summary_text"]

VERDICT_ROW_KINDS = (
    "baseline.verdict.",
    "baseline.missing.",
    "baseline.flags.",
    "baseline.control.",
    "baseline.inputs.",
)
"""The baseline rows that say a verdict changed or cannot be compared (the metric rows
``baseline.<experiment>.`` say a number drifted)."""


def changed_verdicts(report: CheckReport) -> list[CheckRow]:
    """The failing rows that say a verdict differs from the accepted baseline's, beyond what
    rounding alone gives (rows within the baseline's noise allowance are not among them)."""
    return [r for r in report.rows if r.blocks and r.claim.startswith(VERDICT_ROW_KINDS)]


def _drifted(report: CheckReport) -> list[CheckRow]:
    """Metric rows beyond their tolerance, those within the noise allowance left to `_noise`."""
    return [
        r
        for r in report.rows
        if r.status == "fail"
        and r.claim.startswith("baseline.")
        and not r.claim.startswith(VERDICT_ROW_KINDS)
    ]


def _noise(report: CheckReport) -> list[CheckRow]:
    return [r for r in report.rows if r.status == "noise" and r.claim.startswith("baseline.")]


def summary_text(report: CheckReport, report_path: str, check_path: str) -> tuple[str, int]:
    """``(the summary, the exit code)`` of a finished reproduce run (module docstring)."""
    header = f"{'engine':<10} {'held+discr.':>11} {'held other':>10} {'fail':>5} {'not run':>7}"
    lines = ["", "Paper results per engine (held+discr.: holds, and fails under its control)"]
    lines += [header + f" {'unstable':>8}", "-" * (len(header) + 9)]
    for engine, c in report.paper_counts_by_engine().items():
        lines.append(
            f"{engine:<10} {c['discriminating']:>11} {c['pass'] - c['discriminating']:>10} "
            f"{c['fail']:>5} {c['not_run']:>7} {c['unstable']:>8}"
        )
    lines.append("")
    changed = changed_verdicts(report)
    drifted = _drifted(report)
    if report.baseline is None:
        lines.append("no accepted baseline for this profile: verdicts not compared")
        code = 0
    elif changed:
        lines.append(f"{len(changed)} verdicts changed against {report.baseline}:")
        for r in changed[:10]:
            lines.append(f"  {r.claim} ({r.engine}): {r.note.split(';')[0]}")
        if len(changed) > 10:
            lines.append(f"  ... and {len(changed) - 10} more (see {check_path})")
        code = 1
    else:
        lines.append(f"every verdict as in {report.baseline}")
        code = 0
    noise = _noise(report)
    if noise:
        lines.append(
            f"{len(noise)} baseline rows changed within what rounding alone gives (the "
            f"baseline's noise allowance; `check` lists them as NOISE)"
        )
    for r in report.rows:
        if r.claim == "baseline.engine_version":
            lines.append(f"{r.engine}: {r.note.split(':')[0]}")
    if drifted:
        lines.append(
            f"{len(drifted)} baseline metrics moved beyond their tolerance (not a verdict: "
            f"`suctionbench check {report.run.path}` lists them)"
        )
    lines.append(f"claims table: {check_path}")
    lines.append(f"report: {report_path}")
    return "\n".join(lines) + "\n", code
