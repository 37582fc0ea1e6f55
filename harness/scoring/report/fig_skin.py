"""Figure of the skin finding: the PVC suction and drag gains against the skin's stiffness, per
engine, with the paper's 34 % (Sec. IV-A) as a line; the run without the skin at the right
edge."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from suctionbench.harness.scoring.report.canvas import _color, _new_figure, _not_run
from suctionbench.harness.scoring.report.skin import PAPER_SUCTION_GAIN_PCT

RIGID_X_FACTOR = 3.0
"""The rigid point is drawn this factor beyond the stiffest skin."""


def draw_gains_vs_stiffness(rows: pd.DataFrame) -> tuple[Figure, str]:
    """The suction gain [%] (left, with the paper's 34 %) and the drag gain [%] (right, with
    0 %: the paper's drag result is a positive gain, Sec. IV-A) against skin stiffness [N/m]
    (log), one line per engine.

    Returns:
        The figure and a note ("" when at least one point was drawn); a panel with no point
        says "not run" itself.
    """
    fig = _new_figure(11.0, 4.5)
    finite = rows[np.isfinite(rows["stiffness_n_per_m"].astype(float))]
    top = float(finite["stiffness_n_per_m"].max()) if len(finite) else 1e5
    rigid_x = RIGID_X_FACTOR * top
    drawn_in_all = 0
    panels = (
        ("suction_gain_pct", "PVC suction gain [%]", PAPER_SUCTION_GAIN_PCT, "paper (34 %)"),
        ("drag_gain_pct", "PVC drag gain [%]", 0.0, "paper: positive"),
    )
    for i, (column, label, paper_pct, paper_label) in enumerate(panels):
        ax = fig.add_subplot(1, 2, i + 1)
        drawn = 0
        for engine, group in rows.groupby("engine", sort=True):
            group = group[group[column].notna()]
            k = group["stiffness_n_per_m"].to_numpy(dtype=float)
            gain = group[column].to_numpy(dtype=float)
            skin = np.isfinite(k)
            order = np.argsort(k[skin])
            if skin.any():
                ax.plot(k[skin][order], gain[skin][order], "o-", color=_color(engine), label=engine)
                drawn += int(skin.sum())
            if (~skin).any():
                ax.plot([rigid_x], gain[~skin][:1], "s", color=_color(engine), mfc="none", mew=2)
                drawn += 1
        ax.axhline(paper_pct, color="k", ls="--", lw=1.2, label=paper_label)
        ax.set_xscale("log")
        ax.set_xlabel("skin stiffness [N/m] (open squares: no skin, stiff contact)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, which="both")
        if drawn:
            ax.legend(fontsize=8)
        else:
            _not_run(ax)
        drawn_in_all += drawn
    fig.suptitle("PVC tube: the gains against the orifice's skin")
    fig.tight_layout()
    return fig, "" if drawn_in_all else "not run"


__all__ = ["draw_gains_vs_stiffness"]
