"""bench/skin_reproduce.py: the rows whose verdict a variant changes, and the time ratios."""

from __future__ import annotations

import pytest
from bench_scripts import load_bench


def _bench():
    return load_bench("skin_reproduce")


def _fake_runs(monkeypatch, bench, runs):
    monkeypatch.setattr(bench, "run_summary", lambda path, log: runs[path.name])


def test_compare_lists_only_the_changed_verdicts_and_the_time_ratios(monkeypatch, tmp_path):
    bench = _bench()
    shipped = {"x@mujoco": ("pass", 44.4, "paper_result"), "y@dart": ("fail", 0.0, "paper_result")}
    skinned = {"x@mujoco": ("fail", 0.0, "paper_result"), "y@dart": ("fail", 0.0, "paper_result")}
    _fake_runs(
        monkeypatch,
        bench,
        {
            "a": ({"profile": "quick", "elapsed_s": 500.0, "cpu_s": 1000.0}, shipped),
            "b": ({"profile": "quick", "elapsed_s": 1000.0, "cpu_s": 1980.0}, skinned),
            "c": ({"profile": "quick", "elapsed_s": 510.0, "cpu_s": 1010.0}, shipped),
        },
    )
    result = bench.compare([tmp_path / "a", tmp_path / "b", tmp_path / "c"])
    skin, same = result["variants"]
    assert [(r["claim"], r["engine"]) for r in skin["changed"]] == [("x", "mujoco")]
    assert skin["changed"][0]["reference"] == {"verdict": "pass", "simulated": 44.4}
    assert skin["changed"][0]["variant"] == {"verdict": "fail", "simulated": 0.0}
    assert skin["elapsed_ratio"] == 2.0 and skin["cpu_ratio"] == 1.98
    assert same["changed"] == [] and same["elapsed_ratio"] == 1.02


def test_compare_refuses_runs_of_two_profiles_or_a_log_short(monkeypatch, tmp_path):
    bench = _bench()
    runs = {"a": ({"profile": "quick"}, {}), "b": ({"profile": "paper"}, {})}
    _fake_runs(monkeypatch, bench, runs)
    with pytest.raises(SystemExit, match="several profiles: paper, quick"):
        bench.compare([tmp_path / "a", tmp_path / "b"])
    with pytest.raises(SystemExit, match="2 runs but 1 time logs"):
        bench.compare([tmp_path / "a", tmp_path / "b"], [tmp_path / "a.log"])


def test_a_setting_is_named_by_its_skin_or_its_contact():
    bench = _bench()
    assert bench.label("default", None) == "as shipped"
    assert bench.label("stiff", None) == "stiff contact"
    assert bench.label("stiff", 7900.0) == "skin 7900 N/m"


def test_the_time_log_gives_elapsed_and_cpu_seconds(tmp_path):
    log = tmp_path / "time.log"
    log.write_text(
        "\tUser time (seconds): 1948.97\n\tSystem time (seconds): 12.34\n"
        "\tElapsed (wall clock) time (h:mm:ss or m:ss): 17:10.71\n"
    )
    assert _bench().time_log(log) == {"elapsed_s": 1030.7, "cpu_s": 1961.3}
