"""What the orifice's skin and the stiff contact under it do to the whole reproduction.

Reads finished ``reproduce`` runs of one profile: the first as shipped (the reference), each
other one a variant (``--contact stiff``: the engines' stiff contacts alone; ``--skin``: the
harness's skin on them, on every grasp-acquisition experiment). Per run it writes its setting
(contact and skin of its grasp experiments), the headline's paper-result counts per engine
(rows that hold and fail under their control, that hold under it too, that fail), the
paper-result claims on whose verdict the engines differ, the trials' summed wall time in the
grasp experiments per engine, and the elapsed and CPU seconds of its ``/usr/bin/time -v``
log; per variant, every claim × engine row whose verdict differs from the reference's, and its
time as a ratio of the reference's. Nothing is simulated; run the commands one after the other
on the same idle cores:

    suctionbench reproduce --profile quick --out A                       # /usr/bin/time -v > A.log
    suctionbench reproduce --profile quick --contact stiff --out B       # > B.log
    suctionbench reproduce --profile quick --skin default --out C        # > C.log
    .venv/bin/python bench/skin_reproduce.py A B C --time-logs A.log B.log C.log --json FILE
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


def grasp_setting(run) -> tuple[str, float | None]:
    """(contact, skin stiffness [N/m] or None) of the grasp-acquisition experiments of a loaded
    run (`RunData`); a skin without a stated stiffness has the hand's, as the report reads it."""
    from suctionbench.harness.model.hand import HandMechanics

    contacts, skins = set(), set()
    for name in GRASP_EXPERIMENTS:
        experiment = run.experiments[name].info["metadata"]["experiment"]
        contacts.add(experiment.get("contact", "default"))
        hand = experiment.get("hand") or {}
        mechanics = HandMechanics.load(**(hand.get("mechanics") or {}))
        skins.add(mechanics.skin_stiffness_n_per_m if hand.get("skin") else None)
    if len(contacts) != 1 or len(skins) != 1:
        raise SystemExit(f"{run.path}: its grasp experiments ran with several contacts or skins")
    return contacts.pop(), skins.pop()


def label(contact: str, skin_n_per_m: float | None) -> str:
    """How the docs name a setting."""
    if skin_n_per_m is not None:
        return f"skin {skin_n_per_m:g} N/m"
    return "as shipped" if contact == "default" else f"{contact} contact"


