"""The precomputed eq. (5) of the per-step loop equals `suction_force` exactly."""

from __future__ import annotations

import numpy as np
import pytest

from suctionbench.harness.physics import Orifice, Pump, SuctionModel, suction_force


@pytest.mark.parametrize("scale", [0.0, 0.5, 1.0, 10.0])
def test_law_array_and_float_forms_equal_suction_force(scale):
    model = SuctionModel(Pump().scaled(scale), Orifice())
    law = model.law()
    gaps = np.concatenate(
        [[-1e-3, 0.0, model.transition_distance_m or 0.0], np.geomspace(1e-6, 0.1, 200)]
    )
    reference = suction_force(
        gaps,
        model.pump.max_flow_m3s,
        model.pump.max_force_n,
        model.orifice.diameter_m,
        model.orifice.pad_width_m,
    )
    np.testing.assert_allclose(law(gaps), reference, rtol=1e-12, atol=0.0)
    np.testing.assert_allclose(
        [law.scalar(float(g)) for g in gaps], reference, rtol=1e-12, atol=0.0
    )
