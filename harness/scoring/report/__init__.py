"""The run report: ``report.md`` (`text`) and one PNG per paper figure (`figures`, `fig_*`).

May import physics, `harness.scoring` (check, rows, run_data, claims, metrics) and matplotlib.
"""

from suctionbench.harness.scoring.report.common import (
    DETAILS_FILE,
    FIGURES,
    FIGURES_DIR,
    REPORT_FILE,
)
from suctionbench.harness.scoring.report.write import write_report

__all__ = ["DETAILS_FILE", "FIGURES", "REPORT_FILE", "FIGURES_DIR", "write_report"]
