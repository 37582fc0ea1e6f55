"""The gate's noise allowance: each perturbed member, left out of the ensemble, is checked
against the others; the rows such runs fail set how many rows a run may fail by rounding
alone (a Poisson tail at 1 %), in proportion to the rows it puts at stake. Rows within it are
listed as noise; more than it, or any row rounding cannot explain, fail."""

from __future__ import annotations

import json
import math

import pytest
from check_runs import NO_SPEED, rows_of, two_engine_table, write_single

from suctionbench.harness.scoring.baseline import apply_noise_allowance
from suctionbench.harness.scoring.check import check_run, format_table, write_baseline
from suctionbench.harness.scoring.rows import CheckReport, CheckRow
from suctionbench.harness.scoring.sensitivity import noise_allowance, rounding_can_explain

NO_HYDRO_METRIC = "baseline.pvc_tube_grid.area_none_m2"


def _run(tmp_path, name, seed, suction_rows=4, no_hydro_rows=3):
    table = two_engine_table(suction_rows=suction_rows, no_hydro_rows=no_hydro_rows)
    return write_single(tmp_path / name, table.assign(seed=seed))


@pytest.fixture
def baselines(tmp_path):
    """Nominal run accepted with two members, one like it and one a row up: left out, the
    second fails the rows where it differs, so the baseline allows some noise."""
    nominal = _run(tmp_path, "nominal", 0)
    members = [_run(tmp_path, "p1", 1), _run(tmp_path, "p2", 2, suction_rows=5)]
    out = tmp_path / "baselines"
    write_baseline(nominal, out / "default.json", reasons=NO_SPEED, ensemble=members)
    return out


def test_the_allowance_is_the_count_a_poisson_rate_exceeds_below_one_percent():
    assert noise_allowance(0.0) == 0
    # rate 0.3: P(X > 1) = 1 - e^-0.3 (1 + 0.3) = 3.7 %, P(X > 2) = 0.36 %
    assert 1 - math.exp(-0.3) * 1.3 > 0.01
    assert noise_allowance(0.3) == 2
    assert noise_allowance(1.5) == 5  # the CI ensemble's six held-out members: 0 3 0 1 3 2


def test_the_baseline_records_what_each_member_left_out_fails(baselines):
    held = json.loads((baselines / "default.json").read_text())["sensitivity"]["held_out"]
    assert held["members"] == 2 and held["failing_members"] == 1
    assert held["counts"][0] == 0 and held["counts"][1] >= 2
    failing = next(iter(held["failing_rows"].values()))
    assert "baseline.verdict.pvc_tube_grid.suction_gain_pct@mujoco" in failing
    assert held["rate"] == pytest.approx(sum(held["counts"]) / 2)
    assert held["allowance"] == noise_allowance(held["rate"])


def test_a_row_beyond_its_tolerance_within_the_allowance_is_listed_as_noise(tmp_path, baselines):
    report = check_run(_run(tmp_path, "nohydro", 5, no_hydro_rows=2), baselines_dir=baselines)
    row = rows_of(report, NO_HYDRO_METRIC)["mujoco"]
    assert abs(row.error) > row.tolerance and row.verdict == "fail"
    assert row.status == "noise" and not row.blocks
    assert "rounding alone gives up to" in row.noise
    assert report.exit_code == 0
    assert "NOISE" in format_table(report) and "within the noise allowance" in format_table(report)


def _failing_rows(n: int, claim: str = "baseline.pvc_tube_grid.area_m2") -> list[CheckRow]:
    return [
        CheckRow(
            claim=claim, engine=f"e{i}", experiment="pvc_tube_grid", metric="area_m2",
            published=1.0, simulated=2.0, error=1.0, tolerance=0.1, verdict="fail",
            calibrated=False, required=True, source="baseline",
        )  # fmt: skip
        for i in range(n)
    ]


def _baseline(rate: float, stake: float) -> dict:
    return {"sensitivity": {"held_out": {"rate": rate, "rows_at_stake": stake, "counts": []}}}


def test_more_rows_than_the_allowance_all_fail(tmp_path):
    report = CheckReport(run=None, rows=_failing_rows(3))
    # three metric rows at stake, at the rate the members showed: rate 0.3 allows 2
    assert apply_noise_allowance(_baseline(0.3, 3), report) == 2
    assert all(r.blocks for r in report.rows) and report.exit_code == 1
    assert "3 rows beyond their tolerance or changed: more than the 2 of 3" in report.notes[0]
    within = CheckReport(run=None, rows=_failing_rows(2))
    apply_noise_allowance(_baseline(0.3, 2), within)
    assert within.exit_code == 0 and {r.status for r in within.rows} == {"noise"}


def test_the_allowance_scales_with_the_rows_a_run_puts_at_stake():
    # the same rate over ten times the rows the run has: one tenth of it, 0.03 -> 1
    report = CheckReport(run=None, rows=_failing_rows(2))
    assert apply_noise_allowance(_baseline(0.3, 20), report) == 1
    assert report.exit_code == 1


def test_a_baseline_without_held_out_members_allows_nothing():
    report = CheckReport(run=None, rows=_failing_rows(1))
    assert apply_noise_allowance({}, report) is None
    assert report.exit_code == 1


def test_a_row_rounding_cannot_explain_fails_within_the_allowance():
    missing = _failing_rows(1, claim="baseline.missing.pvc_tube_grid.suction_gain_pct")
    report = CheckReport(run=None, rows=_failing_rows(1) + missing)
    apply_noise_allowance(_baseline(1.5, 2), report)
    assert [r.status for r in report.rows] == ["noise", "fail"] and report.exit_code == 1
    assert rounding_can_explain("baseline.verdict.x.y", "y")
    assert rounding_can_explain("baseline.control.x.y", "*")
    assert rounding_can_explain("baseline.pvc_tube_grid.area_m2", "area_m2")
    for structural in ("baseline.flags.x", "baseline.engine_version", "baseline.frequency.x"):
        assert not rounding_can_explain(structural, "*")
    assert not rounding_can_explain("baseline.pvc_tube_grid.*", "*")  # a whole engine gone
    assert not rounding_can_explain("pvc_tube_grid.suction_gain_pct", "suction_gain_pct")
