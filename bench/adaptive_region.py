"""Dense grid vs adaptive boundary search on the PVC tube grid at 5 mm, per engine, in one run.

For each engine and for drag and drag + suction (Sec. IV-A, Figs. 6-7), the paper profile's
5 mm grid (x 0-14 cm mirrored, y 0-12 cm) is run dense, then searched adaptively
(`sweep.grid.refine`, from the 4 cm lattice of `experiments/pvc_tube_grid.yaml`). Reported:
trials each used, the region area each gives, the relative area error, and the error of the
suction gain in percentage points (the engine's, on both of its rows).

    .venv/bin/python bench/adaptive_region.py [--json] [--engines mujoco,pybullet,dart]
        [--workers N] [--out DIR] [--rerun]

`--json` prints ``{"results": [{"engine", "condition", "trials_dense", "trials_adaptive",
"trial_ratio", "area_dense_m2", "area_adaptive_m2", "area_error_rel", "gain_error_pct",
...}, ...]}``. Target: ``trial_ratio <= 0.3``, ``|area_error_rel| <= 0.02`` and
``|gain_error_pct| <= 2`` in every engine.

The search's trials inside the dense grid are the dense grid's own records (the same key):
engines are deterministic (DESIGN.md), so by default they are resumed from the dense run
rather than simulated twice, and only the points the search grows to beyond the grid are
run; `--rerun` simulates every trial of the search afresh. Both measure the same domain: the
search may not grow past the 4 cm lattice that covers the grid (its ``grow_limit_m`` is set
at that lattice's edge), and the area compared is the search's region inside the dense
grid's range (``area_adaptive_m2``; ``area_adaptive_full_m2`` is the whole refined lattice).
``dense_truncated`` says where the region succeeds on the grid's far edge, which the
profile's search (``--grow``) would follow past it. Runs resume from ``--out`` (default
``results/runs/bench-adaptive-region``).
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
from pathlib import Path

from suctionbench.adapters import ENGINES
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand, experiment_params, run_record
from suctionbench.harness.runs.rounds import experiment_plan
from suctionbench.harness.runs.runner import run_plan_to_store, run_records_to_store
from suctionbench.harness.runs.schema import Experiment, load_experiment
from suctionbench.harness.scoring.metrics import gain_pct, region_area_m2, slice_rows
from suctionbench.harness.scoring.metrics.regions import region_table

CONDITIONS = ("drag", "drag_suction")
DEFAULT_OUT = Path("results/runs/bench-adaptive-region")


def experiments(grow: bool = False) -> tuple[Experiment, Experiment]:
    """(dense, adaptive) PVC tube grids at 5 mm, drag and drag + suction, without rays.

    Unless `grow`, the search may not grow past the coarse lattice that covers the dense
    grid (``grow_limit_m`` at its edge), so that both measure the same domain.
    """
    paper = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "paper")
    if paper.sweep.grid.refine is None:
        raise SystemExit("experiments/pvc_tube_grid.yaml has no sweep.grid.refine")
    data = paper.model_dump(mode="json")
    data.update(name="pvc_tube_grid_bench", conditions=list(CONDITIONS), claims=[], profiles={})
    data["sweep"]["rays"] = None
    grid, refine = paper.sweep.grid, paper.sweep.grid.refine
    if not grow:
        coarse = refine.coarse_step_m
        reach = max(math.ceil((r.stop - r.start) / coarse - 1e-9) * coarse + r.start
                    for r in (grid.x_m, grid.y_m))  # fmt: skip
        data["sweep"]["grid"]["refine"]["grow_limit_m"] = round(reach, 9)
    adaptive = Experiment.model_validate(data)
    data["sweep"]["grid"]["refine"] = None
    return Experiment.model_validate(data), adaptive


def _seed_parts(dense_dir: Path, dense_hash: str, adaptive_dir: Path, adaptive_hash: str):
    """The dense run's part files, linked into the search's store (the same records)."""
    source = dense_dir / "parts" / dense_hash
    target = adaptive_dir / "parts" / adaptive_hash
    target.mkdir(parents=True, exist_ok=True)
    for part in source.glob("*.parquet"):
        if part.name.startswith(".") or part.name.endswith(".error.parquet"):
            continue
        dest = target / part.name
        if not dest.exists():
            try:
                dest.hardlink_to(part)
            except OSError:
                shutil.copy2(part, dest)


def _inside_grid(df, experiment: Experiment):
    grid = experiment.sweep.grid
    tol = 1e-9
    return df[
        (df["x_m"] <= grid.x_m.stop + tol)
        & (df["y_m"] <= grid.y_m.stop + tol)
        & (df["x_m"] >= grid.x_m.start - tol)
        & (df["y_m"] >= grid.y_m.start - tol)
    ]


def _touches_edge(df, experiment: Experiment) -> bool:
    """Whether a dense slice succeeds on the grid's far edges (the grid truncates it)."""
    grid = experiment.sweep.grid
    ok = df[df["success"].fillna(False).astype(bool)]
    return bool(
        ((ok["x_m"] >= grid.x_m.stop - 1e-9) | (ok["y_m"] >= grid.y_m.stop - 1e-9)).any()
    )


