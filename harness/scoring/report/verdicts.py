"""The verdict sections of ``report.md``: headline, known disagreements, claims by evidence.

The headline counts the ``paper_result`` rows only: model inputs and engine fidelity are checks
of the harness and of the engines, not reproductions of the paper. The known disagreements come
first: every expected failure of the accepted baseline (its measured value and one-line reason)
and every paper result an engine fails or does not run, each in one sentence with its number.
Then one claims table per kind of evidence, and which claims were calibration.
"""

from __future__ import annotations

from suctionbench.harness.scoring.claims import EVIDENCE, PublishedResults
from suctionbench.harness.scoring.report.common import _fmt
from suctionbench.harness.scoring.report.text import _md_table
from suctionbench.harness.scoring.rows import EVIDENCE_TITLES, CheckReport, CheckRow, control_cell


def _count_text(c: dict[str, int]) -> str:
    text = f"{c['pass']} pass, {c['fail']} fail, {c['not_run']} not run"
    return text + (f" ({c['xfail']} of them expected failures)" if c["xfail"] else "")


def discrimination_table(report: CheckReport) -> list[str]:
    """Per engine: paper results that hold and fail under their control (the evidence), that
    hold under it too, that fail, and that are not run."""
    lines = [
        "| engine | held, discriminating | held under the control too | held, unstable or "
        "control not scored | fail | not run | of all these, unstable |",
        "|---|---|---|---|---|---|---|",
    ]
    for engine, c in report.paper_counts_by_engine().items():
        yes, no = c["discriminating"], c["non_discriminating"]
        lines.append(
            f"| {engine} | {yes} | {no} | {c['pass'] - yes - no} | {c['fail']} | "
            f"{c['not_run']} | {c['unstable']} |"
        )
    return lines


def _pvc_gain_line(report: CheckReport) -> list[str]:
    """The paper's central number, the PVC tube's suction gain (34 %, Sec. IV-A), per engine,
    and the figure it is read from."""
    metrics = report.metrics.get("pvc_tube_grid")
    if not metrics:
        return []
    gains = ", ".join(
        f"{engine} {_fmt(m.get('suction_gain_pct'))} %" for engine, m in sorted(metrics.items())
    )
    return [
        f"PVC tube suction gain (paper: 34 %, Sec. IV-A): {gains}.",
        "",
        "![Fig. 7 redrawn](figures/fig07_pvc_grid.png)",
        "",
    ]


def _headline_section(report: CheckReport) -> list[str]:
    paper = report.counts("paper_result")
    total = len(report.claim_rows("paper_result"))
    out = [
        f"**Headline: {paper['discriminating']} of {total} paper-result claim × engine rows "
        f"hold and fail under their control** ({paper['pass']} hold, of which "
        f"{paper['non_discriminating']} hold under their control too and are no evidence; "
        f"{paper['unstable']} rows are unstable, their verdict flipping between runs 1 µm "
        "apart, and are not counted as evidence either; "
        f"{paper['fail']} fail, {paper['not_run']} not run; {paper['xfail']} of those are "
        f"expected failures of the accepted baseline). Exit code of `suctionbench check`: "
        f"{report.exit_code}.",
        "",
        "A paper result counts only when it could have failed: each names its control, the one "
        "change to the model under which it must not hold (suction off, drag off, tilt off, "
        "the mass axis reversed, or a pump ten times stronger for a claim that suction does "
        "not matter), and a difference smaller than what the sampling resolves (one mirrored "
        "cell pair, one bisection bracket) is no difference.",
        "",
        *discrimination_table(report),
        "",
        *_pvc_gain_line(report),
        "Only paper results count here: what the paper found and the harness reproduces by "
        "simulation. Model inputs (numbers the harness takes from the paper) and engine "
        "fidelity (an engine honouring an input the harness sets) are checks of the harness "
        "and of the engines, counted apart: "
        + "; ".join(
            f"{e.replace('_', ' ')} {_count_text(report.counts(e))}"
            for e in EVIDENCE[1:]
            if report.claim_rows(e)
        )
        + ".",
        "",
    ]
    return out


def _unstable_section(report: CheckReport) -> list[str]:
    """The claim × engine rows whose verdict the baseline's ensemble saw flip (runs whose free
    bodies start 1 µm apart, `harness.scoring.sensitivity`): one run cannot decide them."""
    rows = [r for r in report.claim_rows() if r.unstable]
    noise = [r for r in report.claim_rows() if r.status == "noise"]
    if not rows and not noise:
        return []
    out = [
        "## Unstable verdicts",
        "",
        f"{len(rows)} claim × engine verdicts flip between runs that differ only in their "
        "rounding (every free body 1 µm off, as another machine's arithmetic would move it), "
        "in the ensemble the accepted baseline was made from. Any verdict the ensemble gave "
        "is accepted for them, so they are not evidence either way; their metrics stay gated "
        "by the spread the ensemble measured.",
        "",
        "| claim | engine | evidence | this run | measured | how often it passes |",
        "|---|---|---|---|---|---|",
    ]
    how = {id(r): r.unstable.removeprefix("unstable: ") for r in rows}
    how.update({id(r): "changed in this run, within the noise allowance" for r in noise})
    for r in [*rows, *(r for r in noise if not r.unstable)]:
        out.append(
            f"| `{r.claim}` | {r.engine} | {r.evidence.replace('_', ' ')} | {r.verdict} | "
            f"{_fmt(r.simulated)} | {how[id(r)]} |"
        )
    if noise:
        out += [
            "",
            f"{len(noise)} verdicts differ from the baseline's in this run, but the run fails "
            "no more rows than runs 1 µm apart fail by rounding alone (the baseline's noise "
            f"allowance), so they do not fail `check`: {noise[0].noise}.",
        ]
    return out + [""]


