"""Claims that discriminate: resolutions, controls, and baseline rows that cannot vanish."""

from __future__ import annotations

import io
import json
import math

import pandas as pd
import pytest
import yaml
from check_runs import NO_SPEED, pvc_table, rows_of, two_engine_table, write_single

from suctionbench.harness.paths import PUBLISHED_PATH
from suctionbench.harness.scoring.baseline import MissingReasonError
from suctionbench.harness.scoring.check import check_run, run_check, write_baseline
from suctionbench.harness.scoring.claims import (
    PublishedResults,
    asserts_effect,
    evaluate_claim,
    load_published,
)
from suctionbench.harness.scoring.controls import derived_table

SUCTION_RAY = "pvc_tube_grid.ray_12deg_suction_reach"
CHANGE_AT_10KG = "mass_sweep.ray_12deg_suction_change_at_10kg"
STEP_M = 0.16 / 128  # the last bracket of a 0.16 m bisection halved to 2 mm or less


def test_a_one_step_ray_difference_is_no_extension_and_counts_as_no_change():
    claims = load_published()
    reach = claims.by_id(SUCTION_RAY)
    drag = 0.1
    one_step = evaluate_claim(
        reach, drag + STEP_M, {"ray_reach_drag_12deg_m": drag}, resolution=STEP_M
    )
    assert one_step.verdict == "fail"
    assert one_step.error == pytest.approx(0.0, abs=1e-9)
    two_steps = evaluate_claim(
        reach, drag + 2 * STEP_M, {"ray_reach_drag_12deg_m": drag}, resolution=STEP_M
    )
    assert two_steps.verdict == "pass" and two_steps.error == pytest.approx(STEP_M)
    # Without its resolution the bare '>' passed one step, as it did before resolutions.
    assert evaluate_claim(reach, drag + STEP_M, {"ray_reach_drag_12deg_m": drag}).verdict == "pass"
    change = claims.by_id(CHANGE_AT_10KG)
    assert evaluate_claim(change, STEP_M, resolution=STEP_M).verdict == "pass"
    assert evaluate_claim(change, 2 * STEP_M, resolution=STEP_M).verdict == "fail"
    # A bisection coarser than the claim's 2 mm bound widens "no change" to its bracket.
    assert evaluate_claim(change, 0.004, resolution=0.005).verdict == "pass"


def test_a_gain_smaller_than_one_cell_pair_is_no_gain():
    claims = load_published()
    tilted = claims.by_id("tilt_5deg.suction_gain_pct_tilted")  # positive
    assert asserts_effect(tilted) is True
    assert evaluate_claim(tilted, 12.5, resolution=13.3).verdict == "fail"
    assert evaluate_claim(tilted, 26.7, resolution=13.3).verdict == "pass"
    reduced = claims.by_id("tilt_5deg.gain_reduced_by_tilt")  # tilted < aligned
    # DART on the CI grid: aligned 0 %, tilted -9.1 %, one cell's gain 9.1 %: no difference.
    aligned = {"suction_gain_pct_aligned": 0.0}
    assert evaluate_claim(reduced, -9.09, aligned, resolution=9.09).verdict == "fail"
    at_10kg = claims.by_id("mass_sweep.suction_gain_pct_at_10kg")  # 0 +- 5
    assert asserts_effect(at_10kg) is False
    assert evaluate_claim(at_10kg, 12.5).verdict == "fail"
    assert evaluate_claim(at_10kg, 12.5, resolution=25.0).verdict == "pass"
    substantial = claims.by_id("mass_sweep.suction_gain_pct_at_1kg")  # >= 10
    assert evaluate_claim(substantial, 20.0, resolution=13.3).verdict == "fail"
    assert evaluate_claim(substantial, 25.0, resolution=13.3).verdict == "pass"
    empty = evaluate_claim(tilted, 0.0, resolution=float("inf"))
    assert empty.verdict == "fail"


