"""Calibrate the hand's one free parameter on the PVC-tube grid, for all engines at once.

The paper gives no magnitudes for the finger springs (Sec. II-A gives only their ordering: the
base joint has the smallest preload). This script scales the three preloads of
`hand_description/mechanics.yaml` together and picks the scale whose suction gain on the PVC
tube grid (Sec. IV-A: "Suction increases the grasp region area by 34%") is closest to 34 % in
the MEAN over the three engines — one parameter set for every engine, never one per engine.
That single claim (`pvc_tube_grid.suction_gain_pct`) is marked `calibrated: true` in
`results/published/stuart2019.yaml`; every other claim is held-out validation.

    .venv/bin/python scripts/calibrate.py [--profile quick] [--grid-step-m 0.02]
        [--scales 0.5,1,2] [--workers N] [--out DIR]

It prints one line per scale and the preload values to write into mechanics.yaml.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from suctionbench.harness.model.hand import HandMechanics
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.reproduce import run_experiment
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.scoring.metrics import region_area_m2, suction_gain_pct

TARGET_GAIN_PCT = 34.0


def evaluate(
    scale: float, profile: str, workers: int | None, out_root: Path, grid_step_m: float | None
) -> dict:
    """Suction gain and drag-only area per engine with the preloads scaled by `scale`."""
    base = HandMechanics.load()
    preload = [round(p * scale, 6) for p in base.preload_nm]
    experiment = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", profile)
    update = {"hand": experiment.hand.model_copy(update={"mechanics": {"preload_nm": preload}})}
    if grid_step_m is not None:
        grid = experiment.sweep.grid
        update["sweep"] = experiment.sweep.model_copy(
            update={
                "grid": grid.model_copy(
                    update={
                        "x_m": grid.x_m.model_copy(update={"step": grid_step_m}),
                        "y_m": grid.y_m.model_copy(update={"step": grid_step_m}),
                    }
                )
            }
        )
    experiment = experiment.model_copy(update=update)
    table = run_experiment(
        experiment, out_root / f"scale_{scale:g}", workers=workers, profile=profile
    )
    grid = experiment.sweep.grid
    step = (grid.x_m.step, grid.y_m.step)
    result = {"scale": scale, "preload_nm": preload, "gain_pct": {}, "area_drag_m2": {}}
    for engine, rows in table.groupby("engine"):
        result["gain_pct"][engine] = suction_gain_pct(rows, step, grid.mirror_x)
        drag = rows[rows["condition"] == "drag"]
        result["area_drag_m2"][engine] = region_area_m2(drag, step, grid.mirror_x)
    gains = list(result["gain_pct"].values())
    result["mean_gain_pct"] = sum(gains) / len(gains)
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", default="quick", choices=("ci", "quick", "paper"))
    parser.add_argument("--scales", default="0.5,1,2")
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument(
        "--grid-step-m",
        type=float,
        default=None,
        help="override the profile's grid step (e.g. 0.02)",
    )
    parser.add_argument("--out", default=None, help="keep the runs here (default: a temp dir)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out_root = Path(args.out) if args.out else Path(tmp)
        results = [
            evaluate(float(s), args.profile, args.workers, out_root, args.grid_step_m)
            for s in args.scales.split(",")
        ]
    for r in results:
        per_engine = ", ".join(f"{e} {g:+.1f} %" for e, g in sorted(r["gain_pct"].items()))
        print(
            f"preload x{r['scale']:g} {r['preload_nm']}: mean gain {r['mean_gain_pct']:+.1f} %"
            f" ({per_engine})"
        )
    best = min(results, key=lambda r: abs(r["mean_gain_pct"] - TARGET_GAIN_PCT))
    print(
        f"best: preload_nm: {best['preload_nm']} (mean gain {best['mean_gain_pct']:+.1f} %, "
        f"target {TARGET_GAIN_PCT:.0f} %)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
