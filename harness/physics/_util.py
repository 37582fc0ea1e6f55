"""Array helpers shared by the physics modules (not part of the public API)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def as_float(value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a float64 array (0-d for a scalar) without copying when possible."""
    return np.asarray(value, dtype=np.float64)


def result(value: ArrayLike) -> np.float64 | NDArray[np.float64]:
    """Return ``value`` as ``np.float64`` when it is 0-d, else as a float64 ndarray."""
    return np.asarray(value, dtype=np.float64)[()]
