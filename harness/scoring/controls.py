"""Controls: the one change to the model under which a paper result must not hold.

A pass is evidence only if the claim would have failed without the physics it is about, the
way a test suite is only as good as the mutants it kills. Every ``paper_result`` claim of
``results/published/stuart2019.yaml`` names its control (``control``) and says why it must
fail there (``control_reason``). `harness.scoring.rows.score_run` scores the claim on the run
and on its control; the row is *discriminating* when it holds in the run and fails under the
control, and only discriminating passes make the headline.

Two kinds of control, both the same experiment with one thing changed:

- *Derived* controls need no new trial, because the changed model is a slice the experiment
  already ran, bit for bit:

  - ``suction_off``: the pump off. A ``drag_suction`` trial without its suction law is the
    ``drag`` trial at the same point (the trial code takes one path for both:
    `harness.trials.acquisition.AcquisitionTrial.suction_model` is None, so neither the
    suction force nor the suction friction switch exists), and a pinch ``suction`` trial is
    the ``no_suction`` one. The suction slices are replaced by their no-suction slice.
  - ``drag_off``: no drag. A ``drag`` trial with C_d = 0 and no suction is the ``no_hydro``
    trial; the ``drag`` slice is replaced by ``no_hydro`` (experiments with a ``no_hydro``
    condition only), and ``drag_suction``, which has no drag-free twin, is left out.
  - ``tilt_off``: every tilted slice replaced by the aligned one (Sec. IV-D's 5° removed).
  - ``mass_reversed``: the mass axis reversed (the lightest object's regions labelled with
    the heaviest mass, and so on): a claim about how the region changes with mass must fail
    when the change is reversed, unless nothing changed.

- *Run* controls change the physics, so they run their own trials (`control_experiment`),
  in ``<experiment run>/controls/<name>/``, a single-experiment run that resumes and reuses
  the parent's finished trials wherever a record is unchanged:

  - ``suction_x10``: the pump's blocked force and free flow ten times the RSRX pump's (the
    largest scale of the paper's Fig. 10, "aggressive suction will be needed to extend the
    grasp region of the most massive objects", Sec. IV-C). A claim that suction does not
    matter (10 kg, above 2 kg) must fail when suction is strong enough that it would. Those
    claims are about the masses above `SUCTION_X10_ABOVE_KG` only, so the control runs only
    those: a lighter object under the strong pump tests none of them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

__all__ = [
    "CONTROLS",
    "CONTROL_DIR",
    "SUCTION_X10_ABOVE_KG",
    "Control",
    "control_experiment",
    "control_run_dir",
    "derived_table",
    "run_controls",
]

CONTROL_DIR = "controls"
"""The sub-directory of an experiment's run that holds its run controls, one per name."""


@dataclass(frozen=True)
class Control:
    """One control.

    Attributes:
        name: Its name, as claims write it.
        change: The change to the model, in words.
        runs: Whether it runs its own trials (a run control) or is derived from the run's.
    """

    name: str
    change: str
    runs: bool


CONTROLS: dict[str, Control] = {
    c.name: c
    for c in (
        Control("suction_off", "pump off (no suction force, no suction friction)", False),
        Control("drag_off", "no drag on the object (the no_hydro trials)", False),
        Control("tilt_off", "the tilted object aligned (tilt 0)", False),
        Control("mass_reversed", "the mass axis reversed", False),
        Control("suction_x10", "pump blocked force and free flow x10 (Fig. 10's largest)", True),
    )
}
"""Every control a claim may name."""

SUCTION_X10_ABOVE_KG = 2.0
"""The masses ``suction_x10`` runs: above this. Sec. IV-B finds fingertip suction's gain gone
"above 2 kg" (and nil at 10 kg); the claims that name the control say so, and every one reads
masses above 2 kg only (`tests/harness/test_controls.py` checks it), so the strong pump's
trials of lighter objects would be simulated and never read."""

_SUCTION_PAIRS = (("drag_suction", "drag"), ("suction", "no_suction"))


def control_run_dir(experiment_dir: str | Path, name: str) -> Path:
    """Where the run control ``name`` of an experiment's run lives."""
    return Path(experiment_dir) / CONTROL_DIR / name


def _relabelled(rows: pd.DataFrame, **labels: Any) -> pd.DataFrame:
    out = rows.copy()
    for column, value in labels.items():
        out[column] = value
    return out


