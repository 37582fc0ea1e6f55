"""Output directories that cannot be written, and disks that fill: one line, exit 3 (2 for a bad
path), and the results written before stay readable (issue 14).

The full disk and the read-only directory are real where the tests run as root and may mount a
small tmpfs; everywhere, the same failures are also simulated in-process (a write that raises
ENOSPC, a directory that refuses new files with EACCES): root ignores file modes, so `chmod`
cannot make an unwritable directory here.
"""

from __future__ import annotations

import errno
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from suctionbench.harness.cli import main
from suctionbench.harness.runs.store import read_run

TINY = """schema_version: 1
name: tiny_map
description: a tiny analytic pinch map (eqs. 7-8), six points
paper: "Sec. V-B, Fig. 14"
kind: pinch_map
engines: [analytic]
timing: {max_squeeze_n: 5.5}
sweep:
  vertex_angle_deg: [5, 15, 45]
  mu: [0.2, 0.6]
"""
BIGGER = TINY.replace("[5, 15, 45]", "[5, 15, 25, 35, 45, 55, 65, 75]")


@pytest.fixture(autouse=True)
def _no_git(monkeypatch, tmp_path):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")
    monkeypatch.chdir(tmp_path)


def _experiments(tmp_path: Path) -> tuple[Path, Path]:
    tiny, bigger = tmp_path / "tiny.yaml", tmp_path / "bigger.yaml"
    tiny.write_text(TINY)
    bigger.write_text(BIGGER)
    return tiny, bigger


def _run(path: Path, out: Path, capsys) -> tuple[int, list[str]]:
    code = main(["run", str(path), "--out", str(out), "--workers", "1"])
    return code, capsys.readouterr().err.strip().splitlines()


def test_a_path_through_a_file_is_bad_input_and_writes_nothing(tmp_path, capsys):
    tiny, _ = _experiments(tmp_path)
    (tmp_path / "a_file").write_text("x")
    before = sorted(tmp_path.rglob("*"))
    for out in (tmp_path / "a_file", tmp_path / "a_file" / "run", Path("/etc/passwd/x")):
        code, err = _run(tiny, out, capsys)
        assert code == 2 and len(err) == 1, err
        assert err[0].startswith(f"suctionbench: error: --out {out}: ")
        assert "not a directory" in err[0]
    assert sorted(tmp_path.rglob("*")) == before


@pytest.mark.parametrize(
    "argv",
    [
        ["hand", "export", "--format", "urdf", "--out", "{file}/hand.urdf"],
        ["trial", "--engine", "mujoco", "--mcap", "{file}/trial.mcap"],
    ],
    ids=["hand_export", "trial_mcap"],
)
def test_other_output_paths_through_a_file_are_one_line_exit_2(argv, tmp_path, capsys):
    (tmp_path / "a_file").write_text("x")
    code = main([a.replace("{file}", str(tmp_path / "a_file")) for a in argv])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("suctionbench: error: "), err


def test_a_directory_that_refuses_files_is_exit_3_before_any_trial(tmp_path, capsys, monkeypatch):
    tiny, _ = _experiments(tmp_path)
    out = tmp_path / "locked"
    out.mkdir()
    real_mkstemp = tempfile.mkstemp

    def refuse(*args, dir=None, **kwargs):
        if dir is not None and Path(dir).resolve().is_relative_to(out):
            raise PermissionError(errno.EACCES, "Permission denied", str(dir))
        return real_mkstemp(*args, dir=dir, **kwargs)

    monkeypatch.setattr(tempfile, "mkstemp", refuse)
    code, err = _run(tiny, out, capsys)
    assert code == 3 and len(err) == 1, err
    assert err[0].startswith(f"suctionbench: error: cannot write in {out}: ")
    assert "Permission denied" in err[0]
    assert list(out.iterdir()) == []


def test_a_disk_that_fills_mid_run_is_one_line_exit_3_and_keeps_the_earlier_results(
    tmp_path, capsys, monkeypatch
):
    tiny, bigger = _experiments(tmp_path)
    out = tmp_path / "out"
    assert _run(tiny, out, capsys)[0] == 0
    earlier = read_run(out)[1]
    real_write = pq.write_table
    writes = []

    def fill_up(table, where, *args, **kwargs):
        writes.append(where)
        if len(writes) > 4:  # the fifth part file finds the disk full
            raise OSError(errno.ENOSPC, "No space left on device", str(where))
        return real_write(table, where, *args, **kwargs)

    monkeypatch.setattr(pq, "write_table", fill_up)
    code, err = _run(bigger, out, capsys)
    monkeypatch.setattr(pq, "write_table", real_write)
    assert code == 3 and len(err) == 1, err
    assert "No space left on device" in err[0] and "run the same command again" in err[0]
    assert read_run(out)[1].equals(earlier)  # the earlier table and run.json are untouched
    assert not list(out.rglob(".*.parquet.tmp"))
    assert _run(bigger, out, capsys)[0] == 0  # room again: the same command resumes
    resumed = read_run(out)[1]
    assert _run(bigger, tmp_path / "fresh", capsys)[0] == 0
    assert resumed.equals(read_run(tmp_path / "fresh")[1]) and len(resumed) == 16


def _can_mount() -> bool:
    return hasattr(os, "geteuid") and os.geteuid() == 0 and shutil.which("mount") is not None


@pytest.fixture
def small_tmpfs(tmp_path):
    """A 256 KiB tmpfs mounted in `tmp_path` (root only; skipped where mounting is refused)."""
    if not _can_mount():
        pytest.skip("mounting a tmpfs needs root")
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mnt)],
                          capture_output=True, check=False)  # fmt: skip
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs: {done.stderr.decode().strip()}")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


def test_a_real_full_disk_and_a_read_only_one(small_tmpfs, tmp_path, capsys):
    tiny, bigger = _experiments(tmp_path)
    out = small_tmpfs / "out"
    assert _run(tiny, out, capsys)[0] == 0
    earlier = read_run(out)[1]
    free = os.statvfs(small_tmpfs)
    filler = small_tmpfs / "filler"
    filler.write_bytes(b"\0" * max(0, free.f_bavail * free.f_frsize - 8192))
    code, err = _run(bigger, out, capsys)
    assert code == 3 and len(err) == 1, err
    assert "No space left on device" in err[0]
    assert read_run(out)[1].equals(earlier)
    filler.unlink()
    assert _run(bigger, out, capsys)[0] == 0
    assert len(read_run(out)[1]) == 16
    subprocess.run(["mount", "-o", "remount,ro", str(small_tmpfs)], check=True)
    code, err = _run(tiny, small_tmpfs / "again", capsys)
    assert code == 3 and len(err) == 1 and "Read-only file system" in err[0], err
    code, err = _run(bigger, out, capsys)  # the finished run reads on a read-only disk
    assert code == 3 and "Read-only file system" in err[0] and len(read_run(out)[1]) == 16
