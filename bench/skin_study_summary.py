"""The skin study's gains so far, from its run directories: the summary the README quotes.

Reads every ``pvc_tube_grid-<setting>[-grid<step>mm]`` run directory of a
``suctionbench skin-study`` output, finished study or not (a run counts once it has written its
``run.json``, i.e. once all its trials are in), and writes one row per engine and run: the skin
stiffness (None without the skin), the grid step the region was searched to, the PVC suction
and drag gains as the study report scores them (`harness.scoring.report.skin.gains_of`), the
trials and their summed wall time, and the commit the run was made at. ``--table`` prints the
markdown table of a written summary and, per run setting and grid step, the engines' spread of
the suction gain.

    .venv/bin/python bench/skin_study_summary.py STUDY_DIR [--json FILE]
    .venv/bin/python bench/skin_study_summary.py --table results/bench/skin_study_paper.json
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

from suctionbench.harness.skin_study import GRID, scored_run

_RUN = re.compile(rf"^{GRID}-(?P<setting>rigid|skin-[0-9.e+]+)(?:-grid[0-9.]+mm)?$")


def summarize(study_dir: Path) -> dict:
    """The summary of every finished run under `study_dir` (module docstring)."""
    from suctionbench.harness.scoring.report import skin as finding

    rows = []
    for path in sorted(study_dir.iterdir()):
        match = _RUN.match(path.name)
        scored = None if match is None else scored_run(path, match["setting"])
        if scored is None:
            continue
        data, stiffness, step_m = scored
        setting = match["setting"]
        git = data.info.get("git") or {}
        commit = (git.get("commit") or "")[:7] + ("-dirty" if git.get("dirty") else "")
        table = data.table
        for gain in finding.gains_of(setting, stiffness, table, dict(data.params), step_m):
            engine = gain["engine"]
            mine = table[table["engine"] == engine]
            rows.append(
                {
                    "run": path.name,
                    "engine": engine,
                    "stiffness_n_per_m": stiffness,
                    "grid_step_m": step_m,
                    "timestep_s": float(mine["timestep_s"].iloc[0]),
                    "suction_gain_pct": _finite(gain["suction_gain_pct"]),
                    "drag_gain_pct": _finite(gain["drag_gain_pct"]),
                    "trials": int(len(mine)),
                    "trial_wall_s": round(float(mine["wall_time_s"].fillna(0.0).sum()), 1),
                    "commit": commit,
                }
            )
    if not rows:
        raise SystemExit(f"{study_dir}: no finished {GRID}-<setting> run below it")
    return {"study": study_dir.name, "rows": rows}


def _finite(value) -> float | None:
    return None if value is None or not math.isfinite(float(value)) else round(float(value), 2)


def _stiffness(k: float | None) -> str:
    return "none (rigid pad)" if k is None else f"{k:g}"


def _run_order(row: dict) -> tuple[float, float]:
    """Softest skin first, without the skin last; the coarser grid first."""
    stiffness = row["stiffness_n_per_m"]
    return (math.inf if stiffness is None else stiffness, -row["grid_step_m"])


def markdown_table(summary: dict) -> str:
    """One row per run and engine, softest skin first, without the skin last."""
    lines = [
        "| skin stiffness (N/m) | grid step (mm) | engine | step (ms) | suction gain (paper 34 %) "
        "| drag gain | trials | trial time (s) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    order = sorted(summary["rows"], key=lambda r: (*_run_order(r), r["engine"]))
    for r in order:
        gains = [
            "-" if r[k] is None else f"{r[k]:.1f} %" for k in ("suction_gain_pct", "drag_gain_pct")
        ]
        lines.append(
            f"| {_stiffness(r['stiffness_n_per_m'])} | {r['grid_step_m'] * 1e3:g} | {r['engine']} "
            f"| {r['timestep_s'] * 1e3:g} | {gains[0]} | {gains[1]} | {r['trials']} "
            f"| {r['trial_wall_s']:.0f} |"
        )
    return "\n".join(lines)


def spreads(summary: dict) -> list[dict]:
    """Per run (a setting at one grid step): the engines' suction gains and their spread."""
    out = []
    by_run: dict[str, list[dict]] = {}
    for r in summary["rows"]:
        by_run.setdefault(r["run"], []).append(r)
    for run, rows in sorted(by_run.items(), key=lambda item: _run_order(item[1][0])):
        gains = {
            r["engine"]: r["suction_gain_pct"] for r in rows if r["suction_gain_pct"] is not None
        }
        if len(gains) < 2:
            continue
        out.append(
            {
                "run": run,
                "stiffness_n_per_m": rows[0]["stiffness_n_per_m"],
                "grid_step_m": rows[0]["grid_step_m"],
                "gains_pct": gains,
                "spread_points": round(max(gains.values()) - min(gains.values()), 2),
            }
        )
    return out


def spread_sentences(summary: dict) -> list[str]:
    """One sentence per run: the engines' spread of the PVC suction gain."""
    out = []
    for s in spreads(summary):
        gains = s["gains_pct"]
        low, high = min(gains, key=gains.get), max(gains, key=gains.get)
        k = s["stiffness_n_per_m"]
        where = "Without the skin" if k is None else f"With a {k:g} N/m skin"
        out.append(
            f"{where}, PVC grid to {s['grid_step_m'] * 1e3:g} mm: the suction gain spreads "
            f"{s['spread_points']:.1f} points across {len(gains)} engines ({low} "
            f"{gains[low]:.1f} % to {high} {gains[high]:.1f} %)."
        )
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("study_dir", type=Path, nargs="?")
    parser.add_argument("--json", type=Path, default=None, help="write the summary here")
    parser.add_argument("--table", type=Path, default=None, help="print a summary's table")
    args = parser.parse_args(argv)
    if args.table is not None:
        summary = json.loads(args.table.read_text(encoding="utf-8"))
    elif args.study_dir is not None:
        summary = summarize(args.study_dir)
        if args.json is not None:
            args.json.write_text(json.dumps(summary, indent=1) + "\n", encoding="utf-8")
    else:
        parser.error("give a study directory or --table FILE")
    print(markdown_table(summary))
    print()
    for sentence in spread_sentences(summary):
        print(f"- {sentence}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
