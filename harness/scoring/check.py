"""`suctionbench check RUN_DIR`: every published claim scored for every engine, and baselines.

A run directory is a *reproduce* run (every experiment of ``results/published/stuart2019.yaml``
is scored, and one the run lacks is ``not_run``) or a *single-experiment* run (only that
experiment's claims are scored); `harness.scoring.run_data` reads it, and anything else is not a
run directory (`RunDirError`: exit 2, one line).

Each claim gives one row per engine (`CheckRow`, `harness.scoring.rows`): published value,
simulated value, error (value claims) or signed margin (the other kinds,
`harness.scoring.claims.evaluate_claim`), tolerance, verdict (pass, fail, not_run), its kind of
evidence, whether a model parameter was calibrated on the claim, whether it is required. The
rows are shown in three tables, one per kind of evidence (``paper_result``, ``model_input``,
``engine_fidelity``), and the headline counts the paper results only.

The exit code is 1 when a required row fails *or is not run* (a missing result is no pass:
the row says why), unless the accepted baseline records that very verdict as an expected
failure, or the row is within the baseline's noise allowance (no more rows beyond their
tolerance than runs 1 µm apart fail by rounding alone, `harness.scoring.sensitivity`); else 0.

What the metrics need beyond the tables (grid step, mirroring, pump) comes from the
experiment's ``run.json`` when the run recorded it, else from ``experiments/<name>.yaml`` at
the run's profile (`resolve_params`).

Baselines (`results/baselines/<profile>.json`, written by ``check RUN --accept``,
`harness.scoring.baseline`) hold the accepted metrics, engine versions, verdicts and expected
failures of a run. `check_run` compares each metric like a benchmark regression
(``baseline.<experiment>.<metric>``), and each verdict: a changed verdict fails, in either
direction (``baseline.verdict.<claim>``), beyond the noise allowance. An engine version that
differs from the baseline's fails ``--ci`` with one line saying how to re-accept; without
``--ci`` it is not compared (``not_run``).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, TextIO

import yaml

from suctionbench.harness.scoring import sensitivity
from suctionbench.harness.scoring.baseline import (
    BASELINE_SCHEMA_VERSION,
    DEFAULT_BASELINES_DIR,
    DEFAULT_TOLERANCE_ABS,
    DEFAULT_TOLERANCE_REL,
    MissingReasonError,
    _baseline_row,
    accept_command,
    apply_noise_allowance,
    baseline_path,
    compare_baseline,
    compare_inputs,
    compare_rows,
    compare_verdicts,
    load_baseline,
    version_mismatches,
    write_baseline,
)
from suctionbench.harness.scoring.check_args import add_check_arguments
from suctionbench.harness.scoring.claims import EVIDENCE, PublishedResults, load_published
from suctionbench.harness.scoring.history import release_of
from suctionbench.harness.scoring.rows import (
    EVIDENCE_TITLES,
    CheckReport,
    CheckRow,
    control_cell,
    score_run,
)
from suctionbench.harness.scoring.run_data import (
    ExperimentData,
    RunData,
    RunDirError,
    load_run,
    resolve_params,
)

__all__ = [
    "BASELINE_SCHEMA_VERSION",
    "DEFAULT_BASELINES_DIR",
    "DEFAULT_TOLERANCE_ABS",
    "DEFAULT_TOLERANCE_REL",
    "CheckReport",
    "CheckRow",
    "ExperimentData",
    "MissingReasonError",
    "RunData",
    "RunDirError",
    "add_check_arguments",
    "baseline_path",
    "check_run",
    "compare_baseline",
    "format_table",
    "load_baseline",
    "load_run",
    "main",
    "parse_reasons",
    "resolve_params",
    "run_accept",
    "run_check",
    "run_from_args",
    "write_baseline",
]


def check_run(
    run_dir: str | Path,
    ci_only: bool = False,
    baselines_dir: str | Path | None = None,
    published: PublishedResults | None = None,
    repeats: Sequence[str | Path] = (),
    require_baseline: bool = False,
) -> CheckReport:
    """Scores every claim of the run's experiments for every engine (module docstring).

    Args:
        run_dir: A reproduce run or a single-experiment run.
        ci_only: ``--ci``: score only the claims marked ``ci``, and fail on an engine version
            that differs from the baseline's.
        baselines_dir: Compare with ``<baselines_dir>/<profile>.json`` when it exists; None
            compares with nothing.
        published: The claims; default ``results/published/stuart2019.yaml``.
        repeats: More runs of the same profile (perturbed members, another machine's runs):
            each unstable verdict of the baseline is then gated on its pass frequency over
            all the runs (``baseline.frequency.<claim>`` rows, `frequency_rows`).
        require_baseline: A missing ``<profile>.json`` is an error, not a note (the user
            named the folder: ``check --baselines DIR``).

    Returns:
        The report; its ``exit_code`` is the ``check`` exit code.

    Raises:
        RunDirError: The directory is not a run directory, or a required baseline is missing
            (one-line message).
    """
    run = load_run(run_dir)
    published = published or load_published()
    report = score_run(run, published, ci_only=ci_only)
    if baselines_dir is None:
        return report
    path = baseline_path(baselines_dir, run.profile)
    if not path.is_file() and require_baseline:
        raise RunDirError(
            f"{path}: no baseline for profile {run.profile or 'default'} (write one with "
            f"check {run_dir} --accept --baselines {baselines_dir})"
        )
    if not path.is_file():
        report.notes.append(f"no baseline {path} for profile {run.profile or 'default'}")
        return report
    report.baseline = path
    try:
        baseline = load_baseline(path)
    except (OSError, ValueError) as exc:  # json.JSONDecodeError is a ValueError
        report.notes.append(f"baseline {path} unreadable: {exc}")
        report.rows.append(
            _baseline_row(
                "*", "*", "-", None, None, None, "not_run", str(path), f"unreadable baseline: {exc}"
            )
        )
        return report
    mismatches = version_mismatches(baseline, report)
    report.rows += compare_inputs(baseline, report, path)
    report.rows += compare_verdicts(baseline, report, path, skip=mismatches)
    report.rows += compare_rows(baseline, report, published, path, skip=mismatches)
    report.rows += compare_baseline(baseline, report, path, strict=ci_only)
    apply_noise_allowance(baseline, report)
    if repeats:
        others = [score_run(load_run(r), published, ci_only=ci_only) for r in repeats]
        report.rows += frequency_rows(baseline, [report, *others], path)
    if mismatches and ci_only:
        changes = sorted({f"{e} {then} -> {now}" for (_, e), (then, now) in mismatches.items()})
        report.notes.append(
            f"engine versions differ from {path} ({', '.join(changes)}): re-accept with "
            f"`{accept_command(run.path)}`, which rewrites the baseline and records the versions"
        )
        for engine, versions in sorted(_version_pairs(mismatches).items()):
            report.notes.append(
                f"what the {engine} upgrade moved, claim by claim: `suctionbench drift --engine "
                f"{engine} --versions {','.join(versions)} --profile {run.profile or 'ci'}`"
            )
    return report


def _version_pairs(mismatches: Mapping[tuple[str, str], tuple[Any, Any]]) -> dict[str, list[str]]:
    """Engine -> the baseline's and this run's versions of it, for the drift command."""
    out: dict[str, list[str]] = {}
    for (_, engine), (then, now) in mismatches.items():
        for version in (then, now):
            release = release_of(version) if version else ""
            if release and release not in out.setdefault(engine, []):
                out[engine].append(release)
    return {engine: versions for engine, versions in out.items() if len(versions) > 1}


def frequency_rows(
    baseline: Mapping[str, Any], reports: Sequence[CheckReport], source: str | Path
) -> list[CheckRow]:
    """One ``baseline.frequency.<claim>`` row per unstable claim × engine of the baseline:
    its pass count over `reports`, failing when `sensitivity.frequency_p_value` is below
    `sensitivity.FREQUENCY_P_VALUE` (a frequency that changed, not a single flip)."""
    rows: list[CheckRow] = []
    for (claim, engine), accepted in sorted(sensitivity.unstable_verdicts(baseline).items()):
        verdicts = [
            r.verdict
            for rep in reports
            for r in rep.claim_rows()
            if (r.claim, r.engine) == (claim, engine)
        ]
        if not verdicts:
            continue
        passes = verdicts.count("pass")
        p_value = sensitivity.frequency_p_value(passes, len(verdicts), accepted)
        rows.append(
            _baseline_row(
                claim.split(".", 1)[0], "*", engine, None, float(passes), None,
                "pass" if p_value >= sensitivity.FREQUENCY_P_VALUE else "fail", str(source),
                f"passes in {passes} of {len(verdicts)} runs; the baseline's ensemble "
                f"{accepted.get('pass', 0)} of {sum(accepted.values())} (p = {p_value:.3g})",
                claim=f"baseline.frequency.{claim}",
                expected=f"frequency as in the baseline, p >= {sensitivity.FREQUENCY_P_VALUE:g}",
            )
        )  # fmt: skip
    return rows


# ----------------------------------------------------------------------------- output


def _num(value: float | None) -> str:
    if value is None:
        return "-"
    if not math.isfinite(value):
        return str(value)
    return f"{value:.4g}"


_HEADER = (
    "verdict", "claim", "engine", "simulated", "expected", "error", "resolution", "control",
    "flags", "note",
)  # fmt: skip


def _cells(r: CheckRow) -> tuple[str, ...]:
    flags = ",".join(f for f, on in (("req", r.required), ("cal", r.calibrated)) if on)
    status = r.status.upper().replace("NOT_RUN", "NOT RUN")
    note = {"xfail": f"expected failure: {r.known}", "noise": f"noise: {r.noise}"}.get(
        r.status, r.note
    )
    if r.status in ("xfail", "noise") and r.note:
        note += f" ({r.note})"
    if r.unstable and r.unstable not in note:
        note = f"{r.unstable}; {note}" if note else r.unstable
    return (
        status, r.claim, r.engine, _num(r.simulated), r.expected, _num(r.error),
        _num(r.resolution) if r.resolution is not None else "", control_cell(r), flags, note,
    )  # fmt: skip


def _summary(c: Mapping[str, int], controls: bool = False) -> str:
    if controls:
        text = (
            f"{c['discriminating']} held and discriminating, {c['non_discriminating']} held "
            f"under their control too, {c['pass'] - c['discriminating'] - c['non_discriminating']}"
            f" held otherwise (unstable, or the control not scored), {c['fail']} fail, "
            f"{c['not_run']} not run"
        )
        if c["unstable"]:
            text += f"; {c['unstable']} unstable"
    else:
        text = f"{c['pass']} pass, {c['fail']} fail, {c['not_run']} not run"
    if c["xfail"]:
        text += f" ({c['xfail']} expected failures)"
    if c["noise"]:
        text += f" ({c['noise']} within the noise allowance)"
    return text


def format_table(report: CheckReport, all_baseline_rows: bool = False) -> str:
    """The plain-text claims tables (one per kind of evidence) and the headline.

    Args:
        report: The check report.
        all_baseline_rows: Print every baseline row; by default only those that did not pass
            (a summary line counts the rest).

    Returns:
        The text, ending with a newline.
    """
    sections: list[tuple[str, list[tuple[str, ...]]]] = []
    for evidence in EVIDENCE:
        rows = report.claim_rows(evidence)
        if rows:
            sections.append((EVIDENCE_TITLES[evidence], [_cells(r) for r in rows]))
    base = [r for r in report.rows if r.claim.startswith("baseline.")]
    shown = [r for r in base if all_baseline_rows or r.verdict != "pass"]
    hidden = len(base) - len(shown)
    if shown:
        sections.append(("Baseline", [_cells(r) for r in shown]))
    every = [line for _, lines in sections for line in lines]
    widths = [
        max(len(h), *(len(line[i]) for line in every)) if every else len(h)
        for i, h in enumerate(_HEADER)
    ]
    widths[-1] = 0

    def fmt(cells: Sequence[str]) -> str:
        return "  ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)).rstrip()

    out = [
        f"suctionbench check {report.run.path} ({report.run.kind} run, profile "
        f"{report.run.profile or '-'})"
    ]
    for title, lines in sections:
        out += ["", title, fmt(_HEADER), fmt(["-" * w for w in widths[:-1]] + [""])]
        out += [fmt(line) for line in lines]
    out.append("")
    if hidden:
        out.append(f"({hidden} baseline rows passed, not shown)")
    out += report.notes
    for r in report.blocking():
        why = r.note or f"measured {_num(r.simulated)}, expected {r.expected}"
        out.append(f"required {r.claim} ({r.engine}) {r.verdict.replace('_', ' ')}: {why}")
    paper = report.counts("paper_result")
    rest = "; ".join(
        f"{evidence.replace('_', ' ')}: {_summary(report.counts(evidence))}"
        for evidence in EVIDENCE[1:]
        if report.claim_rows(evidence)
    )
    out.append(f"paper results: {_summary(paper, controls=True)}" + (f" | {rest}" if rest else ""))
    c = report.counts()
    out.append(
        f"{len(report.rows)} rows: {c['pass']} pass, {c['fail']} fail, {c['not_run']} not run, "
        f"{c['xfail']} expected failures"
        + (f", {c['noise']} within the noise allowance" if c["noise"] else "")
        + f"; {c['required_fail']} required rows failing -> "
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
    repeats: Sequence[str | Path] = (),
    require_baseline: bool = False,
) -> int:
    """What ``suctionbench check RUN_DIR [--json] [--ci] [--repeats RUN ...]`` does; returns
    the exit code.

    Args:
        run_dir: The run directory.
        as_json: Print exactly ``{"claims": [...]}`` (`CheckRow` fields) instead of a table.
        ci_only: ``--ci``: score only the ``ci`` claims; another engine version fails.
        baselines_dir: Where ``<profile>.json`` baselines are; None: no baseline check.
        stdout: Where the output goes (default ``sys.stdout``).
        stderr: Where the one-line error goes (default ``sys.stderr``).

    Returns:
        0 when every required claim passes (or is an expected failure), 1 when one fails or
        is not run, 2 for a bad run directory (one line ``suctionbench: error: ...`` on
        stderr).
    """
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    try:
        report = check_run(
            run_dir,
            ci_only=ci_only,
            baselines_dir=baselines_dir,
            repeats=repeats,
            require_baseline=require_baseline,
        )
    except RunDirError as exc:
        print(f"suctionbench: error: {exc}", file=stderr)
        return 2
    if as_json:
        stdout.write(json.dumps(report.to_json(), indent=1, allow_nan=False) + "\n")
    else:
        stdout.write(format_table(report))
    return report.exit_code


def parse_reasons(items: Sequence[str], files: Sequence[str | Path] = ()) -> dict[str, str]:
    """``CLAIM[@ENGINE]=TEXT`` items and YAML files (``CLAIM[@ENGINE]: TEXT``) to a mapping.

    Raises:
        ValueError: An item has no ``=``, or a file is not a mapping of strings.
    """
    out: dict[str, str] = {}
    for file in files:
        data = yaml.safe_load(Path(file).read_text(encoding="utf-8"))
        if not isinstance(data, dict) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in data.items()
        ):
            raise ValueError(f"{file}: reasons must be a mapping CLAIM[@ENGINE]: TEXT")
        out.update({k.strip(): v for k, v in data.items()})
    for item in items:
        key, sep, text = item.partition("=")
        if not sep or not key.strip() or not text.strip():
            raise ValueError(f"--reason {item!r}: expected CLAIM[@ENGINE]=TEXT")
        out[key.strip()] = text
    return out


def run_accept(
    run_dir: str | Path,
    baseline_file: str | Path | None = None,
    tolerance_rel: float = DEFAULT_TOLERANCE_REL,
    reasons: Mapping[str, str] | None = None,
    stdout: TextIO | None = None,
    stderr: TextIO | None = None,
    ensemble: Sequence[str | Path] = (),
    baselines_dir: str | Path = DEFAULT_BASELINES_DIR,
) -> int:
    """What ``suctionbench check RUN_DIR --accept [--ensemble RUN ...]`` does; returns the
    exit code (0 or 2)."""
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    try:
        path = write_baseline(
            run_dir,
            baseline_file,
            tolerance_rel,
            reasons=reasons,
            ensemble=ensemble,
            baselines_dir=baselines_dir,
        )
    except (RunDirError, ValueError) as exc:  # MissingReasonError is a ValueError
        print(f"suctionbench: error: {exc}", file=stderr)
        return 2
    data = load_baseline(path)
    if path.resolve().parent == Path(DEFAULT_BASELINES_DIR).resolve():
        written = _record_history(run_dir, data)
        print(f"appended the accepted verdicts to {written}", file=stdout)
    versions = ", ".join(f"{e} {v}" for e, v in sorted(data["engine_versions"].items()))
    print(
        f"wrote {path}: {len(data['expected_failures'])} expected failures, "
        f"versions {versions or '-'}",
        file=stdout,
    )
    sens = data.get("sensitivity")
    if sens:
        moved = sum(len(m) for per in sens["metric_spread"].values() for m in per.values())
        flips = sum(len(per) for per in sens["verdicts"].values())
        print(
            f"  sensitivity from {sens['runs']} runs 1 um apart: {moved} metrics moved, "
            f"{flips} claim x engine verdicts unstable",
            file=stdout,
        )
        for claim, per_engine in sorted(sens["verdicts"].items()):
            for engine, counts in sorted(per_engine.items()):
                print(f"  unstable {claim}@{engine}: {counts}", file=stdout)
        out = sens.get("held_out")
        if out:
            print(
                f"  each member left out and checked against the others: "
                f"{out['failing_members']} of {out['members']} fail rows "
                f"({', '.join(str(c) for c in out.get('counts', []))} of "
                f"{out.get('rows_at_stake', 0):.0f}); noise allowance {out.get('allowance')} rows "
                f"for a whole run",
                file=stdout,
            )
            for member, rows in sorted(out["failing_rows"].items()):
                print(f"  left out {member}: {', '.join(rows)}", file=stdout)
    for entry in data["expected_failures"]:  # read them: a kept reason may have gone stale
        measured = entry["simulated"]
        measured = _num(measured) if isinstance(measured, float | int) else str(measured or "-")
        print(
            f"  {entry['claim']}@{entry['engine']} {entry['verdict']} (measured {measured}, "
            f"expected {entry['expected']}): {entry['reason']}",
            file=stdout,
        )
    return 0


def _record_history(run_dir: str | Path, baseline: Mapping[str, Any]) -> Path:
    """Appends the accepted run's claim × engine rows to the history of verdicts
    (`harness.scoring.history`), marked unstable where the new baseline's ensemble says so."""
    from suctionbench.harness.scoring.history import append_history, history_rows

    run = load_run(run_dir)
    report = score_run(run, load_published(), ci_only=run.profile == "ci")
    compare_verdicts(baseline, report)
    return append_history(history_rows(report, str(baseline.get("machine", ""))))


def run_from_args(args: argparse.Namespace) -> int:
    """Runs ``check`` (or ``check --accept``) from parsed `add_check_arguments` options."""
    accept_only = {
        "--ensemble": args.ensemble,
        "--reason": args.reason,
        "--reasons": args.reasons,
        "--baseline-file": args.baseline_file,
        "--tolerance-rel": args.tolerance_rel,
    }
    given = [name for name, value in accept_only.items() if value not in (None, [], ())]
    if given and not args.accept:
        print(f"suctionbench: error: {', '.join(given)} need --accept", file=sys.stderr)
        return 2
    if args.repeats and (args.accept or args.no_baseline):
        other = "--accept" if args.accept else "--no-baseline"
        print(
            f"suctionbench: error: --repeats compares with the baseline: not with {other} "
            "(accept perturbed runs with --ensemble)",
            file=sys.stderr,
        )
        return 2
    if args.baselines is not None and args.no_baseline:
        print(
            "suctionbench: error: --baselines and --no-baseline exclude each other", file=sys.stderr
        )
        return 2
    baselines_dir = DEFAULT_BASELINES_DIR if args.baselines is None else args.baselines
    if args.accept:
        try:
            reasons = parse_reasons(args.reason, args.reasons)
        except (OSError, ValueError, yaml.YAMLError) as exc:
            print(f"suctionbench: error: {str(exc).splitlines()[0]}", file=sys.stderr)
            return 2
        tolerance = DEFAULT_TOLERANCE_REL if args.tolerance_rel is None else args.tolerance_rel
        return run_accept(
            args.run_dir,
            args.baseline_file,
            tolerance,
            reasons,
            ensemble=args.ensemble,
            baselines_dir=baselines_dir,
        )
    baselines = None if args.no_baseline else baselines_dir
    return run_check(
        args.run_dir,
        args.json,
        args.ci,
        baselines,
        repeats=args.repeats,
        require_baseline=args.baselines is not None,
    )


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m suctionbench.harness.scoring.check RUN_DIR`` with ``check``'s options."""
    parser = argparse.ArgumentParser(
        prog="python -m suctionbench.harness.scoring.check", description=__doc__.split("\n")[0]
    )
    add_check_arguments(parser)
    return run_from_args(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
