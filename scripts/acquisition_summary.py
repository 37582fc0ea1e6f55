"""Per-engine summary of an acquisition run: fingertip speeds, region areas and gains, outcomes.

    .venv/bin/python scripts/acquisition_summary.py RUN_DIR [--x-max-m 0.14] [--y-max-m 0.12]

RUN_DIR is a `suctionbench run` directory (or one experiment's directory of a reproduce run).
The grid step and mirroring come from the run (`harness.scoring.check.load_run`); `--x-max-m`
and `--y-max-m` keep only the cells inside a smaller grid, to compare runs on the same cells.
Prints one block per engine: peak fingertip speed median / 95th percentile / maximum over the
trials (contacts included) and on the empty hand, the areas without hydrodynamics, with drag,
with drag and suction, the suction and drag gains (Sec. IV-A), truncated regions and outcomes.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from suctionbench.harness.scoring.check import load_run
from suctionbench.harness.scoring.metrics import experiment_metrics


def summarize(run_dir: str, x_max_m: float | None, y_max_m: float | None) -> str:
    """The summary text of one acquisition run."""
    run = load_run(run_dir)
    lines = []
    for name, data in run.experiments.items():
        df = data.table
        if df is None or "x_m" not in df.columns:
            continue
        if x_max_m is not None:
            df = df[df["x_m"].abs() <= x_max_m + 1e-9]
        if y_max_m is not None:
            df = df[df["y_m"] <= y_max_m + 1e-9]
        metrics = experiment_metrics(name, df, data.params)
        lines.append(f"{name} ({len(df)} trials)")
        for engine, rows in df.groupby("engine"):
            m = metrics.get(str(engine), {})
            v = rows["peak_fingertip_speed_ms"].to_numpy(dtype=float)
            cut = [k for k in m if k.startswith("region_truncated{")]

            def cm2(key: str, m=m) -> str:
                return f"{m[key] * 1e4:.0f}" if key in m else "-"

            def pct(key: str, m=m) -> str:
                return f"{m[key]:.1f} %" if key in m else "not scored"

            lines.append(
                f"  {engine}: fingertip speed median {np.median(v):.3f}, p95 "
                f"{np.percentile(v, 95):.3f}, max {v.max():.3f} m/s; empty hand "
                f"{m.get('max_fingertip_speed_ms', float('nan')):.3f} m/s"
            )
            lines.append(
                f"    area cm^2: none {cm2('area_none_m2')}, drag {cm2('area_drag_m2')}, "
                f"drag+suction {cm2('area_drag_suction_m2')}; suction gain "
                f"{pct('suction_gain_pct')}, drag gain {pct('drag_gain_pct')}"
            )
            counts = rows["outcome"].value_counts().to_dict()
            lines.append(
                f"    truncated: {', '.join(cut) or 'none'}; outcomes: "
                + ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
            )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--x-max-m", type=float, default=None)
    parser.add_argument("--y-max-m", type=float, default=None)
    args = parser.parse_args(argv)
    print(summarize(args.run_dir, args.x_max_m, args.y_max_m))
    return 0


if __name__ == "__main__":
    sys.exit(main())
