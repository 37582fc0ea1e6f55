"""The store: atomic parts, resume after `kill -9`, hash isolation, `run.json`."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from test_executors import FakeTrial, deterministic, fake_records, fake_run

from suctionbench.harness.runs.runner import run_records_to_store
from suctionbench.harness.runs.store import (
    GIT_ENV,
    NONDETERMINISTIC_COLUMNS,
    SCHEMA_VERSION,
    RunFormatError,
    RunStore,
    git_info,
    read_run,
)
from suctionbench.harness.trials.records import record_key

HERE = Path(__file__).resolve().parent
N_KILLED = 24


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")


def child_main(out_dir: str) -> None:
    """The run the kill test interrupts: slow fake trials on two workers, every trial logged."""
    records = fake_records(N_KILLED, sleep_s=0.15)
    run_records_to_store("fake", "hk", records, fake_run, out_dir, workers=2, record="all",
                         progress=False)  # fmt: skip


def test_run_killed_midway_resumes_to_the_uninterrupted_table(tmp_path):
    killed = tmp_path / "killed"
    code = (
        f"import sys; sys.path[:0] = [{str(HERE)!r}]; import test_store; "
        f"test_store.child_main({str(killed)!r})"
    )
    env = dict(os.environ, SUCTIONBENCH_GIT="0")
    proc = subprocess.Popen([sys.executable, "-c", code], start_new_session=True, env=env)
    parts = killed / "parts" / "hk"
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None:
            if parts.is_dir() and len(list(parts.glob("*.parquet"))) >= 4:
                break
            time.sleep(0.01)
        assert proc.poll() is None, "the child ended before it could be killed"
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    n_done = len(list(parts.glob("*.parquet")))
    assert 4 <= n_done < N_KILLED
    assert not (killed / "trials.parquet").exists()
    assert not (killed / "log.mcap").exists()  # only a temporary file, never a broken log

    records = fake_records(N_KILLED, sleep_s=0.15)  # the very records of the killed run
    resumed = run_records_to_store("fake", "hk", records, fake_run, killed, workers=2,
                                   record="none", progress=False)  # fmt: skip
    fresh = run_records_to_store("fake", "hk", records, fake_run, tmp_path / "fresh",
                                 workers=2, record="none", progress=False)  # fmt: skip
    pd.testing.assert_frame_equal(deterministic(resumed), deterministic(fresh))
    on_disk = pd.read_parquet(killed / "trials.parquet")
    pd.testing.assert_frame_equal(deterministic(on_disk), deterministic(resumed))
    assert not [p for p in killed.rglob(".*.tmp")]  # stale temporaries removed


def test_resume_runs_only_missing_trials(tmp_path):
    records = fake_records(6)
    first = run_records_to_store("fake", "h", records[:4], fake_run, tmp_path, workers=1,
                                 record="none", progress=False)  # fmt: skip
    assert len(first) == 4
    store = RunStore(tmp_path, "fake", "h")
    assert store.done_keys() == {record_key(r) for r in records[:4]}
    # a finished trial is not run again: its part is kept byte for byte
    part = store.part_path(record_key(records[0]))
    before = part.read_bytes()
    full = run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=1,
                                record="none", progress=False)  # fmt: skip
    assert part.read_bytes() == before
    assert list(full["trial_key"]) == [record_key(r) for r in records]
    assert list(full["trial_order"]) == list(range(6))


def test_error_trials_are_kept_and_run_again_on_resume(tmp_path, monkeypatch):
    records = fake_records(3) + [FakeTrial(x_m=0.5, fail=True)]
    first = run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=1,
                                 record="none", progress=False)  # fmt: skip
    assert first.iloc[3]["outcome"] == "error"
    store = RunStore(tmp_path, "fake", "h")
    assert store.error_keys() == {record_key(records[3])}
    assert record_key(records[3]) not in store.done_keys()
    monkeypatch.setenv("FAKE_FIXED", "1")  # the cause of the error is fixed
    second = run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=1,
                                  record="none", progress=False)  # fmt: skip
    assert second.iloc[3]["outcome"] != "error"
    assert store.error_keys() == set() and len(store.done_keys()) == 4
    # the same rows; only dtypes differ (an error row's missing values made ints floats)
    pd.testing.assert_frame_equal(
        deterministic(first[:3]), deterministic(second[:3]), check_dtype=False
    )


def test_temporary_and_foreign_files_are_not_results(tmp_path):
    store = RunStore(tmp_path, "fake", "h")
    rec = FakeTrial(x_m=0.1)
    row, _ = fake_run(rec, False)
    store.write(rec, row, 0)
    (store.parts_dir / f".{record_key(FakeTrial(x_m=0.2))}.parquet.abc.tmp").write_bytes(b"PAR")
    other = RunStore(tmp_path, "fake", "other-hash")
    other.write(FakeTrial(x_m=0.3), row, 0)
    assert store.done_keys() == {record_key(rec)}
    assert other.done_keys() == {record_key(FakeTrial(x_m=0.3))}


def test_changed_experiment_hash_does_not_see_old_parts(tmp_path):
    old = fake_records(4)
    run_records_to_store("fake", "old", old, fake_run, tmp_path, workers=1, record="none",
                         progress=False)  # fmt: skip
    assert RunStore(tmp_path, "fake", "new").done_keys() == set()
    new = [FakeTrial(x_m=0.01 * i, seed=7) for i in range(3)]
    table = run_records_to_store("fake", "new", old[:1] + new, fake_run, tmp_path, workers=1,
                                 record="none", progress=False)  # fmt: skip
    assert list(table["trial_key"]) == [record_key(r) for r in old[:1] + new]
    meta, on_disk = read_run(tmp_path)
    assert meta["experiment_hash"] == "new" and len(on_disk) == 4


def test_table_columns_and_run_json(tmp_path):
    records = fake_records(4) + [FakeTrial(x_m=0.5, fail=True)]
    table = run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=1,
                                 record="none", metadata={"profile": "quick"},
                                 progress=False)  # fmt: skip
    for column in ("trial_key", "trial_order", "engine", "condition", "x_m", "sub_mass_kg",
                   "sub_radius_m", "outcome", "success", "final_x_m", "final_y_m", "final_z_m",
                   "finger_contacts_left_rear", "solver_settings_json", "wall_time_s"):  # fmt: skip
        assert column in table.columns, column
    assert "started_utc" not in table.columns and "finished_utc" not in table.columns
    assert set(NONDETERMINISTIC_COLUMNS) <= set(table.columns)
    meta, on_disk = read_run(tmp_path)
    assert meta["schema_version"] == SCHEMA_VERSION == 1
    assert meta["experiment"] == "fake" and meta["experiment_hash"] == "h"
    assert meta["engines"]["fake_a"]["version"] == "fake_a-1.0"
    assert meta["engines"]["fake_a"]["solver_settings"]["iterations"] == 50
    assert meta["git"] == {"commit": None, "dirty": None}
    assert {"platform", "python", "cpu_count", "hostname"} <= set(meta["machine"])
    assert meta["started_utc"] <= meta["finished_utc"]
    assert meta["outcomes"]["error"] == 1 and sum(meta["outcomes"].values()) == 5
    assert meta["metadata"] == {"profile": "quick"}
    pd.testing.assert_frame_equal(on_disk, table)


def test_read_run_refuses_another_schema_version(tmp_path):
    run_records_to_store("fake", "h", fake_records(2), fake_run, tmp_path, workers=1,
                         record="none", progress=False)  # fmt: skip
    run_file = tmp_path / "run.json"
    data = json.loads(run_file.read_text())
    data["schema_version"] = 99
    run_file.write_text(json.dumps(data))
    with pytest.raises(RunFormatError, match="schema version 99.*new directory"):
        read_run(tmp_path)
    with pytest.raises(FileNotFoundError, match="not a finished run"):
        read_run(tmp_path / "nothing")


def test_an_atomic_write_is_readable_as_the_umask_says(tmp_path):
    import os

    from suctionbench.harness.runs.store import atomic_write

    old = os.umask(0o022)
    try:
        atomic_write(tmp_path / "run.json", lambda tmp: tmp.write_text("{}"))
    finally:
        os.umask(old)
    assert (tmp_path / "run.json").stat().st_mode & 0o777 == 0o644


def test_git_info_is_dirty_for_code_changes_but_not_for_the_history_it_appends_to(
    tmp_path, monkeypatch
):
    monkeypatch.setenv(GIT_ENV, "1")
    (tmp_path / "results" / "history").mkdir(parents=True)
    (tmp_path / "harness.py").write_text("x = 1\n")
    (tmp_path / "results" / "published.yaml").write_text("claims: []\n")
    (tmp_path / "results" / "history" / "verdicts.csv").write_text("claim,verdict\n")

    def git(*args):
        subprocess.run(["git", *args], cwd=tmp_path, check=True, capture_output=True)

    git("init", "-q")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "start")
    assert git_info(tmp_path)["dirty"] is False
    with (tmp_path / "results" / "history" / "verdicts.csv").open("a") as f:
        f.write("a,pass\n")
    assert git_info(tmp_path)["dirty"] is False  # a drift sweep's own rows
    (tmp_path / "results" / "published.yaml").write_text("claims: [a]\n")
    assert git_info(tmp_path)["dirty"] is True  # the claims are an input
    git("checkout", "-q", "--", "results/published.yaml")
    (tmp_path / "harness.py").write_text("x = 2\n")
    info = git_info(tmp_path)
    assert info["dirty"] is True and len(info["commit"]) == 40
