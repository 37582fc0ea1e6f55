"""The tables `docs/measurements.md` generates from committed bench results are those results."""

from __future__ import annotations

import json

import pytest
from bench_scripts import load_bench

from suctionbench.harness.paths import REPO_DIR

DOC = (REPO_DIR / "docs" / "measurements.md").read_text(encoding="utf-8")
BENCH_RESULTS = REPO_DIR / "results" / "bench"


def _bench(name: str):
    return load_bench(name)


def _table_after(marker: str) -> str:
    lines = DOC[DOC.index(marker) :].splitlines()[1:]
    start = next(i for i, line in enumerate(lines) if line.startswith("|"))
    end = next((i for i in range(start, len(lines)) if not lines[i].startswith("|")), len(lines))
    return "\n".join(lines[start:end])


EARLY_END_RESULTS = sorted(p.name for p in BENCH_RESULTS.glob("early_end_*.json"))


def test_the_early_end_bench_results_are_committed():
    assert "early_end_ci.json" in EARLY_END_RESULTS


@pytest.mark.parametrize("result", EARLY_END_RESULTS)
def test_the_early_end_tables_are_the_committed_bench_results(result):
    summary = json.loads((BENCH_RESULTS / result).read_text(encoding="utf-8"))
    table = _table_after(f"<!-- generated from results/bench/{result}")
    assert table == _bench("early_end_identity").markdown_table(summary)


def test_the_paper_profile_tables_are_the_committed_measurement():
    doc = (REPO_DIR / "docs" / "paper_profile.md").read_text(encoding="utf-8")
    marker = "<!-- generated from results/bench/paper_profile.json"
    data = json.loads((BENCH_RESULTS / "paper_profile.json").read_text(encoding="utf-8"))
    block = doc[doc.index(marker) :].split("\n", 1)[1]
    rendered = _bench("paper_profile").render(data)
    assert block.startswith(rendered + "\n"), "docs/paper_profile.md: rerun bench/paper_profile.py"
    engines = {t["engine"] for t in data["trials"]}
    assert {"mujoco", "pybullet", "dart"} <= engines  # the whole profile, every default engine


def test_the_skin_tables_are_the_committed_measurement():
    doc = (REPO_DIR / "docs" / "skin.md").read_text(encoding="utf-8")
    marker = "<!-- generated from results/bench/skin_mechanism.json"
    rows = json.loads((BENCH_RESULTS / "skin_mechanism.json").read_text(encoding="utf-8"))["rows"]
    block = doc[doc.index(marker) :].split("\n", 1)[1]
    assert block.startswith(_bench("skin_mechanism").render(rows) + "\n")
    press = {
        (r["engine"], r["mechanism"], r["damping_ratio"]): r for r in rows if r["case"] == "press"
    }
    for engine in ("mujoco", "pybullet", "dart", "klampt"):  # the shipped mechanism is exact
        assert abs(press[(engine, "harness", 0.1)]["ratio"] - 1.0) < 1e-3
    assert press[("dart", "native", 1.0)]["ratio"] > 3.0  # the prose's "3.2-4.5 times"
    assert abs(press[("pybullet", "native", 1.0)]["ratio"] - 0.79) < 0.01  # "only 79 % of F / k"
    probe = [r for r in rows if r["case"] == "probe"]
    stiffness = [r["probe_stiffness_n_per_m"] for r in probe]
    assert len(probe) == 24 and all(r["outcome"] == "static" for r in probe)
    assert (max(stiffness) - min(stiffness)) / max(stiffness) < 0.10  # the probe agrees
    off = [r for r in probe if abs(r["resting_gap_mm"]) > 0.011]
    assert {(r["engine"], r["surface"]) for r in off} == {("klampt", "tube")}  # its facets
    assert all(abs(r["resting_gap_mm"] - 0.0579) < 5e-4 for r in off)


