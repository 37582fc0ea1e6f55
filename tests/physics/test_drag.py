"""Drag force, eq. (1) of Stuart et al., T-RO 2019."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suctionbench.harness.physics import CYLINDER_DRAG_COEFFICIENT, WATER_DENSITY_KGM3, drag_force

pytestmark = pytest.mark.filterwarnings("error")


def test_constants_from_sec_iii_a():
    assert CYLINDER_DRAG_COEFFICIENT == 1.17
    assert WATER_DENSITY_KGM3 == 1000.0


def test_drag_by_hand():
    # Cylinder 50 mm diameter x 100 mm long, broadside at the fingertip speed 0.4 m/s:
    # A = 0.05 * 0.1 = 5e-3 m^2; F = 0.5 * 1000 * 0.4^2 * 1.17 * 5e-3 = 0.468 N
    assert drag_force(0.4, 5e-3) == pytest.approx(0.468, rel=1e-12)
    assert drag_force(-0.4, 5e-3) == pytest.approx(0.468, rel=1e-12)  # magnitude
    assert drag_force(0.0, 5e-3) == 0.0
    # Explicit coefficient and density: 0.5 * 1025 * 1^2 * 0.47 * 1e-2 = 2.40875 N
    assert drag_force(1.0, 1e-2, drag_coefficient=0.47, density_kgm3=1025.0) == pytest.approx(
        2.40875, rel=1e-12
    )


@settings(deadline=None, max_examples=200)
@given(
    st.lists(
        st.tuples(st.floats(-5.0, 5.0), st.floats(0.0, 1.0), st.floats(0.1, 2.0)),
        min_size=1,
        max_size=20,
    )
)
def test_drag_vectorised_matches_reference(rows):
    v, area, cd = (np.array(column) for column in zip(*rows, strict=True))
    expected = [0.5 * 1000.0 * s * s * c * a for s, a, c in rows]
    np.testing.assert_allclose(drag_force(v, area, cd), expected, rtol=1e-12, atol=0.0)
    elementwise = [drag_force(s, a, c) for s, a, c in rows]
    np.testing.assert_allclose(drag_force(v, area, cd), elementwise, rtol=1e-15, atol=0.0)
    assert all(math.isfinite(f) and f >= 0.0 for f in elementwise)
