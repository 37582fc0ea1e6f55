"""Redraws the committed drift table and figure of each engine from the history of verdicts.

``suctionbench drift`` writes ``<engine>_moved.csv`` and ``<engine>_claims.png`` under its
``--out`` after a sweep; this writes the same two files under ``results/history/drift/`` from
the committed `results/history/verdicts.csv` and the CI baseline (whose ensemble gives the
rounding noise, `harness.scoring.history.what_moved`), without running anything:

    .venv/bin/python bench/drift_tables.py [--engines mujoco,pybullet,dart] [--until UTC]

`--until` draws them from the rows accepted at or before a time (ISO 8601 UTC, as the
history's `accepted_utc`): the rows of one sweep, when a baseline accepted later under another
harness would otherwise stand in for its version. An engine with fewer than two versions that
ran gets its figure and an empty table.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from suctionbench.harness.drift import drift_figure
from suctionbench.harness.paths import BASELINES_DIR, REPO_DIR
from suctionbench.harness.scoring.baseline import load_baseline
from suctionbench.harness.scoring.history import HISTORY_PATH, read_history, what_moved

OUT_DIR = REPO_DIR / "results" / "history" / "drift"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--engines", default="mujoco")
    parser.add_argument("--out", type=Path, default=OUT_DIR)
    parser.add_argument("--until", help="only rows accepted at or before this UTC time")
    args = parser.parse_args(argv)
    history = read_history(HISTORY_PATH)
    if args.until:
        history = history[history["accepted_utc"] <= args.until]
    baseline = load_baseline(BASELINES_DIR / "ci.json")
    args.out.mkdir(parents=True, exist_ok=True)
    for engine in [e for e in args.engines.split(",") if e]:
        moved = what_moved(history, engine, "ci", baseline)
        table = args.out / f"{engine}_moved.csv"
        moved.to_csv(table, index=False)
        figure = drift_figure(history, engine, "ci", args.out / f"{engine}_claims.png")
        print(f"{engine}: {len(moved)} rows moved -> {table}; figure {figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
