"""bench/skin_reproduce.py: the rows whose verdict the skin changes, and the time ratios."""

from __future__ import annotations

import pytest
from bench_scripts import load_bench


def _bench():
    return load_bench("skin_reproduce")


def test_compare_lists_only_the_changed_verdicts_and_the_time_ratios(monkeypatch, tmp_path):
    bench = _bench()
    runs = {
        "a": (
            {"profile": "quick", "elapsed_s": 500.0, "cpu_s": 1000.0},
            {"x@mujoco": ("pass", 44.4, "paper_result"), "y@dart": ("fail", 0.0, "paper_result")},
        ),
        "b": (
            {"profile": "quick", "elapsed_s": 1000.0, "cpu_s": 1980.0},
            {"x@mujoco": ("fail", 0.0, "paper_result"), "y@dart": ("fail", 0.0, "paper_result")},
        ),
    }
    monkeypatch.setattr(bench, "run_summary", lambda path, log: runs[path.name])
    result = bench.compare(tmp_path / "a", tmp_path / "b", [None, None])
    assert [(r["claim"], r["engine"]) for r in result["changed"]] == [("x", "mujoco")]
    assert result["changed"][0]["without"] == {"verdict": "pass", "simulated": 44.4}
    assert result["elapsed_ratio"] == 2.0 and result["cpu_ratio"] == 1.98


def test_compare_refuses_runs_of_two_profiles(monkeypatch, tmp_path):
    bench = _bench()
    runs = {"a": ({"profile": "quick"}, {}), "b": ({"profile": "paper"}, {})}
    monkeypatch.setattr(bench, "run_summary", lambda path, log: runs[path.name])
    with pytest.raises(SystemExit, match="two profiles: quick and paper"):
        bench.compare(tmp_path / "a", tmp_path / "b")


def test_the_time_log_gives_elapsed_and_cpu_seconds(tmp_path):
    log = tmp_path / "time.log"
    log.write_text(
        "\tUser time (seconds): 1948.97\n\tSystem time (seconds): 12.34\n"
        "\tElapsed (wall clock) time (h:mm:ss or m:ss): 17:10.71\n"
    )
    assert _bench().time_log(log) == {"elapsed_s": 1030.7, "cpu_s": 1961.3}
