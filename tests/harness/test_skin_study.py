"""`suctionbench skin-study` (harness.skin_study): the PVC grid per skin stiffness and without
the skin, on stiff contact, and the report's numbers computed from its runs."""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from suctionbench.harness import skin_study
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import Experiment, load_experiment
from suctionbench.harness.scoring.report import skin as finding


def test_each_setting_is_the_grid_on_stiff_contact_with_or_without_the_skin():
    base = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "ci")
    skinned = skin_study.with_skin(base, 2e4)
    assert skinned.contact == "stiff" and skinned.hand.skin
    assert skinned.hand.mechanics["skin_stiffness_n_per_m"] == 2e4
    steps = {t.engine: t.timestep_s for t in expand(skinned)}
    assert steps == {"mujoco": 2.5e-4, "pybullet": 2.5e-4, "dart": 2.5e-4, "klampt": 2.5e-4}
    rigid = skin_study.with_skin(skinned, None)
    assert rigid.contact == "stiff" and not rigid.hand.skin
    assert "skin_stiffness_n_per_m" not in rigid.hand.mechanics
    assert {t.engine: t.timestep_s for t in expand(rigid)}["dart"] == 1e-3


def _rows(gains):
    """Engine -> [(stiffness or None, suction gain %)] -> the study's rows."""
    rows = []
    for engine, points in gains.items():
        for k, gain in points:
            rows.append(
                {
                    "engine": engine,
                    "setting": finding.setting_name(k),
                    "stiffness_n_per_m": math.inf if k is None else k,
                    "suction_gain_pct": gain,
                    "drag_gain_pct": 10.0,
                }
            )
    return pd.DataFrame(rows, columns=list(finding.COLUMNS))


def test_the_report_states_the_spread_and_the_crossing_of_34_percent():
    rows = _rows(
        {
            "mujoco": [(1e3, 40.0), (1e4, 30.0), (None, 5.0)],
            "dart": [(1e3, 20.0), (1e4, 10.0), (None, 4.0)],
        }
    )
    assert finding.spread_sentences(rows) == [
        "With a 1000 N/m skin, the PVC suction gain spreads 20.0 points across 2 engines "
        "(dart 20.0 % to mujoco 40.0 %).",
        "With a 10000 N/m skin, the PVC suction gain spreads 20.0 points across 2 engines "
        "(dart 10.0 % to mujoco 30.0 %).",
        "Without the skin, the PVC suction gain spreads 1.0 points across 2 engines "
        "(dart 4.0 % to mujoco 5.0 %).",
    ]
    crossings = finding.paper_crossings(rows)
    # mujoco: 40 -> 30 over one decade crosses 34 at 10^(3 + 6/10) N/m
    assert crossings[1] == f"mujoco reaches the paper's 34 % at {10**3.6:.3g} N/m."
    assert crossings[0] == (
        "dart does not reach the paper's 34 % between 1000 and 10000 N/m (gain 10.0 to 20.0 %)."
    )
    table = finding.table_markdown(rows)
    assert table[0] == "| engine | 1000 N/m | 10000 N/m | rigid |"
    assert table[2] == "| dart | 20.0 / 10.0 | 10.0 / 10.0 | 4.0 / 10.0 |"


def _small_grid(monkeypatch, y_start_m: float) -> None:
    """The study's PVC grid cut to x 0-4 cm (mirrored), y from `y_start_m` to 4 cm, no rays."""
    data = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "ci").model_dump()
    data["sweep"]["grid"] = {
        "x_m": {"start": 0.0, "stop": 0.04, "step": 0.04},
        "y_m": {"start": y_start_m, "stop": 0.04, "step": 0.04},
        "mirror_x": True,
    }
    data["sweep"]["rays"] = None
    small = Experiment.model_validate(data)
    monkeypatch.setattr(skin_study, "load_experiment", lambda path, profile: small)


