"""What the orifice's skin does to the whole reproduction: one profile run without and with it.

Reads two finished ``reproduce`` runs of the same profile, one as shipped and one with
``--skin`` (every grasp-acquisition experiment on the harness's skin and stiff contact), and
writes, per run, the skin it ran with, the headline's paper-result counts per engine (rows
that hold and fail under their control, that hold under it too, that fail), the paper-result
claims on whose verdict the engines differ, the trials' summed
wall time in the grasp experiments per engine, and the elapsed and CPU seconds from each run's
``/usr/bin/time -v`` log; then every claim × engine row whose verdict differs between them.
Nothing is simulated; run the two commands one after the other on the same idle cores:

    suctionbench reproduce --profile quick --out A          # under /usr/bin/time -v > A.log
    suctionbench reproduce --profile quick --skin default --out B   # > B.log
    .venv/bin/python bench/skin_reproduce.py A B --time-logs A.log B.log --json FILE
    .venv/bin/python bench/skin_reproduce.py --table FILE   # the markdown tables of a JSON
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from suctionbench.harness.scoring.check import check_run

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from timings_table import parse_time_log, this_machine  # noqa: E402
from trial_time_budget import GRASP_EXPERIMENTS, run_commit, trial_tables  # noqa: E402


def time_log(path: Path) -> dict[str, float]:
    """Elapsed and CPU (user + system) seconds from a ``/usr/bin/time -v`` log."""
    elapsed, cpu = parse_time_log(path.read_text(encoding="utf-8", errors="replace"))
    return {"elapsed_s": round(elapsed, 1), "cpu_s": round(cpu, 1)}


def run_summary(run_dir: Path, log: Path | None) -> tuple[dict, dict]:
    """(the run's summary, claim × engine -> (verdict, simulated)) of one reproduce run."""
    index = json.loads((run_dir / "run.json").read_text(encoding="utf-8"))
    report = check_run(run_dir, baselines_dir=None)
    trials = trial_tables(run_dir)
    grasps = trials[trials["experiment"].str.split("/").str[0].isin(GRASP_EXPERIMENTS)]
    summary = {
        "run": run_dir.name,
        "profile": index.get("profile"),
        "skin_n_per_m": index.get("skin_n_per_m"),
        "commit": run_commit(run_dir),
        "headline": {
            engine: {k: c[k] for k in ("discriminating", "non_discriminating", "pass", "fail")}
            for engine, c in report.paper_counts_by_engine().items()
        },
        "paper_rows": len(report.claim_rows("paper_result")),
        "grasp_trial_time_s": {
            engine: round(float(group["wall_time_s"].fillna(0.0).sum()), 1)
            for engine, group in grasps.groupby("engine")
        },
    }
    if log is not None:
        summary.update(time_log(log))
    verdicts = {
        f"{r.claim}@{r.engine}": (r.verdict, r.simulated, r.evidence) for r in report.claim_rows()
    }
    by_claim: dict[str, set[str]] = {}
    for r in report.claim_rows("paper_result"):
        by_claim.setdefault(r.claim, set()).add(r.verdict)
    summary["paper_claims"] = len(by_claim)
    summary["paper_claims_engines_differ"] = sorted(c for c, v in by_claim.items() if len(v) > 1)
    return summary, verdicts


def compare(without: Path, with_skin: Path, logs: list[Path] | None = None) -> dict:
    """The JSON this bench writes (module docstring)."""
    logs = logs or [None, None]
    a, va = run_summary(without, logs[0])
    b, vb = run_summary(with_skin, logs[1])
    if a["profile"] != b["profile"]:
        raise SystemExit(f"runs of two profiles: {a['profile']} and {b['profile']}")
    changed = []
    for key in sorted(set(va) | set(vb)):
        before, after = va.get(key, (None, None, None)), vb.get(key, (None, None, None))
        if before[0] != after[0]:
            claim, engine = key.rsplit("@", 1)
            changed.append(
                {
                    "claim": claim,
                    "engine": engine,
                    "evidence": before[2] or after[2],
                    "without": {"verdict": before[0], "simulated": before[1]},
                    "with": {"verdict": after[0], "simulated": after[1]},
                }
            )
    result = {"machine": this_machine(), "without": a, "with": b, "changed": changed}
    if "elapsed_s" in a and "elapsed_s" in b:
        result["elapsed_ratio"] = round(b["elapsed_s"] / a["elapsed_s"], 2)
        result["cpu_ratio"] = round(b["cpu_s"] / a["cpu_s"], 2)
    return result


def _value(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return "–" if v is None else str(v)


def markdown_tables(result: dict) -> str:
    """The headline per engine without and with the skin, then the rows that changed."""
    a, b = result["without"], result["with"]
    lines = [
        "| engine | paper results held and discriminating, without the skin | with it | "
        "grasp trials' time without (s) | with (s) |",
        "|---|---|---|---|---|",
    ]
    for engine in sorted(a["headline"]):
        lines.append(
            f"| {engine} | {a['headline'][engine]['discriminating']} | "
            f"{b['headline'][engine]['discriminating']} | {a['grasp_trial_time_s'][engine]:.0f} "
            f"| {b['grasp_trial_time_s'][engine]:.0f} |"
        )
    lines += [
        "",
        "| claim | engine | without the skin | with it |",
        "|---|---|---|---|",
    ]
    for row in result["changed"]:
        w, s = row["without"], row["with"]
        lines.append(
            f"| `{row['claim']}` | {row['engine']} | {w['verdict']} ({_value(w['simulated'])}) "
            f"| {s['verdict']} ({_value(s['simulated'])}) |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", type=Path, help="WITHOUT WITH: the two run dirs")
    parser.add_argument("--time-logs", nargs=2, type=Path, help="their /usr/bin/time -v logs")
    parser.add_argument("--json", type=Path, help="write the comparison here")
    parser.add_argument("--table", type=Path, help="print the markdown tables of a JSON")
    args = parser.parse_args(argv)
    if args.table:
        print(markdown_tables(json.loads(args.table.read_text(encoding="utf-8"))), end="")
        return 0
    if len(args.runs) != 2:
        parser.error("give the run without the skin and the run with it")
    result = compare(args.runs[0], args.runs[1], args.time_logs)
    text = json.dumps(result, indent=1) + "\n"
    if args.json:
        args.json.write_text(text, encoding="utf-8")
    else:
        print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
