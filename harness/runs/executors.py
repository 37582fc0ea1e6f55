"""Run trial records on a local process pool or a Dask cluster, with identical results.

`run_records(records, run_fn, ...)` calls the module-level `run_fn(record)` once per record and
returns the rows in record order, whatever the executor, the number of workers or the order in
which trials finish (`on_result` sees them in completion order, in the main process).

* `local` (default): `concurrent.futures.ProcessPoolExecutor` with the `spawn` context (engines
  are not fork-safe once imported), `workers` processes (default `os.cpu_count()`); one worker
  runs the trials in this process.
* `dask`: `distributed.Client(scheduler)`, or a `LocalCluster` of `workers` single-threaded
  worker processes when no scheduler address is given.

Workers die with their run: each local-pool worker runs `harness.runs.lifeline.watch_parent`
first, so a run killed with `kill -9` leaves no process behind (Dask's own workers exit when
their parent's pipe closes).

A trial whose `run_fn` raises does not stop the run: its row is `error_row(exc)`. A worker
process that dies (a segfault in an engine, the OOM killer) breaks a local pool; the unfinished
trials are then retried in a fresh pool, and after a second break each remaining trial runs in
a process of its own, so that only the trial that kills its process gets an error row.

`Session` keeps one pool (or Dask client) open over several batches, the rounds of an adaptive
sweep (`harness.runs.rounds`), with the same guarantees per batch.
"""

from __future__ import annotations

import concurrent.futures as cf
import functools
import multiprocessing
import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from suctionbench.harness.runs.lifeline import watch_parent

EXECUTORS = ("local", "dask")

OnResult = Callable[[Any, Any], None]


def error_row(exc: BaseException) -> dict[str, Any]:
    """The row of a trial whose run function raised."""
    return {"outcome": "error", "success": False, "message": f"{type(exc).__name__}: {exc}"}


def default_workers() -> int:
    """The default number of workers: every core."""
    return os.cpu_count() or 1


def run_records(
    records: Iterable[Any],
    run_fn: Callable[[Any], Any],
    executor: str = "local",
    workers: int | None = None,
    scheduler: str | None = None,
    on_result: OnResult | None = None,
) -> list[Any]:
    """Run `run_fn(record)` for every record; the results in record order.

    Args:
        records: picklable trial records (or argument tuples), run in any order.
        run_fn: a module-level function, importable by the workers.
        executor: `"local"` (process pool) or `"dask"`.
        workers: number of worker processes (local, or the `LocalCluster`); default all cores.
        scheduler: Dask scheduler address (`tcp://host:port`); None starts a `LocalCluster`.
        on_result: called as `on_result(record, result)` in this process as each trial ends.

    Returns:
        One result per record, in record order; `error_row(exc)` for a trial that raised.
    """
    records = list(records)
    check_executor(executor, workers, scheduler)
    if not records:
        return []
    with Session(executor, workers, scheduler) as session:
        return session.run(records, run_fn, on_result)


def check_executor(executor: str, workers: int | None, scheduler: str | None) -> None:
    """Refuse an unknown executor, fewer than one worker, or a scheduler without Dask."""
    if executor not in EXECUTORS:
        raise ValueError(f"unknown executor {executor!r}; valid: {', '.join(EXECUTORS)}")
    if workers is not None and workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    if scheduler is not None and executor != "dask":
        raise ValueError("a scheduler address needs executor='dask'")


