"""Where a run's time goes: trial wall time per experiment, engine and outcome, from its tables.

Reads every ``trials.parquet`` of a run directory (a ``reproduce`` run or one experiment's)
and prints, per engine, the trials' summed wall time by experiment, and for the grasp
experiments by outcome (count, total, mean). Nothing is simulated: this reads what the run
recorded, so it costs nothing and tells which trials an early end or a cheaper step would
pay for.

    .venv/bin/python bench/trial_time_budget.py RUN_DIR [--json FILE]
    .venv/bin/python bench/trial_time_budget.py --table FILE   # the markdown table of a JSON

Wall times are those of the run's machine and load (its ``run.json`` says which); compare
shares within one run, not seconds across runs.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

GRASP_EXPERIMENTS = ("pvc_tube_grid", "mass_sweep", "pump_sweep", "tilt_5deg")
"""The acquisition experiments, whose trials end in a grasp outcome."""


def trial_tables(run_dir: Path) -> pd.DataFrame:
    """Every trial of the run, with its experiment's name in ``experiment``."""
    tables = []
    for path in sorted(run_dir.glob("**/trials.parquet")):
        if "controls" in path.parts:
            name = f"{path.parent.parent.parent.name}/{path.parent.name}"
        else:
            name = path.parent.name
        tables.append(pd.read_parquet(path).assign(experiment=name))
    if not tables:
        raise SystemExit(f"{run_dir}: no trials.parquet below it")
    return pd.concat(tables, ignore_index=True)


def run_commit(run_dir: Path) -> str | None:
    """The commit the run's experiments ran at (their `run.json`), None if unrecorded."""
    commits = set()
    for path in run_dir.glob("**/run.json"):
        git = json.loads(path.read_text(encoding="utf-8")).get("git") or {}
        if git.get("commit"):
            commits.add(git["commit"][:7] + ("-dirty" if git.get("dirty") else ""))
    return ", ".join(sorted(commits)) or None


def budget(trials: pd.DataFrame, commit: str | None = None) -> dict:
    """``{"by_experiment": {engine: {experiment: s}}, "grasp_outcomes": {engine: {outcome:
    {"trials", "wall_s", "mean_s"}}}, "total_s": s}``."""
    wall = trials["wall_time_s"].fillna(0.0)
    trials = trials.assign(wall_time_s=wall)
    by_experiment = {
        engine: group.groupby("experiment")["wall_time_s"].sum().round(1).to_dict()
        for engine, group in trials.groupby("engine")
    }
    grasps = trials[trials["experiment"].str.split("/").str[0].isin(GRASP_EXPERIMENTS)]
    outcomes: dict[str, dict[str, dict[str, float]]] = {}
    for (engine, outcome), group in grasps.groupby(["engine", "outcome"]):
        outcomes.setdefault(engine, {})[outcome] = {
            "trials": int(len(group)),
            "wall_s": round(float(group["wall_time_s"].sum()), 1),
            "mean_s": round(float(group["wall_time_s"].mean()), 3),
        }
    return {
        "commit": commit,
        "by_experiment": by_experiment,
        "grasp_outcomes": outcomes,
        "total_s": round(float(wall.sum()), 1),
    }


def markdown_table(result: dict) -> str:
    """Per engine, its share of the trials' time and, in the grasp experiments, its trials,
    time and mean time per outcome (the engines in order of their time)."""
    total = result["total_s"] or 1.0
    lines = [
        "| engine | outcome (grasp experiments) | trials | trial time (s) | each (s) "
        "| share of all trial time |",
        "|---|---|---|---|---|---|",
    ]
    spent = {e: sum(per.values()) for e, per in result["by_experiment"].items()}
    for engine in sorted(spent, key=lambda e: -spent[e]):
        if spent[engine] <= 0.0:
            continue
        lines.append(
            f"| **{engine}** | **all experiments** | | **{spent[engine]:.0f}** | "
            f"| **{100 * spent[engine] / total:.0f} %** |"
        )
        outcomes = result["grasp_outcomes"].get(engine, {})
        for outcome, row in sorted(outcomes.items(), key=lambda kv: -kv[1]["wall_s"]):
            lines.append(
                f"| {engine} | {outcome} | {row['trials']} | {row['wall_s']:.0f} | "
                f"{row['mean_s']:.2f} | {100 * row['wall_s'] / total:.1f} % |"
            )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir", type=Path, nargs="?")
    parser.add_argument("--json", type=Path, default=None, help="write the numbers here")
    parser.add_argument("--table", type=Path, default=None, help="print a JSON's table")
    args = parser.parse_args(argv)
    if args.table:
        print(markdown_table(json.loads(args.table.read_text(encoding="utf-8"))))
        return 0
    if args.run_dir is None:
        parser.error("give a run directory or --table FILE")
    result = budget(trial_tables(args.run_dir), run_commit(args.run_dir))
    total = result["total_s"] or 1.0
    print(f"trial wall time: {result['total_s']:.0f} s")
    for engine, per in sorted(result["by_experiment"].items()):
        spent = sum(per.values())
        print(f"{engine}: {spent:.0f} s ({100 * spent / total:.0f} %)")
        for outcome, row in sorted(result["grasp_outcomes"].get(engine, {}).items()):
            print(
                f"  {outcome:<17} {row['trials']:>5} trials {row['wall_s']:>8.1f} s "
                f"({100 * row['wall_s'] / total:4.1f} % of the run), {row['mean_s']:.2f} s each"
            )
    if args.json:
        args.json.write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
