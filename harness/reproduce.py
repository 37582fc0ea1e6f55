"""`suctionbench run` and `suctionbench reproduce`: experiments into run directories.

A reproduce run directory holds one sub-directory per paper experiment (each a complete
single-experiment run: `trials.parquet`, `run.json`, `log.mcap`), a top-level `run.json`
naming them, and, at the end, `report.md` with its figures. An experiment whose claims name a
run control (`harness.scoring.controls`, e.g. the pump ten times stronger) holds it in
``<experiment>/controls/<name>/``, a single-experiment run of its own that reuses the
experiment's finished trials wherever the control leaves a record unchanged. Every step
resumes: running the same command again skips the trials already done.

Experiments share trials: a trial record is the whole input of its trial, so a record that an
earlier experiment of the run already ran (the pump sweep's drag and 1x-pump regions are the
mass sweep's, the tilt sweep's aligned ones its 100 g ones) has the same result. Its part
file is linked into the later experiment's store (`share_parts`) and resumed there, not run
again; the tables are the ones running it would give.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from suctionbench.adapters import REPRODUCE_ENGINES
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.catalogue import PAPER_EXPERIMENTS
from suctionbench.harness.runs.experiments import experiment_params
from suctionbench.harness.runs.schema import SCHEMA_VERSION, Experiment, load_experiment
from suctionbench.harness.runs.store import atomic_write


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
    from suctionbench.harness.runs.rounds import experiment_plan
    from suctionbench.harness.runs.runner import run_plan_to_store

    plan = experiment_plan(experiment, list(engines) if engines else None)
    return run_plan_to_store(
        experiment.name,
        experiment.content_hash(),
        plan,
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


def share_parts(sources: list[tuple[Path, str]], target: Path, target_hash: str) -> int:
    """Link the finished part files of earlier experiments into another experiment's store.

    Args:
        sources: ``(run directory, experiment hash)`` of each earlier experiment.
        target: The run directory of the experiment about to run.
        target_hash: Its experiment hash.

    Returns:
        How many part files were linked (those it already has are left alone).
    """
    import os
    import shutil

    from suctionbench.harness.runs.store import ERROR_SUFFIX, PART_SUFFIX, PARTS_DIR

    dest_dir = target / PARTS_DIR / target_hash
    linked = 0
    for run_dir, experiment_hash in sources:
        source_dir = run_dir / PARTS_DIR / experiment_hash
        if not source_dir.is_dir() or source_dir == dest_dir:
            continue
        dest_dir.mkdir(parents=True, exist_ok=True)
        for part in source_dir.iterdir():
            name = part.name
            finished = name.endswith(PART_SUFFIX) and not name.endswith(ERROR_SUFFIX)
            if name.startswith(".") or not finished:
                continue
            dest = dest_dir / name
            if dest.exists():
                continue
            try:
                os.link(part, dest)
            except OSError:  # a file system without hard links
                shutil.copy2(part, dest)
            linked += 1
    return linked


def run_controls_of(
    experiment: Experiment,
    experiment_dir: Path,
    shared: list[tuple[Path, str]],
    published,
    ci_only: bool = False,
    **run_args,
) -> list[str]:
    """Runs the run controls (`harness.scoring.controls`) that the experiment's claims name.

    Each is a single-experiment run in ``<experiment_dir>/controls/<name>/`` that first links
    the finished trials of ``shared`` (the experiment's own and earlier ones), so only the
    trials the control changes are simulated. ``published`` holds the claims
    (`harness.scoring.claims.load_published`).

    Returns:
        The names of the controls run.
    """
    from suctionbench.harness.scoring.controls import (
        control_experiment,
        control_run_dir,
        run_controls,
    )

    ran = []
    for name in run_controls(published, experiment.name, ci_only=ci_only):
        control = control_experiment(experiment, name)
        if control is None:
            continue
        where = control_run_dir(experiment_dir, name)
        print(f"[{experiment.name}] control {name}", file=sys.stderr)
        share_parts(shared, where, control.content_hash())
        run_experiment(control, where, **run_args)
        ran.append(name)
    return ran


def with_contact(experiment: Experiment, contact: str | None) -> Experiment:
    """The experiment under the contact profile `contact` (None: unchanged)."""
    if contact is None:
        return experiment
    return Experiment.model_validate({**experiment.model_dump(), "contact": contact})


def with_skin(experiment: Experiment, stiffness_n_per_m: float | None) -> Experiment:
    """The experiment on stiff contact, with a skin of `stiffness_n_per_m` (None: none)."""
    data = experiment.model_dump()
    hand = dict(data["hand"])
    mechanics = dict(hand.get("mechanics") or {})
    if stiffness_n_per_m is None:
        hand["skin"] = False
        mechanics = {k: v for k, v in mechanics.items() if not k.startswith("skin_")}
    else:
        hand["skin"] = True
        mechanics["skin_stiffness_n_per_m"] = float(stiffness_n_per_m)
    hand["mechanics"] = mechanics
    return Experiment.model_validate({**data, "hand": hand, "contact": "stiff"})


def with_skin_option(experiment: Experiment, skin_n_per_m: float | None) -> Experiment:
    """A grasp-acquisition experiment with the orifice's skin of `skin_n_per_m` on stiff contact
    (`with_skin`); the other kinds, whose hands carry no skin, unchanged, as is every
    experiment when `skin_n_per_m` is None."""
    if skin_n_per_m is None or experiment.kind != "acquisition":
        return experiment
    return with_skin(experiment, skin_n_per_m)


def with_perturbation(experiment: Experiment, perturbation: int) -> Experiment:
    """The experiment with every seed offset by `perturbation` (0: unchanged).

    A trial whose seed is not 0 starts its free body 1 µm off (`harness.trials.perturbation`):
    perturbation ``k`` is a run that differs from the nominal one only in its arithmetic, the
    ensemble from which a baseline derives its tolerances (`harness.scoring.sensitivity`)."""
    if perturbation == 0:
        return experiment
    data = experiment.model_dump()
    data["sweep"] = {**data["sweep"], "seeds": [s + perturbation for s in experiment.sweep.seeds]}
    return Experiment.model_validate(data)


def reproduce(
    profile: str = "quick",
    engines=REPRODUCE_ENGINES,
    out=None,
    workers=None,
    executor="local",
    scheduler=None,
    contact: str | None = None,
    perturbation: int = 0,
    skin_n_per_m: float | None = None,
) -> int:
    """Every paper experiment at a profile, then the report, the claims table (``check.txt``)
    and a one-screen summary; the exit code is 1 when a verdict differs from the profile's
    accepted baseline, else 0 (`harness.scoring.summary`).

    `contact` names a contact profile (`adapters.contact_profiles`) for every experiment; None
    keeps each experiment's own `contact:` (the defaults unless it says otherwise).
    `perturbation` > 0 runs the perturbed member of that number (`with_perturbation`).
    `skin_n_per_m` puts the orifice's skin of that stiffness on every grasp-acquisition
    experiment, on stiff contact (`with_skin_option`); None keeps each experiment's hand."""
    if skin_n_per_m is not None and contact not in (None, "stiff"):
        raise ValueError(
            f"a skin needs the stiff contact under it (docs/skin.md), not contact {contact!r}"
        )
    out_dir = Path(out) if out else Path("results/runs") / f"reproduce-{profile}"
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    experiments = {}
    from suctionbench.harness.scoring.claims import load_published

    published = load_published()
    controls: dict[str, list[str]] = {}
    acquisitions: list[tuple[Path, str]] = []
    for name in PAPER_EXPERIMENTS:
        experiment = load_experiment(EXPERIMENTS_DIR / f"{name}.yaml", profile)
        experiment = with_perturbation(with_contact(experiment, contact), perturbation)
        experiment = with_skin_option(experiment, skin_n_per_m)
        print(f"[{name}] {experiment.paper}", file=sys.stderr)
        if experiment.kind == "acquisition":
            share_parts(acquisitions, out_dir / name, experiment.content_hash())
            acquisitions.append((out_dir / name, experiment.content_hash()))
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
        ran = run_controls_of(
            experiment,
            out_dir / name,
            [*acquisitions, (out_dir / name, experiment.content_hash())],
            published,
            ci_only=profile == "ci",
            engines=engines,
            workers=workers,
            executor=executor,
            scheduler=scheduler,
            profile=profile,
        )
        if ran:
            controls[name] = ran
    index = {
        "schema_version": SCHEMA_VERSION,
        "kind": "reproduce",
        "profile": profile,
        "perturbation": perturbation,
        "skin_n_per_m": skin_n_per_m,
        "engines": list(engines),
        "experiments": experiments,
        "controls": controls,
    }
    text = json.dumps(index, indent=2) + "\n"
    atomic_write(out_dir / "run.json", lambda tmp: tmp.write_text(text, encoding="utf-8"))
    from suctionbench.harness.scoring.check import DEFAULT_BASELINES_DIR, check_run, format_table
    from suctionbench.harness.scoring.report import write_report
    from suctionbench.harness.scoring.summary import summary_text

    # The report compares with the profile's accepted baseline, so that its known disagreements
    # come first; the CI profile scores the ci claims, as `check --ci` does.
    report_path = write_report(out_dir, baselines_dir=DEFAULT_BASELINES_DIR)
    print(f"all experiments in {time.perf_counter() - start:.0f} s", file=sys.stderr)
    checked = check_run(out_dir, ci_only=profile == "ci", baselines_dir=DEFAULT_BASELINES_DIR)
    check_path = out_dir / "check.txt"
    check_path.write_text(format_table(checked), encoding="utf-8")
    text, code = summary_text(checked, str(report_path), str(check_path))
    print(text, end="")
    return code
