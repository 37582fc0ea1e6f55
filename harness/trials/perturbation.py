"""The start perturbation of a trial's seed: a run that differs from another only in rounding.

Runs are bit-identical on one machine but not across CPUs and compiled kernels: a grasp at a
region's boundary is chaotic, and another machine's arithmetic can flip it. To measure how far
a result moves under that, without a second machine, a trial whose ``seed`` is not 0 starts
its free body (the object, the prism, the pad or the plate) displaced by
`START_PERTURBATION_M`, 1 µm, in a direction drawn from the seed and the rest of the record.
One micrometre is three orders of magnitude below every length the results resolve (the
bisection's 1.25 mm, a 4 cm grid cell, the pads' millimetre-scale contacts) and far above a
rounding error, so it changes the trajectory's arithmetic and nothing physical. Seed 0 is the
nominal trial, exactly as if there were no perturbation. The direction depends on the whole
record, so neighbouring trials are perturbed independently, as a machine's rounding is.
"""

from __future__ import annotations

import dataclasses
import zlib
from typing import Any

import numpy as np

from suctionbench.harness.trials.records import canonical_json

START_PERTURBATION_M = 1e-6
"""Length of a perturbed trial's start offset (module docstring)."""


def start_offset_m(record: Any, plane_normal: Any = None) -> np.ndarray:
    """The start offset [m] of `record`'s free body: zero at seed 0, else `START_PERTURBATION_M`
    long in a direction drawn from the seed and the record.

    Args:
        record: A trial record (a dataclass with an integer ``seed``).
        plane_normal: When given, the offset lies in the plane normal to it, so that a body
            resting on a surface or held at a set gap keeps its contact or its gap.
    """
    seed = int(record.seed)
    if seed == 0:
        return np.zeros(3)
    nominal = canonical_json(dataclasses.replace(record, seed=0)).encode()
    rng = np.random.default_rng([seed, zlib.crc32(nominal)])
    direction = rng.standard_normal(3)
    if plane_normal is not None:
        n = np.asarray(plane_normal, dtype=float)
        n = n / np.linalg.norm(n)
        direction = direction - (direction @ n) * n
    return START_PERTURBATION_M * direction / np.linalg.norm(direction)


def perturbed(position_m: Any, record: Any, plane_normal: Any = None) -> tuple[float, float, float]:
    """`position_m` moved by `start_offset_m`; the position unchanged, bit for bit, at seed 0."""
    if int(record.seed) == 0:
        return tuple(float(v) for v in position_m)
    moved = np.asarray(position_m, dtype=float) + start_offset_m(record, plane_normal)
    return tuple(float(v) for v in moved)
