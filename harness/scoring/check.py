"""`suctionbench check RUN_DIR`: every published claim scored for every engine, and baselines.

A run directory is a *reproduce* run (every experiment of ``results/published/stuart2019.yaml``
is scored, and one the run lacks is ``not_run``) or a *single-experiment* run (only that
experiment's claims are scored); `harness.scoring.run_data` reads it, and anything else is not a
run directory (`RunDirError`: exit 2, one line).

Each claim gives one row per engine (`CheckRow`, `harness.scoring.rows`): published value,
simulated value, error (value claims) or signed margin (the other kinds,
`harness.scoring.claims.evaluate_claim`), tolerance,
verdict (pass, fail, not_run), whether a model parameter was calibrated on the claim, whether
it is required. The exit code is 1 when a required row fails, else 0; ``not_run`` does not
fail (a profile whose sweep cannot resolve a claim says so in the rows).

What the metrics need beyond the tables (grid step, mirroring, pump) comes from the
experiment's ``run.json`` when the run recorded it, else from ``experiments/<name>.yaml`` at
the run's profile (`resolve_params`).

Baselines (`results/baselines/<profile>.json`, written by `write_baseline`,
`harness.scoring.baseline`) hold the accepted metrics of a run with the engine versions that
made them. `check_run` compares each metric with them like a benchmark regression: rows
``baseline.<experiment>.<metric>`` that pass when
``|new - old| <= max(tolerance_abs, tolerance_rel |old|)``; a baseline made with other engine
versions gives ``not_run`` rows with a note. Baseline rows are required: a regression fails
``check``.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from suctionbench.harness.scoring.baseline import (
    BASELINE_SCHEMA_VERSION,
    DEFAULT_BASELINES_DIR,
    DEFAULT_TOLERANCE_ABS,
    DEFAULT_TOLERANCE_REL,
    _baseline_row,
    baseline_path,
    compare_baseline,
    load_baseline,
    write_baseline,
)
from suctionbench.harness.scoring.claims import EXPERIMENTS, PublishedResults, load_published
from suctionbench.harness.scoring.rows import (
    CheckReport,
    CheckRow,
    _experiment_metrics,
    _with_note,
    score_claim,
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
