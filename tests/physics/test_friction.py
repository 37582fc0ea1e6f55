"""Friction coefficients, Table I of Stuart et al., T-RO 2019."""

from __future__ import annotations

import dataclasses
import re

import pytest

from suctionbench.harness.physics import (
    FRICTION_TABLE,
    FrictionEntry,
    friction_coefficient,
    friction_std,
    friction_std_pct,
)

# Table I, transcribed independently of the module: (material, medium, state) -> (mean, std %).
TABLE_I = {
    ("acrylic", "air", "static"): (0.51, 3.9),
    ("acrylic", "air", "dynamic"): (0.21, 4.7),
    ("acrylic", "water", "static"): (0.34, 5.8),
    ("acrylic", "water", "dynamic"): (0.20, 5.9),
    ("acrylic", "suction", "static"): (0.40, 8.1),
    ("acrylic", "suction", "dynamic"): (0.23, 4.2),
    ("sandpaper", "air", "static"): (0.85, 6.0),
    ("sandpaper", "air", "dynamic"): (0.56, 6.0),
    ("sandpaper", "water", "static"): (0.76, 4.3),
    ("sandpaper", "water", "dynamic"): (0.58, 1.5),
    ("sandpaper", "suction", "static"): (1.16, 14.9),
    ("sandpaper", "suction", "dynamic"): (0.93, 19.9),
}


def test_table_has_exactly_the_twelve_cells():
    assert set(FRICTION_TABLE) == set(TABLE_I)
    assert len(FRICTION_TABLE) == 12


@pytest.mark.parametrize(("key", "values"), sorted(TABLE_I.items()), ids=lambda v: str(v))
def test_table_i_values(key, values):
    mean, pct = values
    assert friction_coefficient(*key) == mean
    assert friction_std_pct(*key) == pct
    assert friction_std(*key) == pytest.approx(mean * pct / 100.0, rel=1e-15)
    assert FRICTION_TABLE[key] == FrictionEntry(mean=mean, std_pct=pct)


def test_std_by_hand():
    # Sandpaper with suction, static: 1.16 * 14.9 % = 0.17284
    assert friction_std("sandpaper", "suction", "static") == pytest.approx(0.17284, rel=1e-12)


def test_paper_claims_about_suction():
    # Sec. V-A: suction raises sandpaper friction over water by 53 % static, 60 % dynamic,
    # acrylic by 17 % and 15 %.
    for material, static_pct, dynamic_pct in (("sandpaper", 53, 60), ("acrylic", 17, 15)):
        for state, pct in (("static", static_pct), ("dynamic", dynamic_pct)):
            gain = friction_coefficient(material, "suction", state) / friction_coefficient(
                material, "water", state
            )
            assert 100 * (gain - 1) == pytest.approx(pct, abs=1.0)


def test_table_is_read_only():
    with pytest.raises(TypeError):
        FRICTION_TABLE[("acrylic", "air", "static")] = FrictionEntry(1.0, 0.0)  # type: ignore[index]
    with pytest.raises(dataclasses.FrozenInstanceError):
        FRICTION_TABLE[("acrylic", "air", "static")].mean = 1.0  # type: ignore[misc]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("glass", "air", "static"), "unknown material 'glass'; valid: acrylic, sandpaper"),
        (("acrylic", "oil", "static"), "unknown medium 'oil'; valid: air, water, suction"),
        (("acrylic", "air", "rolling"), "unknown state 'rolling'; valid: static, dynamic"),
    ],
)
@pytest.mark.parametrize("function", [friction_coefficient, friction_std, friction_std_pct])
def test_unknown_names_raise(function, args, message):
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        function(*args)
