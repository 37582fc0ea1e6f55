"""Is each engine's default step converged? Grasp outcomes at that step and at half of it.

Each engine steps at its converged default (`harness/trials/timestep.py`: 1 ms, Klamp't
0.25 ms) unless an experiment says otherwise. This runs the CI profile of `pvc_tube_grid`
(dense 4 cm grid and the bisected 12 and 30 degree rays) in each engine at a step and at half
of it (copies of the YAML with only `timing.timestep_s` set, per engine; the closing profile,
the tendon and the measurement intervals are stated in seconds, so they mean the same at
either step), and reports per engine, on the trials both steps ran (same condition and
position; a ray's bisection may sample other radii), how many differ in success and in
outcome, and the trials' summed wall time at each step. The grid and the rays are also told
apart: a ray's bisection ends on its region's boundary by construction, so its last trials
flip with any change; what a ray resolves is its reach, so the rays are compared by how many
of their last brackets (`bisection_step_m`, 1.25 mm) each reach moves between the steps.
`--timestep-s` compares one step for every engine instead of each engine's default. `--skin`
runs both with the orifice's skin (`hand: {skin: true}`, `contact: stiff`, docs/skin.md), each
engine from the step its trials take with the skin
(`harness.runs.experiments.trial_timestep_s`: the default's, shortened to what it holds).

    .venv/bin/python bench/timestep_convergence.py [--engines mujoco,pybullet,dart,klampt]
        [--timestep-s 0.001] [--skin] [--experiment pvc_tube_grid] [--workers N] [--out DIR]
        [--json]

Runs resume from `--out` (default `results/runs/bench-timestep`); the four engines took 8 min
24 s (976 CPU-s) on 2 cores, Intel Xeon, 2026-12-15, most of it DART and Klamp't. The engines
are deterministic, so a difference is the step's. For scale: DART's trials differ in 2.2 % of
the CI acquisition trials between its NSGS caps of 100 and 400 sweeps
(`bench/dart_sweep_convergence.py`).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from variant_runs import ROOT, flips, run_ci, variant_file

from suctionbench.adapters import ENGINES
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import trial_timestep_s
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.scoring.metrics.regions import bisection_reach_m, bisection_step_m


def _tag(steps_s: dict[str, float], skin: bool = False) -> str:
    """`dt_` and each engine with its step, e.g. ``dt_klampt250us_mujoco1000us``
    (``skin_dt_...`` with the skin): the name of a variant's YAML and of its run directory."""
    tag = "dt_" + "_".join(f"{e}{steps_s[e] * 1e6:.0f}us" for e in sorted(steps_s))
    return "skin_" + tag if skin else tag


def _skinned(doc: dict) -> None:
    """The orifice's skin on, and the engines' own contacts stiff under it (docs/skin.md)."""
    doc.setdefault("hand", {})["skin"] = True
    doc["contact"] = "stiff"


def experiment_file(name: str, steps_s: dict[str, float], out: Path, skin: bool = False) -> Path:
    """A copy of the shipped experiment whose engines step at `steps_s` (engine -> step),
    with the skin when `skin`."""

    def edit(doc: dict) -> None:
        if skin:
            _skinned(doc)
        doc.setdefault("timing", {})["timestep_s"] = dict(steps_s)

    return variant_file(name, _tag(steps_s, skin), edit, out)


def default_steps_s(name: str, engines: list[str], out: Path, skin: bool) -> dict[str, float]:
    """The step each engine's trials of the experiment take when the YAML states none (with
    the skin: shortened to what it holds)."""
    path = variant_file(name, "skin", _skinned, out) if skin else EXPERIMENTS_DIR / f"{name}.yaml"
    experiment = load_experiment(path, "ci")
    return {engine: trial_timestep_s(experiment, engine) for engine in engines}


def run(name: str, steps_s: dict[str, float], workers: int, out: Path, skin: bool = False):
    """The experiment's trials at `steps_s` (simulated, or resumed from `out`)."""
    engines = list(steps_s)
    shown = ", ".join(f"{engine} {steps_s[engine] * 1e3:g} ms" for engine in engines)
    print(f"{name}{' with the skin' if skin else ''} at {shown}", file=sys.stderr, flush=True)
    run_dir = out / _tag(steps_s, skin) / name
    return run_ci(experiment_file(name, steps_s, out, skin), engines, workers, run_dir)


def grid_flips(a, b) -> tuple[int, int]:
    """(grid trials in both runs, their outcome flips): the dense grid's trials, off the rays."""
    on_grid = [t[t["ray_angle_deg"].isna()] if "ray_angle_deg" in t.columns else t for t in (a, b)]
    common, _, outcome = flips(*on_grid)
    return common, outcome


