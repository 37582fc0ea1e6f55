"""The README's timings table, rendered from `results/bench/timings.json`.

Each entry of the JSON is one whole command timed with `/usr/bin/time -v`: its elapsed time,
its CPU-seconds (user + system: the work itself, comparable across loads), the machine it ran
on (`nproc`, CPU model) and what else ran beside it (`load`). The README's table is this
script's output, and `tests/test_readme_numbers.py` checks that it still is.

    .venv/bin/python bench/timings_table.py [results/bench/timings.json]
    .venv/bin/python bench/timings_table.py record TIME_LOG --command "make reproduce" \\
        --what "every paper experiment, quick profile" --commit abc1234 [--file timings.json]

`record` adds (or replaces, by command) the row of a command from the `/usr/bin/time -v`
output in TIME_LOG, with this machine's `nproc` and CPU model.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import sys
from pathlib import Path

DEFAULT = Path(__file__).resolve().parents[1] / "results" / "bench" / "timings.json"


def _minutes(seconds: float) -> str:
    minutes, rest = divmod(round(seconds), 60)
    return f"{minutes} min {rest:02d} s"


def render(data: dict) -> str:
    """The markdown table (and its one-line caption) of a timings file."""
    lines = [
        "Measured with `/usr/bin/time -v`: elapsed time, and CPU-seconds (user + system, the "
        "work itself, comparable across loads).",
        "",
        "| command | what it runs | machine | commit | elapsed | CPU-s |",
        "|---|---|---|---|---|---|",
    ]
    for run in data["runs"]:
        m = run["machine"]
        lines.append(
            f"| `{run['command']}` | {run['what']} | {m['cpu_model']}, {m['nproc']} cores, "
            f"{run.get('load', 'idle')} | "
            f"`{run['commit']}` | {_minutes(run['elapsed_s'])} | {run['cpu_s']:.0f} |"
        )
    return "\n".join(lines)


def parse_time_log(text: str) -> tuple[float, float]:
    """(elapsed, user + system) seconds from `/usr/bin/time -v` output."""
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", text)
    user = re.search(r"User time \(seconds\): ([\d.]+)", text)
    system = re.search(r"System time \(seconds\): ([\d.]+)", text)
    if not (wall and user and system):
        raise ValueError("no /usr/bin/time -v summary in the log")
    elapsed = 0.0
    for part in wall.group(1).split(":"):
        elapsed = elapsed * 60 + float(part)
    return elapsed, float(user.group(1)) + float(system.group(1))


def this_machine() -> dict:
    """`nproc` and the CPU model of this machine (from /proc/cpuinfo on Linux)."""
    model = platform.processor() or platform.machine()
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file():
        found = re.search(r"^model name\s*:\s*(.+)$", cpuinfo.read_text(), re.MULTILINE)
        model = found.group(1).strip() if found else model
    model = re.sub(r"\((R|TM)\)", "", model).replace(" Processor", "").strip()
    return {"nproc": os.cpu_count(), "cpu_model": model}


def record(
    path: Path, log: Path, command: str, what: str, commit: str, load: str = "idle"
) -> dict:
    """Adds or replaces `command`'s row in the timings file; returns the row."""
    elapsed, cpu = parse_time_log(log.read_text(encoding="utf-8", errors="replace"))
    data = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {"runs": []}
    row = {
        "command": command,
        "what": what,
        "commit": commit,
        "elapsed_s": round(elapsed, 2),
        "cpu_s": round(cpu, 2),
        "machine": this_machine(),
        "load": load,
    }
    data["runs"] = [r for r in data["runs"] if r["command"] != command] + [row]
    path.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    return row


def main(argv: list[str]) -> int:
    if argv[:1] == ["record"]:
        parser = argparse.ArgumentParser(prog="timings_table.py record")
        parser.add_argument("log", type=Path)
        parser.add_argument("--command", required=True)
        parser.add_argument("--what", required=True)
        parser.add_argument("--commit", required=True)
        parser.add_argument("--load", default="idle", help="idle, or what else ran beside it")
        parser.add_argument("--file", type=Path, default=DEFAULT)
        args = parser.parse_args(argv[1:])
        print(record(args.file, args.log, args.command, args.what, args.commit, args.load))
        return 0
    parser = argparse.ArgumentParser(
        prog="timings_table.py",
        description="Print the README's timings table; `record TIME_LOG ...` adds a row.",
    )
    parser.add_argument("file", type=Path, nargs="?", default=DEFAULT)
    path = parser.parse_args(argv).file
    if not path.is_file():
        parser.error(f"{path}: no such timings file")
    print(render(json.loads(path.read_text(encoding="utf-8"))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
