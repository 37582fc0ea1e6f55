"""`suctionbench run` and `suctionbench reproduce`: experiments into run directories.

A reproduce run directory holds one sub-directory per paper experiment (each a complete
single-experiment run: `trials.parquet`, `run.json`, `log.mcap`), a top-level `run.json`
naming them, and, at the end, `report.md` with its figures. Every step resumes: running the
same command again skips the trials already done.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from suctionbench.adapters import REPRODUCE_ENGINES
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.catalogue import PAPER_EXPERIMENTS
from suctionbench.harness.runs.experiments import expand, experiment_params
from suctionbench.harness.runs.schema import SCHEMA_VERSION, Experiment, load_experiment


def run_experiment(
    experiment: Experiment,
    out: Path,
    engines=None,
    workers=None,
    executor="local",
    scheduler=None,
    record="default",
    profile=None,
):
    """Run one validated experiment into `out`; returns its table."""
    from suctionbench.harness.runs.experiments import run_record
    from suctionbench.harness.runs.runner import run_records_to_store

    records = expand(experiment, list(engines) if engines else None)
    return run_records_to_store(
        experiment.name,
        experiment.content_hash(),
        records,
        run_record,
        out,
        workers=workers,
        executor=executor,
        scheduler=scheduler,
        record=record,
        metadata={
            "profile": profile,
            "params": experiment_params(experiment),
            "experiment": experiment.model_dump(mode="json"),
        },
    )


def with_contact(experiment: Experiment, contact: str | None) -> Experiment:
    """The experiment under the contact profile `contact` (None: unchanged)."""
    if contact is None:
        return experiment
    return Experiment.model_validate({**experiment.model_dump(), "contact": contact})


def reproduce(
    profile: str = "quick",
    engines=REPRODUCE_ENGINES,
    out=None,
    workers=None,
    executor="local",
    scheduler=None,
    contact: str | None = None,
) -> int:
    """Every paper experiment at a profile, then the report and the claims; exit code.

    `contact` names a contact profile (`adapters.contact_profiles`) for every experiment; None
    keeps each experiment's own `contact:` (the defaults unless it says otherwise)."""
    out_dir = Path(out) if out else Path("results/runs") / f"reproduce-{profile}"
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    experiments = {}
    for name in PAPER_EXPERIMENTS:
        experiment = load_experiment(EXPERIMENTS_DIR / f"{name}.yaml", profile)
        experiment = with_contact(experiment, contact)
        print(f"[{name}] {experiment.paper}", file=sys.stderr)
        run_experiment(
            experiment,
            out_dir / name,
            engines=engines,
            workers=workers,
            executor=executor,
            scheduler=scheduler,
            profile=profile,
        )
        experiments[name] = name
    index = {
        "schema_version": SCHEMA_VERSION,
        "kind": "reproduce",
        "profile": profile,
        "engines": list(engines),
        "experiments": experiments,
    }
    (out_dir / "run.json").write_text(json.dumps(index, indent=2) + "\n")
    from suctionbench.harness.scoring.check import DEFAULT_BASELINES_DIR, run_check
    from suctionbench.harness.scoring.report import write_report

    # The report compares with the profile's accepted baseline, so that its known disagreements
    # come first; the CI profile scores the ci claims, as `check --ci` does.
    report = write_report(out_dir, baselines_dir=DEFAULT_BASELINES_DIR)
    print(f"all experiments in {time.perf_counter() - start:.0f} s", file=sys.stderr)
    run_check(out_dir, as_json=False, ci_only=profile == "ci")
    print(f"report: {report}")
    return 0
