"""`run` ends an acquisition experiment with its areas and a figure, even with no claims."""

from __future__ import annotations

from check_runs import PARAMS, two_engine_table, write_single

from suctionbench.harness.scoring.run_summary import REGIONS_FIGURE, acquisition_summary

USER = {**PARAMS, "kind": "acquisition", "conditions": ["no_hydro", "drag", "drag_suction"]}


def test_a_users_grid_gets_each_engines_areas_gains_and_the_regions_figure(tmp_path):
    table = two_engine_table(suction_rows=4)
    run = write_single(tmp_path / "mine", table, params=USER, experiment="my_grid")
    lines = acquisition_summary(run)
    by_engine = {line.split(":")[0].strip(): line for line in lines if line.startswith("  ")}
    assert set(by_engine) == {"mujoco", "dart"}
    # mirrored cells of 1 cm: 9, 15 and 20 cells of 1 cm² each (check_runs.pvc_table)
    assert "no_hydro 9 cm²; drag 15 cm²; drag_suction 20 cm²" in by_engine["mujoco"]
    assert "suction gain +33.3 %" in by_engine["mujoco"]
    assert (run / REGIONS_FIGURE).stat().st_size > 10_000
    assert lines[-1] == f"figure: {run / REGIONS_FIGURE}"


def test_another_kind_of_run_gets_no_region_summary(tmp_path):
    run = write_single(tmp_path / "mine", two_engine_table(), params={**USER, "kind": "friction"})
    assert acquisition_summary(run) == []
