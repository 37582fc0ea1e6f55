"""Executors: the same rows whatever the executor or the number of workers.

Also home of the fake trial kind the store and MCAP tests share (`FakeTrial`, `fake_run`):
module-level, so spawned workers and Dask workers import them by name (`test_executors`).
"""

from __future__ import annotations

import contextlib
import importlib.util
import math
import multiprocessing
import os
import signal
import socket
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from suctionbench.harness.logs.mcap import FrameBuffer
from suctionbench.harness.runs.executors import error_row, run_records
from suctionbench.harness.runs.runner import run_records_to_store
from suctionbench.harness.runs.store import NONDETERMINISTIC_COLUMNS

REPO = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent


@dataclass(frozen=True)
class FakeSub:
    """A nested part of a fake record."""

    mass_kg: float = 0.1
    dims: tuple[tuple[str, float], ...] = (("radius_m", 0.03),)


@dataclass(frozen=True)
class FakeTrial:
    """A cheap, deterministic stand-in for an acquisition trial."""

    engine: str = "fake"
    condition: str = "drag"
    x_m: float = 0.0
    seed: int = 0
    sub: FakeSub = FakeSub()
    solver: tuple[tuple[str, float], ...] = ()
    sleep_s: float = 0.0
    fail: bool = False
    interrupt: bool = False
    crash: bool = False


class FakeAdapter:
    """Just what `FrameBuffer.record` asks of an adapter."""

    def __init__(self, x_m: float):
        self.x_m = x_m

    def link_names(self):
        return ("palm", "left_rear_p3")

    def link_poses(self, names):
        positions = np.array([[0.0, -0.01, 0.0], [self.x_m, 0.05, 0.0]])[: len(names)]
        return positions, np.stack([np.eye(3)] * len(names))

    def body_state(self, name):
        raise KeyError(name)


FAKE_SCENE = {
    "links": {
        "palm": [
            {"kind": "box", "size_m": [0.1, 0.02, 0.08], "position_m": [0, -0.01, 0],
             "quat_wxyz": [1, 0, 0, 0]}
        ],
        "left_rear_p3": [],
    },
    "bodies": {
        "object": [
            {"kind": "cylinder", "size_m": [0.06, 0.06, 0.1], "position_m": [0, 0, 0],
             "quat_wxyz": [1, 0, 0, 0]}
        ],
        "plate": [
            {"kind": "box", "size_m": [0.2, 0.01, 0.2], "position_m": [0, 0, 0],
             "quat_wxyz": [1, 0, 0, 0]}
        ],
    },
    # the fake adapter reports no state for the plate: its initial pose is used
    "body_poses": {"plate": {"position_m": [0.0, 0.2, 0.0], "quat_wxyz": [1.0, 0.0, 0.0, 0.0]}},
}  # fmt: skip


def fake_row(record: FakeTrial) -> dict:
    """The deterministic row of a fake trial (plus a wall-clock column)."""
    start = time.perf_counter()
    if record.sleep_s:
        time.sleep(record.sleep_s)
    if record.interrupt:
        raise KeyboardInterrupt
    if record.crash and multiprocessing.parent_process() is not None:
        os.kill(os.getpid(), signal.SIGKILL)  # a worker that dies, as in an engine segfault
    if record.fail and os.environ.get("FAKE_FIXED") != "1":
        raise RuntimeError(f"boom at x = {record.x_m}")
    value = math.sin(7.0 * record.x_m + record.seed) * record.sub.mass_kg
    success = value > 0.0
    return {
        "outcome": "power_grasp" if success else "missed",
        "success": success,
        "sim_time_s": 0.25,
        "steps": 250,
        "wall_time_s": time.perf_counter() - start,
        "final_position_m": [record.x_m, value, 1.0 / 3.0],
        "finger_contacts": {"left_rear": int(success), "right_rear": 2},
        "peak_suction_n": value * 1.2,
        "engine_version": f"{record.engine}-1.0",
        "solver_settings": {"iterations": 50, "tolerance": 1e-10, "solref": (0.02, 1.0)},
        "message": "",
    }