def measure(engine: str, out: Path, workers, rerun: bool, grow: bool) -> list[dict]:
    """The two rows (drag, drag + suction) of one engine."""
    dense_exp, adaptive_exp = experiments(grow)
    dense_dir = out / engine / "dense"
    adaptive_dir = out / engine / ("adaptive-grown" if grow else "adaptive")
    dense = run_records_to_store(
        dense_exp.name, dense_exp.content_hash(), expand(dense_exp, [engine]), run_record,
        dense_dir, workers=workers, record="none",
    )  # fmt: skip
    if not rerun:
        _seed_parts(dense_dir, dense_exp.content_hash(), adaptive_dir, adaptive_exp.content_hash())
    adaptive = run_plan_to_store(
        adaptive_exp.name, adaptive_exp.content_hash(), experiment_plan(adaptive_exp, [engine]),
        run_record, adaptive_dir, workers=workers, record="none",
    )  # fmt: skip
    params = experiment_params(adaptive_exp)
    step = dense_exp.sweep.grid.x_m.step
    mirror = dense_exp.sweep.grid.mirror_x
    rows, areas = [], {}
    for condition in CONDITIONS:
        d = slice_rows(dense, condition=condition)
        a = slice_rows(adaptive, condition=condition)
        filled = region_table(a, params)
        area_d = region_area_m2(d, step, mirror)
        area_a = region_area_m2(_inside_grid(filled, dense_exp), step, mirror)
        area_full = region_area_m2(filled, step, mirror)
        areas[condition] = (area_d, area_a)
        rows.append(
            {
                "engine": engine,
                "condition": condition,
                "trials_dense": len(d),
                "trials_adaptive": len(a),
                "trial_ratio": len(a) / len(d),
                "area_dense_m2": area_d,
                "area_adaptive_m2": area_a,
                "area_error_rel": (area_a - area_d) / area_d if area_d else 0.0,
                "area_adaptive_full_m2": area_full,
                "dense_truncated": _touches_edge(d, dense_exp),
                "trials_outside_grid": int(len(a) - len(_inside_grid(a, dense_exp))),
            }
        )
    gain_dense = gain_pct(areas["drag_suction"][0], areas["drag"][0])
    gain_adaptive = gain_pct(areas["drag_suction"][1], areas["drag"][1])
    for row in rows:
        row["gain_dense_pct"] = gain_dense
        row["gain_adaptive_pct"] = gain_adaptive
        row["gain_error_pct"] = gain_adaptive - gain_dense
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--engines", default=",".join(e for e in ENGINES if e != "klampt"))
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--rerun", action="store_true", help="simulate the search afresh")
    parser.add_argument(
        "--grow", action="store_true", help="let the search grow past the grid, as profiles do"
    )
    args = parser.parse_args()
    results = []
    for engine in args.engines.split(","):
        results += measure(engine, args.out, args.workers, args.rerun, args.grow)
    if args.json:
        print(json.dumps({"results": results}))
        return 0
    print(
        f"{'engine':9s} {'condition':13s} {'dense':>6s} {'adapt':>6s} {'ratio':>6s} "
        f"{'A dense cm2':>11s} {'A adapt cm2':>11s} {'err %':>6s} {'gain err pt':>11s}"
    )
    for r in results:
        print(
            f"{r['engine']:9s} {r['condition']:13s} {r['trials_dense']:6d} "
            f"{r['trials_adaptive']:6d} {r['trial_ratio']:6.3f} {r['area_dense_m2'] * 1e4:11.2f} "
            f"{r['area_adaptive_m2'] * 1e4:11.2f} {100 * r['area_error_rel']:6.2f} "
            f"{r['gain_error_pct']:11.2f}" + ("  (dense grid truncates it)" if r["dense_truncated"]
                                              else "")  # fmt: skip
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
