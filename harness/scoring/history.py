"""The history of verdicts: every accepted check, one tidy table, and what moved between two
engine versions.

``suctionbench check RUN --accept`` appends one row per claim × engine of the accepted run to
`HISTORY_PATH` (`results/history/verdicts.csv`, committed with the baseline): when it was
accepted, the profile, the harness commit the run was made with, the machine, the contact
setting, the orifice's skin (its stiffness in N/m; empty for a pad without it), the engine and
its version, the claim, its metric, the simulated value, the claim's tolerance, the verdict,
and whether it was required, its kind of evidence, unstable (`harness.scoring.sensitivity`),
and a note (why a version is ``unsupported``).
`read_history` reads it: ``pandas.read_csv`` with the versions kept as text.

`what_moved` compares adjacent versions of one engine in such a table: the claims whose
verdict changed, and the values that moved by more than the claim's tolerance.
"""

from __future__ import annotations

import datetime as _dt
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from suctionbench.harness.paths import REPO_DIR
from suctionbench.harness.scoring import sensitivity
from suctionbench.harness.scoring.baseline import _engine_versions, _resolution_of
from suctionbench.harness.scoring.rows import CheckReport

__all__ = [
    "COLUMNS",
    "HISTORY_PATH",
    "MOVED_COLUMNS",
    "append_history",
    "history_rows",
    "read_history",
    "release_of",
    "what_moved",
]

HISTORY_PATH = REPO_DIR / "results" / "history" / "verdicts.csv"
COLUMNS = (
    "accepted_utc", "profile", "harness_commit", "machine", "contact", "skin_n_per_m", "engine",
    "engine_version", "claim", "metric", "simulated", "tolerance", "verdict", "required",
    "evidence", "unstable", "note",
)  # fmt: skip


def _run_facts(report: CheckReport) -> dict[str, dict[str, Any]]:
    """Experiment -> its harness commit, contact setting, skin and engine versions."""
    out: dict[str, dict[str, Any]] = {}
    for name, data in report.run.experiments.items():
        info = data.info or {}
        git = info.get("git") if isinstance(info.get("git"), dict) else {}
        meta = info.get("metadata") if isinstance(info.get("metadata"), dict) else {}
        experiment = meta.get("experiment") if isinstance(meta.get("experiment"), dict) else {}
        versions = _engine_versions(data.table)
        commit = str(git.get("commit") or "")[:12]
        out[name] = {
            "commit": commit + ("+dirty" if git.get("dirty") and commit else ""),
            "contact": experiment.get("contact", "default"),
            "skin_n_per_m": _skin_n_per_m(experiment),
            "versions": versions,
        }
    return out


def _skin_n_per_m(experiment: Mapping[str, Any]) -> float | None:
    """The stiffness of the skin an experiment's hand carried (`recorded_skin`: its
    `hand.mechanics` overrides on `hand_description/mechanics.yaml`); None without the skin."""
    from suctionbench.harness.model.hand import recorded_skin

    mechanics = recorded_skin(experiment.get("hand"))
    return None if mechanics is None else float(mechanics.skin_stiffness_n_per_m)


def history_rows(
    report: CheckReport, machine: str, accepted_utc: str | None = None
) -> pd.DataFrame:
    """The history rows of an accepted report (module docstring)."""
    accepted_utc = accepted_utc or _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    facts = _run_facts(report)
    rows = []
    for r in report.claim_rows():
        fact = facts.get(
            r.experiment,
            {"commit": "", "contact": "default", "skin_n_per_m": None, "versions": {}},
        )
        rows.append(
            {
                "accepted_utc": accepted_utc,
                "profile": report.run.profile or "default",
                "harness_commit": fact["commit"],
                "machine": machine,
                "contact": fact["contact"],
                "skin_n_per_m": fact["skin_n_per_m"],
                "engine": r.engine,
                "engine_version": fact["versions"].get(r.engine, ""),
                "claim": r.claim,
                "metric": r.metric,
                "simulated": r.simulated,
                "tolerance": r.tolerance,
                "verdict": r.verdict,
                "required": r.required,
                "evidence": r.evidence,
                "unstable": bool(r.unstable),
                "note": "",
            }
        )
    return pd.DataFrame(rows, columns=list(COLUMNS))


