"""A baseline is compared only with runs of the experiment it was accepted from."""

from __future__ import annotations

import json

import pytest
from check_runs import NO_SPEED, rows_of, two_engine_table, write_single

from suctionbench.harness.paths import BASELINES_DIR, EXPERIMENTS_DIR
from suctionbench.harness.runs.catalogue import PAPER_EXPERIMENTS
from suctionbench.harness.runs.schema import PROFILES, load_experiment
from suctionbench.harness.scoring.check import check_run, write_baseline
from suctionbench.harness.scoring.experiment_inputs import (
    inputs_fingerprint,
    shipped_fingerprints,
)

ROW = "baseline.inputs.pvc_tube_grid"


def _pvc_ci() -> dict:
    return load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "ci").model_dump(mode="json")


def _run_of(tmp_path, name, experiment: dict):
    run = write_single(tmp_path / name, two_engine_table(suction_rows=4))
    info = json.loads((run / "run.json").read_text())
    info.update(profile="ci", metadata={"profile": "ci", "experiment": experiment})
    (run / "run.json").write_text(json.dumps(info))
    return run


def test_seeds_prose_and_engines_are_not_inputs_but_the_grid_is():
    nominal = _pvc_ci()
    same = {
        **nominal,
        "description": "another text",
        "engines": ["mujoco"],
        "sweep": {**nominal["sweep"], "seeds": [3]},
    }
    assert inputs_fingerprint(same) == inputs_fingerprint(nominal)
    grid = dict(nominal["sweep"]["grid"], x_m={"start": 0.0, "stop": 0.16, "step": 0.02})
    coarser = {**nominal, "sweep": {**nominal["sweep"], "grid": grid}}
    assert inputs_fingerprint(coarser) != inputs_fingerprint(nominal)
    heavier = {**nominal, "object": {**nominal["object"], "mass_kg": 0.2}}
    assert inputs_fingerprint(heavier) != inputs_fingerprint(nominal)


def test_a_run_of_an_edited_experiment_fails_check_and_a_perturbed_one_does_not(tmp_path):
    nominal = _pvc_ci()
    baselines = tmp_path / "baselines"
    path = write_baseline(_run_of(tmp_path, "a", nominal), baselines / "ci.json", reasons=NO_SPEED)
    assert json.loads(path.read_text())["experiment_inputs"] == {
        "pvc_tube_grid": inputs_fingerprint(nominal)
    }
    perturbed = {**nominal, "sweep": {**nominal["sweep"], "seeds": [1]}}
    report = check_run(_run_of(tmp_path, "b", perturbed), ci_only=True, baselines_dir=baselines)
    assert not rows_of(report, ROW) and report.exit_code == 0
    timing = {**nominal["timing"], "hold_time_s": 1.0}
    edited = {**nominal, "timing": timing}
    report = check_run(_run_of(tmp_path, "c", edited), ci_only=True, baselines_dir=baselines)
    row = rows_of(report, ROW)["-"]
    assert row.verdict == "fail" and row.required and "re-accept" in row.note
    assert report.exit_code == 1


PROFILE_BASELINES = sorted(p for p in BASELINES_DIR.glob("*.json") if p.stem in PROFILES)


def test_every_profile_has_a_baseline():
    """`make reproduce` (quick), CI (ci) and `reproduce --profile paper` each compare with one."""
    assert {p.stem for p in PROFILE_BASELINES} == set(PROFILES)


@pytest.mark.parametrize("path", PROFILE_BASELINES, ids=lambda p: p.name)
def test_each_committed_baseline_is_of_the_shipped_experiments(path):
    """A profile edited without re-accepting its baseline fails here, not after a CI run."""
    baseline = json.loads(path.read_text(encoding="utf-8"))
    accepted = baseline["experiment_inputs"]
    assert set(accepted) == set(PAPER_EXPERIMENTS)
    assert shipped_fingerprints(baseline["profile"], accepted) == accepted