def test_a_small_study_runs_resumes_and_reports(tmp_path, monkeypatch):
    _small_grid(monkeypatch, y_start_m=0.0)
    out = tmp_path / "study"
    assert skin_study.run_study("ci", ["mujoco"], [7900.0], out=out, workers=1) == 0
    report = (out / skin_study.REPORT_FILE).read_text()
    assert "| engine | 7900 N/m | rigid |" in report
    assert (out / "figures" / skin_study.FIGURE_FILE).stat().st_size > 0
    rows = skin_study.study_rows(out)
    assert sorted(rows["setting"]) == ["rigid", "skin-7900"]
    trials = pd.read_parquet(out / "pvc_tube_grid-skin-7900" / "trials.parquet")
    assert set(trials["timestep_s"]) == {5e-4}
    assert skin_study.run_study("ci", ["mujoco"], [7900.0], out=out, workers=1) == 0  # resumes


def test_an_engine_with_its_own_grid_step_runs_apart_and_the_report_names_it(
    tmp_path, monkeypatch
):
    _small_grid(monkeypatch, y_start_m=0.04)
    out = tmp_path / "study"
    code = skin_study.run_study(
        "ci", ["mujoco", "pybullet"], [700.0], out=out, workers=1, grid_steps_m={"pybullet": 0.02}
    )
    assert code == 0
    index = json.loads((out / "study.json").read_text())
    runs = ["pvc_tube_grid-skin-700", "pvc_tube_grid-skin-700-grid20mm"]
    assert index["runs"]["skin-700"] == runs
    assert index["grid_steps_m"] == {"mujoco": 0.04, "pybullet": 0.02}
    fine = pd.read_parquet(out / "pvc_tube_grid-skin-700-grid20mm" / "trials.parquet")
    assert set(fine["engine"]) == {"pybullet"} and sorted(set(fine["x_m"])) == [0.0, 0.02, 0.04]
    coarse = pd.read_parquet(out / "pvc_tube_grid-skin-700" / "trials.parquet")
    assert set(coarse["engine"]) == {"mujoco"} and sorted(set(coarse["x_m"])) == [0.0, 0.04]
    rows = skin_study.study_rows(out)
    steps = {(r.engine, r.setting): r.grid_step_m for r in rows.itertuples()}
    assert steps[("mujoco", "skin-700")] == 0.04 and steps[("pybullet", "skin-700")] == 0.02
    report = (out / skin_study.REPORT_FILE).read_text()
    assert "| mujoco (40 mm grid) |" in report and "| pybullet (20 mm grid) |" in report
    assert "Runs: `pvc_tube_grid-skin-700`, `pvc_tube_grid-skin-700-grid20mm`, " in report


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--engines", "mujoco", "--grid-step", "klampt=0.01"], "klampt is not among --engines"),
        (["--profile", "paper", "--grid-step", "klampt=0.013"], "power of two"),
        (["--stiffnesses", "1e9"], "needs a step below"),
    ],
)
def test_bad_skin_study_options_are_one_line_and_exit_2_writing_nothing(
    tmp_path, capsys, args, message
):
    from suctionbench.harness.cli import main

    out = tmp_path / "study"
    assert main(["skin-study", *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
    assert not out.exists()


def test_a_gain_panel_without_points_says_not_run_beside_one_with_them():
    from suctionbench.harness.scoring.report.fig_skin import draw_gains_vs_stiffness

    rows = pd.DataFrame(
        {"engine": ["mujoco", "mujoco"], "stiffness_n_per_m": [7900.0, float("inf")],
         "suction_gain_pct": [1.5, 3.0], "drag_gain_pct": [float("nan"), float("nan")]}
    )  # fmt: skip
    fig, note = draw_gains_vs_stiffness(rows)
    suction, drag = fig.axes
    assert note == ""
    assert suction.get_legend() is not None and not [t for t in suction.texts]
    assert drag.get_legend() is None and [t.get_text() for t in drag.texts] == ["not run"]
    empty = rows.assign(suction_gain_pct=float("nan"))
    assert draw_gains_vs_stiffness(empty)[1] == "not run"
