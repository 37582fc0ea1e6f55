"""What the figures and ``report.md`` share: file names, the figure list, run accessors, numbers.

No matplotlib here: `harness.scoring.report.text` takes what it shares with the figures
from this module, not from the drawing modules.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import pandas as pd

from suctionbench.harness.physics import (
    FRICTION_MATERIALS,
    FRICTION_MEDIA,
    FRICTION_STATES,
    friction_coefficient,
    friction_std,
)
from suctionbench.harness.scoring.metrics import metric_key
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.scoring.run_data import RunData

REPORT_FILE = "report.md"
DETAILS_FILE = "report_details.md"
"""Every claim row and every engine-disagreement table, beside the report (which links it)."""
FIGURES_DIR = "figures"
FIGURES: tuple[tuple[str, str, str], ...] = (
    ("fig05", "fig05_suction_force.png", "Fig. 5: suction force vs gap, eq. (5)"),
    ("fig07", "fig07_pvc_grid.png", "Fig. 7: PVC tube grasp regions and rays"),
    ("fig09", "fig09_area_vs_mass.png", "Fig. 9: region area vs object mass"),
    ("fig10", "fig10_pump_gain.png", "Fig. 10: suction gain vs mass per pump scale"),
    ("fig11", "fig11_tilt_regions.png", "Fig. 11: aligned vs 5° tilted regions"),
    ("fig14", "fig14_pinch_map.png", "Fig. 14: maximum pull-out force over α and μ"),
    ("fig15", "fig15_squeeze_limit.png", "Fig. 15: squeeze limit vs vertex angle"),
    ("table1", "table1_friction.png", "Table I: measured friction coefficients"),
)
"""(key, file name under ``figures/``, caption) of every figure the report writes."""


def _table(run: RunData, name: str) -> pd.DataFrame | None:
    data = run.experiments.get(name)
    if data is None or data.table is None or data.table.empty:
        return None
    return data.table


def _params(run: RunData, name: str) -> dict[str, Any]:
    data = run.experiments.get(name)
    return dict(data.params) if data is not None else {}


def _engines_of(df: pd.DataFrame) -> list[str]:
    return sorted({str(e) for e in df["engine"].dropna()}) if "engine" in df.columns else []


def _grid_step(params: Mapping[str, Any]) -> tuple[float, float] | None:
    step = params.get("grid_step_m")
    if step is None:
        return None
    if isinstance(step, int | float):
        return float(step), float(params.get("grid_step_y_m") or step)
    dx, dy = step
    return float(dx), float(dy)


def _mirrored_cells(cells: pd.DataFrame, mirror: bool) -> pd.DataFrame:
    if not mirror:
        return cells
    side = cells[cells["x_m"] > 1e-9].copy()
    side["x_m"] = -side["x_m"]
    return pd.concat([cells, side], ignore_index=True)


def _fmt(value: float | None, digits: int = 4) -> str:
    if value is None:
        return "–"
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    return f"{value:.{digits}g}"


def _table1_rows(run: RunData, report: CheckReport) -> list[dict[str, Any]]:
    metrics = report.metrics.get("friction_table", {})
    rows = []
    for material in FRICTION_MATERIALS:
        for medium in FRICTION_MEDIA:
            for state in FRICTION_STATES:
                key = metric_key(f"mu_{state}", {"material": material, "medium": medium})
                rows.append(
                    {
                        "material": material,
                        "medium": medium,
                        "state": state,
                        "paper": friction_coefficient(material, medium, state),
                        "std": friction_std(material, medium, state),
                        "engines": {e: m.get(key) for e, m in sorted(metrics.items())},
                    }
                )
    return rows
