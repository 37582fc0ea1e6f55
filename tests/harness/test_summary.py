"""The summary that ends `reproduce`: exit 1 on a changed verdict, 0 on drift alone."""

from __future__ import annotations

from check_runs import NO_SPEED, two_engine_table, write_single

from suctionbench.harness.scoring.check import check_run, write_baseline
from suctionbench.harness.scoring.summary import summary_text

GAIN = "pvc_tube_grid.suction_gain_pct"


def _summary(tmp_path, run):
    report = check_run(run, baselines_dir=tmp_path / "baselines")
    return summary_text(report, "REPORT.md", "CHECK.txt")


def test_every_verdict_as_accepted_exits_0_with_the_per_engine_counts(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=4))
    write_baseline(run, tmp_path / "baselines" / "default.json", reasons=NO_SPEED)
    text, code = _summary(tmp_path, run)
    assert code == 0
    assert "every verdict as in" in text and "report: REPORT.md" in text
    lines = {
        line.split()[0]: line.split()[1:]
        for line in text.splitlines()
        if line.startswith(("mujoco ", "dart "))
    }
    assert set(lines) == {"mujoco", "dart"}
    assert len(lines["mujoco"]) == 5  # held+discr., held other, fail, not run, unstable


def test_a_changed_verdict_exits_1_and_names_it(tmp_path):
    accepted = write_single(tmp_path / "accepted", two_engine_table(suction_rows=4))
    write_baseline(accepted, tmp_path / "baselines" / "default.json", reasons=NO_SPEED)
    worse = write_single(tmp_path / "worse", two_engine_table(suction_rows=3))  # gain 0 %
    text, code = _summary(tmp_path, worse)
    assert code == 1
    assert f"baseline.verdict.{GAIN} (mujoco)" in text


def test_metric_drift_within_the_same_verdicts_exits_0_and_says_so(tmp_path):
    accepted = write_single(tmp_path / "accepted", two_engine_table(suction_rows=4))
    write_baseline(accepted, tmp_path / "baselines" / "default.json", reasons=NO_SPEED)
    # one no-hydro row fewer: areas move, the claims' verdicts do not
    drifted = write_single(tmp_path / "drifted", two_engine_table(suction_rows=4, no_hydro_rows=2))
    report = check_run(drifted, baselines_dir=tmp_path / "baselines")
    assert report.exit_code == 1  # check itself fails the drift
    text, code = summary_text(report, "R", "C")
    assert code == 0, text
    assert "baseline metrics moved beyond their tolerance" in text


def test_no_baseline_exits_0_and_says_verdicts_were_not_compared(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=4))
    text, code = _summary(tmp_path, run)
    assert code == 0 and "verdicts not compared" in text
