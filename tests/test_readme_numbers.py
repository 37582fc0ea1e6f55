"""The numbers the README states about results are the committed ones."""

from __future__ import annotations

import json
import re

import pytest

from suctionbench.harness.paths import BASELINES_DIR, REPO_DIR

README = (REPO_DIR / "README.md").read_text(encoding="utf-8")
ENGINES = {"MuJoCo": "mujoco", "PyBullet": "pybullet", "DART": "dart"}


def _table_rows() -> dict[str, list[str]]:
    start = README.index("<!-- generated from results/baselines/quick.json, ci.json and paper.json")
    rows = {}
    for line in README[start:].splitlines()[1:]:
        if not line.startswith("|"):
            if rows:
                break
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        if cells[0] in ENGINES:
            rows[ENGINES[cells[0]]] = cells[1:]
    return rows


def _held_and_discriminating(baseline, engine: str) -> int:
    return sum(
        1
        for claim, per_engine in baseline["discriminating"].items()
        if per_engine.get(engine) is True and (engine, claim) not in _unstable(baseline)
    )


def test_the_quick_start_is_two_commands():
    block = README.split("## Quick start", 1)[1].split("```", 2)[1]
    commands = [line.split("#")[0].strip() for line in block.strip().splitlines()]
    assert commands == ["make reproduce", "make test"]


@pytest.mark.parametrize("engine", sorted(ENGINES.values()))
def test_the_result_table_is_the_quick_ci_and_paper_baselines(engine):
    quick, ci, paper = (
        json.loads((BASELINES_DIR / f"{profile}.json").read_text(encoding="utf-8"))
        for profile in ("quick", "ci", "paper")
    )
    suction, drag, held = _table_rows()[engine]
    gains = [baseline["metrics"]["pvc_tube_grid"][engine] for baseline in (quick, paper)]
    assert suction == " / ".join(f"{m['suction_gain_pct']:.1f} %" for m in gains)
    assert drag == " / ".join(f"{m['drag_gain_pct']:.1f} %" for m in gains)
    counts = [_held_and_discriminating(baseline, engine) for baseline in (quick, ci, paper)]
    assert held == " / ".join(str(c) for c in counts)


def _unstable(baseline) -> set[tuple[str, str]]:
    flips = (baseline.get("sensitivity") or {}).get("verdicts", {})
    return {(engine, claim) for claim, per in flips.items() for engine in per}


def test_the_paper_profile_gains_are_those_of_the_contact_study():
    text = " ".join(README.split())
    sentence = text.split("at the paper's 5 mm the suction gain reads", 1)[1].split(";", 1)[0]
    study = (REPO_DIR / "docs" / "contact_compliance.md").read_text(encoding="utf-8")
    pairs = re.findall(r"([\d.]+) % in (MuJoCo|Klamp't|DART|PyBullet)", " ".join(sentence.split()))
    assert len(pairs) == 4
    for value, engine in pairs:
        row = {"MuJoCo": "mujoco", "Klamp't": "klampt", "DART": "dart", "PyBullet": "pybullet"}
        assert re.search(rf"\| {row[engine]} \| \+{re.escape(value)} \|", study), (engine, value)


DRIFT_SWEPT_UNTIL_UTC = "2026-12-25T04:27:19Z"
"""The last row of the committed MuJoCo release sweep in `results/history/verdicts.csv`."""


