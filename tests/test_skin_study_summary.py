"""The skin study's summary (`bench/skin_study_summary.py`): its spreads and its table."""

from __future__ import annotations

from bench_scripts import load_bench


def _bench():
    return load_bench("skin_study_summary")


def _row(run, engine, k, step_m, suction, drag=5.0):
    return {
        "run": run, "engine": engine, "stiffness_n_per_m": k, "grid_step_m": step_m,
        "timestep_s": 5e-4, "suction_gain_pct": suction, "drag_gain_pct": drag, "trials": 10,
        "trial_wall_s": 12.0, "commit": "abc1234",
    }  # fmt: skip


SUMMARY = {
    "study": "skin-study-paper",
    "rows": [
        _row("pvc_tube_grid-rigid-grid10mm", "mujoco", None, 0.01, 3.0),
        _row("pvc_tube_grid-rigid-grid10mm", "dart", None, 0.01, 11.5),
        _row("pvc_tube_grid-skin-7900-grid10mm", "mujoco", 7900.0, 0.01, 4.2),
        _row("pvc_tube_grid-skin-7900-grid10mm", "dart", 7900.0, 0.01, 4.5),
        _row("pvc_tube_grid-skin-7900-grid10mm", "klampt", 7900.0, 0.01, None),
        _row("pvc_tube_grid-skin-700", "pybullet", 700.0, 0.005, 4.2),
    ],
}


def test_the_spread_of_a_run_is_its_largest_minus_its_smallest_scored_suction_gain():
    spreads = {s["run"]: s for s in _bench().spreads(SUMMARY)}
    assert set(spreads) == {"pvc_tube_grid-rigid-grid10mm", "pvc_tube_grid-skin-7900-grid10mm"}
    skin = spreads["pvc_tube_grid-skin-7900-grid10mm"]
    assert skin["spread_points"] == 0.3 and set(skin["gains_pct"]) == {"mujoco", "dart"}
    assert spreads["pvc_tube_grid-rigid-grid10mm"]["spread_points"] == 8.5


def test_the_sentences_name_the_skin_the_grid_step_and_the_two_ends_softest_first():
    sentences = _bench().spread_sentences(SUMMARY)
    assert sentences == [
        "With a 7900 N/m skin, PVC grid to 10 mm: the suction gain spreads 0.3 points across 2 "
        "engines (mujoco 4.2 % to dart 4.5 %).",
        "Without the skin, PVC grid to 10 mm: the suction gain spreads 8.5 points across 2 "
        "engines (mujoco 3.0 % to dart 11.5 %).",
    ]
    # by stiffness, not by the run directory's name ("…-20000-…" sorts before "…-7900-…")
    stiffer = [
        {**r, "run": r["run"].replace("7900", "20000"), "stiffness_n_per_m": 2e4}
        for r in SUMMARY["rows"]
        if r["run"] == "pvc_tube_grid-skin-7900-grid10mm"
    ]
    ordered = _bench().spread_sentences({**SUMMARY, "rows": SUMMARY["rows"] + stiffer})
    assert [s.split(",")[0] for s in ordered] == [
        "With a 7900 N/m skin", "With a 20000 N/m skin", "Without the skin"
    ]


def test_the_table_runs_from_the_softest_skin_to_none_and_marks_an_unscored_gain():
    lines = _bench().markdown_table(SUMMARY).splitlines()[2:]
    assert [line.split(" | ")[0] for line in lines] == ["| 700"] + ["| 7900"] * 3 + [
        "| none (rigid pad)"
    ] * 2
    assert "| klampt | 0.5 | - | 5.0 % | 10 | 12 |" in lines[2]