@pytest.mark.parametrize("profile", ["ci", "paper"])
def test_the_start_overlap_tables_are_the_committed_survey(profile):
    result = json.loads((BENCH_RESULTS / f"start_overlap_{profile}.json").read_text("utf-8"))
    table = _table_after(f"<!-- generated from results/bench/start_overlap_{profile}.json")
    assert table == _bench("start_overlap").markdown_table(result["experiments"])
    pvc = next(e for e in result["experiments"] if e["experiment"] == "pvc_tube_grid")
    assert set(pvc["engines"]) == {"mujoco", "pybullet", "dart"}


def test_the_skin_timestep_halving_table_is_the_committed_measurement(monkeypatch):
    monkeypatch.syspath_prepend(str(REPO_DIR / "bench"))  # the bench imports variant_runs
    doc = (REPO_DIR / "docs" / "skin.md").read_text(encoding="utf-8")
    marker = "<!-- generated from results/bench/timestep_convergence_skin.json"
    path = BENCH_RESULTS / "timestep_convergence_skin.json"
    data = json.loads(path.read_text(encoding="utf-8"))
    lines = doc[doc.index(marker) :].splitlines()[1:]
    start = next(i for i, line in enumerate(lines) if line.startswith("|"))
    end = next((i for i in range(start, len(lines)) if not lines[i].startswith("|")), len(lines))
    assert "\n".join(lines[start:end]) == _bench("timestep_convergence").markdown_table(data)
    assert data["skin"] is True
    assert {r["engine"] for r in data["results"]} == {"mujoco", "pybullet", "dart", "klampt"}


def test_the_quick_profile_time_budget_is_the_committed_run():
    data = json.loads((BENCH_RESULTS / "trial_time_budget_quick.json").read_text(encoding="utf-8"))
    table = _table_after("<!-- generated from results/bench/trial_time_budget_quick.json")
    assert table == _bench("trial_time_budget").markdown_table(data)
    dart_grasps = data["grasp_outcomes"]["dart"]["power_grasp"]
    assert (dart_grasps["trials"], round(dart_grasps["wall_s"])) == (169, 614)
    assert "DART's 169 power\ngrasps alone take 614 s" in DOC


def test_the_skin_study_table_is_the_committed_summary():
    doc = (REPO_DIR / "docs" / "skin.md").read_text(encoding="utf-8")
    summary = json.loads((BENCH_RESULTS / "skin_study_paper.json").read_text(encoding="utf-8"))
    bench = _bench("skin_study_summary")
    block = doc[doc.index("<!-- generated from results/bench/skin_study_paper.json") :]
    block = block.split("\n", 1)[1]
    expected = bench.markdown_table(summary) + "\n\n"
    expected += "\n".join(f"- {s}" for s in bench.spread_sentences(summary)) + "\n"
    assert block.startswith(expected), "docs/skin.md: rerun bench/skin_study_summary.py --table"


