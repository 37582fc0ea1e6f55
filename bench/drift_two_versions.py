"""A real drift run end to end: the CI profile under two engine releases, into a scratch history.

`suctionbench drift` is not run in CI (it needs the package registry and minutes per release);
this exercises it for real on two releases without touching the committed history: it makes
both environments, runs the CI profile in each, records the rows in ``<out>/verdicts.csv``
and writes what moved between them, then checks what it wrote. Exit 0 when both releases ran,
each gave one row per claim, and the table of what moved was written; 1 otherwise.

    .venv/bin/python bench/drift_two_versions.py [--engine mujoco] [--versions 4.1.0,4.2.0]
        [--out results/drift-bench]

MuJoCo 4.1.0 and 4.2.0, environments included: 7 min 35 s and 414 CPU-s on 2 cores shared with
a CI run (AMD EPYC); nothing moved between them.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import pandas as pd

from suctionbench.harness.drift import drift
from suctionbench.harness.scoring.history import read_history


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--engine", default="mujoco")
    parser.add_argument("--versions", default="4.1.0,4.2.0")
    parser.add_argument("--out", type=Path, default=Path("results/drift-bench"))
    args = parser.parse_args(argv)
    versions = [v for v in args.versions.split(",") if v]
    history = args.out / "verdicts.csv"
    results = drift(args.engine, versions, "ci", args.out, history=history)
    table = read_history(history)
    ok = True
    for result in results:
        # pybullet's versions read "pybullet 3.2.7 (API 202010061)"
        named = table["engine_version"].astype(str).str.contains(re.escape(result.version))
        rows = table[named & (table["claim"] != "*")]
        print(f"{args.engine} {result.version}: {result.status}, {len(rows)} claim rows")
        ok = ok and result.status == "ok" and rows["claim"].is_unique and len(rows) > 0
    moved_path = args.out / f"{args.engine}_moved.csv"
    if moved_path.is_file():
        moved = pd.read_csv(moved_path, dtype=str)
        print(f"what moved: {len(moved)} rows ({moved_path})")
    else:
        ok = False
        print(f"no table of what moved at {moved_path}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