def test_metrics_carry_the_resolution_of_their_sampling(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=4))
    report = check_run(run, baselines_dir=None)
    resolution = report.metrics["pvc_tube_grid"]["mujoco"]["resolution"]
    assert resolution["area_drag_m2"] == pytest.approx(2e-4)  # one mirrored 1 cm cell pair
    assert resolution["suction_gain_pct"] == pytest.approx(100 * 2e-4 / 15e-4)
    assert resolution["ray_reach_drag_12deg_m"] == pytest.approx(0.005)  # samples 5 mm apart
    row = rows_of(report, "pvc_tube_grid.area_drag_suction_ge_drag")["mujoco"]
    assert row.resolution == pytest.approx(2e-4)
    assert row.error == pytest.approx(5e-4 - 2e-4)


def test_the_schema_names_every_control_and_no_other():
    from typing import get_args

    from suctionbench.harness.scoring.claims import ControlName
    from suctionbench.harness.scoring.controls import CONTROLS

    assert set(get_args(ControlName)) == set(CONTROLS)


def test_suction_off_replaces_the_suction_slices_by_their_no_suction_twins():
    table = pvc_table("mujoco", suction_rows=4)
    control = derived_table("suction_off", table)
    assert control is not None
    drag = table[table["condition"] == "drag"].drop(columns="condition").reset_index(drop=True)
    off = control[control["condition"] == "drag_suction"].drop(columns="condition")
    pd.testing.assert_frame_equal(off.reset_index(drop=True), drag)
    assert len(control) == len(table)
    assert derived_table("drag_off", table.assign(condition="drag")) is None  # no no_hydro
    reversed_ = derived_table(
        "mass_reversed",
        pd.concat([table, table.assign(object_mass_kg=10.0)], ignore_index=True),
    )
    assert sorted(set(reversed_["object_mass_kg"])) == [0.11, 10.0]
    assert (reversed_["object_mass_kg"].iloc[: len(table)] == 10.0).all()
    tilted = derived_table("tilt_off", pd.concat([table, table.assign(tilt_deg=5.0)]))
    assert (tilted[tilted["tilt_deg"] == 5.0]["success"].to_numpy()
            == table["success"].to_numpy()).all()  # fmt: skip


def test_suction_claims_discriminate_under_suction_off(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=4))
    report = check_run(run, baselines_dir=None)
    for claim in ("pvc_tube_grid.suction_gain_pct", "pvc_tube_grid.area_drag_suction_ge_drag"):
        row = rows_of(report, claim)["mujoco"]
        assert row.verdict == "pass" and row.control == "suction_off"
        assert row.control_verdict == "fail" and row.discriminating is True
    gain = rows_of(report, "pvc_tube_grid.suction_gain_pct")["mujoco"]
    assert gain.control_simulated == 0.0
    drag = rows_of(report, "pvc_tube_grid.drag_gain_pct")["mujoco"]
    assert drag.control == "drag_off" and drag.discriminating is True
    counts = report.counts("paper_result")
    assert counts["discriminating"] == counts["pass"]


def _published_with(extra: dict) -> PublishedResults:
    data = yaml.safe_load(PUBLISHED_PATH.read_text(encoding="utf-8"))
    data["claims"].append(extra)
    return PublishedResults.model_validate(data)


def test_a_claim_that_passes_under_its_control_is_not_discriminating(tmp_path):
    # "Suction changes the region by at most 100 %" holds with suction and without it.
    loose = {
        "id": "pvc_tube_grid.loose_gain",
        "experiment": "pvc_tube_grid",
        "metric": "suction_gain_pct",
        "source": "Sec. IV-A",
        "quote": "A claim no simulation could refute.",
        "kind": "threshold",
        "op": "<=",
        "bound": 100.0,
        "unit": "%",
        "evidence": "paper_result",
        "control": "suction_off",
        "control_reason": "Suction off gives 0 %, which the bound allows too.",
        "required": True,
        "ci": True,
        "calibrated": False,
    }
    published = _published_with(loose)
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=4))
    from suctionbench.harness.scoring.rows import score_run

    report = score_run(load_run_dir(run), published)
    row = rows_of(report, "pvc_tube_grid.loose_gain")["mujoco"]
    assert row.verdict == "pass" and row.control_verdict == "pass"
    assert row.discriminating is False
    counts = report.counts("paper_result")
    assert counts["non_discriminating"] == 2  # mujoco and dart
    assert counts["discriminating"] == counts["pass"] - 2


def load_run_dir(run):
    from suctionbench.harness.scoring.run_data import load_run

    return load_run(run)