def _unit(published: PublishedResults, claim_id: str) -> str:
    try:
        unit = published.by_id(claim_id).unit
    except KeyError:
        return ""
    return "" if unit in (None, "1") else f" {unit}"


def _sentence(r: CheckRow, published: PublishedResults) -> str:
    what = r.verdict.replace("_", " ")
    if r.verdict == "not_run":
        measured = f"is not run ({r.note or 'no value'})"
    else:
        measured = f"{what}s: measured {_fmt(r.simulated)}{_unit(published, r.claim)}"
    expected = r.expected
    try:
        kind = published.by_id(r.claim).kind
    except KeyError:
        kind = ""
    if kind == "ordering" and r.published is not None:
        expected += f" = {_fmt(r.published)}{_unit(published, r.claim)}"
    flags = "required" if r.required else "not required"
    why = r.known or "no reason recorded: not an expected failure of the accepted baseline"
    return (
        f"- `{r.claim}` in **{r.engine}** {measured}, expected {expected} ({flags}, "
        f"{r.evidence.replace('_', ' ')}). Why: {why}"
    )


def _known_section(report: CheckReport, published: PublishedResults) -> list[str]:
    known = [r for r in report.claim_rows() if r.status == "xfail"]
    paper_bad = [
        r
        for r in report.claim_rows("paper_result")
        if r.verdict != "pass" and not r.known and not r.noise
    ]
    other_bad = [
        r
        for r in report.claim_rows()
        if r.evidence != "paper_result" and r.verdict != "pass" and not r.known and r.blocks
    ]
    out = ["## Known disagreements and failures", ""]
    if report.baseline is None:
        out.append("No accepted baseline was compared, so no failure is known in advance.")
        out.append("")
    if not (known or paper_bad or other_bad):
        return out + ["Every scored claim passes in every engine.", ""]
    if known:
        out.append(
            f"Expected failures recorded in `{report.baseline}` (they do not fail `check`; a "
            "change of any verdict does):"
        )
        out.append("")
        out += [_sentence(r, published) for r in known]
        out.append("")
    if paper_bad or other_bad:
        out.append("Failures the accepted baseline does not expect:")
        out.append("")
        out += [_sentence(r, published) for r in paper_bad + other_bad]
        out.append("")
    return out


def _claims_section(report: CheckReport) -> list[str]:
    out = ["## Claims", ""]
    if not report.claim_rows():
        return out + ["No claims were scored.", ""]
    c = report.counts()
    out.append(
        f"{len(report.claim_rows())} claim × engine rows, in one table per kind of evidence. "
        f"Exit code of `suctionbench check`: {report.exit_code} "
        f"({c['required_fail']} required rows fail or are not run without being expected)."
    )
    out.append("")
    for evidence in EVIDENCE:
        rows = report.claim_rows(evidence)
        if not rows:
            continue
        out += [f"### {EVIDENCE_TITLES[evidence]}", "", _count_text(report.counts(evidence)), ""]
        out += _md_table(
            (
                "claim",
                "engine",
                "source",
                "expected",
                "simulated",
                "error / margin",
                "resolution",
                "verdict",
                "control",
                "required",
                "calibrated",
                "note",
            ),
            [
                (
                    r.claim,
                    r.engine,
                    r.source,
                    r.expected,
                    _fmt(r.simulated),
                    _fmt(r.error),
                    _fmt(r.resolution) if r.resolution is not None else "",
                    "expected failure" if r.status == "xfail" else r.verdict,
                    control_cell(r),
                    "yes" if r.required else "no",
                    "yes" if r.calibrated else "no",
                    r.known or r.note,
                )
                for r in rows
            ],
        )
        out.append("")
    return out


def _calibration_section(report: CheckReport, published: PublishedResults) -> list[str]:
    cal = [c for c in published.claims if c.calibrated]
    held = [c for c in published.claims if not c.calibrated]
    out = ["## Calibrated and held-out claims", ""]
    if cal:
        ids = ", ".join(f"`{c.id}`" for c in cal)
        out.append(
            f"Calibration targets (a model parameter was fitted on them, so agreement "
            f"there is by construction, not validation): {ids}."
        )
        for c in cal:
            if c.note:
                out.append(f"- `{c.id}`: {c.note}")
    else:
        out.append("No claim was used to calibrate the model.")
    rows = [r for r in report.claim_rows("paper_result") if not r.calibrated]
    c = {"pass": 0, "fail": 0, "not_run": 0}
    for r in rows:
        c[r.verdict] += 1
    out.append("")
    out.append(
        f"The other {len(held)} claims are held-out validation. Over this run's held-out "
        f"paper-result rows: {c['pass']} pass, {c['fail']} fail, {c['not_run']} not run."
    )
    return out + [""]
