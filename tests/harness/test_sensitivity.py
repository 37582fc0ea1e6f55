"""Tolerances from the sensitivity ensemble: a baseline accepted with perturbed members lets a
run move as far as the members moved (twice), accepts a verdict the members saw flip, and
still fails what they never showed."""

from __future__ import annotations

import json

import pytest
from check_runs import NO_SPEED, rows_of, two_engine_table, write_single

from suctionbench.harness.cli import main as cli_main
from suctionbench.harness.scoring.check import check_run, format_table, write_baseline
from suctionbench.harness.scoring.sensitivity import SPREAD_FACTOR

GAIN = "pvc_tube_grid.suction_gain_pct"
GAIN_METRIC = "baseline.pvc_tube_grid.suction_gain_pct"
NO_HYDRO_METRIC = "baseline.pvc_tube_grid.area_none_m2"
# 4 suction rows: gain 100 (20 - 15) / 15 = 33 %, inside 34 ± 20; 5 rows: 67 %, outside it.
TOO_HIGH = {GAIN: "the perturbed member's region is one row larger (67 %)"}


def _run(tmp_path, name, seed, suction_rows=4, no_hydro_rows=3):
    table = two_engine_table(suction_rows=suction_rows, no_hydro_rows=no_hydro_rows)
    return write_single(tmp_path / name, table.assign(seed=seed))


@pytest.fixture
def baselines(tmp_path):
    """Nominal run (4 suction rows) accepted with three members: one the same, two a row up
    (so that each member left out is like one of the others: no noise allowance)."""
    nominal = _run(tmp_path, "nominal", 0)
    members = [
        _run(tmp_path, "p1", 1),
        _run(tmp_path, "p2", 2, suction_rows=5),
        _run(tmp_path, "p2b", 22, suction_rows=5),
    ]
    out = tmp_path / "baselines"
    write_baseline(nominal, out / "default.json", reasons=NO_SPEED, ensemble=members)
    return out


def test_the_baseline_stores_each_metrics_largest_deviation_and_the_flipped_verdicts(baselines):
    stored = json.loads((baselines / "default.json").read_text())["sensitivity"]
    assert stored["runs"] == 4 and stored["perturbation_m"] == 1e-6
    gain = stored["metric_spread"]["pvc_tube_grid"]["mujoco"]["suction_gain_pct"]
    assert gain == pytest.approx(100 * 25 / 15 - 100 * 20 / 15)  # 33.3 points
    assert "area_drag_m2" not in stored["metric_spread"]["pvc_tube_grid"]["mujoco"]
    assert stored["verdicts"][GAIN]["mujoco"] == {"fail": 2, "pass": 2}


def test_a_run_like_a_member_passes_and_its_flipped_verdict_is_labelled_unstable(
    tmp_path, baselines
):
    unseen = _run(tmp_path, "p3", 3, suction_rows=5)
    report = check_run(unseen, baselines_dir=baselines)
    assert report.exit_code == 0, format_table(report)
    gain = rows_of(report, GAIN)["mujoco"]
    assert gain.verdict == "fail" and gain.status == "xfail"
    assert gain.unstable == "unstable: passes in 2 of 4 runs 1 um apart"
    metric = rows_of(report, GAIN_METRIC)["mujoco"]
    assert metric.verdict == "pass"
    assert metric.tolerance == pytest.approx(SPREAD_FACTOR * 100 * 5 / 15)
    assert "unstable: passes in 2 of 4" in format_table(report)


def test_without_the_ensemble_the_same_run_fails(tmp_path):
    nominal = _run(tmp_path, "nominal", 0)
    write_baseline(nominal, tmp_path / "b" / "default.json", reasons=NO_SPEED)
    report = check_run(_run(tmp_path, "p3", 3, suction_rows=5), baselines_dir=tmp_path / "b")
    assert report.exit_code == 1
    assert rows_of(report, f"baseline.verdict.{GAIN}")["mujoco"].verdict == "fail"
    assert rows_of(report, GAIN_METRIC)["mujoco"].verdict == "fail"


def test_a_change_beyond_twice_the_spread_still_fails(tmp_path, baselines):
    # 7 rows: gain 133 %, 100 points off against an allowed 2 x 33.3
    report = check_run(_run(tmp_path, "big", 4, suction_rows=7), baselines_dir=baselines)
    assert report.exit_code == 1
    assert rows_of(report, GAIN_METRIC)["mujoco"].verdict == "fail"


