"""Run results that survive: one atomic part file per trial, then `trials.parquet` and `run.json`.

Layout of a run directory (`results/runs/<name>/` or `--out`):

    parts/<experiment_hash>/<record_key>.parquet   one row per finished trial, written atomically
    trials.parquet                                 the table: current-hash parts by trial order
    run.json                                       what produced it (schema version 1)
    log.mcap                                       recorded trials (`harness.logs.mcap`)

Every file is written to a temporary file in its own directory, fsynced and `os.replace`d, so a
run killed at any moment (even `kill -9`) leaves only complete files; running it again skips the
keys in `done_keys()` and ends with exactly the table an uninterrupted run gives. Parts of
another experiment hash are never read, so a changed experiment does not mix old results in.
One run directory has one writer at a time.

A trial whose outcome is `error` (its run function raised, or its worker died) is stored as
`<record_key>.error.parquet`: it is in the table, but not done, so the next invocation runs it
again (after a fix, or when the failure was the machine's); a success replaces it.

`trials.parquet` holds no timestamps; its only columns that differ from run to run are
`NONDETERMINISTIC_COLUMNS` (wall-clock), which comparisons drop.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import json
import os
import platform
import socket
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from suctionbench.harness._files import readable_mode
from suctionbench.harness.paths import REPO_DIR
from suctionbench.harness.runs.crashpoints import crash_point
from suctionbench.harness.trials.records import (
    record_columns,
    record_key,
    result_columns,
    to_jsonable,
)

SCHEMA_VERSION = 1
NONDETERMINISTIC_COLUMNS = ("wall_time_s",)
"""Columns of `trials.parquet` that differ between identical runs (wall-clock time)."""

TRIALS_FILE = "trials.parquet"
RUN_FILE = "run.json"
PARTS_DIR = "parts"
KEY_COLUMNS = ("trial_key", "trial_order")
PART_SUFFIX = ".parquet"
ERROR_SUFFIX = ".error.parquet"
GIT_ENV = "SUCTIONBENCH_GIT"
"""Set to `0` to skip the git lookup for `run.json` (commit and dirty become null)."""


class RunFormatError(ValueError):
    """A run directory written by another, incompatible version of suctionbench."""


def _utc_now() -> str:
    return _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")


def _fsync_dir(directory: Path) -> None:
    with contextlib.suppress(OSError):  # not every platform or file system allows it
        fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def atomic_write(path: Path, write, suffix: str = ".tmp") -> None:
    """Write `path` atomically: `write(tmp_path)`, fsync, `os.replace`, fsync the directory.

    The temporary file lies in the same directory, named `.<name>.<random><suffix>`, so it is
    never mistaken for a result.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=suffix)
    os.close(fd)
    try:
        os.chmod(tmp, readable_mode())
        write(Path(tmp))
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        crash_point("replace")
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    _fsync_dir(path.parent)


def _write_json(path: Path, data: dict[str, Any]) -> None:
    text = json.dumps(to_jsonable(data), indent=2, sort_keys=False) + "\n"
    atomic_write(path, lambda tmp: tmp.write_text(text))


HARNESS_WRITTEN_PATHS = ("results/history",)
"""Tracked paths the harness itself appends to (the history of verdicts): a change there is not
a change of the harness, so it leaves `dirty` false (a drift sweep appends one engine version's
rows before running the next)."""


def git_info(repo_dir: Path = REPO_DIR) -> dict[str, Any]:
    """`{"commit": sha or None, "dirty": bool or None}` of the repository holding the harness;
    `dirty` is whether a tracked file outside `HARNESS_WRITTEN_PATHS` differs from the commit."""
    if os.environ.get(GIT_ENV, "1") == "0":
        return {"commit": None, "dirty": None}

    def git(*args: str) -> str | None:
        try:
            done = subprocess.run(
                ["git", "--no-optional-locks", *args],
                cwd=repo_dir,
                capture_output=True,
                text=True,
                timeout=10,
                check=False,
            )
        except (OSError, subprocess.SubprocessError):
            return None
        return done.stdout if done.returncode == 0 else None

    commit = git("rev-parse", "HEAD")
    if commit is None:
        return {"commit": None, "dirty": None}
    excluded = [f":(exclude){path}" for path in HARNESS_WRITTEN_PATHS]
    status = git("status", "--porcelain", "--untracked-files=no", "--", ".", *excluded)
    return {"commit": commit.strip(), "dirty": None if status is None else bool(status.strip())}


