"""`check` on hand-made run directories: verdicts, exit codes, JSON shape, bad dirs, baselines."""

from __future__ import annotations

import io
import itertools
import json
import math
from pathlib import Path

import pandas as pd
import pytest

from suctionbench.harness.scoring.check import (
    RunDirError,
    check_run,
    load_run,
    run_check,
    write_baseline,
)
from suctionbench.harness.scoring.claims import load_published

STEP = 0.01
PARAMS = {"grid_step_m": STEP, "mirror_x": True, "engines": ["mujoco", "dart"]}


def pvc_table(engine="mujoco", suction_rows=4, version="1.0", n=6, no_hydro_rows=3):
    """A pvc_tube_grid table: no_hydro 2 x 3 block, drag 3 x 3, drag+suction 3 x `suction_rows`.

    Mirrored areas: 9, 15 and 5 x suction_rows cells; gain 100 (5 r - 15) / 15 %. The far
    corner cell is a miss; the hand closes empty (missed, pushed away) in 1.0 s. Ray samples
    on top (not grid cells): reach 2, 3 and 4 cm along both rays.
    """
    blocks = {"no_hydro": (2, no_hydro_rows), "drag": (3, 3), "drag_suction": (3, suction_rows)}
    rows = []
    for condition, (nx, ny) in blocks.items():
        for i, j in itertools.product(range(n), range(n)):
            ok = i < nx and j < ny
            outcome = "power_grasp" if ok else "pushed_away"
            if (i, j) == (n - 1, n - 1):
                outcome = "missed"
            rows.append(
                {
                    "engine": engine,
                    "condition": condition,
                    "x_m": round(i * STEP, 9),
                    "y_m": round(j * STEP, 9),
                    "object_mass_kg": 0.11,
                    "tilt_deg": 0.0,
                    "pump_scale": 1.0,
                    "success": ok,
                    "outcome": outcome,
                    "closing_time_s": 0.7 if ok else 1.0,
                    "peak_drag_n": 0.01,
                    "engine_version": version,
                    "solver_settings_json": json.dumps({"solver": "x"}),
                    "trial_key": f"{engine}{condition}{i}{j}",
                    "trial_order": len(rows),
                }
            )
    # Bisection samples along the 12 and 30 degree rays (sweep.rays): the reach grows from no
    # hydrodynamics (2 cm) to drag (3 cm) to drag + suction (4 cm).
    reach = {"no_hydro": 0.02, "drag": 0.03, "drag_suction": 0.04}
    for condition, angle in itertools.product(blocks, (12.0, 30.0)):
        for radius in (0.01, reach[condition], reach[condition] + 0.005):
            ok = radius <= reach[condition]
            rows.append(
                {
                    "engine": engine,
                    "condition": condition,
                    "x_m": round(radius * math.cos(math.radians(angle)), 9),
                    "y_m": round(radius * math.sin(math.radians(angle)), 9),
                    "object_mass_kg": 0.11,
                    "tilt_deg": 0.0,
                    "pump_scale": 1.0,
                    "success": ok,
                    "outcome": "power_grasp" if ok else "pushed_away",
                    "closing_time_s": 0.7 if ok else 1.0,
                    "peak_drag_n": 0.01,
                    "engine_version": version,
                    "solver_settings_json": json.dumps({"solver": "x"}),
                    "trial_key": f"{engine}{condition}ray{angle:g}_{radius:g}",
                    "trial_order": len(rows),
                    "ray_angle_deg": angle,
                    "ray_radius_m": radius,
                }
            )
    return pd.DataFrame(rows)


def write_single(run_dir: Path, table: pd.DataFrame, params=PARAMS, experiment="pvc_tube_grid"):
    run_dir.mkdir(parents=True, exist_ok=True)
    table.to_parquet(run_dir / "trials.parquet")
    info = {
        "schema_version": 1,
        "experiment": experiment,
        "experiment_hash": "h0",
        "params": params,
    }
    (run_dir / "run.json").write_text(json.dumps(info))
    return run_dir


def two_engine_table(suction_rows=4, dart_version="1.0", no_hydro_rows=3):
    return pd.concat(
        [
            pvc_table("mujoco", suction_rows, no_hydro_rows=no_hydro_rows),
            pvc_table("dart", suction_rows, dart_version, no_hydro_rows=no_hydro_rows),
        ],
        ignore_index=True,
    )


def rows_of(report, claim_id):
    return {r.engine: r for r in report.rows if r.claim == claim_id}