def run_summary(run_dir: Path, log: Path | None) -> tuple[dict, dict]:
    """(the run's summary, claim@engine -> (verdict, simulated, evidence)) of one run."""
    report = check_run(run_dir, baselines_dir=None)
    contact, skin = grasp_setting(report.run)
    trials = trial_tables(run_dir)
    grasps = trials[trials["experiment"].str.split("/").str[0].isin(GRASP_EXPERIMENTS)]
    by_claim: dict[str, set[str]] = {}
    for r in report.claim_rows("paper_result"):
        by_claim.setdefault(r.claim, set()).add(r.verdict)
    summary = {
        "run": run_dir.name,
        "label": label(contact, skin),
        "profile": report.run.profile,
        "contact": contact,
        "skin_n_per_m": skin,
        "commit": run_commit(run_dir),
        "headline": {
            engine: {k: c[k] for k in ("discriminating", "non_discriminating", "pass", "fail")}
            for engine, c in report.paper_counts_by_engine().items()
        },
        "paper_claims": len(by_claim),
        "paper_claims_engines_differ": sorted(c for c, v in by_claim.items() if len(v) > 1),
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
    return summary, verdicts


def changed_rows(reference: dict, variant: dict) -> list[dict]:
    """The claim × engine rows whose verdict differs between the two runs' verdicts."""
    rows = []
    for key in sorted(set(reference) | set(variant)):
        before = reference.get(key, (None, None, None))
        after = variant.get(key, (None, None, None))
        if before[0] != after[0]:
            claim, engine = key.rsplit("@", 1)
            rows.append(
                {
                    "claim": claim,
                    "engine": engine,
                    "evidence": before[2] or after[2],
                    "reference": {"verdict": before[0], "simulated": before[1]},
                    "variant": {"verdict": after[0], "simulated": after[1]},
                }
            )
    return rows


def compare(runs: list[Path], logs: list[Path] | None = None) -> dict:
    """The JSON this bench writes (module docstring); `runs[0]` is the reference."""
    logs = logs or [None] * len(runs)
    if len(logs) != len(runs):
        raise SystemExit(f"{len(runs)} runs but {len(logs)} time logs")
    summaries = [run_summary(run, log) for run, log in zip(runs, logs, strict=True)]
    reference, reference_verdicts = summaries[0]
    profiles = sorted({s["profile"] for s, _ in summaries})
    if len(profiles) != 1:
        raise SystemExit(f"runs of several profiles: {', '.join(profiles)}")
    variants = []
    for summary, verdicts in summaries[1:]:
        summary["changed"] = changed_rows(reference_verdicts, verdicts)
        if "elapsed_s" in reference and "elapsed_s" in summary:
            summary["elapsed_ratio"] = round(summary["elapsed_s"] / reference["elapsed_s"], 2)
            summary["cpu_ratio"] = round(summary["cpu_s"] / reference["cpu_s"], 2)
        variants.append(summary)
    return {"machine": this_machine(), "reference": reference, "variants": variants}


def _value(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return "–" if v is None else str(v)


def markdown_tables(result: dict) -> str:
    """Per run its time, the claims the engines differ on and each engine's held and
    discriminating paper results; then per variant the rows whose verdict changed."""
    runs = [result["reference"], *result["variants"]]
    engines = sorted(result["reference"]["headline"])
    lines = [
        "| setting | elapsed (s) | CPU (s) | paper claims the engines differ on | "
        + " | ".join(f"{e}: held, discriminating" for e in engines)
        + " | "
        + " | ".join(f"{e}: grasp trials (s)" for e in engines)
        + " |",
        "|---" * (4 + 2 * len(engines)) + "|",
    ]
    for run in runs:
        cells = [
            run["label"],
            f"{run['elapsed_s']:.0f}" if "elapsed_s" in run else "–",
            f"{run['cpu_s']:.0f}" if "cpu_s" in run else "–",
            f"{len(run['paper_claims_engines_differ'])} of {run['paper_claims']}",
            *(str(run["headline"][e]["discriminating"]) for e in engines),
            *(f"{run['grasp_trial_time_s'][e]:.0f}" for e in engines),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    for run in result["variants"]:
        lines += [
            "",
            f"Verdicts that differ, {result['reference']['label']} -> {run['label']}:",
            "",
            "| claim | engine | " + result["reference"]["label"] + f" | {run['label']} |",
            "|---|---|---|---|",
        ]
        for row in run["changed"]:
            r, v = row["reference"], row["variant"]
            lines.append(
                f"| `{row['claim']}` | {row['engine']} | {r['verdict']} "
                f"({_value(r['simulated'])}) | {v['verdict']} ({_value(v['simulated'])}) |"
            )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", type=Path, help="the reference run, then variants")
    parser.add_argument("--time-logs", nargs="+", type=Path, help="their /usr/bin/time -v logs")
    parser.add_argument("--json", type=Path, help="write the comparison here")
    parser.add_argument("--table", type=Path, help="print the markdown tables of a JSON")
    args = parser.parse_args(argv)
    if args.table:
        print(markdown_tables(json.loads(args.table.read_text(encoding="utf-8"))), end="")
        return 0
    if len(args.runs) < 2:
        parser.error("give the run as shipped and at least one variant")
    result = compare(args.runs, args.time_logs)
    text = json.dumps(result, indent=1) + "\n"
    if args.json:
        args.json.write_text(text, encoding="utf-8")
    else:
        print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
