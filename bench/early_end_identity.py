"""Does ending a settled grasp early change any outcome? The same trials, full hold and early end.

Expands acquisition experiments at a profile to their fixed lattice (the points a refined
profile's search starts from are the profile's grid: `refine` is dropped so that both arms run
exactly the same trials), runs every trial twice, with `end_when_settled` off and on
(`harness.trials.settling`), and reports per engine:

* the trials whose outcome changed, each with its place, both outcomes and where it settled;
* the simulated and wall time of both arms, by the full-hold outcome;
* the trials whose fingertip peak (a reported grid statistic) moved.

    .venv/bin/python bench/early_end_identity.py --profile ci --out DIR [--workers 2]
        [--experiments pvc_tube_grid tilt_5deg ...] [--engines mujoco dart ...]

Each pair is appended to ``DIR/pairs.jsonl`` as it finishes, so a run resumes where it stopped;
``DIR/summary.json`` holds the numbers printed. The acceptance bar is the engine's own
timestep noise (`bench/timestep_convergence.py`: 2-3 % of CI outcomes move when the step is
halved in MuJoCo, PyBullet and DART).
"""

from __future__ import annotations

import argparse
import json
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import replace
from pathlib import Path

from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.trials.acquisition import run_acquisition
from suctionbench.harness.trials.records import record_key

REPO = Path(__file__).resolve().parents[1]

GRASP_EXPERIMENTS = ("pvc_tube_grid", "mass_sweep", "pump_sweep", "tilt_5deg")
_KEPT = (
    "outcome", "settled_at_s", "sim_time_s", "wall_time_s", "peak_fingertip_speed_ms",
    "final_palm_gap_m", "palm_contact",
)  # fmt: skip


def lattice_trials(experiment: str, profile: str, engines: list[str] | None) -> list:
    """The experiment's trials on its profile's fixed lattice, full hold, in a fixed order."""
    exp = load_experiment(REPO / "experiments" / f"{experiment}.yaml", profile)
    if exp.sweep.grid is not None and exp.sweep.grid.refine is not None:
        exp = exp.model_copy(
            update={
                "sweep": exp.sweep.model_copy(
                    update={"grid": exp.sweep.grid.model_copy(update={"refine": None})}
                )
            }
        )
    return [replace(t, end_when_settled=False) for t in expand(exp, engines)]


def run_pair(trial) -> dict:
    """One trial at its full hold and with the early end: their outcomes and times."""
    full = run_acquisition(trial)
    early = run_acquisition(replace(trial, end_when_settled=True))
    row = {
        "engine": trial.engine, "condition": trial.condition, "x_m": trial.x_m, "y_m": trial.y_m,
        "mass_kg": trial.object.mass_kg, "pump_scale": trial.pump_scale,
        "tilt_deg": trial.tilt_deg,
    }  # fmt: skip
    for name in _KEPT:
        row[f"full_{name}"] = getattr(full, name)
        row[f"early_{name}"] = getattr(early, name)
    return row


def _tally() -> dict:
    return {
        "pairs": 0, "ended_early": 0, "changed": [], "peak_moved": 0,
        "sim_s": {"full": 0.0, "early": 0.0}, "wall_s": {"full": 0.0, "early": 0.0},
    }  # fmt: skip


def _add(tally: dict, row: dict) -> None:
    tally["pairs"] += 1
    tally["ended_early"] += row["early_settled_at_s"] == row["early_settled_at_s"]  # not NaN
    peaks = {row[f"{arm}_peak_fingertip_speed_ms"] for arm in ("full", "early")}
    tally["peak_moved"] += len(peaks) > 1
    for arm in ("full", "early"):
        tally["sim_s"][arm] += row[f"{arm}_sim_time_s"]
        tally["wall_s"][arm] += row[f"{arm}_wall_time_s"]
    if row["full_outcome"] != row["early_outcome"]:
        tally["changed"].append({k: row[k] for k in (
            "condition", "x_m", "y_m", "mass_kg", "pump_scale", "tilt_deg", "full_outcome",
            "early_outcome", "early_settled_at_s", "full_peak_fingertip_speed_ms",
            "early_peak_fingertip_speed_ms", "full_final_palm_gap_m",
            "early_final_palm_gap_m")})  # fmt: skip