def test_the_drift_table_and_its_sentences_are_the_committed_history():
    import pandas as pd

    from suctionbench.harness.scoring.history import HISTORY_PATH, read_history, what_moved

    drift = " ".join((REPO_DIR / "docs" / "drift.md").read_text(encoding="utf-8").split())
    assert f"bench/drift_tables.py --until {DRIFT_SWEPT_UNTIL_UTC}" in drift
    history = read_history(HISTORY_PATH)
    history = history[history["accepted_utc"] <= DRIFT_SWEPT_UNTIL_UTC]
    baseline = json.loads((BASELINES_DIR / "ci.json").read_text(encoding="utf-8"))
    moved = what_moved(history, "mujoco", "ci", baseline)
    committed = pd.read_csv(REPO_DIR / "results/history/drift/mujoco_moved.csv", dtype=str)
    assert committed["claim"].tolist() == moved["claim"].tolist()
    assert committed["change"].tolist() == moved["change"].tolist()
    assert not set(moved["to_version"]) & {"4.1.0", "4.2.0"}  # "no verdict and no value"
    # docs/drift.md reads the CI profile's history; other profiles' acceptances are not drift
    ci_rows = history[history["profile"] == "ci"]
    rows = ci_rows[(ci_rows["engine"] == "mujoco") & (ci_rows["claim"] != "*")]
    latest = rows.sort_values("accepted_utc").groupby(["engine_version", "claim"]).tail(1)
    verdict = latest.pivot(index="claim", columns="engine_version", values="verdict")
    gained = ((verdict["3.3.7"] == "fail") & (verdict["4.0.1"] == "pass")).sum()
    assert f"3.3.7 fails {gained} claims that 4.0.1 passes" in drift
    passing = (verdict == "pass").sum()
    assert (
        "37 under 3.3.7, 49 under 3.17.0, 53 under 4.0.1, 4.1.0 and 4.2.0"
        in drift
    )
    assert passing.to_dict() == {"3.17.0": 49, "3.3.7": 37, "4.0.1": 53, "4.1.0": 53, "4.2.0": 53}
    value = latest.pivot(index="claim", columns="engine_version", values="simulated")
    suction = value.loc["pvc_tube_grid.suction_gain_pct"].astype(float)
    drag = value.loc["pvc_tube_grid.drag_gain_pct"].astype(float)
    assert f"PVC suction gain rises {suction['3.3.7']:.1f} → {suction['3.17.0']:.1f} %" in drift
    later = ["3.17.0", "4.0.1", "4.1.0", "4.2.0"]
    assert suction[later].nunique() == 1 and drag[later].nunique() == 1
    assert f"suction {suction['4.0.1']:.1f} % and drag {drag['4.0.1']:.0f} % from 3.17.0" in drift


BASELINES_README = " ".join((BASELINES_DIR / "README.md").read_text(encoding="utf-8").split())


def _held_out(profile: str) -> tuple[dict, str]:
    """The held-out measurement of a committed baseline, and its counts as prose quotes them."""
    baseline = json.loads((BASELINES_DIR / f"{profile}.json").read_text(encoding="utf-8"))
    held = baseline["sensitivity"]["held_out"]
    counts = [str(c) for c in held["counts"]]
    return held, ", ".join(counts[:-1]) + " and " + counts[-1]


def test_the_baselines_readme_quotes_the_held_out_members_of_ci_json():
    held, quoted = _held_out("ci")
    text = BASELINES_README
    assert f"fails {quoted} of the {held['rows_at_stake']:.0f} rows at stake" in text
    rate, allowance = held["rate"], held["allowance"]
    assert f"A mean of {rate:.2f} gives a whole run an allowance of {allowance} rows" in text


def test_the_baselines_readme_quotes_the_held_out_members_of_quick_json():
    held, quoted = _held_out("quick")
    text = BASELINES_README.split("### The quick baseline", 1)[1]
    assert f"fail {quoted} of the {held['rows_at_stake']:.0f} rows at stake" in text
    assert f"mean of {held['rate']:.2f} gives a whole quick run an allowance of" in text
    assert f"an allowance of {held['allowance']} rows" in text


def test_the_baselines_readme_quotes_the_held_out_member_of_paper_json():
    baseline = json.loads((BASELINES_DIR / "paper.json").read_text(encoding="utf-8"))
    held = baseline["sensitivity"]["held_out"]
    text = BASELINES_README.split("### The paper baseline", 1)[1].split("##", 1)[0]
    assert held["members"] == 1 and "one perturbed member" in text
    assert f"fails {held['counts'][0]} of the {held['rows_at_stake']:.0f} rows at stake" in text
    assert f"A mean of {held['rate']:.2f} gives a whole paper run an allowance of" in text
    assert f"an allowance of {held['allowance']} rows" in text
    flips = baseline["sensitivity"]["verdicts"]
    assert sum(len(per) for per in flips.values()) == 2 and "Two verdicts flip" in text
    moved = sum(
        len(v) for per in baseline["sensitivity"]["metric_spread"].values() for v in per.values()
    )
    assert f"{moved} metric × engine values move" in text
    count = len(baseline["expected_failures"])
    assert f"Each of its {count} expected failures" in " ".join(text.split())


