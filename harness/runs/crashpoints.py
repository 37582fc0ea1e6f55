"""Named crash points for the crash tests: `SUCTIONBENCH_CRASH_AT=point:n[+ms]` kills the run.

For tests only (`tests/harness/test_crash_points.py`): a run started with the variable set sends
itself SIGKILL, as `kill -9` would (no clean-up, no `finally`, workers left to the lifeline), the
n-th time it passes `crash_point(point)`, or `ms` milliseconds later while the code after the
point runs. The delay is a SIGALRM timer whose handler runs in the run's own thread between two
bytecodes, so the kill lands inside that code however loaded the machine is (a timer thread
could wake too late). Unset (always, outside those tests) `crash_point` is one lookup.

The points, all in the run's own process:

* `part`: a trial's part file is written (`harness.runs.runner`);
* `replace`: an atomically written file is complete, not yet moved into place (every part,
  `trials.parquet`, `run.json`: `harness.runs.store.atomic_write`);
* `consolidate`: one more part was read into `trials.parquet` (`RunStore.finalize`);
* `run_json`: `trials.parquet` is in place, `run.json` not yet;
* `mcap_close`: every trial has ended and the log is about to be merged and closed; with `+ms`
  the kill lands inside the merge.
"""

from __future__ import annotations

import os
import signal
import threading

CRASH_ENV = "SUCTIONBENCH_CRASH_AT"
_passes: dict[str, int] = {}


def _kill() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def crash_point(name: str) -> None:
    """Count one pass of point `name`; SIGKILL this process at the pass `CRASH_ENV` names."""
    spec = os.environ.get(CRASH_ENV)
    if not spec or spec.partition(":")[0] != name:
        return
    count, _, delay_ms = spec.partition(":")[2].partition("+")
    _passes[name] = _passes.get(name, 0) + 1
    if _passes[name] != int(count or 1):
        return
    if not delay_ms:
        _kill()
    delay_s = max(float(delay_ms) / 1000.0, 1e-6)  # setitimer(0) would disarm the timer
    try:
        signal.signal(signal.SIGALRM, lambda *_: _kill())
        signal.setitimer(signal.ITIMER_REAL, delay_s)
    except (AttributeError, ValueError):  # no setitimer (Windows), or not the main thread
        timer = threading.Timer(delay_s, _kill)
        timer.daemon = True
        timer.start()