class Session:
    """One executor kept open over several batches of records (the rounds of an adaptive
    sweep), so that workers start, and import their engines, once per run.

    `run(records, run_fn, on_result)` behaves as `run_records` does for one batch: results in
    record order, a raising trial an error row, a dying worker costing only its own trial
    (the broken pool is replaced for the next batch); a first batch of one record runs in
    this process, and the pool has as many workers as the largest batch needs, at most
    `workers`. Use as a context manager.

    Args:
        executor: `"local"` or `"dask"`.
        workers: worker processes (default all cores); one runs the trials in this process.
        scheduler: Dask scheduler address; None starts a `LocalCluster` on first use.
    """

    def __init__(self, executor: str = "local", workers: int | None = None, scheduler=None):
        check_executor(executor, workers, scheduler)
        self.executor = executor
        self.workers = workers or default_workers()
        self.scheduler = scheduler
        self._pool: cf.ProcessPoolExecutor | None = None
        self._pool_size = 0
        self._client = None
        self._cluster = None

    def __enter__(self) -> Session:
        return self

    def __exit__(self, kind, value, traceback) -> None:
        self.close(wait=kind is None)

    def run(self, records: Sequence[Any], run_fn, on_result: OnResult | None = None) -> list:
        """Run one batch; the results in record order (`run_records`)."""
        records = list(records)
        results: list[Any] = [None] * len(records)

        def deliver(index: int, result: Any) -> None:
            results[index] = result
            if on_result is not None:
                on_result(records[index], result)

        if not records:
            return results
        size = min(self.workers, len(records))
        if self.executor == "dask":
            _run_dask(records, run_fn, self._dask_client(), deliver)
        elif size == 1 and self._pool is None:
            _run_inline(records, run_fn, deliver)
        else:
            if self._pool is not None and self._pool_size < size:
                self._pool.shutdown(wait=True)  # a larger batch than the pool was made for
                self._pool = None
            self._run_pool(records, run_fn, deliver, size)
        return results

    def _run_pool(self, records: Sequence[Any], run_fn, deliver, size: int) -> None:
        pending = list(range(len(records)))
        for _attempt in range(2):
            if self._pool is None:
                self._pool, self._pool_size = _spawn_pool(size), size
            pending = _pool_pass(self._pool, records, pending, run_fn, deliver)
            if not pending:
                return
            self._pool.shutdown(wait=True)  # broken: a fresh pool for what is left
            self._pool = None
        _run_isolated(records, pending, run_fn, self.workers, deliver)

    def _dask_client(self):
        if self._client is None:
            from distributed import Client, LocalCluster

            if self.scheduler is None:
                self._cluster = LocalCluster(
                    n_workers=self.workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                )
                self._client = Client(self._cluster)
            else:
                self._client = Client(self.scheduler)
        return self._client

    def close(self, wait: bool = True) -> None:
        """Stop the workers (`wait=False`: without waiting for running trials)."""
        if self._pool is not None:
            if wait:
                self._pool.shutdown(wait=True)
            else:
                self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None
        if self._client is not None:
            self._client.close()
            self._client = None
        if self._cluster is not None:
            self._cluster.close()
            self._cluster = None


def _call(run_fn: Callable[[Any], Any], record: Any) -> Any:
    try:
        return run_fn(record)
    except Exception as exc:  # a failing trial is a row, not the end of the run
        return error_row(exc)


def _run_inline(records: Sequence[Any], run_fn, deliver) -> None:
    for index, record in enumerate(records):
        deliver(index, _call(run_fn, record))


def _spawn_pool(workers: int) -> cf.ProcessPoolExecutor:
    return cf.ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=watch_parent,
        initargs=(os.getpid(),),
    )


def _pool_pass(pool, records, indices: list[int], run_fn, deliver) -> list[int]:
    """Run `indices` on `pool`; the indices left unfinished when the pool broke."""
    broken: list[int] = []
    try:
        futures = {pool.submit(_call, run_fn, records[i]): i for i in indices}
        for future in cf.as_completed(futures):
            index = futures[future]
            try:
                result = future.result()
            except BrokenProcessPool:
                broken.append(index)
                continue
            except Exception as exc:  # e.g. the record or result did not pickle
                result = error_row(exc)
            deliver(index, result)
    except BaseException:  # Ctrl-C or a failing callback: do not wait for running trials
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    return sorted(broken)


def _run_isolated(records, indices: list[int], run_fn, workers: int, deliver) -> None:
    """Each trial in a process of its own, `workers` at a time."""
    queue = list(indices)
    running: dict[cf.Future, tuple[int, cf.ProcessPoolExecutor]] = {}
    try:
        while queue or running:
            while queue and len(running) < workers:
                index = queue.pop(0)
                pool = _spawn_pool(1)
                running[pool.submit(_call, run_fn, records[index])] = (index, pool)
            done, _ = cf.wait(running, return_when=cf.FIRST_COMPLETED)
            for future in done:
                index, pool = running.pop(future)
                try:
                    result = future.result()
                except BrokenProcessPool as exc:
                    result = error_row(
                        BrokenProcessPool(f"the worker process running this trial died ({exc})")
                    )
                except Exception as exc:
                    result = error_row(exc)
                pool.shutdown(wait=True)
                deliver(index, result)
    finally:
        for _index, pool in running.values():
            pool.shutdown(wait=False, cancel_futures=True)


def _run_dask(records: Sequence[Any], run_fn, client, deliver) -> None:
    from distributed import as_completed

    futures = client.map(functools.partial(_call, run_fn), records, pure=False)
    index_of = {future.key: i for i, future in enumerate(futures)}
    for future in as_completed(futures):
        index = index_of[future.key]
        try:
            result = future.result()
        except Exception as exc:  # KilledWorker, a result that did not unpickle, ...
            result = error_row(exc)
        deliver(index, result)
        future.release()
