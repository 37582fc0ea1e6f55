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
    without, with_skin = result["without"], result["with"]
    assert without["skin_n_per_m"] is None and with_skin["skin_n_per_m"] == 7900.0
    assert without["profile"] == with_skin["profile"] == "quick"
    text = " ".join(doc.split())
    differ = len(without["paper_claims_engines_differ"])
    assert f"on {differ} of the {without['paper_claims']} paper-result claims" in text
    assert with_skin["paper_claims_engines_differ"] == []
    assert f"({result['elapsed_ratio']:.2f} and {result['cpu_ratio']:.2f} times)" in text
    assert f"{without['elapsed_s']:.0f} s elapsed and {without['cpu_s']:.0f} CPU-s" in text
    assert f"{with_skin['elapsed_s']:.0f} s and {with_skin['cpu_s']:.0f} CPU-s" in text
    held = {e: c["discriminating"] for e, c in with_skin["headline"].items()}
    assert set(held.values()) == {7} and "each of the three engines holds 7 paper results" in text
    shipped = {e: c["discriminating"] for e, c in without["headline"].items()}
    assert shipped == {"dart": 7, "mujoco": 20, "pybullet": 7}
    changed = {(r["claim"], r["engine"]) for r in result["changed"]}
    assert sum(e == "mujoco" for _, e in changed) == 10 and "ten of MuJoCo's" in text
    assert changed - {(c, "mujoco") for c, _ in changed} == {
        ("pvc_tube_grid.ray_30deg_suction_reach", "dart")
    }