def summarise(rows: list[dict]) -> dict:
    """Per engine, and per engine and full-hold outcome: pairs, pairs ended early, changed
    outcomes (listed), simulated and wall time of both arms, fingertip peaks moved."""
    out: dict[str, dict] = {}
    for row in rows:
        engine = out.setdefault(row["engine"], {**_tally(), "by_outcome": {}})
        _add(engine, row)
        _add(engine["by_outcome"].setdefault(row["full_outcome"], _tally()), row)
    return out


ENGINE_NAMES = {"mujoco": "MuJoCo", "pybullet": "PyBullet", "dart": "DART", "klampt": "Klamp't"}


def markdown_table(summary: dict) -> str:
    """The summary as the table `docs/measurements.md` shows (checked against the JSON by
    `tests/test_doc_numbers.py`): one row per engine and full-hold outcome, then the engine's
    total."""
    lines = [
        "| engine | full-hold outcome | trials | ended early | outcomes changed "
        "| simulated s, full -> early | wall s, full -> early | wall saved |",
        "|---|---|---|---|---|---|---|---|",
    ]

    def row(name: str, outcome: str, t: dict) -> str:
        sim, wall = t["sim_s"], t["wall_s"]
        saved = 100 * (1 - wall["early"] / wall["full"]) if wall["full"] > 0 else 0.0
        return (
            f"| {name} | {outcome} | {t['pairs']} | {t['ended_early']} | {len(t['changed'])} "
            f"| {sim['full']:.0f} -> {sim['early']:.0f} | {wall['full']:.0f} -> "
            f"{wall['early']:.0f} | {saved:.0f} % |"
        )

    for engine, name in ENGINE_NAMES.items():
        if engine not in summary:
            continue
        e = summary[engine]
        for outcome, t in sorted(e["by_outcome"].items()):
            lines.append(row(name, outcome, t))
        lines.append(row(f"**{name}**", "**all**", e))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--profile", default="ci", help="the experiments' profile (default ci)")
    parser.add_argument("--out", type=Path, required=True, help="pairs.jsonl and summary.json")
    parser.add_argument("--experiments", nargs="+", default=list(GRASP_EXPERIMENTS))
    parser.add_argument("--engines", nargs="+", default=None, help="default: each file's")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument(
        "--table", action="store_true", help="print DIR/summary.json as a table, run nothing"
    )
    args = parser.parse_args(argv)
    if args.table:
        print(markdown_table(json.loads((args.out / "summary.json").read_text())))
        return 0
    args.out.mkdir(parents=True, exist_ok=True)
    pairs_path = args.out / "pairs.jsonl"
    done: dict[str, dict] = {}
    if pairs_path.exists():
        for line in pairs_path.read_text().splitlines():
            entry = json.loads(line)
            done[entry["key"]] = entry["row"]
    trials = {}
    for name in args.experiments:
        for trial in lattice_trials(name, args.profile, args.engines):
            trials.setdefault(record_key(trial), trial)  # experiments share trials
    todo = {key: t for key, t in trials.items() if key not in done}
    print(f"{len(trials)} trials, {len(trials) - len(todo)} done, {len(todo)} to run", flush=True)
    with pairs_path.open("a") as sink, ProcessPoolExecutor(args.workers) as pool:
        futures = {pool.submit(run_pair, t): key for key, t in todo.items()}
        for n, future in enumerate(as_completed(futures), 1):
            key = futures[future]
            done[key] = future.result()
            sink.write(json.dumps({"key": key, "row": done[key]}) + "\n")
            sink.flush()
            if n % 25 == 0:
                print(f"  {n}/{len(todo)}", flush=True)
    summary = summarise([done[key] for key in trials])
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    for engine, e in sorted(summary.items()):
        sim, wall = e["sim_s"], e["wall_s"]
        print(
            f"{engine}: {e['pairs']} trials, {len(e['changed'])} outcomes changed, "
            f"{e['ended_early']} ended early; simulated {sim['full']:.0f} -> {sim['early']:.0f} s, "
            f"wall {wall['full']:.0f} -> {wall['early']:.0f} s "
            f"({100 * (1 - wall['early'] / max(wall['full'], 1e-9)):.0f} % saved); "
            f"fingertip peak moved in {e['peak_moved']}"
        )
        for outcome, o in sorted(e["by_outcome"].items()):
            print(
                f"  {outcome:<17} {o['pairs']:>4} trials, {o['ended_early']:>4} ended early, "
                f"simulated {o['sim_s']['full']:.1f} -> {o['sim_s']['early']:.1f} s, "
                f"wall {o['wall_s']['full']:.1f} -> {o['wall_s']['early']:.1f} s"
            )
        for change in e["changed"]:
            print(f"  changed: {change}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