def test_all_required_claims_pass_exit_0(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=4))
    report = check_run(run)
    gain = rows_of(report, "pvc_tube_grid.suction_gain_pct")
    assert set(gain) == {"mujoco", "dart"}
    assert gain["mujoco"].verdict == "pass"
    assert gain["mujoco"].simulated == pytest.approx(100 * (20 - 15) / 15)
    assert gain["mujoco"].published == 34.0
    assert gain["mujoco"].error == pytest.approx(100 / 3 - 34.0)
    assert gain["mujoco"].tolerance == 20.0
    assert gain["mujoco"].calibrated is True
    assert rows_of(report, "pvc_tube_grid.closing_time_s")["dart"].verdict == "pass"
    assert all(r.verdict != "fail" for r in report.rows if r.required)
    assert report.exit_code == 0
    out, err = io.StringIO(), io.StringIO()
    assert run_check(run, stdout=out, stderr=err, baselines_dir=None) == 0
    assert "pvc_tube_grid.suction_gain_pct" in out.getvalue()
    assert err.getvalue() == ""


def test_a_claim_that_should_fail_fails_and_exits_1(tmp_path):
    # Suction adds nothing: gain 0 %, outside 34 +- 20 %.
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=3))
    report = check_run(run)
    gain = rows_of(report, "pvc_tube_grid.suction_gain_pct")
    assert gain["mujoco"].verdict == "fail"
    assert gain["mujoco"].simulated == 0.0
    assert report.exit_code == 1
    assert run_check(run, stdout=io.StringIO(), baselines_dir=None) == 1


def test_missing_engine_and_missing_metric_are_not_run(tmp_path):
    params = {**PARAMS, "engines": ["mujoco", "dart", "pybullet"]}
    run = write_single(tmp_path / "run", two_engine_table(), params=params)
    report = check_run(run)
    gain = rows_of(report, "pvc_tube_grid.suction_gain_pct")
    assert gain["pybullet"].verdict == "not_run"
    assert "no trials" in gain["pybullet"].note
    speed = rows_of(report, "pvc_tube_grid.max_fingertip_speed_ms")["mujoco"]
    assert speed.verdict == "not_run" and speed.simulated is None
    assert report.exit_code == 0  # not_run is not a failure


def test_ci_only_scores_only_ci_claims(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table())
    published = load_published()
    ci_ids = {c.id for c in published.for_experiment("pvc_tube_grid") if c.ci}
    report = check_run(run, ci_only=True)
    assert {r.claim for r in report.rows} == ci_ids


def test_json_output_has_the_documented_shape(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table())
    out = io.StringIO()
    assert run_check(run, as_json=True, stdout=out, baselines_dir=None) == 0
    data = json.loads(out.getvalue())
    assert list(data) == ["claims"]
    needed = {
        "claim",
        "engine",
        "published",
        "simulated",
        "error",
        "tolerance",
        "verdict",
        "calibrated",
        "required",
    }
    assert data["claims"]
    for row in data["claims"]:
        assert needed <= set(row)
        assert row["verdict"] in ("pass", "fail", "not_run")
        assert isinstance(row["calibrated"], bool) and isinstance(row["required"], bool)
        for key in ("published", "simulated", "error", "tolerance"):
            assert row[key] is None or (
                isinstance(row[key], float | int) and math.isfinite(row[key])
            )


def _one_line_exit_2(path) -> str:
    out, err = io.StringIO(), io.StringIO()
    assert run_check(path, stdout=out, stderr=err) == 2
    assert out.getvalue() == ""
    lines = err.getvalue().splitlines()
    assert len(lines) == 1 and lines[0].startswith("suctionbench: error: ")
    return lines[0]


def test_missing_directory_exits_2_with_one_line(tmp_path):
    assert "no such directory" in _one_line_exit_2(tmp_path / "nope")


def test_foreign_directories_exit_2_with_one_line(tmp_path):
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("hello")
    assert "not a suctionbench run directory (no run.json)" in _one_line_exit_2(foreign)
    (foreign / "run.json").write_text(json.dumps({"name": "something else"}))
    assert "not a suctionbench run directory" in _one_line_exit_2(foreign)
    (foreign / "run.json").write_text("{not json")
    assert "not a suctionbench run directory" in _one_line_exit_2(foreign)
    (foreign / "run.json").write_text(json.dumps({"schema_version": 1}))
    assert "names no experiment" in _one_line_exit_2(foreign)
    (foreign / "run.json").write_text(json.dumps({"schema_version": 7, "experiment": "x"}))
    assert "schema version 7" in _one_line_exit_2(foreign)
    a_file = tmp_path / "file"
    a_file.write_text("")
    assert "not a directory" in _one_line_exit_2(a_file)
    with pytest.raises(RunDirError):
        load_run(foreign)


