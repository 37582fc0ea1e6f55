"""Failing is possible (issue 10): missing results, engine versions, expected failures, verdicts."""

from __future__ import annotations

import io
import json

import pytest
from check_runs import NO_SPEED, rows_of, two_engine_table, write_single

from suctionbench.harness.cli import main as cli_main
from suctionbench.harness.scoring.check import (
    MissingReasonError,
    check_run,
    format_table,
    run_check,
    write_baseline,
)
from suctionbench.harness.scoring.report import write_report

GAIN = "pvc_tube_grid.suction_gain_pct"
LARGER = "pvc_tube_grid.area_drag_suction_ge_drag"
# Suction adds nothing (suction_rows=3): the 34 % gain and the strict "suction increases the
# region" fail in both engines; these are their reasons.
NO_GAIN = {
    **NO_SPEED,
    GAIN: "suction adds no cell in this hand-made table (0 %)",
    LARGER: "equal areas in this hand-made table",
}


def _output(run, **kwargs) -> tuple[int, str]:
    out = io.StringIO()
    code = run_check(run, stdout=out, **kwargs)
    return code, out.getvalue()


def test_a_required_claim_whose_trials_are_removed_fails_naming_it(tmp_path):
    table = two_engine_table()
    complete = write_single(tmp_path / "complete", table)
    assert check_run(complete).exit_code == 0
    # Without the no-hydrodynamics trials, the drag gain and the drag reach along both rays
    # (required) cannot be measured.
    run = write_single(tmp_path / "run", table[table["condition"] != "no_hydro"])
    report = check_run(run)
    assert {r.claim for r in report.blocking()} == {
        "pvc_tube_grid.drag_gain_pct",
        "pvc_tube_grid.ray_12deg_drag_reach",
        "pvc_tube_grid.ray_30deg_drag_reach",
    }
    assert {r.verdict for r in report.blocking()} == {"not_run"}
    code, text = _output(run, baselines_dir=None)
    assert code == 1
    assert "required pvc_tube_grid.drag_gain_pct (mujoco) not run: metric not computed" in text
    assert text.rstrip().endswith("-> FAIL")


def test_another_engine_version_fails_ci_with_the_reaccept_line(tmp_path):
    baselines = tmp_path / "baselines"
    run = write_single(tmp_path / "run", two_engine_table())
    write_baseline(run, baselines / "default.json", reasons=NO_SPEED)
    code, _ = _output(run, ci_only=True, baselines_dir=baselines)
    assert code == 0
    upgraded = write_single(tmp_path / "up", two_engine_table(dart_version="2.0"))
    code, text = _output(upgraded, ci_only=True, baselines_dir=baselines)
    assert code == 1
    lines = [line for line in text.splitlines() if line.startswith("engine versions differ")]
    assert len(lines) == 1
    assert "dart 1.0 -> 2.0" in lines[0]
    assert f"re-accept with `suctionbench check {upgraded} --accept`" in lines[0]
    drift = "what the dart upgrade moved, claim by claim: `suctionbench drift --engine dart "
    assert drift + "--versions 1.0,2.0 --profile ci`" in text
    row = rows_of(
        check_run(upgraded, ci_only=True, baselines_dir=baselines), "baseline.engine_version"
    )
    assert set(row) == {"dart"} and row["dart"].verdict == "fail" and row["dart"].required
    # Without --ci the other version is not compared, and does not fail by itself.
    plain = check_run(upgraded, baselines_dir=baselines)
    version = rows_of(plain, "baseline.engine_version")["dart"]
    assert version.verdict == "not_run" and not version.required
    assert plain.exit_code == 0


