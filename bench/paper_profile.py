"""What a whole paper-profile run costs and says: trials per experiment and engine, trial time
per engine, and the headline per engine.

Reads a finished `suctionbench reproduce --profile paper` run directory and writes
`results/bench/paper_profile.json`; `render` gives the tables `docs/paper_profile.md` quotes
(`tests/test_doc_numbers.py` checks them). A trial shared between experiments (the pump
sweep's drag and 1x regions are the mass sweep's) is counted once, where it was simulated.

    .venv/bin/python bench/paper_profile.py RUN_DIR --time-log LOG [--time-log LOG2 ...] \\
        --commit abc1234 [--out results/bench/paper_profile.json]
    .venv/bin/python bench/paper_profile.py --render [results/bench/paper_profile.json]

Each `--time-log` is the `/usr/bin/time -v` output of one command that ran into RUN_DIR (a
run done in parts, e.g. two engines first and the third resumed into the same directory,
gives one log per part); their elapsed times and CPU-seconds are summed.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = ROOT / "results" / "bench" / "paper_profile.json"
sys.path.insert(0, str(ROOT / "bench"))

from timings_table import _minutes, parse_time_log, this_machine  # noqa: E402


def trial_counts(run_dir: Path) -> pd.DataFrame:
    """One row per experiment (controls included) and engine: trials simulated there and their
    summed wall time; a trial linked in from an earlier experiment is not counted again."""
    frames = []
    for path in sorted(run_dir.glob("**/trials.parquet")):
        table = pd.read_parquet(path)
        if "wall_time_s" not in table:  # the analytic pinch map times nothing
            continue
        table = table[["trial_key", "engine", "wall_time_s"]].copy()
        table["experiment"] = path.parent.relative_to(run_dir).as_posix()
        frames.append(table)
    trials = pd.concat(frames, ignore_index=True)
    order = sorted(trials["experiment"].unique(), key=_run_order)
    trials["order"] = trials["experiment"].map({e: i for i, e in enumerate(order)})
    first = trials.sort_values("order").drop_duplicates(["trial_key", "engine"])
    return (
        first.groupby(["experiment", "engine"], sort=False)
        .agg(trials=("trial_key", "size"), wall_s=("wall_time_s", "sum"))
        .reset_index()
    )


def _run_order(experiment: str) -> tuple[int, int]:
    """Where `reproduce` runs an experiment: in the catalogue's order, each one's controls right
    after it; the experiment that ran first owns a shared trial."""
    from suctionbench.harness.runs.catalogue import PAPER_EXPERIMENTS

    name, _, control = experiment.partition("/")
    order = list(PAPER_EXPERIMENTS)
    return (order.index(name) if name in order else len(order), 1 if control else 0)


def summarize(run_dir: Path, logs: list[Path], commit: str) -> dict:
    from suctionbench.harness.scoring.claims import load_published
    from suctionbench.harness.scoring.rows import score_run
    from suctionbench.harness.scoring.run_data import load_run

    run = load_run(run_dir)
    report = score_run(run, load_published())
    counts = trial_counts(run_dir)
    headline = {}
    for engine, c in report.paper_counts_by_engine().items():
        pvc = report.metrics.get("pvc_tube_grid", {}).get(engine, {})
        headline[engine] = {
            "held_discriminating": c["discriminating"],
            "held_other": c["pass"] - c["discriminating"],
            "fail": c["fail"],
            "not_run": c["not_run"],
            "pvc_suction_gain_pct": pvc.get("suction_gain_pct"),
            "pvc_drag_gain_pct": pvc.get("drag_gain_pct"),
        }
    times = [parse_time_log(p.read_text(encoding="utf-8")) for p in logs]
    return {
        "run": run_dir.name,
        "commit": commit,
        "machine": this_machine(),
        "elapsed_s": round(sum(t[0] for t in times), 2),
        "cpu_s": round(sum(t[1] for t in times), 2),
        "parts": len(times),
        "trials": [
            {
                "experiment": r.experiment,
                "engine": r.engine,
                "trials": int(r.trials),
                "wall_s": round(float(r.wall_s), 1),
            }
            for r in counts.itertuples()
        ],
        "headline": headline,
    }


def render(data: dict) -> str:
    """Two markdown tables: trials per experiment and engine, and the headline per engine."""
    table = pd.DataFrame(data["trials"])
    engines = sorted(table["engine"].unique())
    lines = [
        "| experiment | " + " | ".join(engines) + " |",
        "|---|" + "---|" * len(engines),
    ]
    by = table.pivot_table(index="experiment", columns="engine", values="trials", aggfunc="sum")
    wall = table.pivot_table(index="experiment", columns="engine", values="wall_s", aggfunc="sum")
    for experiment in by.index:
        cells = []
        for engine in engines:
            n = by.loc[experiment].get(engine)
            cells.append("-" if pd.isna(n) else f"{int(n)} ({wall.loc[experiment, engine]:.0f} s)")
        lines.append(f"| {experiment} | " + " | ".join(cells) + " |")
    totals = table.groupby("engine")[["trials", "wall_s"]].sum()
    lines.append(
        "| **all** | "
        + " | ".join(
            f"**{int(totals.loc[e, 'trials'])} ({totals.loc[e, 'wall_s']:.0f} s)**" for e in engines
        )
        + " |"
    )
    lines += [
        "",
        "| engine | paper results that hold and discriminate | hold otherwise | fail | not run "
        "| PVC suction gain (paper 34 %) | PVC drag gain |",
        "|---|---|---|---|---|---|---|",
    ]
    for engine, h in sorted(data["headline"].items()):
        if engine == "analytic":
            continue
        gain = h["pvc_suction_gain_pct"]
        drag = h["pvc_drag_gain_pct"]
        lines.append(
            f"| {engine} | {h['held_discriminating']} | {h['held_other']} | {h['fail']} | "
            f"{h['not_run']} | {'-' if gain is None else f'{gain:.1f} %'} | "
            f"{'-' if drag is None else f'{drag:.1f} %'} |"
        )
    m = data["machine"]
    lines += [
        "",
        f"Whole run: {_minutes(data['elapsed_s'])} elapsed, {data['cpu_s']:.0f} CPU-s "
        f"({data['parts']} part{'s' if data['parts'] > 1 else ''}), {m['cpu_model']}, "
        f"`nproc` {m['nproc']}, commit `{data['commit']}`.",
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir", nargs="?", type=Path)
    parser.add_argument("--time-log", type=Path, action="append", default=[])
    parser.add_argument("--commit")
    parser.add_argument("--out", type=Path, default=DEFAULT)
    parser.add_argument("--render", nargs="?", const=DEFAULT, type=Path)
    args = parser.parse_args(argv)
    if args.render is not None:
        print(render(json.loads(args.render.read_text(encoding="utf-8"))))
        return 0
    if args.run_dir is None or not args.time_log or not args.commit:
        parser.error("RUN_DIR, --time-log and --commit are needed (or --render)")
    data = summarize(args.run_dir, args.time_log, args.commit)
    args.out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    print(render(data))
    return 0


if __name__ == "__main__":
    sys.exit(main())
