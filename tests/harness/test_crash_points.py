"""Crash points: a run killed at seeded moments resumes to the identical table, no orphan left.

A child process runs fake trials on two workers with `SUCTIONBENCH_CRASH_AT` set
(`harness.runs.crashpoints`): it SIGKILLs itself at a named moment (after a part, mid atomic
write, inside the final parquet consolidation, between `trials.parquet` and `run.json`, inside
the MCAP merge). Then: the workers must be gone within a second (`harness.runs.lifeline`), the
earlier `log.mcap` must be readable, and running the same records again must give exactly the
table of an uninterrupted run (resumed and compared on one worker: the executors give the same
table on any number, `test_executors`). The default suite runs a few fixed points; the
`paper`-marked variant 20 seeded ones.
"""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from mcap.reader import make_reader
from processes import kill_all, orphans_after, tagged_env
from test_executors import deterministic, fake_records, fake_run

from suctionbench.harness.runs.crashpoints import CRASH_ENV
from suctionbench.harness.runs.runner import LOG_FILE, run_records_to_store
from suctionbench.harness.runs.store import TRIALS_FILE

HERE = Path(__file__).resolve().parent
N_TRIALS = 24
N_EARLIER = 30
"""Trials of the earlier, complete run that a `mcap_close` case merges (~30 ms of merge)."""
HASH = "hc"


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")


def crash_records(n: int):
    """The records of a crash case: slow enough that two workers are busy when it is killed."""
    return fake_records(n, sleep_s=0.02)


def child_main(out_dir: str, n: int) -> None:
    """The run that kills itself: `n` records on two workers, every trial logged."""
    run_records_to_store("fake", HASH, crash_records(n), fake_run, out_dir, workers=2,
                         record="all", progress=False)  # fmt: skip


def log_trials(path: Path) -> set[str]:
    """The trial keys in an MCAP log (it must read to its end)."""
    keys = set()
    with open(path, "rb") as f:
        for _schema, channel, _message in make_reader(f).iter_messages():
            if channel.topic.startswith("/trial/"):
                keys.add(channel.topic.split("/")[2])
    return keys


def kill_points(seed: int, n: int) -> list[str]:
    """`n` seeded crash specs over every point and moment of a run of `N_TRIALS` trials."""
    rng = random.Random(seed)
    makers = [
        lambda: f"part:{rng.randrange(1, N_TRIALS)}",
        lambda: f"part:{rng.randrange(1, N_TRIALS)}+{rng.randrange(1, 30)}",
        lambda: f"replace:{rng.randrange(1, N_TRIALS + 3)}",  # parts, trials.parquet, run.json
        lambda: f"consolidate:{rng.randrange(1, N_TRIALS + 1)}",
        lambda: f"consolidate:1+{rng.randrange(0, 6)}",
        lambda: "run_json:1",
        lambda: f"mcap_close:1+{rng.randrange(0, 6)}",
    ]
    specs = [make() for make in makers]  # each point at least once
    specs += [rng.choice(makers)() for _ in range(n - len(specs))]
    return specs[:n]


_REFERENCE: dict[int, pd.DataFrame] = {}


def reference(n: int, tmp_path: Path) -> pd.DataFrame:
    """The table of an uninterrupted run of `n` crash records (computed once per `n`)."""
    if n not in _REFERENCE:
        _REFERENCE[n] = run_records_to_store("fake", HASH, crash_records(n), fake_run,
                                             tmp_path / "reference", workers=1, record="none",
                                             progress=False)  # fmt: skip
    return _REFERENCE[n]


def crash_and_resume(spec: str, tmp_path: Path, case: int = 0) -> dict:
    """Kill a fresh run at `spec`, check what it left, resume it; a summary of what happened."""
    out = tmp_path / f"{case:02d}_{spec.replace(':', '_').replace('+', '_')}"
    merge = spec.startswith("mcap_close")
    n = N_EARLIER + 4 if merge else N_TRIALS
    earlier_log = None
    if merge:  # a complete earlier run of most trials: the killed run merges its log
        run_records_to_store("fake", HASH, crash_records(n)[:N_EARLIER], fake_run, out,
                             workers=1, record="all", progress=False)  # fmt: skip
        earlier_log = (out / LOG_FILE).read_bytes()
    tag, env = tagged_env(**{CRASH_ENV: spec})
    code = (f"import sys; sys.path[:0] = [{str(HERE)!r}]; import test_crash_points as t; "
            f"t.child_main({str(out)!r}, {n})")  # fmt: skip
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, cwd=tmp_path)
    try:
        returncode = proc.wait(timeout=120)
        orphans = orphans_after(tag, 1.0)
        kill_all(orphans)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    summary = {"spec": spec, "returncode": returncode, "orphans": len(orphans)}
    assert returncode == -9, f"{spec}: the crash point was not reached ({returncode})"
    assert not orphans, f"{spec}: processes left behind: {orphans}"
    if merge:  # killed inside the merge: the earlier log was not replaced, and still reads
        assert (out / LOG_FILE).read_bytes() == earlier_log, f"{spec}: killed after the merge"
    if (out / LOG_FILE).exists():
        log_trials(out / LOG_FILE)
    if (out / TRIALS_FILE).exists():  # a table moved into place is complete
        pd.read_parquet(out / TRIALS_FILE)
    done_before = {p.name for p in (out / "parts" / HASH).glob("*.parquet")}
    resumed = run_records_to_store("fake", HASH, crash_records(n), fake_run, out, workers=1,
                                   record="all", progress=False)  # fmt: skip
    pd.testing.assert_frame_equal(deterministic(resumed), deterministic(reference(n, tmp_path)))
    on_disk = pd.read_parquet(out / TRIALS_FILE)
    pd.testing.assert_frame_equal(deterministic(on_disk), deterministic(resumed))
    assert json.loads((out / "run.json").read_text())["trials"] == n
    assert not list(out.rglob(".*.tmp")), "stale temporaries left"
    logged = log_trials(out / LOG_FILE) if (out / LOG_FILE).exists() else set()
    run_again = {k for k in resumed["trial_key"] if f"{k}.parquet" not in done_before}
    assert run_again <= logged, f"{spec}: trials run on resume missing from the log"
    summary["resumed_trials"] = len(run_again)
    return summary


@pytest.mark.parametrize("spec", ["part:6", "consolidate:9", "mcap_close:1+2"])
def test_killed_run_resumes_to_the_identical_table_with_no_orphan(spec, tmp_path):
    """`part:6`: both workers busy; `consolidate:9`: inside the final parquet consolidation;
    `mcap_close:1+2`: inside the MCAP merge (the paper variant has every point)."""
    crash_and_resume(spec, tmp_path)


@pytest.mark.paper
def test_20_seeded_kill_points(tmp_path):
    specs = kill_points(2019, 20)
    summaries = [crash_and_resume(spec, tmp_path, i) for i, spec in enumerate(specs)]
    for s in summaries:
        print(s)
    print(f"\n20 kill points: {len(summaries)} identical tables, "
          f"{sum(s['orphans'] for s in summaries)} orphans")  # fmt: skip