def ray_reach_moves(a, b) -> list[dict]:
    """Per condition and ray of one engine: the reach at the step and at half of it [m], and
    the move in brackets of the bisection at the step (None where a run has no reach)."""
    if "ray_angle_deg" not in a.columns:
        return []
    out = []
    for condition in sorted(set(a["condition"])):
        rays_a = a[(a["condition"] == condition) & a["ray_angle_deg"].notna()]
        rays_b = b[(b["condition"] == condition) & b["ray_angle_deg"].notna()]
        for angle in sorted({float(v) for v in rays_a["ray_angle_deg"]}):
            reach, reach_half = bisection_reach_m(rays_a, angle), bisection_reach_m(rays_b, angle)
            step = bisection_step_m(rays_a, angle)
            moved = None
            if reach is not None and reach_half is not None and step:
                moved = round((reach_half - reach) / step, 2)
            out.append(
                {"condition": condition, "angle_deg": angle, "reach_m": reach,
                 "reach_half_step_m": reach_half, "bracket_m": step, "brackets_moved": moved}
            )  # fmt: skip
    return out


def markdown_table(result: dict) -> str:
    """The `--json` result as the Markdown table docs/skin.md shows (one row per engine)."""
    lines = [
        "| engine | step (ms) | trials | in both runs | success flips | outcome flips | "
        "grid: in both, outcome flips | rays: reaches moved by 0 / 1 / more brackets | "
        "wall time (s) | at half step (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in result["results"]:
        share = 100.0 * r["outcome_flips"] / r["common_trials"] if r["common_trials"] else 0.0
        grid_share = 100.0 * r["grid_outcome_flips"] / r["grid_common"] if r["grid_common"] else 0.0
        moved = [abs(m["brackets_moved"]) for m in r["rays"] if m["brackets_moved"] is not None]
        counts = (
            sum(m == 0 for m in moved), sum(0 < m <= 1 for m in moved), sum(m > 1 for m in moved)
        )  # fmt: skip
        lines.append(
            f"| {r['engine']} | {r['timestep_s'] * 1e3:g} | {r['trials']} | "
            f"{r['common_trials']} | {r['success_flips']} | {r['outcome_flips']} ({share:.1f} %) | "
            f"{r['grid_common']}, {r['grid_outcome_flips']} ({grid_share:.1f} %) | "
            f"{' / '.join(str(c) for c in counts)} | "
            f"{r['wall_time_s']:.0f} | {r['wall_time_half_step_s']:.0f} |"
        )
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--engines", default=",".join(ENGINES))
    parser.add_argument("--timestep-s", type=float, default=None)
    parser.add_argument("--skin", action="store_true", help="with the orifice's skin")
    parser.add_argument("--experiment", default="pvc_tube_grid")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=ROOT / "results/runs/bench-timestep")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    engines = args.engines.split(",")
    if args.timestep_s:
        steps_s = {e: args.timestep_s for e in engines}
    else:
        steps_s = default_steps_s(args.experiment, engines, args.out, args.skin)
    full = run(args.experiment, steps_s, args.workers, args.out, args.skin)
    half_steps_s = {e: dt / 2 for e, dt in steps_s.items()}
    half = run(args.experiment, half_steps_s, args.workers, args.out, args.skin)
    rows = []
    for engine in engines:
        a, b = full[full["engine"] == engine], half[half["engine"] == engine]
        common, success, outcome = flips(a, b)
        grid_common, grid_outcome = grid_flips(a, b)
        rows.append(
            {
                "engine": engine,
                "timestep_s": steps_s[engine],
                "trials": len(a),
                "common_trials": common,
                "success_flips": success,
                "outcome_flips": outcome,
                "wall_time_s": float(a["wall_time_s"].sum()),
                "wall_time_half_step_s": float(b["wall_time_s"].sum()),
                "grid_common": grid_common,
                "grid_outcome_flips": grid_outcome,
                "rays": ray_reach_moves(a, b),
            }
        )
    if args.json:
        print(json.dumps({"experiment": args.experiment, "skin": args.skin, "results": rows}))
        return 0
    skin = ", with the skin" if args.skin else ""
    print(f"{args.experiment}, CI profile{skin}: each engine's step against half of it")
    print(
        f"{'engine':10s} {'step (ms)':>9s} {'common':>7s} {'success flips':>14s} "
        f"{'outcome flips':>14s} {'wall time (s)':>14s} {'at half step':>13s}"
    )
    for r in rows:
        print(
            f"{r['engine']:10s} {r['timestep_s'] * 1e3:9g} {r['common_trials']:7d} "
            f"{r['success_flips']:14d} {r['outcome_flips']:14d} {r['wall_time_s']:14.0f} "
            f"{r['wall_time_half_step_s']:13.0f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