def test_a_metric_that_did_not_move_in_the_ensemble_is_gated_at_its_resolution(
    tmp_path, baselines
):
    # one row of the no-hydro block fewer: 3 cells of 1 cm² (mirrored) against one cell pair
    report = check_run(_run(tmp_path, "nohydro", 5, no_hydro_rows=2), baselines_dir=baselines)
    row = rows_of(report, NO_HYDRO_METRIC)["mujoco"]
    assert row.tolerance == pytest.approx(2e-4)  # one mirrored cell pair, not 1 % of 9 cm²
    assert "what the sampling resolves" in row.note
    assert abs(row.error) > row.tolerance and row.verdict == "fail"
    assert report.exit_code == 1
    ray = rows_of(report, "baseline.pvc_tube_grid.ray_reach_drag_12deg_m")["mujoco"]
    assert ray.verdict == "pass" and ray.tolerance > 0.01 * ray.published


def test_a_member_that_is_not_a_perturbed_run_is_refused(tmp_path):
    nominal = _run(tmp_path, "nominal", 0)
    again = _run(tmp_path, "again", 0)
    with pytest.raises(ValueError, match="not a perturbed member"):
        write_baseline(nominal, tmp_path / "b.json", reasons=NO_SPEED, ensemble=[again])
    assert not (tmp_path / "b.json").exists()


def test_ensemble_without_accept_is_bad_input(tmp_path, capsys):
    nominal = _run(tmp_path, "nominal", 0)
    assert cli_main(["check", str(nominal), "--ensemble", str(nominal)]) == 2
    assert capsys.readouterr().err.strip() == "suctionbench: error: --ensemble need --accept"


def test_the_report_lists_the_unstable_verdicts_with_their_pass_frequency(tmp_path, baselines):
    from suctionbench.harness.scoring.report import write_report

    unseen = _run(tmp_path, "p3", 3, suction_rows=5)
    text = write_report(unseen, baselines_dir=baselines).read_text(encoding="utf-8")
    section = text.split("## Unstable verdicts", 1)[1].split("\n## ", 1)[0]
    assert f"| `{GAIN}` | mujoco | paper result | fail |" in section
    assert "passes in 2 of 4 runs 1 um apart" in section



def test_the_binomial_p_value_of_a_pass_frequency():
    from suctionbench.harness.scoring.sensitivity import frequency_p_value

    # an ensemble of 4 that passed 2: any count of 3 more runs is plausible
    assert frequency_p_value(0, 3, {"pass": 2, "fail": 2}) == pytest.approx(0.25)
    # one that passed 4 of 4 (shrunk to 0.9): 0 passes in 6 runs is not
    assert frequency_p_value(0, 6, {"pass": 4}) == pytest.approx(0.1**6)


def test_several_runs_gate_an_unstable_verdict_on_how_often_it_passes(tmp_path):
    nominal = _run(tmp_path, "nominal", 0)
    members = [_run(tmp_path, f"p{k}", k) for k in range(1, 6)]
    members.append(_run(tmp_path, "p6", 6, suction_rows=5))  # passes 6 of 7
    out = tmp_path / "baselines"
    write_baseline(nominal, out / "default.json", reasons=NO_SPEED, ensemble=members)
    failing = [_run(tmp_path, f"f{k}", 10 + k, suction_rows=5) for k in range(6)]
    one = check_run(failing[0], baselines_dir=out)
    assert one.exit_code == 0  # one failing run: a verdict the ensemble gave
    report = check_run(failing[0], baselines_dir=out, repeats=failing[1:])
    row = rows_of(report, f"baseline.frequency.{GAIN}")["mujoco"]
    assert row.verdict == "fail" and "passes in 0 of 6 runs" in row.note
    assert report.exit_code == 1
    fine = check_run(nominal, baselines_dir=out, repeats=members[:3])
    assert rows_of(fine, f"baseline.frequency.{GAIN}")["mujoco"].verdict == "pass"


class _Scored:
    """What `measure` reads of a report: its metrics and claim rows."""

    def __init__(self, metrics):
        self.metrics = metrics

    def claim_rows(self):
        return []


def test_a_metric_some_members_do_not_compute_is_no_regression_when_absent():
    from suctionbench.harness.scoring.baseline import metric_row
    from suctionbench.harness.scoring.sensitivity import measure

    nominal = _Scored({"mass_sweep": {"pybullet": {"threshold_kg": 0.1, "area_m2": 0.02}}})
    members = [
        _Scored({"mass_sweep": {"pybullet": {"area_m2": 0.02}}}),
        _Scored({"mass_sweep": {"pybullet": {"threshold_kg": 0.1, "area_m2": 0.02}}}),
    ]
    section = measure(nominal, members, ["p1", "p2"])
    assert section["metric_absent"] == {"mass_sweep": {"pybullet": {"threshold_kg": 1}}}
    baseline = {"metrics": {"mass_sweep": {"pybullet": {"threshold_kg": 0.1, "area_m2": 0.02}}}}
    baseline["sensitivity"] = section
    absent = metric_row(baseline, "mass_sweep", "pybullet", "threshold_kg", None)
    assert absent.verdict == "pass" and "nor in 1 of the 3 runs" in absent.note
    assert metric_row(baseline, "mass_sweep", "pybullet", "area_m2", None).verdict == "fail"
