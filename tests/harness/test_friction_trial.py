"""Friction trial (Table I, Sec. V-A): what each engine makes of the static and dynamic μ."""

from __future__ import annotations

import math

import pytest

from suctionbench.adapters import ENGINES
from suctionbench.harness.physics import FRICTION_MATERIALS, FRICTION_MEDIA
from suctionbench.harness.trials.friction import FrictionTrial, run_friction

# Measured breakaway / sliding ratios for acrylic in water (Table I: 0.34 / 0.20), defaults,
# dt = 1 ms, N = 1 N, 1 N/s: mujoco 0.3440 / 0.1966, pybullet 0.3425 / 0.2009,
# dart 0.3442 / 0.2000. The breakaway reads ~0.004 high in every engine: the slip criterion
# (1 mm/s) is crossed about 3-4 steps after the true onset, 3-4 mN later on the ramp.


@pytest.mark.parametrize("engine", list(ENGINES))
def test_acrylic_in_water_reproduces_table_i(engine):
    row = run_friction(FrictionTrial(engine, "acrylic", "water"))
    assert row.outcome == "slid", row.message
    assert (row.mu_static_set, row.mu_dynamic_set) == (0.34, 0.20)
    assert row.breakaway_ratio == pytest.approx(0.34, rel=0.10)
    assert row.sliding_ratio == pytest.approx(0.20, rel=0.15)
    assert row.slip_time_s == pytest.approx(0.34, rel=0.10)
    assert row.sliding_samples >= 20
    assert row.travel_m >= 0.05  # stopped by the 5 cm of travel


def _cells():
    for engine in ENGINES:
        for material in FRICTION_MATERIALS:
            for medium in FRICTION_MEDIA:
                marks = ()
                if (engine, material, medium) == ("mujoco", "sandpaper", "suction"):
                    marks = pytest.mark.xfail(
                        strict=True,
                        reason="MuJoCo soft contact: the pad pitches and creeps past 0.2 mm at "
                        "F_t/N = 0.902 before reaching the set static μ 1.16 (measured)",
                    )
                yield pytest.param(engine, material, medium, marks=marks)


@pytest.mark.parametrize("engine,material,medium", list(_cells()))
def test_every_table_i_cell(engine, material, medium):
    row = run_friction(FrictionTrial(engine, material, medium))
    assert row.outcome == "slid", row.message
    assert row.breakaway_ratio == pytest.approx(row.mu_static_set, rel=0.10)
    assert row.sliding_ratio == pytest.approx(row.mu_dynamic_set, rel=0.15)


def test_suction_medium_counts_the_sealed_orifice_in_the_normal_load():
    row = run_friction(FrictionTrial("dart", "acrylic", "suction", normal_force_n=2.0))
    assert row.suction_force_n == 1.2
    assert row.press_force_n == pytest.approx(0.8)
    assert row.normal_force_n == 2.0
    assert row.breakaway_ratio == pytest.approx(0.40, rel=0.03)
    assert row.sliding_ratio == pytest.approx(0.23, rel=0.03)


def test_no_slip_before_the_time_limit():
    row = run_friction(FrictionTrial("mujoco", "acrylic", "water", extra_time_s=-0.2))
    assert row.outcome == "no_slip"
    assert math.isnan(row.breakaway_ratio) and math.isnan(row.sliding_ratio)
    assert row.sim_time_s == pytest.approx(0.14, abs=1e-3)


def test_record_rejects_unknown_names():
    with pytest.raises(ValueError, match="material"):
        FrictionTrial("mujoco", "glass", "water")
    with pytest.raises(ValueError, match="medium"):
        FrictionTrial("mujoco", "acrylic", "oil")