def _ci_run(tmp_path, name="run", **kw):
    run = write_single(tmp_path / name, two_engine_table(suction_rows=4, **kw))
    info = json.loads((run / "run.json").read_text())
    (run / "run.json").write_text(json.dumps({**info, "profile": "ci"}))
    return run


def _accept(run, baselines):
    return write_baseline(run, baselines / "ci.json", reasons=NO_SPEED)


def _switched(published_path, claim_id, **flags):
    data = yaml.safe_load(PUBLISHED_PATH.read_text(encoding="utf-8"))
    for claim in data["claims"]:
        if claim["id"] == claim_id:
            claim.update(flags)
    published_path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    return load_published(published_path)


def test_a_switched_off_ci_flag_and_a_missing_baseline_row_fail_check(tmp_path):
    run = _ci_run(tmp_path)
    baselines = tmp_path / "baselines"
    _accept(run, baselines)
    assert check_run(run, ci_only=True, baselines_dir=baselines).exit_code == 0
    switched = _switched(tmp_path / "claims.yaml", "pvc_tube_grid.suction_gain_pct", ci=False)
    report = check_run(run, ci_only=True, baselines_dir=baselines, published=switched)
    missing = rows_of(report, "baseline.missing.pvc_tube_grid.suction_gain_pct")
    assert set(missing) == {"mujoco", "dart"}
    assert "ci flag is off" in missing["mujoco"].note
    assert report.exit_code == 1
    # A flag that changes while the row stays (not required any more) fails too.
    demoted = _switched(tmp_path / "c2.yaml", "pvc_tube_grid.drag_gain_pct", required=False)
    report = check_run(run, ci_only=True, baselines_dir=baselines, published=demoted)
    flags = rows_of(report, "baseline.flags.pvc_tube_grid.drag_gain_pct")["-"]
    assert flags.verdict == "fail" and "required True -> False" in flags.note
    # A baseline row whose claim no longer exists fails.
    path = baselines / "ci.json"
    data = json.loads(path.read_text())
    data["verdicts"]["pvc_tube_grid.withdrawn"] = {"mujoco": "pass"}
    path.write_text(json.dumps(data))
    report = check_run(run, ci_only=True, baselines_dir=baselines)
    gone = rows_of(report, "baseline.missing.pvc_tube_grid.withdrawn")["mujoco"]
    assert gone.verdict == "fail" and "no such claim" in gone.note
    assert run_check(run, ci_only=True, baselines_dir=baselines, stdout=io.StringIO()) == 1


def test_re_accepting_a_switched_flag_needs_a_reason(tmp_path, monkeypatch):
    run = _ci_run(tmp_path)
    baselines = tmp_path / "baselines"
    _accept(run, baselines)
    switched = _switched(tmp_path / "claims.yaml", "pvc_tube_grid.suction_gain_pct", ci=False)
    with pytest.raises(MissingReasonError, match="suction_gain_pct"):
        write_baseline(run, baselines / "ci.json", published=switched, reasons=NO_SPEED)
    reasons = {**NO_SPEED, "pvc_tube_grid.suction_gain_pct": "the grid cannot resolve it"}
    path = write_baseline(run, baselines / "ci.json", published=switched, reasons=reasons)
    change = json.loads(path.read_text())["flag_changes"][0]
    assert change["claim"] == "pvc_tube_grid.suction_gain_pct"
    assert change["now"] == "not scored" and change["reason"] == "the grid cannot resolve it"


def test_a_claim_that_stops_discriminating_fails_the_gate(tmp_path):
    run = _ci_run(tmp_path)
    baselines = tmp_path / "baselines"
    path = _accept(run, baselines)
    stored = json.loads(path.read_text())
    assert stored["discriminating"]["pvc_tube_grid.suction_gain_pct"]["mujoco"] is True
    assert stored["claims"]["pvc_tube_grid.suction_gain_pct"]["required"] is True
    assert "/" not in stored["source_run"] or not stored["source_run"].startswith("/")
    assert "nproc" in stored["machine"]
    # The same claim with a control that leaves it holding: it no longer discriminates.
    weak = _switched(tmp_path / "claims.yaml", "pvc_tube_grid.suction_gain_pct", control="tilt_off")
    report = check_run(run, ci_only=True, baselines_dir=baselines, published=weak)
    row = rows_of(report, "baseline.control.pvc_tube_grid.suction_gain_pct")["mujoco"]
    assert row.verdict == "fail" and "tilt_off was not scored" in row.note


