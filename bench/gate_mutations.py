"""Does the CI gate still catch real regressions? Mutated models against the accepted baseline.

The CI baseline's tolerances come from how far each number moves when only the rounding does
(`harness.scoring.sensitivity`). Tolerances that wide must still fail a model that is wrong.
This runs, at the CI profile in MuJoCo, PyBullet and DART, shipped experiments with one
physical change each, and scores every run with ``check --ci`` against
`results/baselines/ci.json`:

- ``suction_halved``: the pump's blocked pull-off force F_max 1.2 -> 0.6 N (eq. 5);
- ``drag_off``: the object's drag coefficient 1.17 -> 1e-9 (eq. 1: no drag);
- ``max_force_0.001``: F_max 0.001 N, suction as good as off;
- ``mu_sandpaper``: the PVC tube with Table I's sandpaper mu instead of acrylic's;
- ``mu_sandpaper_pinch``: the fixture pinch of Fig. 13 with the same change;
- ``suction_halved_pinch``: the fixture pinch of Fig. 13 with F_max 1.2 -> 0.6 N (eq. 5), the
  pump halved where suction holds the object against the pinch's squeeze.

Each must fail ``check --ci`` in the engines run on a row the physics moves: a required row of
MuJoCo, PyBullet or DART, or a baseline row, failing. The inputs' fingerprint
(``baseline.inputs.<experiment>``) fails for every mutation, because every mutation edits the
experiment's YAML; it says the run is of another experiment, not that the model regressed (a
regression in the shared code leaves the YAML as it is), so it does not count as caught. The
script prints, per mutation, the required rows that fail, and writes them to ``--json`` (the
committed record is `results/baselines/mutations_ci.json`).

    .venv/bin/python bench/gate_mutations.py [--out DIR] [--workers N] [--json FILE]
        [--only NAME,...]

Runs resume from ``--out`` (default ``results/runs/bench-mutations``); the pvc_tube_grid
mutations take about 3.5 min each on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from variant_runs import run_ci, variant_file

from suctionbench.adapters import REPRODUCE_ENGINES
from suctionbench.harness.paths import BASELINES_DIR
from suctionbench.harness.scoring.baseline import apply_noise_allowance, load_baseline
from suctionbench.harness.scoring.check import check_run
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.scoring.sensitivity import rounding_can_explain


def _set(path: str, value):
    def edit(doc: dict) -> None:
        *parents, leaf = path.split(".")
        node = doc
        for key in parents:
            node = node.setdefault(key, {})
        node[leaf] = value

    return edit


MUTATIONS = {
    "suction_halved": ("pvc_tube_grid", "pump.max_force_n", 0.6),
    "drag_off": ("pvc_tube_grid", "medium.drag_coefficient", 1e-9),
    "max_force_0.001": ("pvc_tube_grid", "pump.max_force_n", 0.001),
    "mu_sandpaper": ("pvc_tube_grid", "object.material", "sandpaper"),
    "mu_sandpaper_pinch": ("triangle_pinch", "object.material", "sandpaper"),
    "suction_halved_pinch": ("triangle_pinch", "pump.max_force_n", 0.6),
}
"""Mutation -> (experiment, the YAML field changed, its value)."""

INPUTS_FINGERPRINT_ROW = "baseline.inputs."
"""The prefix of the row that fails for any edit of an experiment's inputs (module docstring)."""


def caught_by(failing: list[str]) -> list[str]:
    """The failing rows (``claim@engine``) that a change of the physics moves: every one but
    the inputs' fingerprint, which any edit of the YAML trips."""
    return [row for row in failing if not row.startswith(INPUTS_FINGERPRINT_ROW)]


def run_mutation(name: str, out: Path, workers: int, baseline: dict) -> dict:
    """Runs one mutation (resuming) and scores it with ``check --ci`` against the baseline
    (`baseline` is that file's content, for the noise allowance of a run this size)."""
    experiment, field, value = MUTATIONS[name]
    print(f"{name}: {experiment} {field} = {value}", file=sys.stderr, flush=True)
    path = variant_file(experiment, name.replace(".", "_"), _set(field, value), out)
    run_dir = out / name
    run_ci(path, list(REPRODUCE_ENGINES), workers, run_dir)
    report = check_run(run_dir, ci_only=True, baselines_dir=BASELINES_DIR)
    # rows of the engines run (the experiment file also lists Klamp't, which is not run here)
    failing = [
        f"{r.claim}@{r.engine}"
        for r in report.blocking()
        if r.engine in REPRODUCE_ENGINES or r.engine == "-"
    ]
    caught = bool(caught_by(failing))
    explained = [
        r
        for r in report.rows
        if r.verdict == "fail"
        and r.claim.startswith("baseline.")
        and rounding_can_explain(r.claim, r.metric)
        and not r.known
    ]
    return {
        "mutation": name,
        "experiment": experiment,
        "change": f"{field} = {value}",
        "check_exit_code": report.exit_code,
        "caught": caught,
        "required_rows_failing": len(failing),
        # rows rounding could explain, against what the baseline allows a run this size
        "rows_beyond_tolerance": len(explained),
        "noise_allowance": apply_noise_allowance(
            baseline, CheckReport(run=report.run, rows=list(report.rows), metrics=report.metrics)
        ),  # on a copy of the rows: the allowance marks rows in place
        "failing": failing,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=Path("results/runs/bench-mutations"))
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--json", type=Path, default=None, help="write the results here")
    parser.add_argument("--only", default="", help="comma-separated mutations (default: all)")
    args = parser.parse_args(argv)
    names = [n for n in args.only.split(",") if n] or list(MUTATIONS)
    unknown = [n for n in names if n not in MUTATIONS]
    if unknown:
        parser.error(f"unknown mutation {unknown[0]!r}; valid: {', '.join(MUTATIONS)}")
    baseline = load_baseline(BASELINES_DIR / "ci.json")
    results = [run_mutation(n, args.out, args.workers, baseline) for n in names]
    for r in results:
        shown = ", ".join(r["failing"][:6]) + (" ..." if len(r["failing"]) > 6 else "")
        print(
            f"{r['mutation']:<20} {'caught' if r['caught'] else 'MISSED'}  "
            f"{r['required_rows_failing']:>3} required rows fail ({r['rows_beyond_tolerance']} "
            f"beyond tolerance, noise allowance {r['noise_allowance']}): {shown}"
        )
    if args.json:
        body = {"baseline_machine": baseline.get("machine"), "mutations": results}
        args.json.write_text(json.dumps(body, indent=1) + "\n", encoding="utf-8")
    caught = all(r["caught"] for r in results)
    print("every mutation fails check --ci" if caught else "a mutation PASSES check --ci")
    return 0 if caught else 1


if __name__ == "__main__":
    sys.exit(main())