def _suction_off(table: pd.DataFrame) -> pd.DataFrame | None:
    conditions = set(table["condition"].dropna().astype(str))
    for with_, without in _SUCTION_PAIRS:
        if with_ in conditions and without in conditions:
            kept = table[table["condition"] != with_]
            twin = table[table["condition"] == without]
            parts = [kept]
            scales = [None]
            if "pump_scale" in table.columns:
                scales = sorted(table.loc[table["condition"] == with_, "pump_scale"].unique())
            for scale in scales:
                labels: dict[str, Any] = {"condition": with_}
                if scale is not None:
                    labels["pump_scale"] = scale
                parts.append(_relabelled(twin, **labels))
            return pd.concat(parts, ignore_index=True)
    return None


def _drag_off(table: pd.DataFrame) -> pd.DataFrame | None:
    conditions = set(table["condition"].dropna().astype(str))
    if not {"drag", "no_hydro"} <= conditions:
        return None
    kept = table[table["condition"] == "no_hydro"]
    return pd.concat([kept, _relabelled(kept, condition="drag")], ignore_index=True)


def _tilt_off(table: pd.DataFrame) -> pd.DataFrame | None:
    if "tilt_deg" not in table.columns:
        return None
    tilt = pd.to_numeric(table["tilt_deg"], errors="coerce")
    aligned = table[tilt.abs() < 1e-9]
    tilts = sorted({float(t) for t in tilt.dropna() if abs(t) >= 1e-9})
    if aligned.empty or not tilts:
        return None
    parts = [aligned] + [_relabelled(aligned, tilt_deg=t) for t in tilts]
    return pd.concat(parts, ignore_index=True)


def _mass_reversed(table: pd.DataFrame) -> pd.DataFrame | None:
    if "object_mass_kg" not in table.columns:
        return None
    masses = sorted({float(m) for m in table["object_mass_kg"].dropna()})
    if len(masses) < 2:
        return None
    mapping = dict(zip(masses, reversed(masses), strict=True))
    out = table.copy()
    out["object_mass_kg"] = [mapping.get(float(m), m) for m in table["object_mass_kg"]]
    return out


_DERIVED = {
    "suction_off": _suction_off,
    "drag_off": _drag_off,
    "tilt_off": _tilt_off,
    "mass_reversed": _mass_reversed,
}


def derived_table(name: str, table: pd.DataFrame) -> pd.DataFrame | None:
    """The trial table of a derived control (module docstring), from the run's own table.

    Args:
        name: A derived control of `CONTROLS`.
        table: The experiment's trials.

    Returns:
        The table the model with that change gives; None when the experiment has nothing the
        control changes (no suction slice, no ``no_hydro`` slice, one mass, no tilt).

    Raises:
        KeyError: ``name`` is not a derived control.
    """
    if "condition" not in table.columns:
        return None
    return _DERIVED[name](table)


def control_experiment(experiment: Any, name: str) -> Any | None:
    """The experiment of a run control (a validated `harness.runs.schema.Experiment`), or
    None when the control changes nothing in it.

    ``suction_x10`` scales every pump scale of an acquisition sweep by ten and keeps only the
    masses above `SUCTION_X10_ABOVE_KG` (None when there are none); trials without suction
    keep their records, so a control run reuses them.
    """
    if name != "suction_x10":
        raise KeyError(f"{name!r} is not a run control")
    if experiment.kind != "acquisition" or "drag_suction" not in experiment.conditions:
        return None
    data = experiment.model_dump(mode="json")
    sweep = data["sweep"]
    heavy = [
        float(m)
        for m in (sweep.get("mass_kg") or [experiment.object.mass_kg])
        if float(m) > SUCTION_X10_ABOVE_KG
    ]
    if not heavy:
        return None
    if sweep.get("mass_kg"):
        sweep["mass_kg"] = heavy
    rays = sweep.get("rays")
    if rays and rays.get("mass_kg"):
        ray_masses = [float(m) for m in rays["mass_kg"] if float(m) > SUCTION_X10_ABOVE_KG]
        if ray_masses:
            rays["mass_kg"] = ray_masses
        else:
            sweep["rays"] = None
    scales = sweep.get("pump_scale") or [1.0]
    sweep["pump_scale"] = [round(10.0 * float(s), 9) for s in scales]
    return type(experiment).model_validate(data)


def run_controls(claims: Any, experiment: str, ci_only: bool = False) -> list[str]:
    """The run controls that an experiment's claims name, in `CONTROLS` order.

    Args:
        claims: The published claims (`harness.scoring.claims.PublishedResults`).
        experiment: The experiment's name.
        ci_only: Only the claims the CI profile scores.
    """
    named = {
        c.control
        for c in claims.claims
        if c.experiment == experiment and c.control and (c.ci or not ci_only)
    }
    return [n for n, c in CONTROLS.items() if c.runs and n in named]
