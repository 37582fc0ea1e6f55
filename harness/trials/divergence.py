"""When a trial has blown up: one rule for every trial kind and engine.

A simulation that blows up is an outcome (`diverged`), never an exception out of the harness.
"""

from __future__ import annotations

import numpy as np

RUNAWAY_SPEED_MS = 20.0
"""No body in these experiments moves faster than ~1 m/s (Sec. III-A: fingertips ~0.4 m/s)."""
RUNAWAY_DISTANCE_M = 5.0
"""A body 5 m from where it started has left a 0.3 m scene."""


def blew_up(adapter, state, start_m: np.ndarray) -> bool:
    """The engine reports divergence, or the body's state is non-finite or runs away."""
    if adapter.diverged():
        return True
    v = np.asarray(state.linear_velocity_ms)
    p = np.asarray(state.position_m) - start_m
    if not (np.all(np.isfinite(v)) and np.all(np.isfinite(p))):
        return True
    with np.errstate(over="ignore"):  # a speed of 1e160 m/s squares to inf: a runaway
        return bool(v @ v > RUNAWAY_SPEED_MS**2 or p @ p > RUNAWAY_DISTANCE_M**2)
