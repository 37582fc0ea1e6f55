"""bench/gate_mutations.py: a mutation counts as caught only by rows the physics moves."""

from __future__ import annotations

import json
import re

import pytest
from bench_scripts import load_bench

from suctionbench.harness.paths import BASELINES_DIR, REPO_DIR


@pytest.fixture
def bench(monkeypatch):
    monkeypatch.syspath_prepend(str(REPO_DIR / "bench"))  # the bench imports variant_runs
    return load_bench("gate_mutations")


def test_a_mutation_failing_only_the_inputs_fingerprint_is_not_caught(bench):
    assert bench.caught_by(["baseline.inputs.pvc_tube_grid@-"]) == []


def test_a_mutation_is_caught_by_its_verdict_and_metric_rows(bench):
    failing = [
        "pvc_tube_grid.suction_gain_pct@mujoco",
        "baseline.inputs.pvc_tube_grid@-",
        "baseline.pvc_tube_grid.area_drag_suction_m2@mujoco",
    ]
    assert bench.caught_by(failing) == [
        "pvc_tube_grid.suction_gain_pct@mujoco",
        "baseline.pvc_tube_grid.area_drag_suction_m2@mujoco",
    ]


def _committed():
    return json.loads((BASELINES_DIR / "mutations_ci.json").read_text(encoding="utf-8"))


def test_every_committed_mutation_is_caught_by_rows_the_physics_moves(bench):
    mutations = _committed()["mutations"]
    assert {m["mutation"] for m in mutations} == set(bench.MUTATIONS)
    for m in mutations:
        physical = bench.caught_by(m["failing"])
        assert m["caught"] is bool(physical), m["mutation"]
        assert len(physical) >= m["rows_beyond_tolerance"] > m["noise_allowance"], m["mutation"]


def test_the_baselines_readme_quotes_the_committed_mutation_counts():
    mutations = _committed()["mutations"]
    text = " ".join((BASELINES_DIR / "README.md").read_text(encoding="utf-8").split())
    required = [m["required_rows_failing"] for m in mutations]
    beyond = [m["rows_beyond_tolerance"] for m in mutations]
    assert f"each fail {min(required)} to {max(required)} required rows" in text
    assert f"with {min(beyond)} to {max(beyond)} rows beyond their tolerance" in text
    assert f"the mutations below move {min(beyond)} to {max(beyond)} rows" in text
    allowance = {m["noise_allowance"] for m in mutations}
    assert re.search(rf"allowance of a one-experiment run is {allowance.pop()}\b", text)
