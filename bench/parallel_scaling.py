"""Trials per second of the same sweep with 1 and 2 local workers and 2 Dask workers, in one run.

    .venv/bin/python bench/parallel_scaling.py [--json] [--experiment pvc_tube_grid]
        [--profile ci] [--engines mujoco] [--out FILE]

Each pass runs the experiment into a fresh temporary directory (nothing resumed, no MCAP):
one worker (the trials in this process), two local worker processes, and a Dask
`LocalCluster` of two single-threaded worker processes (`harness.runs.executors`; its start
is part of the pass, as it is of a user's run). The rate of a pass is its trials over its
elapsed time. Targets on 2 cores: each 2-worker pass at least 1.8x the rate of 1 worker.
The three tables must be equal (the executor changes nothing but the order trials finish).

Two things keep a pass from the ideal, and the bench separates them. `trial_s` sums the trials'
own wall times: when two workers share the 2 cores it grows if each trial runs slower beside
another (shared caches, memory, a host that places both vCPUs on one physical core), and
`2 x trial_s(1) / trial_s(2)` is the speedup that alone allows. The rest is waiting: the
experiment runs in rounds (the rays' bisection, and the boundary search of the refined
profiles), and a round waits for its slowest trial, so a round of few trials leaves a worker
idle.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import sys
import tempfile
import time
from pathlib import Path

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.reproduce import run_experiment
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.runs.store import NONDETERMINISTIC_COLUMNS

TARGET_SPEEDUP = 1.8


def _cpu_s() -> float:
    """CPU seconds of this process and its finished children (local workers and Dask's)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _pass(experiment, engines, workers: int, executor: str) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        cpu0, start = _cpu_s(), time.perf_counter()
        table = run_experiment(
            experiment,
            Path(tmp),
            engines=engines,
            workers=workers,
            executor=executor,
            record="none",
        )
        seconds = time.perf_counter() - start
        cpu = _cpu_s() - cpu0
    trial_s = float(table["wall_time_s"].sum())
    table = table.drop(columns=list(NONDETERMINISTIC_COLUMNS)).sort_values("trial_key")
    return {
        "executor": executor,
        "workers": workers,
        "elapsed_s": seconds,
        "cpu_s": cpu,
        "trial_s": trial_s,
        "trials_per_s": len(table) / seconds,
        "table": table.reset_index(drop=True),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument("--experiment", default="pvc_tube_grid", help="a paper experiment")
    parser.add_argument("--profile", default="ci", help="its profile")
    parser.add_argument("--engines", default="mujoco", help="comma-separated engines")
    parser.add_argument("--out", type=Path, help="also write the JSON result here")
    args = parser.parse_args()
    experiment = load_experiment(EXPERIMENTS_DIR / f"{args.experiment}.yaml", args.profile)
    engines = args.engines.split(",")
    passes = [
        _pass(experiment, engines, 1, "local"),
        _pass(experiment, engines, 2, "local"),
        _pass(experiment, engines, 2, "dask"),
    ]
    reference = passes[0]["table"]
    one = passes[0]["trials_per_s"]
    result = {
        "experiment": args.experiment,
        "profile": args.profile,
        "engines": engines,
        "trials": len(reference),
        "nproc": os.cpu_count(),
        "cpu_model": _cpu_model(),
        "target_speedup": TARGET_SPEEDUP,
        "passes": [
            {
                **{k: v for k, v in p.items() if k != "table"},
                "speedup": p["trials_per_s"] / one,
                "trial_time_bound": p["workers"] * passes[0]["trial_s"] / p["trial_s"],
                "table_identical": bool(p["table"].equals(reference)),
            }
            for p in passes
        ],
    }
    text = json.dumps(result, indent=1)
    if args.out:
        args.out.write_text(text + "\n", encoding="utf-8")
    if args.json:
        print(text)
    else:
        print(
            f"{result['trials']} trials of {args.experiment} ({args.profile}, "
            f"{','.join(engines)}); nproc {result['nproc']}, {result['cpu_model']}"
        )
        for p in result["passes"]:
            print(
                f"  {p['executor']:<5} {p['workers']} worker(s): {p['elapsed_s']:6.1f} s, "
                f"{p['cpu_s']:6.1f} CPU-s, {p['trials_per_s']:.2f} trials/s, "
                f"speedup {p['speedup']:.2f}x (trial-time bound {p['trial_time_bound']:.2f}x), "
                f"same table: {p['table_identical']}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
