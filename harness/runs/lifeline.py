"""Worker processes that die with their run: a parent-death watch each worker installs.

A run killed with `kill -9` cannot stop its workers, and a process-pool worker does not notice
by itself: it holds the write end of its own call queue (the queue is pickled whole into every
worker), so its next read waits forever; the issue that this fixes saw such orphans alive for
35 minutes at 160 MB each. `watch_parent(parent_pid)`, the pool's worker initializer, makes a
worker exit promptly when the run's process is gone:

* on Linux, `prctl(PR_SET_PDEATHSIG, SIGKILL)`: the kernel kills the worker when the thread
  that started it ends (a pool is started and shut down within one call of the thread that
  runs the trials, so that thread outlives its workers), even inside a long engine call;
* everywhere, a daemon thread that polls `os.getppid()` every `POLL_S` and `os._exit`s when the
  worker has been handed to another parent (its run is gone).

Dask's `LocalCluster` workers need none of this: distributed's `AsyncProcess` gives each worker
the read end of a pipe whose write end only the parent holds, and the worker exits when it
closes (`tests/harness/test_crash_points.py` checks both).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import signal
import sys
import threading
import time

POLL_S = 0.2
"""How often the fallback thread looks at the parent pid [s]."""
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def _kernel_watch() -> bool:
    """Ask Linux to SIGKILL this process when its parent thread ends; False elsewhere."""
    if not sys.platform.startswith("linux"):
        return False
    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0
    return False


def _poll(parent_pid: int) -> None:
    while True:
        if os.getppid() != parent_pid:
            os._exit(1)  # no clean-up: the run that would read our results is gone
        time.sleep(POLL_S)


def watch_parent(parent_pid: int) -> None:
    """Exit this process promptly once `parent_pid` is no longer its parent.

    Args:
        parent_pid: the pid of the run's process, taken there (`os.getpid()`) when the pool
            is made, so that a parent that died before this call is noticed too.
    """
    _kernel_watch()
    if os.getppid() != parent_pid:  # the parent died before the kernel watch was set
        os._exit(1)
    threading.Thread(target=_poll, args=(parent_pid,), name="parent-watch", daemon=True).start()
