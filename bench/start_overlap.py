"""Which grid starts put the object inside the open hand, and what each engine made of them.

For every acquisition experiment of a run directory (`reproduce --out RUN`), each distinct start
of its trials (position, tilt, object) is measured against the open hand with
`harness.trials.acquisition.start_penetration` (Pinocchio + coal, the same in every engine).
Prints, per experiment: the starts, those that overlap a finger (with the depth range), and per
engine the trials that start overlapping and how many of them the run counts as a success (a
cell of a grasp region that no hand could have been given).

    .venv/bin/python bench/start_overlap.py RUN [--json]

Only unperturbed runs (seed 0): a perturbed member moves every start by its own offset.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

from suctionbench.harness.trials.acquisition import (
    AcquisitionTrial,
    ObjectParams,
    start_penetration,
)

ACQUISITION = ("pvc_tube_grid", "mass_sweep", "pump_sweep", "tilt_5deg")
START = ["object_shape", "object_radius_m", "object_length_m", "x_m", "y_m", "tilt_deg"]
HAND = ["hand_args_orifice_diameter_m", "hand_args_pad_width_m", "hand_args_skin"]


def _hand_args(row) -> dict:
    args = {}
    for column in HAND:
        value = row.get(column)
        if isinstance(value, str) and value:
            args[column.removeprefix("hand_args_")] = value
    return args


def penetration_of(row) -> float:
    """The start's overlap with the open hand [m], at the pose the trial places the object
    (`harness.trials.acquisition.start_penetration`; cylinders and spheres)."""
    radius = float(row["object_radius_m"])
    dims = (("radius_m", radius),)
    if row["object_shape"] == "cylinder":
        dims += (("length_m", float(row["object_length_m"])),)
    trial = AcquisitionTrial(
        engine="mujoco",  # the placement is the same in every engine
        object=ObjectParams(shape=row["object_shape"], dims=dims),
        x_m=float(row["x_m"]),
        y_m=float(row["y_m"]),
        tilt_deg=float(row["tilt_deg"]),
        hand_args=tuple(sorted(_hand_args(row).items())),
    )
    return start_penetration(trial)[0]


def survey(run: Path) -> list[dict]:
    """One entry per acquisition experiment of `run` (those it holds)."""
    out = []
    for name in ACQUISITION:
        path = run / name / "trials.parquet"
        if not path.is_file():
            continue
        table = pd.read_parquet(path)
        table = table[table["outcome"].notna()]
        if "seed" in table and (table["seed"].fillna(0) != 0).any():
            raise SystemExit(f"{path}: a perturbed run (seed != 0); give an unperturbed one")
        columns = [c for c in START + HAND if c in table.columns]
        starts = table[columns].drop_duplicates().reset_index(drop=True)
        starts["penetration_m"] = [penetration_of(row) for _, row in starts.iterrows()]
        table = table.merge(starts, on=columns, how="left")
        inside = table[table["penetration_m"] > 0.0]
        overlapping = starts[starts["penetration_m"] > 0.0]
        entry = {
            "experiment": name,
            "starts": len(starts),
            "overlapping_starts": len(overlapping),
            "max_penetration_mm": float(overlapping["penetration_m"].max() * 1e3)
            if len(overlapping)
            else 0.0,
            "min_penetration_mm": float(overlapping["penetration_m"].min() * 1e3)
            if len(overlapping)
            else 0.0,
            "engines": {},
        }
        for engine, rows in table.groupby("engine"):
            engine_inside = inside[inside["engine"] == engine]
            entry["engines"][engine] = {
                "trials": len(rows),
                "successes": int(rows["success"].sum()),
                "trials_starting_inside": len(engine_inside),
                "successes_starting_inside": int(engine_inside["success"].sum()),
                "outcomes_starting_inside": engine_inside["outcome"].value_counts().to_dict(),
            }
        out.append(entry)
    return out


def markdown_table(entries: list[dict]) -> str:
    lines = [
        "| experiment | engine | starts overlapping / all | depth (mm) | trials starting inside | "
        "of them successes | successes in the run |",
        "|---|---|---|---|---|---|---|",
    ]
    for e in entries:
        depth = f"{e['min_penetration_mm']:.1f}-{e['max_penetration_mm']:.1f}"
        for engine, r in e["engines"].items():
            lines.append(
                f"| {e['experiment']} | {engine} | {e['overlapping_starts']} / {e['starts']} | "
                f"{depth} | {r['trials_starting_inside']} | {r['successes_starting_inside']} | "
                f"{r['successes']} |"
            )
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    entries = survey(args.run)
    if not entries:
        print(f"{args.run}: no acquisition experiment's trials.parquet", file=sys.stderr)
        return 2
    print(
        json.dumps({"run": str(args.run), "experiments": entries})
        if args.json
        else markdown_table(entries)
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
