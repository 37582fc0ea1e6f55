"""Public surface of suctionbench.harness.physics (DESIGN.md, "Interfaces users rely on")."""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import suctionbench.harness.physics as physics

SIGNATURES = {
    "bernoulli_force": (
        "flow_m3s",
        "gap_m",
        "orifice_diameter_m",
        "pad_width_m",
        "density_kgm3",
    ),
    "orifice_force": ("pressure_pa", "orifice_diameter_m"),
    "transition_distance": (
        "max_flow_m3s",
        "max_force_n",
        "orifice_diameter_m",
        "pad_width_m",
        "density_kgm3",
    ),
    "suction_force": (
        "gap_m",
        "max_flow_m3s",
        "max_force_n",
        "orifice_diameter_m",
        "pad_width_m",
        "density_kgm3",
    ),
    "drag_force": ("speed_ms", "area_m2", "drag_coefficient", "density_kgm3"),
    "pinch_max_pullout": ("alpha_rad", "mu", "suction_force_n", "max_squeeze_n"),
    "pinch_squeeze_limit": ("alpha_rad", "mu", "suction_force_n"),
    "critical_angle": ("mu",),
    "friction_coefficient": ("material", "medium", "state"),
    "friction_std": ("material", "medium", "state"),
    "friction_std_pct": ("material", "medium", "state"),
}


def test_all_is_exported():
    for name in physics.__all__:
        assert hasattr(physics, name), name
    assert set(SIGNATURES) <= set(physics.__all__)


@pytest.mark.parametrize(("name", "parameters"), sorted(SIGNATURES.items()))
def test_keyword_names(name, parameters):
    assert tuple(inspect.signature(getattr(physics, name)).parameters) == parameters


def test_defaults():
    assert inspect.signature(physics.drag_force).parameters["drag_coefficient"].default == 1.17
    for name in ("bernoulli_force", "transition_distance", "suction_force", "drag_force"):
        density = inspect.signature(getattr(physics, name)).parameters["density_kgm3"]
        assert density.default == 1000.0


@pytest.mark.parametrize(
    ("function", "args"),
    [
        (physics.bernoulli_force, (4e-5, 1e-3, 5e-3, 1.6e-2)),
        (physics.orifice_force, (-5e4, 5e-3)),
        (physics.transition_distance, (4e-5, 1.2, 5e-3, 1.6e-2)),
        (physics.suction_force, (1e-3, 4e-5, 1.2, 5e-3, 1.6e-2)),
        (physics.drag_force, (0.4, 5e-3)),
        (physics.pinch_max_pullout, (0.3, 0.4, 1.2, 5.0)),
        (physics.pinch_squeeze_limit, (1.0, 0.4, 1.2)),
        (physics.critical_angle, (0.4,)),
    ],
)
def test_scalar_in_float64_out_and_arrays_broadcast(function, args):
    scalar = function(*args)
    assert type(scalar) is np.float64
    array = function(np.full(3, args[0]), *args[1:])
    assert isinstance(array, np.ndarray)
    assert array.dtype == np.float64
    assert array.shape == (3,)
    np.testing.assert_array_equal(array, scalar)
