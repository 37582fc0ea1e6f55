"""The pad-prism contact of both pinch rigs (Stuart et al., T-RO 2019, Sec. V-B, eq. 7).

`PrismContact` is a mixin for a pinch trial's record (the fixture's `PinchTrial`, the hand's
`HandPinchTrial`): from its `vertex_angle_deg`, `condition`, `material`, `medium`,
`friction_state` and `friction_under_suction` it gives eq. (7)'s alpha, the Table I μ of the
contact and the sealed orifice's pull F_s. With suction the contact is under suction flow with
the orifice sealed, the condition of Table I's `suction` row, when `friction_under_suction`.
"""

from __future__ import annotations

import math

from suctionbench.harness.physics import SuctionModel, friction_coefficient
from suctionbench.harness.trials import rig


class PrismContact:
    """alpha, the contact's Table I row and μ, and F_s, for a pinch trial record."""

    @property
    def alpha_rad(self) -> float:
        """The vertex angle alpha [rad]."""
        return math.radians(self.vertex_angle_deg)

    @property
    def contact_medium(self) -> str:
        """The Table I row of the pad-prism contact (module docstring)."""
        if self.condition == "suction" and self.friction_under_suction:
            return "suction"
        return self.medium

    @property
    def mu(self) -> float:
        """The pad-prism friction coefficient (Table I mean)."""
        return friction_coefficient(self.material, self.contact_medium, self.friction_state)

    def suction_model(self) -> SuctionModel | None:
        """The fingertip suction law, None without suction."""
        return rig.suction_model(self) if self.condition == "suction" else None

    @property
    def suction_force_n(self) -> float:
        """F_s of eq. (7): the sealed orifice's pull, the pump's F_max; 0 without suction."""
        model = self.suction_model()
        return 0.0 if model is None else model.pump.max_force_n
