"""The contact study (issue 13, point 4): its table, its spread sentence, region outlines, and
one real run of `suctionbench contact-study` at the ci profile."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from matplotlib.path import Path as MplPath

from suctionbench.harness.scoring.report.contact import (
    TABLE_COLUMNS,
    engines_with_same_settings,
    gain_spreads,
    probe_at,
    spread_sentence,
    study_table,
    table_markdown,
)
from suctionbench.harness.scoring.report.fig_contact import (
    draw_gain_vs_gap,
    draw_outlines,
    membership_grid,
    outline_lines,
)


def _probe(rows):
    return pd.DataFrame(
        rows,
        columns=["engine", "surface", "normal_force_n", "resting_gap_m",
                 "normal_stiffness_n_per_m", "outcome"],
    )  # fmt: skip


def _hand_table(gains_default, gains_matched, gaps_default, gaps_matched):
    probes = {
        "default": probe_at(_probe(
            [(e, "tube", 1.0, g, 1e5, "static") for e, g in gaps_default.items()]
        )),
        "matched": probe_at(_probe(
            [(e, "tube", 1.0, g, 1e5, "static") for e, g in gaps_matched.items()]
        )),
    }  # fmt: skip
    return study_table(probes, {"default": gains_default, "matched": gains_matched})


def test_probe_at_takes_the_surface_and_the_press_nearest_1n_per_engine():
    probe = _probe(
        [
            ("mujoco", "plate", 1.0, -1e-5, 1e5, "static"),
            ("mujoco", "tube", 0.5, -1e-5, 4e4, "static"),
            ("mujoco", "tube", 1.0, -2e-5, 5e4, "static"),
            ("pybullet", "tube", 2.0, -3e-5, 9e4, "moving"),
        ]
    )
    rows = probe_at(probe, "tube", 1.0)
    assert list(rows["engine"]) == ["mujoco", "pybullet"]
    assert rows["resting_gap_m"].tolist() == [-2e-5, -3e-5]
    assert rows["normal_stiffness_n_per_m"].tolist() == [5e4, 9e4]
    assert rows["normal_force_n"].tolist() == [1.0, 2.0]  # pybullet's only press is 2 N


def test_study_table_has_every_engine_with_nan_where_a_setting_lacks_it():
    table = _hand_table(
        {"mujoco": 20.0, "pybullet": -5.0},
        {"mujoco": 10.0},
        {"mujoco": -7.9e-4, "pybullet": -1e-5},
        {"mujoco": -2e-5, "pybullet": -2.1e-5},
    )
    assert tuple(table.columns) == TABLE_COLUMNS
    assert list(table["engine"]) == ["mujoco", "pybullet"]
    mj = table.iloc[0]
    assert (mj["gain_default_pct"], mj["gain_matched_pct"]) == (20.0, 10.0)
    assert (mj["gap_default_m"], mj["gap_matched_m"]) == (-7.9e-4, -2e-5)
    assert mj["stiffness_matched_n_per_m"] == 1e5
    assert math.isnan(table.iloc[1]["gain_matched_pct"])
    lines = table_markdown(table)
    assert lines[2] == "| mujoco | +20.0 | +10.0 | -0.7900 | -0.0200 | 1e+05 | 1e+05 |"
    assert lines[3].startswith("| pybullet | -5.0 | – | -0.0100 | -0.0210 |")


def test_spread_sentence_states_the_removed_and_remaining_points():
    table = _hand_table(
        {"mujoco": 40.0, "pybullet": 0.0, "dart": 10.0},
        {"mujoco": 25.0, "pybullet": 5.0, "dart": 10.0},
        {"mujoco": -8e-4, "pybullet": -1e-5, "dart": -2e-7},
        {"mujoco": -2e-5, "pybullet": -2.1e-5, "dart": -2e-7},
    )
    spreads = gain_spreads(table)
    assert spreads["gain_default"] == (40.0, "pybullet", "mujoco")
    assert spreads["gain_matched"] == (20.0, "pybullet", "mujoco")
    assert spreads["gap_default"][0] == pytest.approx(8e-4 - 2e-7)
    sentence = spread_sentence(table)
    assert "spreads 40.0 points with default contact (pybullet +0.0 % to mujoco +40.0 %)" in (
        sentence
    )
    assert "20.0 points with matched contact (pybullet +5.0 % to mujoco +25.0 %)" in sentence
    assert "removes 20.0 points (50 % of it) and 20.0 remain" in sentence
    assert "from 0.7998 mm to 0.0208 mm" in sentence


def test_spread_sentence_says_when_matching_widens_the_spread_and_who_is_left_out():
    table = _hand_table(
        {"mujoco": 10.0, "pybullet": 5.0, "klampt": 30.0},
        {"mujoco": 20.0, "pybullet": 0.0},
        {"mujoco": -8e-4, "pybullet": -1e-5},
        {"mujoco": -2e-5, "pybullet": -2.1e-5},
    )
    sentence = spread_sentence(table)
    assert sentence.startswith("Over mujoco, pybullet (klampt left out: no gain under both)")
    assert "spreads 5.0 points with default" in sentence
    assert "widens it by 15.0 points, to 20.0" in sentence


def test_spread_sentence_with_one_engine_says_there_is_no_spread():
    table = _hand_table({"mujoco": 10.0}, {"mujoco": 12.0}, {}, {})
    assert spread_sentence(table).startswith("No spread to compare")


def test_engines_the_matched_profile_leaves_at_their_defaults():
    matched = {"mujoco": {"contact_solref": (0.0053, 1.0)}, "pybullet": {"k": 1.0}}
    assert engines_with_same_settings(["dart", "mujoco", "klampt"], matched) == ["dart", "klampt"]


def _rectangle_cells(step=0.02):
    """A 6 x 5 lattice (x 0..10 cm, y 0..8 cm) with the region x in [2, 6] cm, y in [2, 4] cm."""
    xs, ys = np.arange(6) * step, np.arange(5) * step
    x, y = (a.ravel() for a in np.meshgrid(xs, ys, indexing="ij"))
    inside = (x > 0.01) & (x < 0.07) & (y > 0.01) & (y < 0.05)
    return pd.DataFrame({"x_m": x, "y_m": y, "in_region": inside})


def test_outline_of_a_rectangle_of_cells_encloses_exactly_those_cells():
    cells = _rectangle_cells()
    x, y, grid = membership_grid(cells, (0.02, 0.02), mirror_x=False)
    assert grid.shape == (5 + 2, 6 + 2)  # a ring of outside cells around the lattice
    assert grid.sum() == 3 * 2
    lines = outline_lines(x, y, grid)
    assert len(lines) == 1
    line = lines[0]
    # The contour runs half-way between inside and outside cells: on the cells' edges.
    assert line[:, 0].min() == pytest.approx(0.01) and line[:, 0].max() == pytest.approx(0.07)
    assert line[:, 1].min() == pytest.approx(0.01) and line[:, 1].max() == pytest.approx(0.05)
    path = MplPath(line)
    centres = cells[["x_m", "y_m"]].to_numpy()
    assert (path.contains_points(centres) == cells["in_region"].to_numpy()).all()


def test_mirrored_outline_spans_both_sides_of_x0():
    cells = pd.DataFrame(
        {"x_m": [0.0, 0.02, 0.04, 0.0, 0.02, 0.04], "y_m": [0.0, 0.0, 0.0, 0.02, 0.02, 0.02],
         "in_region": [True, True, False, True, False, False]}
    )  # fmt: skip
    x, y, grid = membership_grid(cells, (0.02, 0.02), mirror_x=True)
    assert grid.sum() == 2 + 1 + 1  # (0, 0), (+-2, 0), (0, 2)
    lines = outline_lines(x, y, grid)
    assert len(lines) == 1
    path = MplPath(lines[0])
    inside = [(-0.02, 0.0), (0.0, 0.0), (0.02, 0.0), (0.0, 0.02)]
    outside = [(-0.04, 0.0), (0.04, 0.0), (-0.02, 0.02), (0.02, 0.02)]
    assert path.contains_points(inside).all()
    assert not path.contains_points(outside).any()
    assert lines[0][:, 0].min() == pytest.approx(-0.03) and lines[0][:, 0].max() == (
        pytest.approx(0.03)
    )


def test_figures_draw_from_hand_made_tables():
    cells = _rectangle_cells()
    rows = []
    for engine in ("mujoco", "pybullet"):
        for condition in ("no_hydro", "drag", "drag_suction"):
            for c in cells.to_dict("records"):
                rows.append({"engine": engine, "condition": condition, "x_m": c["x_m"],
                             "y_m": c["y_m"], "success": bool(c["in_region"]),
                             "outcome": "power_grasp" if c["in_region"] else "missed"})  # fmt: skip
    grid = pd.DataFrame(rows)
    params = {"grid_step_m": 0.02, "mirror_x": True}
    fig, note = draw_outlines({"default": (grid, params), "matched": (grid, params)})
    assert note == ""
    # every engine x setting draws one contour set in each of the three condition panels
    assert [len(ax.collections) for ax in fig.axes] == [4, 4, 4]
    table = _hand_table(
        {"mujoco": 20.0, "pybullet": -5.0}, {"mujoco": 10.0, "pybullet": 0.0},
        {"mujoco": -7.9e-4, "pybullet": -1e-5}, {"mujoco": -2e-5, "pybullet": -2.1e-5},
    )  # fmt: skip
    fig, note = draw_gain_vs_gap(table, "tube")
    assert note == ""
    assert len(fig.axes[0].get_lines()) == 4 + 1  # 2 engines x 2 settings, and the x = 0 line


def test_spread_sentence_when_matching_brings_every_engine_to_one_gain():
    table = _hand_table(
        {"mujoco": 13.3, "pybullet": 0.0}, {"mujoco": 0.0, "pybullet": 0.0},
        {"mujoco": -1.4286e-3, "pybullet": -1.09e-5}, {"mujoco": -2.01e-5, "pybullet": -2.1e-5},
    )  # fmt: skip
    sentence = spread_sentence(table)
    assert "0.0 points with matched contact (every engine +0.0 %)" in sentence
    assert "removes 13.3 points (100 % of it) and 0.0 remain" in sentence


@pytest.mark.slow
def test_contact_study_at_the_ci_profile_in_mujoco_and_pybullet(tmp_path, capsys):
    """The whole study, real engines (about 100 s on one core): four runs, the report, resume."""
    from suctionbench.adapters.contact_profiles import MATCHED_GAP_TOLERANCE_M
    from suctionbench.harness.cli import main
    from suctionbench.harness.contact_study import (
        GAIN_FIGURE,
        OUTLINE_FIGURE,
        REPORT_FILE,
        study_data,
    )

    out = tmp_path / "study"
    argv = ["contact-study", "--profile", "ci", "--engines", "mujoco,pybullet", "--workers", "1",
            "--out", str(out)]  # fmt: skip
    assert main(argv) == 0
    for sub in ("contact_compliance-default", "contact_compliance-matched",
                "pvc_tube_grid-default", "pvc_tube_grid-matched"):  # fmt: skip
        assert (out / sub / "trials.parquet").is_file()
    assert (out / "figures" / GAIN_FIGURE).stat().st_size > 10_000
    assert (out / "figures" / OUTLINE_FIGURE).stat().st_size > 10_000
    table, probes, grids = study_data(out)
    assert list(table["engine"]) == ["mujoco", "pybullet"]
    assert np.isfinite(table[["gain_default_pct", "gain_matched_pct"]].to_numpy()).all()
    # MuJoCo's default soft contact sinks the pad over a millimetre into the tube at 1 N; the
    # matched profile puts both engines' pads within the gap tolerance of 20 um deep.
    mujoco = table.set_index("engine").loc["mujoco"]
    assert mujoco["gap_default_m"] < -1e-3
    gaps = table["gap_matched_m"].to_numpy()
    assert np.all(np.abs(gaps + 2e-5) < MATCHED_GAP_TOLERANCE_M)
    report = (out / REPORT_FILE).read_text()
    assert spread_sentence(table) in report
    assert table_markdown(table)[2] in report
    # The same command again resumes every trial.
    capsys.readouterr()
    assert main(argv) == 0
    err = capsys.readouterr().err
    assert err.count("(0 new, ") == 4