def fake_run(record: FakeTrial, want_frames: bool):
    """A `RunFn`: the fake row, and a `FrameBuffer` payload fed by a fake adapter."""
    row = fake_row(record)
    payload = None
    if want_frames:
        buf = FrameBuffer(scene_info=FAKE_SCENE)
        adapter = FakeAdapter(record.x_m)
        water = SimpleNamespace(
            distal_links=("left_rear_p3",),
            suction_n=np.array([0.5]),
            gap_m=np.array([np.inf]),
            drag_n=0.01,
        )
        for step in range(100):
            state = SimpleNamespace(
                position_m=np.array([record.x_m, 0.03 + 1e-4 * step, 0.0]),
                quat_wxyz=np.array([1.0, 0.0, 0.0, 0.0]),
            )
            buf.record(step * 1e-3, adapter, state, water)
        payload = buf.to_payload()
    return row, payload


def fake_records(n: int = 12, **kwargs) -> list[FakeTrial]:
    """`n` fake records over two engines and two conditions."""
    return [
        FakeTrial(
            engine=("fake_a", "fake_b")[i % 2],
            condition=("drag", "drag_suction")[(i // 2) % 2],
            x_m=0.01 * i,
            seed=i % 3,
            **kwargs,
        )
        for i in range(n)
    ]


def deterministic(table: pd.DataFrame) -> pd.DataFrame:
    """The table without its wall-clock columns."""
    return table.drop(columns=[c for c in NONDETERMINISTIC_COLUMNS if c in table.columns])


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")


def _square(x: int) -> int:
    if x == 3:
        raise ValueError("three is not allowed")
    return x * x


def test_rows_come_back_in_record_order_and_errors_are_rows():
    seen = []
    rows = run_records(range(6), _square, workers=2, on_result=lambda r, row: seen.append(r))
    assert rows[:3] == [0, 1, 4] and rows[4:] == [16, 25]
    assert rows[3] == {"outcome": "error", "success": False,
                       "message": "ValueError: three is not allowed"}  # fmt: skip
    assert sorted(seen) == list(range(6))
    assert run_records(range(6), _square, workers=1) == rows
    assert error_row(KeyError("k"))["message"] == "KeyError: 'k'"


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="unknown executor"):
        run_records([1], _square, executor="ray")
    with pytest.raises(ValueError, match="workers"):
        run_records([1], _square, workers=0)
    assert run_records([], _square) == []


def test_one_and_two_workers_give_identical_tables(tmp_path):
    records = fake_records(10) + [FakeTrial(x_m=0.5, fail=True)]
    tables = [
        run_records_to_store(
            "fake", "h1", records, fake_run, tmp_path / f"w{n}", workers=n, progress=False
        )
        for n in (1, 2)
    ]
    pd.testing.assert_frame_equal(deterministic(tables[0]), deterministic(tables[1]))
    assert list(tables[0]["trial_order"]) == list(range(len(records)))
    error = tables[0].iloc[-1]
    assert error["outcome"] == "error" and error["message"] == "RuntimeError: boom at x = 0.5"


def test_a_dying_worker_costs_only_its_own_trial(tmp_path):
    records = fake_records(3) + [FakeTrial(x_m=0.9, crash=True)]
    table = run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=2,
                                 record="none", progress=False)  # fmt: skip
    assert list(table["outcome"][:3]) == list(
        run_records_to_store("fake", "h", records[:3], fake_run, tmp_path / "ok", workers=1,
                             record="none", progress=False)["outcome"]
    )  # fmt: skip
    crashed = table.iloc[3]
    assert crashed["outcome"] == "error" and "BrokenProcessPool" in crashed["message"]


def test_local_dask_cluster_gives_the_local_table(tmp_path):
    pytest.importorskip("distributed")
    records = fake_records(6) + [FakeTrial(x_m=0.5, fail=True)]
    dask_table = run_records_to_store("fake", "h", records, fake_run, tmp_path / "dask",
                                      executor="dask", workers=2, progress=False)  # fmt: skip
    local = run_records_to_store("fake", "h", records, fake_run, tmp_path / "local", workers=1,
                                 progress=False)  # fmt: skip
    pd.testing.assert_frame_equal(deterministic(dask_table), deterministic(local))


