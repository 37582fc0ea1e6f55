"""The history of verdicts: its rows, and what moved between adjacent engine versions."""

from __future__ import annotations

import pandas as pd
import pytest
from check_runs import NO_SPEED, two_engine_table, write_single

from suctionbench.harness.scoring.check import check_run
from suctionbench.harness.scoring.history import (
    COLUMNS,
    HISTORY_PATH,
    append_history,
    history_rows,
    read_history,
    what_moved,
)

GAIN = "pvc_tube_grid.suction_gain_pct"


def _rows(tmp_path, name, version, suction_rows=4):
    run = write_single(tmp_path / name, two_engine_table(suction_rows, dart_version=version))
    return history_rows(check_run(run), machine="test machine", accepted_utc=f"t{version}")


def test_an_accepted_run_appends_one_tidy_row_per_claim_and_engine(tmp_path):
    rows = _rows(tmp_path, "a", "1.0")
    path = append_history(rows, tmp_path / "history" / "verdicts.csv")
    append_history(rows, path)
    table = read_history(path)
    assert list(table.columns) == list(COLUMNS)
    assert len(table) == 2 * len(rows)
    gain = table[(table["claim"] == GAIN) & (table["engine"] == "dart")].iloc[0]
    assert gain["verdict"] == "pass" and gain["engine_version"] == "1.0"
    assert gain["simulated"] == pytest.approx(100 * 5 / 15)


def test_what_moved_names_the_changed_verdicts_between_adjacent_versions(tmp_path):
    history = pd.concat(
        [
            _rows(tmp_path, "v1", "1.0", suction_rows=4),  # gain 33 %: holds 34 ± 20
            _rows(tmp_path, "v2", "1.1", suction_rows=4),
            _rows(tmp_path, "v3", "2.0", suction_rows=3),  # gain 0 %: fails
        ]
    )
    history["profile"] = "ci"
    moved = what_moved(history, "dart")
    changed = moved[moved["claim"] == GAIN]
    assert changed[["from_version", "to_version", "change"]].values.tolist() == [
        ["1.1", "2.0", "verdict"]
    ]
    assert what_moved(history, "mujoco").empty  # one version only


def test_accepting_into_another_file_leaves_the_shipped_history_alone(tmp_path):
    from suctionbench.harness.cli import main

    before = HISTORY_PATH.read_bytes() if HISTORY_PATH.exists() else None
    run = write_single(tmp_path / "run", two_engine_table())
    reason = f"--reason={next(iter(NO_SPEED))}=no speed column"
    assert (
        main(["check", str(run), "--accept", "--baseline-file", str(tmp_path / "b.json"), reason])
        == 0
    )
    assert (HISTORY_PATH.read_bytes() if HISTORY_PATH.exists() else None) == before


def test_what_moved_knows_the_rounding_noise_of_the_baseline_ensemble(tmp_path):
    history = pd.concat(
        [
            _rows(tmp_path, "v1", "1.0", suction_rows=4),  # gain 33 %
            _rows(tmp_path, "v2", "2.0", suction_rows=3),  # gain 0 %: fails
        ]
    )
    history["profile"] = "ci"
    plain = what_moved(history, "dart")
    assert plain[plain["claim"] == GAIN]["noise"].tolist() == [""]
    # an ensemble in which this verdict flipped, and whose spread covers the area's move
    baseline = {
        "sensitivity": {
            "spread_factor": 2.0,
            "verdicts": {GAIN: {"dart": {"pass": 2, "fail": 1}}},
            "metric_spread": {"pvc_tube_grid": {"dart": {"area_drag_suction_m2": 1.0}}},
        }
    }
    noisy = what_moved(history, "dart", baseline=baseline)
    assert noisy[noisy["claim"] == GAIN]["noise"].tolist() == ["unstable"]


def test_a_value_moves_only_beyond_the_ensembles_tolerance_too():
    row = dict.fromkeys(COLUMNS, "")
    row.update(profile="ci", engine="dart", claim=GAIN, metric="suction_gain_pct", verdict="pass")
    history = pd.DataFrame(
        [
            {**row, "engine_version": "1.0", "accepted_utc": "t1", "simulated": 20.0,
             "tolerance": 20.0},
            {**row, "engine_version": "2.0", "accepted_utc": "t2", "simulated": 45.0,
             "tolerance": 20.0},
        ]
    )  # fmt: skip
    assert what_moved(history, "dart")["change"].tolist() == ["value"]  # 25 > 20
    spread = {"pvc_tube_grid": {"dart": {"suction_gain_pct": 13.3}}}  # 2 x 13.3 = 26.6 > 25
    baseline = {"sensitivity": {"spread_factor": 2.0, "metric_spread": spread}}
    assert what_moved(history, "dart", baseline=baseline).empty


def _with_hand(run_dir, hand, contact="stiff"):
    import json

    info = json.loads((run_dir / "run.json").read_text())
    info["metadata"] = {"experiment": {"hand": hand, "contact": contact}}
    (run_dir / "run.json").write_text(json.dumps(info))
    return run_dir


def test_each_row_records_the_skin_its_experiment_ran_with(tmp_path):
    from suctionbench.harness.model.hand import HandMechanics

    default = HandMechanics.load().skin_stiffness_n_per_m
    hands = {
        "own": ({"skin": False}, None),
        "default": ({"skin": True}, default),
        "soft": ({"skin": True, "mechanics": {"skin_stiffness_n_per_m": 700.0}}, 700.0),
    }
    for name, (hand, expected) in hands.items():
        run = _with_hand(write_single(tmp_path / name, two_engine_table()), hand)
        rows = history_rows(check_run(run), machine="test machine", accepted_utc="t")
        assert set(rows["contact"]) == {"stiff"}
        skins = set(rows["skin_n_per_m"])
        assert skins == {expected}, name
    path = append_history(rows, tmp_path / "verdicts.csv")
    assert read_history(path)["skin_n_per_m"].tolist() == [700.0] * len(rows)


def test_a_history_written_before_the_skin_column_gains_it_empty_in_its_old_rows(tmp_path):
    rows = _rows(tmp_path, "a", "1.0")
    path = tmp_path / "verdicts.csv"
    rows.drop(columns="skin_n_per_m").to_csv(path, index=False, lineterminator="\n")
    before = path.read_text().splitlines()
    append_history(rows.assign(skin_n_per_m=7900.0), path)
    table = read_history(path)
    assert list(table.columns) == list(COLUMNS)
    assert len(table) == 2 * len(rows)
    assert table["skin_n_per_m"].isna().sum() == len(rows)
    assert (table["skin_n_per_m"].iloc[len(rows) :] == 7900.0).all()
    import csv

    after = list(csv.reader(path.read_text().splitlines()))
    column = after[0].index("skin_n_per_m")
    old_rows = [row[:column] + row[column + 1 :] for row in after[: len(before)]]
    assert old_rows == list(csv.reader(before))  # the old rows' text, every digit kept
