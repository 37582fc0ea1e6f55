"""What a baseline was sampled from: each experiment's inputs, as one fingerprint.

A baseline's metrics and verdicts are comparable with a run's only when both sampled the same
experiment: the same object, conditions, timing, hand, solver, grid, masses and rays. A
profile edited after its baseline was accepted (a coarser grid, another mass) moves numbers
for no physical reason, and the metric rows alone would report that as a regression of the
engines. So the baseline stores each experiment's fingerprint and ``check`` fails a run whose
experiment differs (``baseline.inputs.<experiment>``), naming the re-accept.

Left out, because they are no input of a trial's physics: the prose (``description``,
``paper``, ``tags``), the claims list (scored rows have their own gate), the engines asked for
(``--engines`` picks among them), the other profiles' overrides (``profiles``), and the seeds,
which a perturbed member of the sensitivity ensemble offsets
(`harness.reproduce.with_perturbation`).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from typing import Any

__all__ = ["NOT_INPUTS", "inputs_fingerprint", "run_fingerprints", "shipped_fingerprints"]

NOT_INPUTS = ("description", "paper", "tags", "claims", "engines", "profiles")
"""Top-level keys of an experiment that are not inputs of its trials (module docstring)."""


def inputs_fingerprint(experiment: Mapping[str, Any]) -> str:
    """A 16-hex-digit hash of an experiment's inputs.

    Args:
        experiment: The experiment as its run records it (``Experiment.model_dump(mode="json")``).
    """
    from suctionbench.harness.runs.schema import drop_default_skin

    data = {k: v for k, v in experiment.items() if k not in NOT_INPUTS}
    if isinstance(data.get("hand"), dict):
        data["hand"] = dict(data["hand"])
    data["sweep"] = dict(data.get("sweep") or {})
    drop_default_skin(data)
    data["sweep"].pop("seeds", None)
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def run_fingerprints(run) -> dict[str, str]:
    """``experiment -> fingerprint`` of each experiment of a loaded run
    (`harness.scoring.run_data.RunData`) whose ``run.json`` records the experiment."""
    out: dict[str, str] = {}
    for name, data in run.experiments.items():
        if data.table is None:
            continue
        metadata = data.info.get("metadata")
        experiment = metadata.get("experiment") if isinstance(metadata, dict) else None
        if isinstance(experiment, dict):
            out[name] = inputs_fingerprint(experiment)
    return out


def shipped_fingerprints(profile: str | None, names) -> dict[str, str]:
    """``experiment -> fingerprint`` of the shipped ``experiments/<name>.yaml`` at `profile`."""
    from suctionbench.harness.paths import EXPERIMENTS_DIR
    from suctionbench.harness.runs.schema import load_experiment

    return {
        name: inputs_fingerprint(
            load_experiment(EXPERIMENTS_DIR / f"{name}.yaml", profile).model_dump(mode="json")
        )
        for name in names
    }