def _mujoco_works() -> bool:
    if importlib.util.find_spec("mujoco") is None or not (REPO / "adapters/mujoco.py").exists():
        return False
    try:
        from suctionbench.adapters import make_adapter

        make_adapter("mujoco")
    except Exception:
        return False
    return True


def mujoco_trials():
    """A few short real MuJoCo acquisition trials (0.25 s simulated each)."""
    from suctionbench.harness.trials.acquisition import AcquisitionTrial

    return [
        AcquisitionTrial(engine="mujoco", condition=c, x_m=x, close_time_s=0.2, hold_time_s=0.05)
        for c in ("no_hydro", "drag_suction")
        for x in (0.0, 0.01)
    ]


@pytest.mark.skipif(not _mujoco_works(), reason="the MuJoCo adapter is not available")
def test_real_mujoco_trials_identical_with_one_and_two_workers(tmp_path):
    from suctionbench.harness.runs.runner import acquisition_run_fn

    records = mujoco_trials()
    one, two = (
        run_records_to_store(
            "mj", "h", records, acquisition_run_fn, tmp_path / f"w{n}", workers=n,
            record="none", progress=False,
        )
        for n in (1, 2)
    )  # fmt: skip
    pd.testing.assert_frame_equal(deterministic(one), deterministic(two))
    assert set(one["engine"]) == {"mujoco"}
    assert {"final_x_m", "object_radius_m", "solver_settings_json"} <= set(one.columns)
    assert not (one["outcome"] == "error").any(), one["message"].tolist()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _dask_cli() -> list[str]:
    exe = Path(sys.executable).with_name("dask")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "dask"]


def test_dask_scheduler_and_two_workers_give_the_local_table(tmp_path):
    pytest.importorskip("distributed")
    from distributed import Client

    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(HERE), str(REPO), env.get("PYTHONPATH", "")])
    logs = [open(tmp_path / f"dask{i}.log", "wb") for i in range(3)]
    procs: list[subprocess.Popen] = []
    try:
        procs.append(
            subprocess.Popen(
                [*_dask_cli(), "scheduler", "--host", "127.0.0.1", "--port", str(port),
                 "--no-dashboard"],
                env=env, stdout=logs[0], stderr=subprocess.STDOUT, cwd=tmp_path,
            )
        )  # fmt: skip
        for i in (1, 2):
            procs.append(
                subprocess.Popen(
                    [*_dask_cli(), "worker", address, "--nthreads", "1", "--nworkers", "1",
                     "--no-dashboard", "--death-timeout", "60", "--name", f"w{i}"],
                    env=env, stdout=logs[i], stderr=subprocess.STDOUT, cwd=tmp_path,
                )
            )  # fmt: skip
        deadline = time.monotonic() + 60
        while True:
            try:
                with Client(address, timeout=5) as client:
                    client.wait_for_workers(2, timeout=max(1, deadline - time.monotonic()))
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.5)
        records = fake_records(8) + [FakeTrial(x_m=0.5, fail=True)]
        dask_table = run_records_to_store(
            "fake", "h", records, fake_run, tmp_path / "dask", executor="dask",
            scheduler=address, record="all", progress=False,
        )  # fmt: skip
        local = run_records_to_store(
            "fake", "h", records, fake_run, tmp_path / "local", workers=1, record="all",
            progress=False,
        )  # fmt: skip
        pd.testing.assert_frame_equal(deterministic(dask_table), deterministic(local))
        assert dask_table.iloc[-1]["outcome"] == "error"
    finally:
        for proc in reversed(procs):
            proc.terminate()
        for proc in reversed(procs):
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                with contextlib.suppress(subprocess.TimeoutExpired):
                    proc.wait(timeout=5)
        for f in logs:
            f.close()
