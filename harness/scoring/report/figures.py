"""Every figure of the report drawn into ``figures/``: one drawer per `FIGURES` key.

The drawers live in `harness.scoring.report.fig_forces` (Figs. 5, 14, 15, Table I) and
`harness.scoring.report.fig_regions` (Figs. 7, 9, 10, 11). Every figure is always written: one
whose data is missing says "not run" on it, one that cannot be drawn says why.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from matplotlib.figure import Figure

from suctionbench.harness.scoring.report.canvas import _DPI, _new_figure, _not_run
from suctionbench.harness.scoring.report.common import FIGURES
from suctionbench.harness.scoring.report.fig_forces import _fig05, _fig14, _fig15, _table1
from suctionbench.harness.scoring.report.fig_regions import _fig07, _fig09, _fig10, _fig11
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.scoring.run_data import RunData

_DRAWERS: dict[str, Callable[[RunData, CheckReport], tuple[Figure, str]]] = {
    "fig05": _fig05,
    "fig07": _fig07,
    "fig09": _fig09,
    "fig10": _fig10,
    "fig11": _fig11,
    "fig14": _fig14,
    "fig15": _fig15,
    "table1": _table1,
}


def _draw_all(run: RunData, report: CheckReport, out_dir: Path) -> dict[str, str]:
    """Write every figure; returns key -> note ("" when drawn with data)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    notes: dict[str, str] = {}
    for key, filename, caption in FIGURES:
        try:
            fig, note = _DRAWERS[key](run, report)
        except Exception as exc:  # one odd table must not cost the report its other figures
            fig = _new_figure(7.5, 4.0)
            ax = fig.add_subplot()
            ax.set_axis_off()
            _not_run(ax, f"could not draw: {type(exc).__name__}: {exc}"[:120])
            fig.suptitle(caption, fontsize=10)
            note = f"could not draw: {type(exc).__name__}: {exc}"
        fig.savefig(out_dir / filename, dpi=_DPI)
        notes[key] = note
    return notes