def append_history(rows: pd.DataFrame, path: str | Path = HISTORY_PATH) -> Path:
    """Appends `rows` to the history CSV (written with its header when new). A file written
    before a column was added is rewritten once with it, empty in its old rows, so that the
    appended rows stay under their own header."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    new = not path.is_file() or path.stat().st_size == 0
    if not new:
        with path.open(encoding="utf-8") as handle:
            header = handle.readline().rstrip("\r\n").split(",")
        if header != list(rows.columns):
            old = pd.read_csv(path, dtype=str, keep_default_na=False)
            columns = list(dict.fromkeys([*rows.columns, *old.columns]))
            old = old.reindex(columns=columns, fill_value="")
            old.to_csv(path, index=False, lineterminator="\n")
            rows = rows.reindex(columns=old.columns)
    rows.to_csv(path, mode="a", header=new, index=False, lineterminator="\n")
    return path


def read_history(path: str | Path = HISTORY_PATH) -> pd.DataFrame:
    """The history table, versions and commits as text."""
    return pd.read_csv(path, dtype={"engine_version": str, "harness_commit": str})


def version_order(versions) -> list[str]:
    """Engine versions oldest first (PEP 440 order; PyBullet's ``pybullet X (API n)`` by X)."""
    return sorted({str(v) for v in versions}, key=_version_key)


def release_of(version: Any) -> str:
    """The release in an engine's version text: ``4.0.1`` as it is, or ``3.2.7`` of PyBullet's
    ``pybullet 3.2.7 (API 202010061)`` (the first dotted number); the text itself when it has
    none (``eqs. 7-8``)."""
    from packaging.version import InvalidVersion, Version

    text = str(version or "")
    try:
        Version(text)
        return text  # a release already ("0.10.1.post1" stays whole)
    except InvalidVersion:
        found = re.search(r"\d+(?:\.\d+)+", text)
        return found.group(0) if found else text


def _version_key(version: str) -> tuple:
    from packaging.version import InvalidVersion, Version

    text = release_of(version)
    try:
        return (0, Version(text))
    except InvalidVersion:
        return (1, text)


MOVED_COLUMNS = ("from_version", "to_version", "claim", "change", "before", "after", "noise")


def what_moved(
    history: pd.DataFrame,
    engine: str,
    profile: str = "ci",
    baseline: Mapping[str, Any] | None = None,
) -> pd.DataFrame:
    """Between each pair of adjacent versions of `engine` (the latest accepted rows of each,
    one profile and contact setting): ``from_version, to_version, claim, change, before,
    after, noise`` where ``change`` is ``verdict`` (the verdict differs) or ``value`` (same
    verdict, the value moved by more than its tolerance).

    With the profile's `baseline` the comparison knows the rounding noise its sensitivity
    ensemble measured (`harness.scoring.sensitivity`): a value must move by more than the
    claim's tolerance *and* the metric's tolerance in the baseline (twice its spread among
    runs 1 µm apart, one step of what its sampling resolves), and a verdict change of a claim
    whose verdict flips in the ensemble, or that either version's row marks unstable, says so
    in ``noise`` (``unstable``): one run of each version cannot tell it from rounding."""
    df = history[
        (history["engine"] == engine) & (history["profile"] == profile) & (history["claim"] != "*")
    ]
    out = []
    if df.empty:
        return pd.DataFrame(columns=list(MOVED_COLUMNS))
    flipping = sensitivity.unstable_verdicts(baseline or {})
    latest = df.sort_values("accepted_utc").groupby(["engine_version", "claim"]).tail(1)
    versions = version_order(latest["engine_version"].unique())
    for a, b in zip(versions, versions[1:], strict=False):
        left = latest[latest["engine_version"] == a].set_index("claim")
        right = latest[latest["engine_version"] == b].set_index("claim")
        for claim in sorted(set(left.index) & set(right.index)):
            x, y = left.loc[claim], right.loc[claim]
            if x["verdict"] != y["verdict"]:
                unstable = (
                    (claim, engine) in flipping or _true(x["unstable"]) or _true(y["unstable"])
                )
                noise = "unstable" if unstable else ""
                out.append((a, b, claim, "verdict", x["verdict"], y["verdict"], noise))
                continue
            tol = x["tolerance"]
            if pd.notna(x["simulated"]) and pd.notna(y["simulated"]) and pd.notna(tol):
                allowed = float(tol)
                if baseline is not None and isinstance(x["metric"], str):
                    experiment = claim.split(".", 1)[0]
                    spread_tol, _ = sensitivity.metric_tolerance(
                        baseline, experiment, engine, x["metric"]
                    )
                    resolution = _resolution_of(baseline, experiment, engine, x["metric"])
                    allowed = max(allowed, spread_tol, resolution)
                if abs(float(y["simulated"]) - float(x["simulated"])) > allowed:
                    out.append((a, b, claim, "value", x["simulated"], y["simulated"], ""))
    return pd.DataFrame(out, columns=list(MOVED_COLUMNS))


def _true(value: Any) -> bool:
    return str(value).strip().lower() in ("true", "1")
