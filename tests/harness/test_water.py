"""Water forces: the projected area of eq. (1) and the drag the harness applies."""

from __future__ import annotations

import math

import numpy as np
import pytest

from suctionbench.harness.model.geometry import make_body
from suctionbench.harness.model.scene import BodyState
from suctionbench.harness.model.water import ProjectedArea, WaterForces
from suctionbench.harness.physics import drag_force


def test_cylinder_area_broadside_and_end_on():
    tube = make_body("object", "cylinder", {"radius_m": 0.024, "length_m": 0.1}, 0.11)
    area = ProjectedArea(tube)
    assert area((1.0, 0.0, 0.0)) == pytest.approx(0.048 * 0.1, rel=1e-12)
    assert area((0.0, 0.0, -1.0)) == pytest.approx(math.pi * 0.024**2, rel=1e-12)


def test_box_area_is_exact_for_an_oblique_direction():
    box = make_body("object", "box", {"half_extents_m": (0.01, 0.02, 0.03)}, 0.1)
    d = np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    assert ProjectedArea(box)(d) == pytest.approx((0.04 * 0.06 + 0.02 * 0.06) / math.sqrt(2))


class _Recorder:
    def __init__(self):
        self.calls = []

    def apply_force(self, target, force_n, point_m, torque_nm=None):
        self.calls.append((target, np.asarray(force_n), np.asarray(point_m), torque_nm))


def test_drag_opposes_velocity_with_eq_1_magnitude():
    tube = make_body("object", "cylinder", {"radius_m": 0.024, "length_m": 0.1}, 0.11)
    water = WaterForces(tube, (), suction=None, drag=True)
    state = BodyState(
        np.zeros(3), np.array([1.0, 0, 0, 0]), np.array([0.3, -0.4, 0.0]), np.zeros(3)
    )
    adapter = _Recorder()
    water.apply(adapter, state, np.eye(3))
    ((target, force, point, _),) = adapter.calls
    assert target == "object"
    expected = drag_force(0.5, 0.048 * 0.1)
    assert np.linalg.norm(force) == pytest.approx(expected, rel=1e-12)
    np.testing.assert_allclose(force / np.linalg.norm(force), [-0.6, 0.8, 0.0], atol=1e-12)


@pytest.mark.parametrize("speed_ms", [1e200, math.inf, math.nan, 2e3])
def test_a_blown_up_velocity_raises_before_any_force_reaches_the_engine(speed_ms):
    """An overflowing velocity would become a non-finite drag force (Klamp't's ODE then aborts
    the process); the hook raises FloatingPointError, which the stepping loop records as
    `diverged`."""
    tube = make_body("object", "cylinder", {"radius_m": 0.024, "length_m": 0.1}, 0.11)
    water = WaterForces(tube, (), suction=None, drag=True)
    state = BodyState(
        np.zeros(3), np.array([1.0, 0, 0, 0]), np.array([speed_ms, 0.0, 0.0]), np.zeros(3)
    )
    adapter = _Recorder()
    with pytest.raises(FloatingPointError, match="the state has blown up"):
        water.apply(adapter, state, np.eye(3))
    assert adapter.calls == []
    fast = BodyState(np.zeros(3), np.array([1.0, 0, 0, 0]), np.array([900.0, 0, 0]), np.zeros(3))
    water.apply(adapter, fast, np.eye(3))  # fast, but not blown up: drag as usual
    assert len(adapter.calls) == 1