def test_the_whole_reproduction_with_the_skin_is_the_committed_comparison():
    doc = (REPO_DIR / "docs" / "skin.md").read_text(encoding="utf-8")
    result = json.loads((BENCH_RESULTS / "skin_reproduce_quick.json").read_text(encoding="utf-8"))
    bench = _bench("skin_reproduce")
    marker = "<!-- generated from results/bench/skin_reproduce_quick.json"
    block = doc[doc.index(marker) :].split("\n", 1)[1]
    assert block.startswith(bench.markdown_tables(result)), "rerun bench/skin_reproduce.py"
    shipped = result["reference"]
    stiff, skin = result["variants"]
    assert (shipped["contact"], shipped["skin_n_per_m"]) == ("default", None)
    assert (stiff["contact"], stiff["skin_n_per_m"]) == ("stiff", None)
    assert (skin["contact"], skin["skin_n_per_m"]) == ("stiff", 7900.0)
    assert {shipped["profile"], stiff["profile"], skin["profile"]} == {"quick"}
    text = " ".join(doc.split())
    differ = [len(r["paper_claims_engines_differ"]) for r in (shipped, stiff, skin)]
    assert differ == [10, 1, 0]
    assert (
        f"different verdicts on {differ[0]} of the {shipped['paper_claims']} paper-result claims;"
        f" on the stiff contact alone on {differ[1]}" in text
    )
    assert stiff["paper_claims_engines_differ"] == ["pvc_tube_grid.ray_30deg_suction_reach"]
    assert f"with the skin on {differ[2]}." in text
    assert f"The stiff contact takes {stiff['elapsed_ratio']:.2f} times" in text
    ratios = f"{skin['elapsed_ratio']:.2f} times ({skin['cpu_ratio']:.2f} times the CPU)"
    assert f"the skin {ratios}" in text
    for run in (stiff, skin):
        assert {c["discriminating"] for c in run["headline"].values()} == {7}
        paper = [r for r in run["changed"] if r["evidence"] == "paper_result"]
        assert {r["engine"] for r in paper} <= {"mujoco", "dart"}
        assert all(r["reference"]["verdict"] == "pass" for r in paper)
    assert "each engine holds 7 paper results that fail under their control" in text
    shipped_held = {e: c["discriminating"] for e, c in shipped["headline"].items()}
    assert shipped_held == {"dart": 7, "mujoco": 20, "pybullet": 7}
    fidelity = {r["claim"] for r in stiff["changed"] if r["evidence"] == "engine_fidelity"}
    assert len(fidelity) == 3 and "moves three of its Table I fidelity rows" in text


def test_the_heavy_pad_paragraph_is_the_committed_bench():
    doc = " ".join((REPO_DIR / "docs" / "skin.md").read_text(encoding="utf-8").split())
    result = json.loads((BENCH_RESULTS / "skin_pad_mass.json").read_text(encoding="utf-8"))
    assert result["densities_kgm3"] == [1100.0, 3950.0] and result["steps_s"] == [5e-4, 1e-3]
    rows = {r["engine"]: r for r in result["results"]}
    m, p, d = rows["mujoco"], rows["pybullet"], rows["dart"]
    assert (
        f"changes {m['outcome_flips']} of {m['in_both']} outcomes in MuJoCo, "
        f"{p['outcome_flips']} of {p['in_both']} in PyBullet and "
        f"{d['outcome_flips']} of {d['in_both']} in DART" in doc
    )
    shares = [r["outcome_flips"] / r["in_both"] for r in rows.values()]
    assert f"({100 * min(shares):.0f}-{100 * max(shares):.0f} % of the trials" in doc
    for r in rows.values():  # "halves the trials' time"
        assert 0.3 < r["wall_s_heavy_1ms"] / r["wall_s_silicone_500us"] < 0.6


def test_the_skin_timestep_halving_paragraph_is_the_committed_grid_and_ray_split():
    doc = " ".join((REPO_DIR / "docs" / "skin.md").read_text(encoding="utf-8").split())
    data = json.loads((BENCH_RESULTS / "timestep_convergence_skin.json").read_text("utf-8"))
    rows = {r["engine"]: r for r in data["results"]}
    grid = {e: (r["grid_outcome_flips"], r["grid_common"]) for e, r in rows.items()}
    assert grid == {"mujoco": (0, 60), "dart": (0, 60), "pybullet": (1, 60), "klampt": (1, 60)}
    assert "0 of 60 outcomes in MuJoCo and DART and 1 of 60 in PyBullet and Klamp't" in doc
    moved = {e: [abs(m["brackets_moved"]) for m in r["rays"]] for e, r in rows.items()}
    assert all(len(m) == 6 for m in moved.values())
    assert all(max(moved[e]) <= 1 for e in ("mujoco", "dart", "klampt"))
    assert sorted(moved["pybullet"])[-2:] == [1.0, 2.0]
    assert "one of PyBullet's six by two (its 12° reach with drag and suction, 96.25" in doc
    brackets = {m["bracket_m"] for r in rows.values() for m in r["rays"]}
    assert brackets == {0.00125}
