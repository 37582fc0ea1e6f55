"""Run an expanded experiment into a run directory: resume, execute, store, log, show progress.

`run_plan_to_store` is what `suctionbench run` does with one experiment's plan, its rounds of
trial records (`harness.runs.rounds`: one round for a fixed sweep, several for a region
search or a ray bisection); `run_records_to_store` runs a list of records as one round. For
each round it

1. keys every record (`record_key`; duplicates run once, at their first position) and skips
   the keys the store already has for this experiment hash (resume; trials that ended in an
   error are run again);
2. runs the rest on the chosen executor (`harness.runs.executors`), each through `run_one`;
3. writes each trial's part file as it arrives, and the frames of the recorded trials
   (`harness.logs.mcap.select_recorded`) to `log.mcap`, in this process only;
4. asks the plan for the next round once every trial of this one has finished (from this
   invocation's results and the stored parts only), and at the end finalizes
   `trials.parquet` and `run.json` (sorted by round, then by order within the round) and
   returns the table.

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
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from suctionbench.harness.logs.mcap import McapLog, select_recorded
from suctionbench.harness.runs.crashpoints import crash_point
from suctionbench.harness.runs.executors import error_row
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
    """A rich progress bar (stderr, TTY only) plus the one-line summary at the end.

    Records come in rounds (`add`): the bar's total grows with each round of a search.
    """

    def __init__(self, name: str, enabled: bool):
        from rich.console import Console

        self.console = Console(stderr=True)
        self.enabled = enabled
        self.engines: list[str] = []
        self.total: Counter[str] = Counter()
        self.finished: Counter[str] = Counter()
        self.outcomes: Counter[str] = Counter()
        self.name = name
        self.rounds = 0
        self.bar = None
        self.task = None

    def add(self, records: Sequence[Any], done: set[int]) -> None:
        """A round's unique records (their index is `len(self.engines)` onwards); `done` holds
        the indices, within `records`, of those already finished."""
        first = len(self.engines)
        self.rounds += 1
        engines = [str(getattr(r, "engine", "trials")) for r in records]
        self.engines += engines
        self.total.update(engines)
        self.finished.update(engines[i] for i in done)
        if not (self.enabled and self.console.is_terminal):
            return
        if self.bar is None:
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
                self._engines_text(), total=len(records), completed=len(done), name=self.name,
                rate="",
            )  # fmt: skip
            self.bar.start()
        elif first:
            label = f"{self.name} (round {self.rounds})"
            self.bar.update(
                self.task, total=len(self.engines), advance=len(done), name=label,
                description=self._engines_text(),
            )  # fmt: skip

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

    def summary(self, table, new: int, resumed: int, seconds: float, note: str = "") -> str:
        counts = Counter(str(v) for v in table["outcome"]) if "outcome" in table else Counter()
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) or "no trials"
        plural = "" if len(table) == 1 else "s"
        rounds = f" in {self.rounds} rounds" if self.rounds > 1 else ""
        line = (
            f"{self.name}: {len(table)} trial{plural}{rounds} ({new} new, {resumed} resumed) in "
            f"{seconds:.1f} s: {outcomes}{note}"
        )
        if self.enabled:
            self.console.print(line, highlight=False, soft_wrap=True)
        return line


class _Outcomes(Mapping[str, "bool | None"]):
    """Record key -> success, for a plan: this invocation's results, else the stored part
    (read on first use: a fixed sweep, which asks for none, reads none)."""

    def __init__(self, store: RunStore):
        self.store = store
        self.known: dict[str, bool | None] = {}
        self.stored: set[str] = set()

    def __getitem__(self, key: str) -> bool | None:
        if key not in self.known:
            if key not in self.stored:
                raise KeyError(key)
            self.known[key] = self.store.success(key)
        return self.known[key]

    def __iter__(self):
        return iter(set(self.known) | self.stored)

    def __len__(self) -> int:
        return len(set(self.known) | self.stored)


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
    from suctionbench.harness.runs.rounds import FixedPlan

    return run_plan_to_store(
        name, experiment_hash, FixedPlan(records), run_fn, out_dir, workers=workers,
        executor=executor, scheduler=scheduler, record=record, metadata=metadata,
        progress=progress,
    )  # fmt: skip


def run_plan_to_store(
    name: str,
    experiment_hash: str,
    plan,
    run_fn: RunFn,
    out_dir: str | Path,
    workers: int | None = None,
    executor: str = "local",
    scheduler: str | None = None,
    record: str = "default",
    metadata: dict[str, Any] | None = None,
    progress: bool = True,
):
    """Run a plan's rounds of records into `out_dir`, resuming; returns the table.

    Each round (`plan.next_round(outcomes)`, `harness.runs.rounds`) runs as
    `run_records_to_store` runs its records, on one executor session kept open over the
    rounds; the next round is asked for once every trial of this one has finished. A record
    gets the next position (`trial_order`) when it first appears, so the table is sorted by
    round, then by the order within the round, whatever the workers or executor. Resume:
    the rounds are recomputed from the stored outcomes, so a run killed in any round goes on
    with the very records an uninterrupted run would have used.

    Args: as `run_records_to_store`, with `plan` (`FixedPlan`, `SlicedPlan`, ...) instead of
    the records.

    Returns:
        The `trials.parquet` table as a DataFrame.
    """
    from suctionbench.harness.runs.executors import Session

    start = time.perf_counter()
    out_dir = Path(out_dir)
    store = RunStore(out_dir, name, experiment_hash, metadata)
    done = store.done_keys()
    outcomes = _Outcomes(store)
    order: dict[str, int] = {}
    seen: list[Any] = []
    bar = _Progress(name, progress)
    frames_mode = "failures" if record == "failures" else "always"
    log: McapLog | None = None
    new = 0

    def on_result(item, result) -> None:
        position, key, rec = meta_of[id(item)]
        if isinstance(result, tuple) and len(result) == 2:
            row, payload = result
        else:  # the executor's own error row (a worker died, a result did not unpickle)
            row, payload = dict(result), None
        store.write(rec, row, position)
        crash_point("part")
        outcomes.known[key] = None if row.get("outcome") == "error" else bool(row.get("success"))
        if log is not None and item[2] is not None:
            if payload is not None or row.get("outcome") == "error":
                scene = payload.get("scene") if payload else None
                log.write_trial(key, scene, record_columns(rec), row, payload)
        bar.advance(position, str(row.get("outcome")))

    try:
        with Session(executor, workers, scheduler) as session:
            batch = plan.next_round(outcomes)
            while batch:
                unique: list[tuple[int, str, Any]] = []
                for rec in batch:
                    key = record_key(rec)
                    if key not in order:
                        order[key] = len(order)
                        unique.append((order[key], key, rec))
                seen += [rec for _, _, rec in unique]
                recorded = select_recorded(seen, record)
                todo = [(pos, key, rec) for pos, key, rec in unique if key not in done]
                outcomes.stored |= {key for _, key, _ in unique if key in done}
                items = [
                    (run_fn, rec, frames_mode if key in recorded else None) for _, key, rec in todo
                ]
                meta_of = {id(item): t for item, t in zip(items, todo, strict=True)}
                bar.add([rec for _, _, rec in unique],
                        {i for i, (_, key, _) in enumerate(unique) if key in done})  # fmt: skip
                if log is None and any(item[2] is not None for item in items):
                    log = McapLog(
                        out_dir / LOG_FILE,
                        merge_from=out_dir / LOG_FILE,
                        metadata={"experiment": name, "experiment_hash": experiment_hash},
                    )
                new += len(todo)
                session.run(items, run_one, on_result)
                batch = plan.next_round(outcomes)
    finally:
        bar.stop()
        if log is not None:
            crash_point("mcap_close")
            log.close()
    table = store.finalize(order=order)
    note = ""
    if getattr(plan, "stalled", False):
        note = "; a search stopped at a trial that ended in an error: run again to go on"
    bar.summary(table, new, len(order) - new, time.perf_counter() - start, note)
    return table
