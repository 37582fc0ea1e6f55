"""Hydrodynamic drag on the object, eq. (1) of Stuart et al., T-RO 2019, Sec. III-A."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suctionbench.harness.physics._util import as_float, result
from suctionbench.harness.physics.constants import CYLINDER_DRAG_COEFFICIENT, WATER_DENSITY_KGM3


def drag_force(
    speed_ms: ArrayLike,
    area_m2: ArrayLike,
    drag_coefficient: ArrayLike = CYLINDER_DRAG_COEFFICIENT,
    density_kgm3: ArrayLike = WATER_DENSITY_KGM3,
) -> np.float64 | NDArray[np.float64]:
    """Drag force magnitude, eq. (1): ``F_d = 1/2 rho v^2 C_d A``.

    The force acts opposite the object's velocity relative to still water; only its
    magnitude is returned, so a negative ``speed_ms`` gives the same force as its
    absolute value. ``C_d`` defaults to 1.17, the cylinder value for Re 1e4 to 1e6; the
    paper keeps it constant at lower Re too, knowingly underestimating drag there.

    Args:
        speed_ms: Object speed v relative to the fluid [m/s] (signed or not).
        area_m2: Projected area A normal to the velocity [m^2].
        drag_coefficient: Drag coefficient C_d [-].
        density_kgm3: Fluid density rho [kg/m^3].

    Returns:
        Drag force magnitude [N].
    """
    v = as_float(speed_ms)
    return result(
        0.5 * as_float(density_kgm3) * v * v * as_float(drag_coefficient) * as_float(area_m2)
    )
