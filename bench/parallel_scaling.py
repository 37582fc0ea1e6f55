"""Trials per second of the same sweep with 1 and with 2 local workers, in one run.

    .venv/bin/python bench/parallel_scaling.py [--json] [--experiment pvc_tube_grid]
        [--profile quick] [--engines mujoco]

Each pass runs into a fresh temporary directory (nothing resumed). Target: 2 workers
at least 1.8x the rate of 1 on 2 cores. The two tables are compared too: they must be equal.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.reproduce import run_experiment
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.runs.store import NONDETERMINISTIC_COLUMNS


def _pass(experiment, engines, workers: int):
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        table = run_experiment(
            experiment, Path(tmp), engines=engines, workers=workers, record="none"
        )
        seconds = time.perf_counter() - start
    return len(table) / seconds, table.drop(columns=list(NONDETERMINISTIC_COLUMNS))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--experiment", default="pvc_tube_grid")
    parser.add_argument("--profile", default="quick")
    parser.add_argument("--engines", default="mujoco")
    args = parser.parse_args()
    experiment = load_experiment(EXPERIMENTS_DIR / f"{args.experiment}.yaml", args.profile)
    engines = args.engines.split(",")
    rate_1, table_1 = _pass(experiment, engines, 1)
    rate_2, table_2 = _pass(experiment, engines, 2)
    result = {
        "experiment": args.experiment,
        "profile": args.profile,
        "engines": engines,
        "trials": len(table_1),
        "trials_per_s_1_worker": rate_1,
        "trials_per_s_2_workers": rate_2,
        "speedup": rate_2 / rate_1,
        "tables_identical": bool(table_1.equals(table_2)),
    }
    if args.json:
        print(json.dumps(result))
    else:
        print(
            f"{result['trials']} trials of {args.experiment} ({args.profile}, "
            f"{','.join(engines)}): 1 worker {rate_1:.2f}/s, 2 workers {rate_2:.2f}/s, "
            f"speedup {result['speedup']:.2f}x, identical tables: "
            f"{result['tables_identical']}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