def test_reproduce_run_scores_every_experiment_and_marks_the_missing(tmp_path):
    run = tmp_path / "repro"
    write_single(run / "pvc", two_engine_table())
    info = {
        "schema_version": 1,
        "kind": "reproduce",
        "profile": "ci",
        "experiments": {"pvc_tube_grid": "pvc", "mass_sweep": "mass"},
    }
    (run / "run.json").write_text(json.dumps(info))
    report = check_run(run)
    assert report.run.kind == "reproduce" and report.run.profile == "ci"
    by_experiment = {}
    for r in report.rows:
        by_experiment.setdefault(r.experiment, set()).add(r.verdict)
    assert "pass" in by_experiment["pvc_tube_grid"]
    assert by_experiment["mass_sweep"] == {"not_run"}  # listed, but no trials.parquet
    assert by_experiment["friction_table"] == {"not_run"}  # not listed at all
    assert "pulloff" not in by_experiment  # optional experiment, not run
    assert report.run.experiments["friction_table"].note == "not run"
    assert report.exit_code == 0


def test_baseline_regression_is_flagged(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=4))
    baselines = tmp_path / "baselines"
    path = write_baseline(run, baselines / "default.json", tolerance_rel=0.01)
    stored = json.loads(path.read_text())
    assert stored["engine_versions"] == {"dart": "1.0", "mujoco": "1.0"}
    assert stored["tolerance_rel"] == 0.01
    assert stored["metrics"]["pvc_tube_grid"]["mujoco"]["area_drag_suction_m2"] == pytest.approx(
        20e-4
    )
    same = check_run(run, baselines_dir=baselines)
    base_rows = [r for r in same.rows if r.claim.startswith("baseline.")]
    assert base_rows and all(r.verdict == "pass" for r in base_rows)
    assert same.exit_code == 0

    # The no-hydrodynamics region grows from 9 to 12 cells, far beyond 1 %; every claim passes.
    changed = write_single(tmp_path / "changed", two_engine_table(no_hydro_rows=4))
    report = check_run(changed, baselines_dir=baselines)
    row = next(
        r
        for r in report.rows
        if r.claim == "baseline.pvc_tube_grid.area_none_m2" and r.engine == "mujoco"
    )
    assert row.verdict == "fail"
    assert row.published == pytest.approx(9e-4) and row.simulated == pytest.approx(12e-4)
    assert row.required
    claims = [r for r in report.rows if not r.claim.startswith("baseline.")]
    assert all(r.verdict != "fail" for r in claims if r.required)
    assert report.exit_code == 1
    out = io.StringIO()
    assert run_check(changed, stdout=out, baselines_dir=baselines) == 1
    assert "baseline.pvc_tube_grid.area_none_m2" in out.getvalue()


def test_baseline_of_other_engine_versions_is_not_run(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table())
    baselines = tmp_path / "baselines"
    write_baseline(run, baselines / "default.json")
    upgraded = write_single(tmp_path / "up", two_engine_table(dart_version="2.0", no_hydro_rows=4))
    report = check_run(upgraded, baselines_dir=baselines)
    dart = [r for r in report.rows if r.claim.startswith("baseline.") and r.engine == "dart"]
    assert len(dart) == 1 and dart[0].verdict == "not_run"
    assert "dart 1.0" in dart[0].note and "2.0" in dart[0].note
    mujoco = [r for r in report.rows if r.claim.startswith("baseline.") and r.engine == "mujoco"]
    assert any(r.verdict == "fail" for r in mujoco)  # same version: still compared


def test_unscorable_experiment_is_not_run_with_the_reason(tmp_path):
    params = {"mirror_x": True, "engines": ["mujoco"], "grid_step_m": 0.05}  # coarser than data
    run = write_single(tmp_path / "run", pvc_table(), params=params)
    report = check_run(run)
    gain = rows_of(report, "pvc_tube_grid.suction_gain_pct")["mujoco"]
    assert gain.verdict == "not_run" and "grid step" in gain.note
    assert report.exit_code == 0
