"""The options of ``suctionbench check`` (argparse only, so building the CLI imports no more).

`harness.scoring.check.run_from_args` runs them; `harness.cli` and
``python -m suctionbench.harness.scoring.check`` share them.
"""

from __future__ import annotations

import argparse

__all__ = ["add_check_arguments"]


def add_check_arguments(parser: argparse.ArgumentParser) -> None:
    """Adds ``RUN_DIR [--json] [--ci] [--no-baseline] [--accept [--reason ...] ...]``."""
    parser.add_argument("run_dir")
    parser.add_argument("--json", action="store_true", help='print {"claims": [...]}')
    parser.add_argument(
        "--ci",
        "--ci-only",
        dest="ci",
        action="store_true",
        help="only the claims marked for CI; an engine version unlike the baseline's fails",
    )
    parser.add_argument("--no-baseline", action="store_true", help="skip the baseline check")
    parser.add_argument(
        "--baselines",
        default=None,
        metavar="DIR",
        help="the folder of <profile>.json baselines to compare with and, with --accept, to "
        "write to: a project's own, for its own experiments (default: the shipped "
        "results/baselines, the paper's)",
    )
    parser.add_argument(
        "--repeats",
        nargs="+",
        default=[],
        metavar="RUN",
        help="more runs of the same profile: each verdict the baseline found unstable is gated "
        "on how often it passes over all the runs, not on one",
    )
    parser.add_argument(
        "--accept",
        action="store_true",
        help="write the run as its profile's baseline (versions, verdicts, expected failures)",
    )
    parser.add_argument(
        "--reason",
        action="append",
        default=[],
        metavar="CLAIM[@ENGINE]=TEXT",
        help="with --accept: the one-line reason of an expected failure (repeatable)",
    )
    parser.add_argument(
        "--reasons",
        action="append",
        default=[],
        metavar="FILE",
        help="with --accept: a YAML mapping CLAIM[@ENGINE]: TEXT of reasons",
    )
    parser.add_argument(
        "--ensemble",
        nargs="+",
        default=[],
        metavar="RUN",
        help="with --accept: the run's perturbed members (`reproduce --perturb K`); the "
        "baseline's tolerances come from how far each number and verdict moves among them, "
        "and its noise allowance (how many rows a run may fail by rounding alone) from each "
        "member checked against the others",
    )
    parser.add_argument("--baseline-file", default=None, help="with --accept: where to write")
    parser.add_argument(
        "--tolerance-rel",
        type=float,
        default=None,
        help="with --accept: allowed relative change of a metric (default 1 %%)",
    )
