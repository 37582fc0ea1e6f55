"""What ``suctionbench run`` prints at the end of an acquisition experiment, claims or not.

A user's own grid experiment names no published claim, so ``check`` has nothing to score;
the run still ends with what it measured: per engine and condition, the grasp region's area
(or that the region touches the grid's edge, so its area is not known), the suction and drag
gains where both regions are, and ``regions.png``, the outcome of every cell
(`harness.scoring.report.fig_regions.draw_regions`).
"""

from __future__ import annotations

from pathlib import Path

from suctionbench.harness.scoring.claims import load_published
from suctionbench.harness.scoring.report.canvas import _DPI
from suctionbench.harness.scoring.report.fig_regions import draw_regions
from suctionbench.harness.scoring.rows import score_run
from suctionbench.harness.scoring.run_data import load_run
from suctionbench.harness.scoring.truncation import truncated_conditions

__all__ = ["REGIONS_FIGURE", "acquisition_summary"]

REGIONS_FIGURE = "regions.png"
_AREA_KEYS = {
    "no_hydro": "area_none_m2",
    "drag": "area_drag_m2",
    "drag_suction": "area_drag_suction_m2",
}
_SLICE_AXES = ("object_mass_kg", "pump_scale", "tilt_deg")


def acquisition_summary(run_dir: str | Path) -> list[str]:
    """The lines `run` prints for a finished single-experiment acquisition run (module
    docstring), after writing ``regions.png`` into it; [] for any other kind of run."""
    run = load_run(run_dir)
    if run.kind != "single" or len(run.experiments) != 1:
        return []
    name, data = next(iter(run.experiments.items()))
    if data.table is None or data.params.get("kind") != "acquisition":
        return []
    report = score_run(run, load_published())
    metrics = report.metrics.get(name, {})
    lines = ["", "grasp regions (mirrored area; success is a power or two-finger grasp):"]
    for engine in sorted(metrics):
        m = metrics[engine]
        cells = []
        for condition in data.params.get("conditions", []):
            area = m.get(_AREA_KEYS.get(condition, ""))
            cut = condition in truncated_conditions(m)
            if area is not None:
                cells.append(f"{condition} {area * 1e4:.4g} cm²")
            elif cut:
                cells.append(f"{condition} touches the grid's edge (widen sweep.grid)")
        for gain in ("suction_gain_pct", "drag_gain_pct"):
            if m.get(gain) is not None:
                cells.append(f"{gain.split('_')[0]} gain {m[gain]:+.3g} %")
        lines.append(f"  {engine}: " + "; ".join(cells or ["no region"]))
    table = data.table
    one_slice = all(axis not in table.columns or table[axis].nunique() <= 1 for axis in _SLICE_AXES)
    if one_slice:
        fig, _ = draw_regions(run, report, name, f"{name}: grasp regions")
        path = Path(run_dir) / REGIONS_FIGURE
        fig.savefig(path, dpi=_DPI)
        lines.append(f"figure: {path}")
    return lines