def machine_info() -> dict[str, Any]:
    """Where the run ran: platform, Python, cores, host name."""
    return {
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "implementation": platform.python_implementation(),
        "cpu_count": os.cpu_count(),
        "hostname": socket.gethostname(),
    }


class RunStore:
    """The results of one experiment in one run directory.

    Args:
        out_dir: the run directory.
        experiment_name: the experiment's name, for `run.json`.
        experiment_hash: hash of the expanded experiment; parts of other hashes are ignored.
        metadata: anything else to keep in `run.json` under `"metadata"` (profile, spec, ...).
    """

    def __init__(
        self,
        out_dir: str | Path,
        experiment_name: str,
        experiment_hash: str,
        metadata: dict[str, Any] | None = None,
    ):
        if not experiment_hash or any(c in experiment_hash for c in "/\\. "):
            raise ValueError(f"experiment hash must be a plain token, got {experiment_hash!r}")
        self.out_dir = Path(out_dir)
        self.experiment_name = experiment_name
        self.experiment_hash = experiment_hash
        self.metadata = dict(metadata or {})
        self.parts_dir = self.out_dir / PARTS_DIR / experiment_hash
        self.started_utc = _utc_now()

    def part_path(self, key: str, error: bool = False) -> Path:
        """The part file of one trial key (`error`: of a trial that ended in an error)."""
        return self.parts_dir / (f"{key}{ERROR_SUFFIX}" if error else f"{key}{PART_SUFFIX}")

    def _part_files(self) -> tuple[set[str], set[str]]:
        """(keys with a result part, keys with an error part), temporary files ignored."""
        done: set[str] = set()
        errors: set[str] = set()
        if self.parts_dir.is_dir():
            for p in self.parts_dir.iterdir():
                name = p.name
                if name.startswith("."):
                    continue
                if name.endswith(ERROR_SUFFIX):
                    errors.add(name[: -len(ERROR_SUFFIX)])
                elif name.endswith(PART_SUFFIX):
                    done.add(name[: -len(PART_SUFFIX)])
        return done, errors

    def done_keys(self) -> set[str]:
        """Keys of the trials finished for this experiment hash (errors are not finished)."""
        return self._part_files()[0]

    def error_keys(self) -> set[str]:
        """Keys of the trials whose last run ended in an error (run again on resume)."""
        done, errors = self._part_files()
        return errors - done

    def success(self, key: str) -> bool:
        """The ``success`` of a finished trial, read from its part file."""
        table = pq.read_table(self.part_path(key), columns=["success"])
        return bool(table.column("success")[0].as_py())

    def row(self, record: Any, row: dict[str, Any], order: int) -> dict[str, Any]:
        """The table row of one trial: key, order, input columns, result columns."""
        inputs = record_columns(record)
        outputs = result_columns(row)
        # A result may echo an input (a trial reporting its material); the same value is kept
        # once, a different one is a bug in the trial.
        for name in set(inputs) & set(outputs):
            if outputs[name] == inputs[name]:
                del outputs[name]
        clash = (set(inputs) | set(KEY_COLUMNS)) & set(outputs)
        if clash:
            raise ValueError(f"result columns contradict input columns: {sorted(clash)}")
        return {"trial_key": record_key(record), "trial_order": int(order), **inputs, **outputs}

    def write(self, record: Any, row: dict[str, Any], order: int) -> Path:
        """Write one trial's part file atomically; returns its path."""
        full = self.row(record, row, order)
        table = pa.Table.from_pylist([full])
        key = full["trial_key"]
        error = full.get("outcome") == "error"
        path = self.part_path(key, error=error)
        atomic_write(path, lambda tmp: pq.write_table(table, tmp), suffix=".parquet.tmp")
        if not error:
            with contextlib.suppress(FileNotFoundError):
                self.part_path(key, error=True).unlink()
        return path

    def _read_parts(self, order: dict[str, int] | None) -> pa.Table | None:
        done, errors = self._part_files()
        present = done | errors
        keys = sorted(present) if order is None else [k for k in order if k in present]
        tables = []
        for key in keys:
            table = pq.read_table(self.part_path(key, error=key not in done))
            crash_point("consolidate")
            if order is not None:
                index = table.schema.get_field_index("trial_order")
                table = table.set_column(
                    index, "trial_order", pa.array([order[key]], type=pa.int64())
                )
            tables.append(table)
        if not tables:
            return None
        tables.sort(key=lambda t: t.column("trial_order")[0].as_py())
        return pa.concat_tables(tables, promote_options="permissive")

    def table(self, order: dict[str, int] | None = None):
        """The current-hash parts as a DataFrame sorted by trial order (None: every part)."""
        import pandas as pd

        table = self._read_parts(order)
        if table is None:
            return pd.DataFrame(columns=list(KEY_COLUMNS))
        return table.to_pandas().reset_index(drop=True)

    def finalize(self, order: dict[str, int] | None = None):
        """Write `trials.parquet` and `run.json` (both atomically); returns the table.

        Args:
            order: trial key -> position in the expansion. Only those keys are in the table,
                with those positions (so a narrower expansion of the same hash shows only its
                trials); None takes every part of this hash with its stored order.
        """
        table = self._read_parts(order)
        if table is None:
            table = pa.table({"trial_key": pa.array([], pa.string()),
                              "trial_order": pa.array([], pa.int64())})  # fmt: skip
        atomic_write(
            self.out_dir / TRIALS_FILE,
            lambda tmp: pq.write_table(table, tmp),
            suffix=".parquet.tmp",
        )
        frame = table.to_pandas().reset_index(drop=True)
        crash_point("run_json")
        _write_json(self.out_dir / RUN_FILE, self._run_info(frame))
        self._remove_stale_temporaries()
        return frame

    def _run_info(self, frame) -> dict[str, Any]:
        engines: dict[str, Any] = {}
        if "engine" in frame.columns:
            for engine, group in frame.groupby("engine", sort=True):
                versions = sorted(
                    {str(v) for v in group.get("engine_version", []) if isinstance(v, str)}
                )
                settings = []
                for text in group.get("solver_settings_json", []):
                    if isinstance(text, str) and json.loads(text) not in settings:
                        settings.append(json.loads(text))
                engines[str(engine)] = {
                    "version": versions[0] if len(versions) == 1 else (versions or None),
                    "solver_settings": settings[0] if len(settings) == 1 else (settings or None),
                    "trials": len(group),
                }
        outcomes = Counter(str(v) for v in frame.get("outcome", []))
        return {
            "schema_version": SCHEMA_VERSION,
            "experiment": self.experiment_name,
            "experiment_hash": self.experiment_hash,
            "engines": engines,
            "git": git_info(),
            "machine": machine_info(),
            "started_utc": self.started_utc,
            "finished_utc": _utc_now(),
            "trials": len(frame),
            "outcomes": dict(sorted(outcomes.items())),
            "nondeterministic_columns": list(NONDETERMINISTIC_COLUMNS),
            "metadata": self.metadata,
        }

    def _remove_stale_temporaries(self) -> None:
        """Temporary files left by a killed writer (one writer per directory)."""
        for directory in (self.out_dir, self.parts_dir):
            if directory.is_dir():
                for p in directory.iterdir():
                    if p.name.startswith(".") and p.name.endswith(".tmp"):
                        with contextlib.suppress(OSError):
                            p.unlink()


def read_run(out_dir: str | Path):
    """`(run.json as a dict, trials.parquet as a DataFrame)` of a finished run directory.

    Raises:
        FileNotFoundError: the directory holds no finished run.
        RunFormatError: `run.json` has another schema version.
    """
    import pandas as pd

    out_dir = Path(out_dir)
    run_file = out_dir / RUN_FILE
    if not run_file.is_file():
        raise FileNotFoundError(
            f"{out_dir}: no {RUN_FILE}; not a finished run directory (run `suctionbench run` "
            "to complete it)"
        )
    metadata = json.loads(run_file.read_text())
    version = metadata.get("schema_version")
    if version != SCHEMA_VERSION:
        raise RunFormatError(
            f"{run_file}: schema version {version!r}, this suctionbench reads version "
            f"{SCHEMA_VERSION}; rerun the experiment into a new directory (--out) or delete "
            f"{out_dir} and run it again"
        )
    return metadata, pd.read_parquet(out_dir / TRIALS_FILE)
