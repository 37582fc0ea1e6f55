"""Rounds of trial records through the runner: searches resume after `kill -9`, give the same
table with 1 and 2 workers and Dask, and a sweep without searches is exactly `expand`.

The trials are the synthetic oracle of `test_sampling` (no engine): module-level, so spawned
and Dask workers import them by name (`test_rounds`).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import pytest
from test_executors import deterministic
from test_sampling import oracle

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.rounds import (
    FixedPlan,
    RaySlice,
    RayTrial,
    RegionSlice,
    SlicedPlan,
    experiment_plan,
)
from suctionbench.harness.runs.runner import run_plan_to_store
from suctionbench.harness.runs.sampling import RaySearch, RegionLattice
from suctionbench.harness.runs.schema import ExperimentError, load_experiment
from suctionbench.harness.scoring.metrics.regions import (
    bisection_reach_m,
    region_area_m2,
    region_table,
)
from suctionbench.harness.trials.acquisition import AcquisitionTrial
from suctionbench.harness.trials.records import record_key

HERE = Path(__file__).resolve().parent
STEP_M, NX, NY = 0.01, 14, 12  # the oracle at 1 cm, x 0..0.14 m, y 0..0.12 m (few trials)
LATTICE = RegionLattice(0.0, 0.0, STEP_M, 4, NX, NY, grow=("x_max", "y_max"))


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")


@dataclass(frozen=True)
class OracleTrial:
    """A trial whose outcome is the synthetic oracle at (x, y)."""

    engine: str = "oracle"
    condition: str = "drag"
    x_m: float = 0.0
    y_m: float = 0.0
    seed: int = 0
    sleep_s: float = 0.0
    fail_at_x_m: float = -1.0


def oracle_run(record, want_frames: bool):
    """A `RunFn`: success where the oracle holds (a shifted copy for seed 1)."""
    if record.sleep_s:
        time.sleep(record.sleep_s)
    if getattr(record, "fail_at_x_m", -1.0) == record.x_m and os.environ.get("ORACLE_OK") != "1":
        raise RuntimeError("oracle failure")
    success = oracle(record.x_m, record.y_m - 0.005 * record.seed, island=False)
    return {
        "outcome": "power_grasp" if success else "missed",
        "success": success,
        "engine_version": "oracle-1",
        "wall_time_s": 0.0,
    }, None


def oracle_plan(sleep_s: float = 0.0, seeds=(0,), conditions=("drag", "drag_suction"),
                **kwargs) -> SlicedPlan:  # fmt: skip
    """Region slices (one per condition) of the oracle."""
    return SlicedPlan(
        [
            RegionSlice(LATTICE, OracleTrial(condition=c, sleep_s=sleep_s, **kwargs), seeds)
            for c in conditions
        ]
    )


def run(plan, out: Path, **kwargs):
    return run_plan_to_store("oracle", "ho", plan, oracle_run, out, record="none",
                             progress=False, **kwargs)  # fmt: skip


def child_main(out_dir: str) -> None:
    """The run the kill test interrupts: slow oracle trials on two workers."""
    run(oracle_plan(sleep_s=0.05), Path(out_dir), workers=2)


def test_refinement_killed_midway_resumes_to_the_identical_samples(tmp_path):
    killed = tmp_path / "killed"
    code = (
        f"import sys; sys.path[:0] = [{str(HERE)!r}]; import test_rounds; "
        f"test_rounds.child_main({str(killed)!r})"
    )
    env = dict(os.environ, SUCTIONBENCH_GIT="0")
    proc = subprocess.Popen([sys.executable, "-c", code], start_new_session=True, env=env)
    parts = killed / "parts" / "ho"
    round0 = 2 * len(LATTICE.initial_points())
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if parts.is_dir() and len(list(parts.glob("*.parquet"))) >= round0 + 10:
                break
            time.sleep(0.01)
        assert proc.poll() is None, "the child ended before it could be killed"
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    n_done = len(list(parts.glob("*.parquet")))
    assert not (killed / "trials.parquet").exists()
    resumed = run(oracle_plan(), killed, workers=1)  # a refinement round was under way
    fresh = run(oracle_plan(), tmp_path / "fresh", workers=1)
    assert round0 + 10 <= n_done < len(fresh)
    pd.testing.assert_frame_equal(deterministic(resumed), deterministic(fresh))
    assert list(resumed["trial_order"]) == list(range(len(fresh)))


def test_one_two_workers_and_dask_give_the_identical_refined_table(tmp_path):
    pytest.importorskip("distributed")
    def plan():
        return oracle_plan(seeds=(0, 1), conditions=("drag",))

    tables = [
        run(plan(), tmp_path / "w1", workers=1),
        run(plan(), tmp_path / "w2", workers=2),
        run(plan(), tmp_path / "dask", workers=2, executor="dask"),
    ]
    for other in tables[1:]:
        pd.testing.assert_frame_equal(deterministic(tables[0]), deterministic(other))
    table = tables[0]
    assert len(table) < 2 * (NX + 1) * (NY + 1)  # fewer trials than the dense grid
    assert table["trial_key"].is_unique


def test_refined_table_gives_the_oracle_area(tmp_path):
    table = run(oracle_plan(), tmp_path, workers=1)
    params = {"grid_step_m": STEP_M, "mirror_x": True, "refine_coarse_step_m": 4 * STEP_M,
              "grid_x0_m": 0.0, "grid_y0_m": 0.0}  # fmt: skip
    filled = region_table(table[table["condition"] == "drag"], params)
    dense = pd.DataFrame(
        [{"x_m": round(i * STEP_M, 9), "y_m": round(j * STEP_M, 9),
          "success": oracle(i * STEP_M, j * STEP_M, island=False)}
         for i in range(NX + 1) for j in range(NY + 1)]
    )  # fmt: skip
    assert region_area_m2(filled, STEP_M, True) == pytest.approx(
        region_area_m2(dense, STEP_M, True), abs=1e-12
    )
    assert set(filled["outcome"]) >= {"inferred_inside", "inferred_outside"}


def test_a_slice_stops_at_an_error_and_goes_on_when_run_again(tmp_path, monkeypatch):
    plan = oracle_plan(fail_at_x_m=0.08, conditions=("drag",))
    first = run(plan, tmp_path, workers=1)
    assert plan.stalled and (first["outcome"] == "error").any()
    monkeypatch.setenv("ORACLE_OK", "1")
    second = run(oracle_plan(fail_at_x_m=0.08, conditions=("drag",)), tmp_path, workers=1)
    clean = run(oracle_plan(fail_at_x_m=0.08, conditions=("drag",)), tmp_path / "clean",
                workers=1)  # fmt: skip
    assert len(second) > len(first)
    pd.testing.assert_frame_equal(deterministic(second), deterministic(clean))
    assert not (second["outcome"] == "error").any()


def ray_oracle_run(record, want_frames: bool):
    """A `RunFn` for acquisition records: success inside a disc of 7.3 cm at the palm."""
    success = (record.x_m**2 + record.y_m**2) ** 0.5 <= 0.073
    return {"outcome": "power_grasp" if success else "missed", "success": success,
            "engine_version": "oracle-1"}, None  # fmt: skip


def test_ray_bisection_runs_as_rounds_of_ray_trials(tmp_path):
    template = AcquisitionTrial(engine="mujoco", condition="drag")
    plan = SlicedPlan([RaySlice(RaySearch(a), template, [0]) for a in (12.0, 30.0)])
    table = run_plan_to_store("rays", "hr", plan, ray_oracle_run, tmp_path, record="none",
                              progress=False, workers=1)  # fmt: skip
    assert len(table) == 14  # 7 bisection steps per ray
    for angle in (12.0, 30.0):
        reach = bisection_reach_m(table, angle)
        assert reach <= 0.073 < reach + 0.002
    record = RayTrial(engine="mujoco", ray_angle_deg=30.0, ray_radius_m=0.08)
    assert isinstance(record, AcquisitionTrial) and record_key(record) != record_key(template)


def test_a_sweep_without_searches_is_one_round_of_expand():
    experiment = load_experiment(EXPERIMENTS_DIR / "tilt_5deg.yaml", "ci")
    plan = experiment_plan(experiment)
    assert isinstance(plan, FixedPlan)
    assert plan.next_round({}) == expand(experiment) and plan.next_round({}) == []


def test_a_refined_grid_samples_the_dense_grid_points_and_rays_on_top():
    experiment = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "paper")
    assert experiment.sweep.grid.refine is not None and experiment.sweep.rays is not None
    plan = experiment_plan(experiment, ["mujoco"])
    round0 = plan.next_round({})
    dense = {record_key(r) for r in expand(experiment, ["mujoco"])}
    grid = [r for r in round0 if not isinstance(r, RayTrial)]
    rays = [r for r in round0 if isinstance(r, RayTrial)]
    assert {record_key(r) for r in grid if r.x_m <= 0.14 and r.y_m <= 0.12} <= dense
    assert len(rays) == len(experiment.conditions) * 2
    assert [r.ray_radius_m for r in rays] == [0.08] * len(rays)


def test_refine_and_rays_are_validated(tmp_path):
    base = """schema_version: 1