def _five_mm_gains(text: str, lead: str) -> list[tuple[str, str]]:
    sentence = " ".join(text.split()).split(lead, 1)[1].split("(paper", 1)[0].split(";", 1)[0]
    return re.findall(r"([\d.]+) % in (MuJoCo|Klamp't|DART|PyBullet)", sentence)


def test_the_engine_findings_quote_the_contact_studys_5_mm_gains():
    findings = (REPO_DIR / "docs" / "engine_findings.md").read_text(encoding="utf-8")
    readme_pairs = _five_mm_gains(README, "at the paper's 5 mm the suction gain reads")
    findings_pairs = _five_mm_gains(findings, "At the paper's 5 mm grid the PVC suction gain is")
    assert len(findings_pairs) == 4
    assert sorted(findings_pairs) == sorted(readme_pairs)


def test_the_readme_example_is_the_shipped_experiment():
    import yaml

    block = README.split("```yaml", 1)[1].split("```", 1)[0]
    shipped = REPO_DIR / "experiments" / "examples" / "light_sphere.yaml"
    assert yaml.safe_load(block) == yaml.safe_load(shipped.read_text(encoding="utf-8"))


def _timings_table():
    """`bench/timings_table.py` (a script, not a package module)."""
    from bench_scripts import load_bench

    return load_bench("timings_table")


def test_the_timings_table_is_the_committed_measurements():
    module = _timings_table()
    data = json.loads((REPO_DIR / "results" / "bench" / "timings.json").read_text("utf-8"))
    assert {"make reproduce"} <= {run["command"] for run in data["runs"]}
    marker = "<!-- generated from results/bench/timings.json"
    block = README.split(marker, 1)[1].split("\n", 1)[1]
    rendered = module.render(data)
    assert block[: len(rendered)] == rendered
    assert block[len(rendered) : len(rendered) + 2] == "\n\n"


def test_a_time_log_gives_the_elapsed_and_cpu_seconds(tmp_path):
    module = _timings_table()
    log = (
        "\tUser time (seconds): 6000.50\n\tSystem time (seconds): 297.50\n"
        "\tElapsed (wall clock) time (h:mm:ss or m:ss): 55:12.67\n"
    )
    assert module.parse_time_log(log) == (3312.67, 6298.0)
    hours = log.replace("55:12.67", "1:02:03")
    assert module.parse_time_log(hours)[0] == 3723.0


def test_the_share_of_successes_starting_inside_the_hand_is_the_committed_survey():
    survey = json.loads(
        (REPO_DIR / "results" / "bench" / "start_overlap_paper.json").read_text(encoding="utf-8")
    )
    pvc = next(e for e in survey["experiments"] if e["experiment"] == "pvc_tube_grid")["engines"]
    share = {
        engine: round(100 * r["successes_starting_inside"] / r["successes"])
        for engine, r in pvc.items()
    }
    text = " ".join(README.split())
    expected = (
        f"such starts made {share['dart']} % of DART's successful PVC trials in the paper "
        f"profile, {share['mujoco']} % of MuJoCo's and {share['pybullet']} % of PyBullet's"
    )
    assert expected in text


def _skin_study_gains(stiffness_n_per_m: float | None) -> tuple[dict[str, float], str, float]:
    """The committed skin study's 1 cm suction gains at one setting, the README's way of
    listing MuJoCo's, PyBullet's and DART's, and the engines' spread."""
    summary = json.loads(
        (REPO_DIR / "results" / "bench" / "skin_study_paper.json").read_text(encoding="utf-8")
    )
    gains = {
        r["engine"]: r["suction_gain_pct"]
        for r in summary["rows"]
        if r["stiffness_n_per_m"] == stiffness_n_per_m and r["grid_step_m"] == 0.01
    }
    names = {"mujoco": "MuJoCo", "pybullet": "PyBullet", "dart": "DART"}
    listed = ", ".join(f"{names[e]} {gains[e]:.1f} %" for e in names)
    return gains, listed, max(gains.values()) - min(gains.values())