def test_an_expected_failure_neither_hides_nor_blocks(tmp_path):
    baselines = tmp_path / "baselines"
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=3))
    assert check_run(run).exit_code == 1
    path = write_baseline(run, baselines / "default.json", reasons=NO_GAIN)
    stored = json.loads(path.read_text())
    failures = {(e["claim"], e["engine"]): e for e in stored["expected_failures"]}
    assert failures[(GAIN, "dart")]["simulated"] == 0.0
    assert failures[(GAIN, "dart")]["reason"] == NO_GAIN[GAIN]
    assert failures[(GAIN, "dart")]["evidence"] == "paper_result"
    assert stored["verdicts"][GAIN] == {"dart": "fail", "mujoco": "fail"}
    assert stored["verdicts"]["pvc_tube_grid.drag_gain_pct"] == {"dart": "pass", "mujoco": "pass"}
    assert stored["engine_versions"] == {"dart": "1.0", "mujoco": "1.0"}

    for ci_only in (False, True):
        report = check_run(run, ci_only=ci_only, baselines_dir=baselines)
        assert report.exit_code == 0
        gain = rows_of(report, GAIN)["mujoco"]
        assert (gain.verdict, gain.status, gain.known) == ("fail", "xfail", NO_GAIN[GAIN])
    text = format_table(report)
    assert f"XFAIL    {GAIN}" in text and f"expected failure: {NO_GAIN[GAIN]}" in text
    assert "(2 expected failures)" in text.split("paper results: ")[1]
    data = report.to_json()["claims"]
    assert {"evidence", "known"} <= set(data[0])

    # The report names it first, with its number and reason.
    md = write_report(run, baselines_dir=baselines).read_text()
    known = md.index("## Known disagreements")
    assert known < md.index("## Experiments") < md.index("## Details")
    assert (
        f"- `{GAIN}` in **mujoco** fails: measured 0 %, expected 34 ± 20 (required, paper "
        f"result). Why: {NO_GAIN[GAIN]}"
    ) in md
    assert "**Headline:" in md.split("## Known disagreements")[0]
    details = (run / "report_details.md").read_text()
    assert "### Paper results" in details and "### Engine fidelity" not in details  # pvc: none


def test_accepting_a_failure_without_a_reason_is_refused(tmp_path):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=3))
    path = tmp_path / "baselines" / "default.json"
    with pytest.raises(MissingReasonError, match=f"{GAIN}@dart \\(fail, measured 0"):
        write_baseline(run, path, reasons=NO_SPEED)
    assert not path.exists()
    # One reason for every engine of a claim, or one per engine; later accepts keep them.
    write_baseline(
        run, path, reasons={**NO_SPEED, GAIN: "all", f"{LARGER}@dart": "d", f"{LARGER}@mujoco": "m"}
    )
    write_baseline(run, path, reasons={f"{GAIN}@dart": "now for dart"})
    reasons = {
        (e["claim"], e["engine"]): e["reason"]
        for e in json.loads(path.read_text())["expected_failures"]
    }
    assert reasons[(GAIN, "dart")] == "now for dart" and reasons[(GAIN, "mujoco")] == "all"
    assert reasons[(LARGER, "mujoco")] == "m"


def test_any_changed_verdict_fails_in_either_direction(tmp_path):
    baselines = tmp_path / "baselines"
    failing = write_single(tmp_path / "failing", two_engine_table(suction_rows=3))
    write_baseline(failing, baselines / "default.json", reasons=NO_GAIN)
    # An expected failure that now passes fails, as a strict xfail does.
    passing = write_single(tmp_path / "passing", two_engine_table(suction_rows=4))
    for ci_only in (False, True):
        report = check_run(passing, ci_only=ci_only, baselines_dir=baselines)
        assert report.exit_code == 1
        changed = rows_of(report, f"baseline.verdict.{GAIN}")
        assert set(changed) == {"dart", "mujoco"}
        assert changed["dart"].verdict == "fail" and changed["dart"].required
        assert "an expected failure now passes" in changed["dart"].note
        assert f"suctionbench check {passing} --accept" in changed["dart"].note
    # A pass that now fails fails too, even for a claim that is not required.
    write_baseline(passing, baselines / "default.json", reasons=NO_SPEED)
    report = check_run(failing, baselines_dir=baselines)
    changed = rows_of(report, f"baseline.verdict.{GAIN}")
    assert "pass in the accepted baseline, fail now" in changed["mujoco"].note
    assert rows_of(report, GAIN)["mujoco"].known == ""  # not an expected failure


def test_cli_check_accept_writes_versions_verdicts_and_reasons(tmp_path, capsys):
    run = write_single(tmp_path / "run", two_engine_table(suction_rows=3))
    out = tmp_path / "base.json"
    args = ["check", str(run), "--accept", "--baseline-file", str(out)]
    assert cli_main(args) == 2  # failures without reasons
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and "need a one-line reason" in err[0]
    reasons = tmp_path / "reasons.yaml"
    reasons.write_text(f"{GAIN}: no gain here\n")
    extra = [
        f"--reason={LARGER}=equal areas",
        "--reason",
        f"{next(iter(NO_SPEED))}=no speed column",
        "--reasons",
        str(reasons),
    ]
    assert cli_main(args + extra) == 0
    assert "expected failures" in capsys.readouterr().out
    stored = json.loads(out.read_text())
    assert stored["schema_version"] == 2
    assert {e["reason"] for e in stored["expected_failures"]} == {
        "no gain here",
        "equal areas",
        "no speed column",
    }
    assert cli_main(args + ["--reason", "no equals sign"]) == 2