name: refined_sphere
description: A sphere's region, to validate the adaptive options against.
paper: not in the paper
kind: acquisition
engines: [mujoco]
object: {shape: sphere, diameter_m: 0.05, mass_kg: 0.04, buoyancy: neutral}
conditions: [drag, drag_suction]
sweep:
  grid:
    x_m: {start: 0.0, stop: 0.12, step: 0.01}
    y_m: {start: 0.0, stop: 0.10, step: 0.01}
    mirror_x: true
"""

    def problems(extra: str) -> str:
        path = tmp_path / "exp.yaml"
        path.write_text(base.replace("    mirror_x: true\n", "    mirror_x: true\n" + extra, 1))
        with pytest.raises(ExperimentError) as info:
            load_experiment(path)
        return str(info.value)

    assert "power of two" in problems("    refine: {coarse_step_m: 0.03}\n")
    assert "grow_limit_m" in problems("    refine: {coarse_step_m: 0.04, grow_limit_m: 0.1}\n")
    assert "unknown key" in problems("    refine: {coarse_step_m: 0.04, step: 1}\n")
    assert "at most 90 degrees" in problems("  rays: {angles_deg: [12, 120]}\n")
    assert "not a swept mass" in problems("  rays: {angles_deg: [12], mass_kg: [3.0]}\n")
    assert "smaller than max_reach_m" in problems("  rays: {angles_deg: [12], resolution_m: 0.2}\n")


def test_the_hash_of_an_experiment_without_searches_is_unchanged():
    """Experiments written before `refine` and `rays`, the contact options and the skin
    existed keep their hash (and trials)."""
    import hashlib
    import json

    experiment = load_experiment(EXPERIMENTS_DIR / "tilt_5deg.yaml", "ci")
    data = experiment.model_dump(mode="json")
    assert data["sweep"].pop("rays") is None and data["sweep"]["grid"].pop("refine") is None
    for key in ("solver", "normal_force_n", "surfaces", "skin_stiffness_n_per_m"):
        assert data["sweep"].pop(key) is None
    assert data.pop("contact") == "default" and data.pop("rig") == "fixture"
    assert data["hand"].pop("skin") is False
    old = hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]
    assert experiment.content_hash() == old


def test_reproduce_shares_an_earlier_experiments_trials(tmp_path):
    """A record an earlier experiment ran is linked in and resumed: the same table, no trial
    run twice (`harness.reproduce.share_parts`)."""
    from suctionbench.harness.reproduce import share_parts

    run(oracle_plan(), tmp_path / "first", workers=1)  # drag and drag_suction, hash "ho"
    linked = share_parts([(tmp_path / "first", "ho")], tmp_path / "second", "hs")
    assert linked == len(list((tmp_path / "first" / "parts" / "ho").glob("*.parquet")))
    calls = []

    def counting_run(record, want_frames):
        calls.append(record)
        return oracle_run(record, want_frames)

    plan = oracle_plan(conditions=("drag",))
    shared = run_plan_to_store("oracle", "hs", plan, counting_run, tmp_path / "second",
                               record="none", progress=False, workers=1)  # fmt: skip
    assert calls == []
    fresh = run(oracle_plan(conditions=("drag",)), tmp_path / "fresh", workers=1)
    pd.testing.assert_frame_equal(deterministic(shared), deterministic(fresh))
    assert share_parts([(tmp_path / "first", "ho")], tmp_path / "second", "hs") == 0
