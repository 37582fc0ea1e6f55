"""The names of the paper's experiments: the one vocabulary that experiment files, the claims
file and the scorers share. It lives with the runs (below scoring), so that scoring reads it
and nothing here needs to know how a claim is scored."""

from __future__ import annotations

import functools
from typing import Literal, get_args

import yaml

from suctionbench.harness.paths import PUBLISHED_PATH

ExperimentName = Literal[
    "suction_force_curve",
    "pvc_tube_grid",
    "mass_sweep",
    "pump_sweep",
    "tilt_5deg",
    "triangle_pinch",
    "triangle_pinch_hand",
    "pinch_map",
    "friction_table",
    "pulloff",
]
EXPERIMENT_NAMES: tuple[str, ...] = get_args(ExperimentName)

# Every experiment the published claims name, except the optional pull-off test (Fig. 12),
# which needs surface porosity the rigid engines cannot represent.
PAPER_EXPERIMENTS: tuple[str, ...] = tuple(name for name in EXPERIMENT_NAMES if name != "pulloff")

DIAGNOSTIC_EXPERIMENTS: tuple[str, ...] = ("contact_compliance",)
"""Shipped experiments that test the engines, not the paper: no claims, not in `reproduce`
(the contact probe, docs/contact_compliance.md)."""


@functools.cache
def published_claim_ids() -> frozenset[str]:
    """The ids of the claims in `results/published/stuart2019.yaml`, read as data (the file's
    full schema is `suctionbench.harness.scoring.claims`, which validates it when scoring)."""
    data = yaml.safe_load(PUBLISHED_PATH.read_text(encoding="utf-8"))
    return frozenset(str(claim["id"]) for claim in data.get("claims", ()))
