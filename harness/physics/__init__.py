"""Shared, engine-independent force laws of Stuart et al., T-RO 2019 (all SI units).

Drag, eq. (1); suction, eqs. (2)-(6); pinch security, eqs. (7)-(8); friction, Table I.
Pure numpy: functions broadcast over arrays and give ``np.float64`` for scalar input.
"""

from suctionbench.harness.physics.constants import (
    CYLINDER_DRAG_COEFFICIENT,
    FLAT_PLATE_DRAG_COEFFICIENT,
    WATER_DENSITY_KGM3,
)
from suctionbench.harness.physics.drag import drag_force
from suctionbench.harness.physics.friction import (
    FRICTION_MATERIALS,
    FRICTION_MEDIA,
    FRICTION_STATES,
    FRICTION_TABLE,
    FrictionEntry,
    friction_coefficient,
    friction_std,
    friction_std_pct,
)
from suctionbench.harness.physics.pinch import (
    critical_angle,
    pinch_max_pullout,
    pinch_squeeze_limit,
)
from suctionbench.harness.physics.suction import (
    Orifice,
    Pump,
    SuctionLaw,
    SuctionModel,
    bernoulli_force,
    orifice_force,
    suction_force,
    transition_distance,
)

__all__ = [
    "CYLINDER_DRAG_COEFFICIENT",
    "FLAT_PLATE_DRAG_COEFFICIENT",
    "FRICTION_MATERIALS",
    "FRICTION_MEDIA",
    "FRICTION_STATES",
    "FRICTION_TABLE",
    "WATER_DENSITY_KGM3",
    "FrictionEntry",
    "Orifice",
    "Pump",
    "SuctionLaw",
    "SuctionModel",
    "bernoulli_force",
    "critical_angle",
    "drag_force",
    "friction_coefficient",
    "friction_std",
    "friction_std_pct",
    "orifice_force",
    "pinch_max_pullout",
    "pinch_squeeze_limit",
    "suction_force",
    "transition_distance",
]