def _mass_sweep_table(masses) -> pd.DataFrame:
    """drag and drag_suction regions per mass: a 3 x 3 block with drag, one row more with
    suction below 2 kg, the same block above (so every gain is positive or nil); rays at 10 kg
    whose reach suction does not change."""
    rows = []
    for mass in masses:
        for condition in ("drag", "drag_suction"):
            ny = 4 if condition == "drag_suction" and mass < 2.0 else 3
            for i in range(5):
                for j in range(5):
                    ok = i < 3 and j < ny
                    rows.append(
                        {
                            "engine": "mujoco",
                            "condition": condition,
                            "x_m": round(i * 0.01, 9),
                            "y_m": round(j * 0.01, 9),
                            "object_mass_kg": mass,
                            "tilt_deg": 0.0,
                            "pump_scale": 10.0,
                            "success": ok,
                            "outcome": "power_grasp" if ok else "pushed_away",
                            "closing_time_s": 1.0,
                            "trial_key": f"{mass}{condition}{i}{j}",
                            "trial_order": len(rows),
                        }
                    )
            if mass == 10.0:
                for angle in (12.0, 30.0):
                    for radius in (0.02, 0.03):
                        rows.append(
                            {
                                **rows[-1],
                                "x_m": round(radius * math.cos(math.radians(angle)), 9),
                                "y_m": round(radius * math.sin(math.radians(angle)), 9),
                                "success": radius < 0.025,
                                "outcome": "power_grasp" if radius < 0.025 else "pushed_away",
                                "ray_angle_deg": angle,
                                "ray_radius_m": radius,
                                "trial_key": f"ray{condition}{angle}{radius}",
                                "trial_order": len(rows),
                            }
                        )
    return pd.DataFrame(rows)


def test_every_claim_under_the_strong_pump_reads_only_masses_above_2_kg():
    """suction_x10 runs the masses above 2 kg only; that is safe only while every claim that
    names it is computed from those masses alone."""
    from suctionbench.harness.scoring.controls import SUCTION_X10_ABOVE_KG
    from suctionbench.harness.scoring.metrics.dispatch import experiment_metrics

    published = load_published()
    named = [c for c in published.claims if c.control == "suction_x10"]
    assert {c.experiment for c in named} == {"mass_sweep"} and len(named) == 4
    params = {"grid_step_m": 0.01, "mirror_x": True}
    every = _mass_sweep_table([0.05, 0.1, 1.0, 5.0, 10.0])
    heavy = every[every["object_mass_kg"] > SUCTION_X10_ABOVE_KG]
    full = experiment_metrics("mass_sweep", every, params)["mujoco"]
    kept = experiment_metrics("mass_sweep", heavy, params)["mujoco"]
    for claim in named:
        assert claim.metric in full, claim.id
        assert kept[claim.metric] == full[claim.metric], claim.id
    assert full["suction_gain_pct_at_1kg"] > 0  # the light masses do differ from the heavy


@pytest.mark.parametrize("profile", ["quick", "ci", "paper"])
def test_the_strong_pump_control_runs_the_heavy_masses_at_ten_times_the_pump(profile):
    from suctionbench.harness.paths import EXPERIMENTS_DIR
    from suctionbench.harness.runs.schema import load_experiment
    from suctionbench.harness.scoring.controls import control_experiment

    experiment = load_experiment(EXPERIMENTS_DIR / "mass_sweep.yaml", profile)
    control = control_experiment(experiment, "suction_x10")
    heavy = [m for m in experiment.sweep.mass_kg if m > 2.0]
    assert control.sweep.mass_kg == heavy and heavy
    assert control.sweep.pump_scale == [10.0]
    assert control.sweep.rays.mass_kg == [10.0]
    assert control.sweep.grid == experiment.sweep.grid
    assert control.conditions == experiment.conditions
    pvc = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", profile)  # 110 g only
    assert control_experiment(pvc, "suction_x10") is None
