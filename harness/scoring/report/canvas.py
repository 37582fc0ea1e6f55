"""The matplotlib canvas every figure draws on: size, resolution, engine colours, "not run".

Figures draw on an Agg canvas directly (no pyplot, no global backend switch).
"""

from __future__ import annotations

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

_DPI = 90
_ENGINE_COLORS = {
    "mujoco": "tab:blue",
    "pybullet": "tab:orange",
    "dart": "tab:green",
    "klampt": "tab:red",
}


def _color(engine: str, index: int = 0) -> str:
    return _ENGINE_COLORS.get(engine, f"C{3 + index % 7}")


def _new_figure(width_in: float, height_in: float) -> Figure:
    fig = Figure(figsize=(width_in, height_in), dpi=_DPI)
    FigureCanvasAgg(fig)
    return fig


def _not_run(ax, text: str = "not run") -> None:
    ax.text(
        0.5,
        0.5,
        text,
        ha="center",
        va="center",
        transform=ax.transAxes,
        fontsize=13,
        color="0.35",
        bbox={"boxstyle": "round", "fc": "0.95", "ec": "0.6"},
    )
