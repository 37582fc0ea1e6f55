"""Workers die with their run, in the local pool and the local Dask cluster (issue 14).

Regression: after `kill -9` of a run, its pool workers lived on (one pair for 35 minutes at
160 MB each). And a Dask worker killed mid-run has its trials run again elsewhere: the table is
the one of an uninterrupted local run.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from processes import kill_all, orphans_after, tagged_env, tagged_processes
from test_executors import FakeTrial, deterministic, fake_records, fake_run

from suctionbench.harness.runs.runner import run_records_to_store

HERE = Path(__file__).resolve().parent
KILL_ONCE_ENV = "SUCTIONBENCH_TEST_KILL_ONCE"
KILLED_X_M = 0.05


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")


def child_main(out_dir: str, executor: str) -> None:
    """A run whose two workers are busy in long trials when the test kills it."""
    records = fake_records(8, sleep_s=60.0)
    run_records_to_store("fake", "hl", records, fake_run, out_dir, workers=2, executor=executor,
                         record="none", progress=False)  # fmt: skip


def _start(code: str, tmp_path: Path, n_processes: int) -> tuple[subprocess.Popen, str]:
    """Start `code` in a tagged child; wait until it has `n_processes` tagged descendants."""
    tag, env = tagged_env()
    full = f"import sys; sys.path[:0] = [{str(HERE)!r}]; {code}"
    proc = subprocess.Popen([sys.executable, "-c", full], env=env, cwd=tmp_path,
                            start_new_session=True)  # fmt: skip
    deadline = time.monotonic() + 90
    while len(tagged_processes(tag)) < 1 + n_processes:
        assert proc.poll() is None, f"the child ended early ({proc.returncode})"
        assert time.monotonic() < deadline, "the child's workers did not start"
        time.sleep(0.1)
    time.sleep(1.0)  # the workers are inside their first trial
    return proc, tag


def _kill_and_count_orphans(proc: subprocess.Popen, tag: str, within_s: float = 1.0) -> list:
    try:
        os.kill(proc.pid, signal.SIGKILL)  # the run's process only, as `kill -9 PID` does
        proc.wait(timeout=10)
        orphans = orphans_after(tag, within_s)
    finally:
        kill_all(tagged_processes(tag))
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return orphans


def test_pool_workers_exit_within_a_second_of_their_run_being_killed(tmp_path):
    code = f"import test_lifeline as t; t.child_main({str(tmp_path / 'out')!r}, 'local')"
    proc, tag = _start(code, tmp_path, n_processes=2)  # two workers (and a resource tracker)
    assert _kill_and_count_orphans(proc, tag) == []


def test_the_fallback_thread_alone_ends_an_orphan(tmp_path):
    """Where `prctl` is missing: the `os.getppid()` poll ends a worker whose parent died."""
    grandchild = (
        "import os, time; from suctionbench.harness.runs import lifeline; "
        "import threading; threading.Thread(target=lifeline._poll, args=(os.getppid(),), "
        "daemon=True).start(); time.sleep(60)"
    )
    code = (
        "import subprocess, time; "
        f"subprocess.Popen([sys.executable, '-c', {grandchild!r}]); time.sleep(60)"
    )
    proc, tag = _start(code, tmp_path, n_processes=1)
    assert _kill_and_count_orphans(proc, tag) == []


def test_local_dask_cluster_workers_exit_when_their_run_is_killed(tmp_path):
    pytest.importorskip("distributed")
    code = f"import test_lifeline as t; t.child_main({str(tmp_path / 'out')!r}, 'dask')"
    proc, tag = _start(code, tmp_path, n_processes=2)
    # Dask's workers notice the closed pipe on their own event loop's next turn, later than
    # the pool's watcher thread on a loaded machine (1 s was seen to miss at load average 8).
    assert _kill_and_count_orphans(proc, tag, within_s=5.0) == []


def kill_once_run(record: FakeTrial, want_frames: bool):
    """`fake_run`, except that the worker that first runs the trial at `KILLED_X_M` dies."""
    marker_dir = os.environ.get(KILL_ONCE_ENV)
    if marker_dir and record.x_m == KILLED_X_M:
        marker = Path(marker_dir) / "killed"
        if not marker.exists():
            marker.write_text(str(os.getpid()))
            os.kill(os.getpid(), signal.SIGKILL)
    return fake_run(record, want_frames)


def test_a_dask_worker_killed_mid_run_does_not_change_the_table(tmp_path, monkeypatch):
    pytest.importorskip("distributed")
    records = fake_records(8, sleep_s=0.2) + [FakeTrial(x_m=0.5, fail=True)]
    assert any(r.x_m == KILLED_X_M for r in records)
    monkeypatch.setenv(KILL_ONCE_ENV, str(tmp_path))
    dask_table = run_records_to_store("fake", "h", records, kill_once_run, tmp_path / "dask",
                                      executor="dask", workers=2, record="all",
                                      progress=False)  # fmt: skip
    assert (tmp_path / "killed").exists(), "no worker was killed"
    monkeypatch.delenv(KILL_ONCE_ENV)
    local = run_records_to_store("fake", "h", records, fake_run, tmp_path / "local", workers=1,
                                 record="all", progress=False)  # fmt: skip
    pd.testing.assert_frame_equal(deterministic(dask_table), deterministic(local))
    assert (dask_table["outcome"] == "error").sum() == 1  # only the trial that always fails
