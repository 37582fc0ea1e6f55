"""The contact finding: PVC suction gain against the pad's resting gap.

Pure tables and text of `harness.contact_study`'s ``contact_report.md``, no matplotlib (the
figures are `harness.scoring.report.fig_contact`'s):

- `probe_at`: the contact probe's rows (`harness.trials.contact_probe`) at one surface and
  press, one per engine: the resting gap (eq. 5's gap, Sec. III-B, Fig. 4) and stiffness;
- `pvc_suction_gains`: each engine's PVC tube suction gain (Sec. IV-A, "suction increases the
  grasp region area by 34 %") as the claims score it (`experiment_metrics`, truncation included);
- `study_table`: engine x {gain, gap, stiffness} x {default, matched contact};
- `spread_sentence`: how much of the engines' spread of the gain matching the contact removes,
  and what remains, in points, from the table (no number is written in by hand).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from suctionbench.harness.scoring.metrics import experiment_metrics

SETTINGS = ("default", "matched")
"""The contact settings the study compares (`adapters.contact_profiles.PROFILES`)."""
STUDY_SURFACE = "tube"
"""The probe surface the study reads: the 48 mm PVC tube, what a fingertip presses in the grid."""
STUDY_FORCE_N = 1.0
"""The press the study reads [N] (the matched profile is set at 1 N)."""
TABLE_COLUMNS = (
    "engine",
    "gain_default_pct",
    "gain_matched_pct",
    "gap_default_m",
    "gap_matched_m",
    "stiffness_default_n_per_m",
    "stiffness_matched_n_per_m",
)


def probe_at(
    probe: pd.DataFrame | None, surface: str = STUDY_SURFACE, force_n: float = STUDY_FORCE_N
) -> pd.DataFrame:
    """One probe row per engine at `surface` and the press nearest `force_n`.

    Args:
        probe: A contact probe table (``engine``, ``surface``, ``normal_force_n``,
            ``resting_gap_m``, ``normal_stiffness_n_per_m``, ``outcome``), or None.
        surface: ``plate`` or ``tube``.
        force_n: The press [N]; a table without it gives its nearest press.

    Returns:
        Columns ``engine``, ``normal_force_n``, ``resting_gap_m``,
        ``normal_stiffness_n_per_m``, ``outcome``, sorted by engine (empty when nothing).
    """
    columns = ["engine", "normal_force_n", "resting_gap_m", "normal_stiffness_n_per_m", "outcome"]
    if probe is None or probe.empty:
        return pd.DataFrame({c: [] for c in columns})
    rows = probe[probe["surface"].astype(str) == surface]
    out = []
    for engine, group in rows.groupby(rows["engine"].astype(str), sort=True):
        forces = group["normal_force_n"].to_numpy(dtype=float)
        nearest = forces[np.argmin(np.abs(forces - force_n))]
        row = group[np.isclose(forces, nearest, rtol=0.0, atol=1e-12)].iloc[0]
        out.append({"engine": engine, **{c: row[c] for c in columns[1:]}})
    return pd.DataFrame(out, columns=columns)


def pvc_suction_gains(
    table: pd.DataFrame | None, params: Mapping[str, Any]
) -> dict[str, float | None]:
    """Each engine's PVC suction gain [%] (Sec. IV-A), as `experiment_metrics` scores it.

    Returns:
        Engine -> ``suction_gain_pct``; None where the metrics have none (a region cut by the
        grid's edge is not scored, `harness.scoring.truncation`).
    """
    if table is None or table.empty:
        return {}
    metrics = experiment_metrics("pvc_tube_grid", table, params)
    return {engine: m.get("suction_gain_pct") for engine, m in sorted(metrics.items())}


def study_table(
    probes: Mapping[str, pd.DataFrame],
    gains: Mapping[str, Mapping[str, float | None]],
) -> pd.DataFrame:
    """Engine x {gain, gap, stiffness} x {default, matched}: the finding's table.

    Args:
        probes: Setting -> `probe_at` rows of that setting's probe run.
        gains: Setting -> engine -> PVC suction gain [%] (`pvc_suction_gains`).

    Returns:
        `TABLE_COLUMNS`, one row per engine of any input (NaN where a setting lacks it).
    """
    engines = sorted(
        {e for g in gains.values() for e in g}
        | {str(e) for p in probes.values() for e in p.get("engine", [])}
    )
    rows = []
    for engine in engines:
        row: dict[str, Any] = {"engine": engine}
        for setting in SETTINGS:
            gain = gains.get(setting, {}).get(engine)
            row[f"gain_{setting}_pct"] = math.nan if gain is None else float(gain)
            probe = probes.get(setting)
            hit = probe[probe["engine"] == engine] if probe is not None and len(probe) else None
            found = hit is not None and not hit.empty
            row[f"gap_{setting}_m"] = float(hit["resting_gap_m"].iloc[0]) if found else math.nan
            row[f"stiffness_{setting}_n_per_m"] = (
                float(hit["normal_stiffness_n_per_m"].iloc[0]) if found else math.nan
            )
        rows.append(row)
    return pd.DataFrame(rows, columns=list(TABLE_COLUMNS))


def _spread(values: Mapping[str, float]) -> tuple[float, str, str]:
    """(max - min, engine of the min, engine of the max) over finite values."""
    low = min(values, key=values.__getitem__)
    high = max(values, key=values.__getitem__)
    return values[high] - values[low], low, high


def gain_spreads(table: pd.DataFrame) -> dict[str, Any]:
    """The spread (max - min over engines) of the gain and of the gap, default vs matched.

    Only engines with a finite gain under both settings count, so that both spreads are over
    the same engines.

    Returns:
        ``engines`` (those counted), ``left_out`` (the others), and for each setting
        ``gain_<s>`` = (spread [points], engine of the min, engine of the max) and
        ``gap_<s>`` = (spread [m], ...); the gain spreads are None with fewer than 2 engines.
    """
    finite = table[
        np.isfinite(table["gain_default_pct"].to_numpy(dtype=float))
        & np.isfinite(table["gain_matched_pct"].to_numpy(dtype=float))
    ]
    out: dict[str, Any] = {
        "engines": list(finite["engine"]),
        "left_out": [e for e in table["engine"] if e not in set(finite["engine"])],
    }
    for setting in SETTINGS:
        gains = dict(zip(finite["engine"], finite[f"gain_{setting}_pct"], strict=True))
        out[f"gain_{setting}"] = _spread(gains) if len(gains) >= 2 else None
        gaps = {
            e: float(g)
            for e, g in zip(finite["engine"], finite[f"gap_{setting}_m"], strict=True)
            if math.isfinite(float(g))
        }
        out[f"gap_{setting}"] = _spread(gaps) if len(gaps) >= 2 else None
    return out


def _value(table: pd.DataFrame, engine: str, column: str) -> float:
    return float(table.loc[table["engine"] == engine, column].iloc[0])


def spread_sentence(table: pd.DataFrame, surface: str = STUDY_SURFACE) -> str:
    """One sentence, with the table's numbers: how much of the spread matching removes.

    The spread of the PVC suction gain over the engines with both gains, in percentage
    points, with default and with matched contact; the difference (removed, or added when
    matching widens it) and what remains; and the spread of the resting gap under each, so the
    reader sees what the matching did change.
    """
    s = gain_spreads(table)
    if s["gain_default"] is None:
        return (
            "No spread to compare: fewer than two engines have a PVC suction gain under both "
            f"default and matched contact (have: {', '.join(s['engines']) or 'none'})."
        )
    d, d_low, d_high = s["gain_default"]
    m, m_low, m_high = s["gain_matched"]
    engines = ", ".join(s["engines"])

    def ends(low: str, high: str, setting: str) -> str:
        col = f"gain_{setting}_pct"
        lo, hi = _value(table, low, col), _value(table, high, col)
        if lo == hi:
            return f"every engine {lo:+.1f} %"
        return f"{low} {lo:+.1f} % to {high} {hi:+.1f} %"

    if d > 0.0:
        share = f" ({100.0 * (d - m) / d:.0f} % of it)"
    else:
        share = ""
    if m < d:
        change = f"matching the contact removes {d - m:.1f} points{share} and {m:.1f} remain"
    elif m > d:
        change = f"matching the contact widens it by {m - d:.1f} points, to {m:.1f}"
    else:
        change = f"matching the contact leaves it unchanged at {m:.1f} points"
    gap = ""
    if s["gap_default"] is not None and s["gap_matched"] is not None:
        gap = (
            f", while the spread of the resting gap on the {surface} at 1 N goes from "
            f"{1e3 * s['gap_default'][0]:.4f} mm to {1e3 * s['gap_matched'][0]:.4f} mm"
        )
    left = f" ({', '.join(s['left_out'])} left out: no gain under both)" if s["left_out"] else ""
    return (
        f"Over {engines}{left}, the PVC suction gain spreads {d:.1f} points with default "
        f"contact ({ends(d_low, d_high, 'default')}) and {m:.1f} points with matched contact "
        f"({ends(m_low, m_high, 'matched')}): {change}{gap}."
    )


def _num(value: float, scale: float = 1.0, fmt: str = ".1f") -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if math.isinf(value):
        return "inf (rigid)" if value > 0 else "-inf"
    return f"{scale * value:{fmt}}"


def table_markdown(table: pd.DataFrame) -> list[str]:
    """The study table as markdown lines (gains in %, gaps in mm, stiffness in N/m)."""
    lines = [
        "| engine | gain default [%] | gain matched [%] | gap default [mm] | gap matched [mm] "
        "| stiffness default [N/m] | stiffness matched [N/m] |",
        "|---|---|---|---|---|---|---|",
    ]
    for row in table.to_dict("records"):
        lines.append(
            f"| {row['engine']} | {_num(row['gain_default_pct'], fmt='+.1f')} "
            f"| {_num(row['gain_matched_pct'], fmt='+.1f')} "
            f"| {_num(row['gap_default_m'], 1e3, '+.4f')} "
            f"| {_num(row['gap_matched_m'], 1e3, '+.4f')} "
            f"| {_num(row['stiffness_default_n_per_m'], fmt='.3g')} "
            f"| {_num(row['stiffness_matched_n_per_m'], fmt='.3g')} |"
        )
    return lines


def unsettled_notes(probes: Mapping[str, pd.DataFrame]) -> list[str]:
    """One line per probe row of the table that did not come to rest (`outcome` not static)."""
    notes = []
    for setting in SETTINGS:
        probe = probes.get(setting)
        if probe is None or probe.empty:
            continue
        for row in probe.to_dict("records"):
            if str(row["outcome"]) != "static":
                notes.append(
                    f"{row['engine']} ({setting}): the probe ended `{row['outcome']}`, its gap "
                    "and stiffness are where the pad was, not where it rests"
                )
    return notes


def engines_with_same_settings(
    engines: Sequence[str], matched_settings: Mapping[str, Mapping[str, Any]]
) -> list[str]:
    """The engines whose matched profile sets nothing (it keeps their defaults)."""
    return [e for e in engines if not matched_settings.get(e)]
