"""Finding the processes a test started, however deep, even after their parent was killed.

A child started with `tagged_env()` passes the tag to every process below it (workers, the
multiprocessing resource tracker, Dask's nanny workers) through the environment, which no
re-parenting changes; `tagged_processes(tag)` lists those still alive (zombies are dead).
"""

from __future__ import annotations

import contextlib
import os
import time
import uuid

import psutil

TAG_ENV = "SUCTIONBENCH_TEST_TAG"


def tagged_env(**extra: str) -> tuple[str, dict[str, str]]:
    """(a fresh tag, an environment carrying it and `extra`)."""
    tag = uuid.uuid4().hex
    return tag, dict(os.environ, SUCTIONBENCH_GIT="0", **{TAG_ENV: tag}, **extra)


def tagged_processes(tag: str) -> list[psutil.Process]:
    """The live processes whose environment holds `tag` (this test process excluded)."""
    found = []
    for proc in psutil.process_iter():
        if proc.pid == os.getpid():
            continue
        with contextlib.suppress(psutil.Error):
            if proc.status() == psutil.STATUS_ZOMBIE:
                continue
            if proc.environ().get(TAG_ENV) == tag:
                found.append(proc)
    return found


def orphans_after(tag: str, seconds: float) -> list[psutil.Process]:
    """The tagged processes still alive `seconds` from now (returns early when none is)."""
    deadline = time.monotonic() + seconds
    while True:
        alive = tagged_processes(tag)
        if not alive or time.monotonic() >= deadline:
            return alive
        time.sleep(0.05)


def kill_all(processes: list[psutil.Process]) -> None:
    """SIGKILL each of `processes` (the clean-up of a failed test)."""
    for proc in processes:
        with contextlib.suppress(psutil.Error):
            proc.kill()
