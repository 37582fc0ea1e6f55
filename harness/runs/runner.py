"""Run an expanded experiment into a run directory: resume, execute, store, log, show progress.

`run_records_to_store` is what `suctionbench run` does with one experiment's trial records:

1. keys every record (`record_key`; duplicates run once, at their first position) and skips
   the keys the store already has for this experiment hash (resume; trials that ended in an
   error are run again);
2. runs the rest on the chosen executor (`harness.runs.executors`), each through `run_one`;
3. writes each trial's part file as it arrives, and the frames of the recorded trials
   (`harness.logs.mcap.select_recorded`) to `log.mcap`, in this process only;
4. finalizes `trials.parquet` and `run.json` and returns the table.

MCAP on resume: an MCAP file cannot be appended to, so each invocation that records anything
writes a new `log.mcap` (to a temporary file, moved into place when closed) holding the trials
it recorded plus every trial of the previous `log.mcap`. `log.mcap` is therefore always a valid,
properly closed file with every recorded trial whose invocation ended or was interrupted with
Ctrl-C; only the frames recorded by an invocation killed with `kill -9` are lost (their results
are not: they are in the part files). Trials already done are not run again to record them.

A run interrupted by Ctrl-C keeps every finished part and a closed log, and writes no
`trials.parquet`: running the same command again completes it.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from suctionbench.harness.logs.mcap import McapLog, select_recorded
from suctionbench.harness.runs.crashpoints import crash_point
from suctionbench.harness.runs.executors import error_row, run_records
from suctionbench.harness.runs.store import RunStore
from suctionbench.harness.trials.records import record_columns, record_key

RunFn = Callable[[Any, bool], tuple[dict[str, Any], dict[str, Any] | None]]
"""A trial runner: `run_fn(record, want_frames) -> (row, payload or None)`, module-level."""

LOG_FILE = "log.mcap"


def run_one(args: tuple[RunFn, Any, str | None]) -> tuple[dict[str, Any], dict[str, Any] | None]:
    """Run one trial in a worker: `args = (run_fn, record, frames)`.

    `frames` is None (no recording), `"always"` or `"failures"` (the frames of a successful
    trial are dropped here, in the worker, so they never travel). An exception becomes an
    error row, so one failing trial never ends a run.
    """
    run_fn, record, frames = args
    try:
        row, payload = run_fn(record, frames is not None)
    except Exception as exc:
        return error_row(exc), None
    if frames is None or (frames == "failures" and row.get("success")):
        payload = None
    return row, payload


def acquisition_run_fn(trial, want_frames: bool) -> tuple[dict[str, Any], dict[str, Any] | None]:
    """The `RunFn` of a grasp-acquisition trial (`harness.trials.acquisition.run_acquisition`)."""
    from suctionbench.harness.logs.frames import FrameBuffer, scene_description
    from suctionbench.harness.trials.acquisition import build_scene, run_acquisition

    buffer = None
    if want_frames:
        scene, _hand = build_scene(trial)
        buffer = FrameBuffer(scene_info=scene_description(scene))
    result = run_acquisition(trial, recorder=buffer)
    return result.to_dict(), (buffer.to_payload() if buffer is not None else None)


class _Progress:
    """A rich progress bar (stderr, TTY only) plus the one-line summary at the end."""

    def __init__(self, name: str, records: Sequence[Any], done: set[int], enabled: bool):
        from rich.console import Console

        self.console = Console(stderr=True)
        self.enabled = enabled
        self.engines = [str(getattr(r, "engine", "trials")) for r in records]
        self.total = Counter(self.engines)
        self.finished = Counter(self.engines[i] for i in done)
        self.outcomes: Counter[str] = Counter()
        self.name = name
        self.bar = None
        if enabled and self.console.is_terminal:
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            self.bar = Progress(
                TextColumn("[bold]{task.fields[name]}[/]"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("{task.fields[rate]}"),
                TimeElapsedColumn(),
                TextColumn("left"),
                TimeRemainingColumn(),
                TextColumn("{task.description}"),
                console=self.console,
                transient=False,
            )
            self.task = self.bar.add_task(
                self._engines_text(),
                total=len(records),
                completed=len(done),
                name=name,
                rate="",
            )
            self.bar.start()

    def _engines_text(self) -> str:
        return "  ".join(f"{e} {self.finished[e]}/{n}" for e, n in self.total.items())

    def advance(self, index: int, outcome: str) -> None:
        self.finished[self.engines[index]] += 1
        self.outcomes[outcome] += 1
        if self.bar is not None:
            self.bar.advance(self.task)
            speed = self.bar.tasks[0].speed
            rate = f"{speed:.2f} trials/s" if speed else ""
            self.bar.update(self.task, description=self._engines_text(), rate=rate)

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()
            self.bar = None

    def summary(self, table, new: int, resumed: int, seconds: float) -> str:
        counts = Counter(str(v) for v in table["outcome"]) if "outcome" in table else Counter()
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) or "no trials"
        plural = "" if len(table) == 1 else "s"
        line = (
            f"{self.name}: {len(table)} trial{plural} ({new} new, {resumed} resumed) in "
            f"{seconds:.1f} s: {outcomes}"
        )
        if self.enabled:
            self.console.print(line, highlight=False, soft_wrap=True)
        return line


def run_records_to_store(
    name: str,
    experiment_hash: str,
    records: Sequence[Any],
    run_fn: RunFn,
    out_dir: str | Path,
    workers: int | None = None,
    executor: str = "local",
    scheduler: str | None = None,
    record: str = "default",
    metadata: dict[str, Any] | None = None,
    progress: bool = True,
):
    """Run an experiment's trial records into `out_dir`, resuming; returns the table.

    Args:
        name: the experiment's name (`run.json`, the progress bar).
        experiment_hash: hash of the experiment; another hash never sees these results.
        records: the expanded trial records, in expansion order (their `trial_order`).
        run_fn: module-level `run_fn(record, want_frames) -> (row, payload or None)`, e.g.
            `acquisition_run_fn`.
        out_dir: the run directory.
        workers: worker processes (default all cores).
        executor: `"local"` or `"dask"`.
        scheduler: Dask scheduler address; None starts a `LocalCluster`.
        record: `default`, `all`, `failures` or `none` (`harness.logs.mcap.select_recorded`).
        metadata: kept in `run.json` under `"metadata"`.
        progress: show the progress bar (when stderr is a terminal) and the summary line.

    Returns:
        The `trials.parquet` table as a DataFrame.
    """
    start = time.perf_counter()
    out_dir = Path(out_dir)
    store = RunStore(out_dir, name, experiment_hash, metadata)
    order: dict[str, int] = {}
    unique: list[tuple[int, str, Any]] = []
    for position, rec in enumerate(records):
        key = record_key(rec)
        if key not in order:
            order[key] = position
            unique.append((position, key, rec))
    recorded = select_recorded([rec for _, _, rec in unique], record)
    done = store.done_keys()
    todo = [(pos, key, rec) for pos, key, rec in unique if key not in done]
    frames_mode = "failures" if record == "failures" else "always"
    items = [(run_fn, rec, frames_mode if key in recorded else None) for _, key, rec in todo]
    meta_of = {id(item): t for item, t in zip(items, todo, strict=True)}
    bar = _Progress(
        name,
        [rec for _, _, rec in unique],
        {i for i, (_, key, _) in enumerate(unique) if key in done},
        progress,
    )
    index_of = {key: i for i, (_, key, _) in enumerate(unique)}
    log = None
    if any(item[2] is not None for item in items):
        log = McapLog(
            out_dir / LOG_FILE,
            merge_from=out_dir / LOG_FILE,
            metadata={"experiment": name, "experiment_hash": experiment_hash},
        )

    def on_result(item, result) -> None:
        position, key, rec = meta_of[id(item)]
        if isinstance(result, tuple) and len(result) == 2:
            row, payload = result
        else:  # the executor's own error row (a worker died, a result did not unpickle)
            row, payload = dict(result), None
        store.write(rec, row, position)
        crash_point("part")
        if log is not None and item[2] is not None:
            if payload is not None or row.get("outcome") == "error":
                scene = payload.get("scene") if payload else None
                log.write_trial(key, scene, record_columns(rec), row, payload)
        bar.advance(index_of[key], str(row.get("outcome")))

    try:
        run_records(
            items,
            run_one,
            executor=executor,
            workers=workers,
            scheduler=scheduler,
            on_result=on_result,
        )
    finally:
        bar.stop()
        if log is not None:
            crash_point("mcap_close")
            log.close()
    table = store.finalize(order=order)
    bar.summary(table, len(todo), len(unique) - len(todo), time.perf_counter() - start)
    return table
