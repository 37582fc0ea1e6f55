"""`suctionbench trial`: one JSON object, and exit codes 0 (grasp), 1 (no grasp), 2 (bad input)."""

from __future__ import annotations

import json

import pytest

from suctionbench.harness.cli import main

ARGS = [
    "trial",
    "--engine",
    "mujoco",
    "--object",
    "cylinder",
    "--diameter-m",
    "0.048",
    "--length-m",
    "0.1",
    "--mass-kg",
    "0.110",
    "--y-m",
    "0.02",
    "--condition",
    "drag_suction",
    "--json",
]
KEYS = {
    "engine",
    "engine_version",
    "outcome",
    "success",
    "sim_time_s",
    "steps",
    "wall_time_s",
    "final_position_m",
    "finger_contacts",
    "peak_suction_n",
    "peak_drag_n",
    "solver_settings",
}


def test_centred_tube_prints_one_json_object_and_exits_0(capsys):
    assert main([*ARGS, "--x-m", "0.0"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert KEYS <= set(report)
    assert report["outcome"] == "power_grasp" and report["peak_suction_n"] == pytest.approx(1.2)
    # the grasp settles before the hold ends and is classified 0.1 s later
    assert report["steps"] == pytest.approx(round((report["settled_at_s"] + 0.1) / 1e-3))
    assert report["steps"] < 1500


def test_full_hold_runs_every_step_of_the_hold(capsys):
    assert main([*ARGS, "--x-m", "0.0", "--full-hold"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["outcome"] == "power_grasp" and report["steps"] == 1500
    assert report["settled_at_s"] is None or report["settled_at_s"] != report["settled_at_s"]


def test_far_tube_is_a_failed_grasp_exit_1(capsys):
    assert main([*ARGS, "--x-m", "0.3"]) == 1
    assert json.loads(capsys.readouterr().out)["outcome"] == "missed"


@pytest.mark.parametrize("bad", [["--mass-kg", "-1"], ["--engine", "gazebo"], ["--x-m", "nan"]])
def test_bad_argument_is_one_line_and_exit_2(bad, capsys):
    args = [*ARGS, "--x-m", "0.0"]
    for i in range(0, len(bad), 2):
        if bad[i] in args:
            args[args.index(bad[i]) + 1] = bad[i + 1]
    with pytest.raises(SystemExit) as exc:
        main(args)
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("suctionbench trial: error: argument")


@pytest.mark.parametrize("command", ["run", "reproduce", "drift"])
def test_a_bad_worker_count_names_what_is_wrong_not_an_internal_function(command, capsys):
    args = {
        "run": ["run", "experiments/pvc_tube_grid.yaml"],
        "reproduce": ["reproduce"],
        "drift": ["drift", "--engine", "mujoco", "--versions", "4.0.1"],
    }[command]
    with pytest.raises(SystemExit) as exc:
        main([*args, "--workers", "abc"])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.endswith("argument --workers: must be a whole number >= 1, got 'abc'")
    assert "_arg" not in err