def test_the_default_skin_spread_is_the_committed_skin_study():
    gains, listed, spread = _skin_study_gains(7900.0)
    assert set(gains) == {"mujoco", "pybullet", "dart", "klampt"}
    summary = json.loads(
        (REPO_DIR / "results" / "bench" / "skin_study_paper.json").read_text(encoding="utf-8")
    )
    assert {r["grid_step_m"] for r in summary["rows"] if r["stiffness_n_per_m"] == 7900.0} == {0.01}
    text = " ".join(README.split())
    assert (
        f"reads {listed} and Klamp't {gains['klampt']:.1f} %, a spread of {spread:.1f} points "
        "across the four engines" in text
    )
    default = [
        json.loads((BASELINES_DIR / "paper.json").read_text(encoding="utf-8"))["metrics"][
            "pvc_tube_grid"
        ][e]["suction_gain_pct"]
        for e in ("mujoco", "pybullet", "dart")
    ]
    assert f"against {max(default) - min(default):.1f} points across the three default" in text


def test_the_stiff_contact_spread_without_the_skin_is_the_committed_skin_study():
    gains, listed, spread = _skin_study_gains(None)
    assert set(gains) == {"mujoco", "pybullet", "dart", "klampt"}
    assert (
        f"gain reads {listed} and Klamp't {gains['klampt']:.1f} %, a spread of {spread:.1f} points."
        in " ".join(README.split())
    )


def test_the_readme_quotes_the_whole_reproduction_with_the_skin():
    result = json.loads(
        (REPO_DIR / "results" / "bench" / "skin_reproduce_quick.json").read_text(encoding="utf-8")
    )
    shipped = result["reference"]
    stiff, skin = result["variants"]
    assert skin["skin_n_per_m"] == 7900.0 and skin["paper_claims_engines_differ"] == []
    text = " ".join(README.split())
    assert (
        f"reach the same verdict on all {skin['paper_claims']} paper-result claims (they "
        f"differ on {len(shipped['paper_claims_engines_differ'])} as shipped" in text
    )
    assert f"in {skin['elapsed_ratio']:.2f} times the time" in text
    assert (
        f"stiff contacts alone (`--contact stiff`) they differ on "
        f"{len(stiff['paper_claims_engines_differ'])}, in {stiff['elapsed_ratio']:.2f} times"
        in text
    )


def test_no_skin_stiffness_moves_an_engines_gain_past_two_cell_pairs_nor_to_the_paper():
    summary = json.loads(
        (REPO_DIR / "results" / "bench" / "skin_study_paper.json").read_text(encoding="utf-8")
    )
    rows = [r for r in summary["rows"] if r["grid_step_m"] == 0.01]
    assert {r["stiffness_n_per_m"] for r in rows} == {700.0, 2000.0, 7900.0, 2e4, 1e5, None}
    cell_pair_pct = 1.5  # one mirrored 1 cm cell pair of the ~133 cm² drag region
    for engine in ("mujoco", "pybullet", "dart", "klampt"):
        gains = [r["suction_gain_pct"] for r in rows if r["engine"] == engine]
        assert len(gains) == 6 and max(gains) < 34.0
        assert (max(gains) - min(gains)) / cell_pair_pct < 2.1, engine
    text = " ".join(README.split())
    assert "no engine's gain moves by more than about two cell pairs, and none reaches" in text


def test_klampts_cost_is_the_committed_one_engine_timings():
    data = json.loads((REPO_DIR / "results" / "bench" / "timings.json").read_text("utf-8"))
    cpu = {
        run["command"].rsplit(" ", 1)[1]: run["cpu_s"]
        for run in data["runs"]
        if run["command"].startswith("suctionbench run experiments/pvc_tube_grid.yaml")
    }
    assert set(cpu) == {"mujoco", "pybullet", "dart", "klampt"}
    assert {r["commit"] for r in data["runs"] if "pvc_tube_grid.yaml" in r["command"]} == {
        "2b0c78c"
    }
    text = " ".join(README.split())
    assert (
        f"it takes {cpu['klampt'] / cpu['dart']:.1f} times DART's CPU-seconds and "
        f"{cpu['klampt'] / cpu['mujoco']:.0f} times MuJoCo's" in text
    )
