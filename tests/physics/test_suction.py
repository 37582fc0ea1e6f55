"""Suction force, eqs. (2)-(6) of Stuart et al., T-RO 2019, against hand numbers and a reference."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from suctionbench.harness.physics import (
    Orifice,
    Pump,
    SuctionModel,
    bernoulli_force,
    orifice_force,
    suction_force,
    transition_distance,
)

# Any numpy RuntimeWarning (division by zero, invalid value, overflow) fails the test.
pytestmark = pytest.mark.filterwarnings("error")

SETTINGS = settings(deadline=None, max_examples=300)

# RSRX pump and orifice (Fig. 5 caption, Sec. III-B); d2 = 16 mm is the project's choice.
Q_MAX_M3S = 2.6e-3 / 60.0  # 2.6 L/min = 4.3333e-5 m^3/s
F_MAX_N = 1.2
D1_M = math.sqrt(4.0 * 21e-6 / math.pi)  # 21 mm^2 orifice -> 5.1709 mm
D2_M = 0.016
RHO = 1000.0
RSRX = {
    "max_flow_m3s": Q_MAX_M3S,
    "max_force_n": F_MAX_N,
    "orifice_diameter_m": D1_M,
    "pad_width_m": D2_M,
    "density_kgm3": RHO,
}

# Hand arithmetic, eq. (6):
#   d1 = sqrt(4 * 21e-6 / pi)          = 5.17088e-3 m
#   ln(d2/d1) = ln(0.016 / 5.17088e-3) = ln(3.09425) = 1.129545
#   Q^2 = (4.33333e-5)^2               = 1.877778e-9 m^6/s^2
#   3 rho Q^2 ln = 3 * 1000 * 1.877778e-9 * 1.129545 = 6.363105e-6
#   4 pi F_max   = 4 * pi * 1.2        = 15.079645
#   delta_t^2 = 6.363105e-6 / 15.079645 = 4.219665e-7 m^2  ->  delta_t = 6.4959e-4 m (0.650 mm)
DELTA_T_HAND_M = 6.4959e-4


def reference_suction(gap, q_max, f_max, d1, d2, rho):
    """Slow, obviously-correct scalar eq. (5) with eq. (6), written with `math`."""
    if q_max == 0.0 or f_max == 0.0:
        return 0.0  # no suction at all
    log_ratio = math.log(d2 / d1)
    delta_t = math.sqrt(3.0 * rho * q_max**2 * log_ratio / (4.0 * math.pi * f_max))
    if gap <= 0.0:
        return f_max
    if gap < delta_t:
        return f_max * (1.0 - 2.0 * gap / (3.0 * delta_t))
    return q_max**2 * rho * log_ratio / (4.0 * math.pi * gap**2)


# Physically meaningful ranges: pumps up to 60 L/min and 50 N, orifices 0.5-20 mm.
flows = st.one_of(st.just(0.0), st.floats(1e-7, 1e-3))
forces = st.one_of(st.just(0.0), st.floats(1e-3, 50.0))
pumps = st.tuples(st.floats(1e-7, 1e-3), st.floats(1e-3, 50.0))
geometries = st.tuples(st.floats(5e-4, 2e-2), st.floats(1.01, 20.0), st.floats(800.0, 1100.0))
gaps = st.one_of(st.just(0.0), st.floats(-1e-2, 0.2))


def params(pump, geometry):
    (q, f), (d1, ratio, rho) = pump, geometry
    return {
        "max_flow_m3s": q,
        "max_force_n": f,
        "orifice_diameter_m": d1,
        "pad_width_m": d1 * ratio,
        "density_kgm3": rho,
    }


def test_transition_distance_rsrx_by_hand():
    delta_t = transition_distance(**RSRX)
    assert delta_t == pytest.approx(DELTA_T_HAND_M, rel=1e-4)
    # Same arithmetic, unrounded.
    expected = math.sqrt(3 * 1000 * Q_MAX_M3S**2 * math.log(D2_M / D1_M) / (4 * math.pi * 1.2))
    assert delta_t == pytest.approx(expected, rel=1e-12)
    assert SuctionModel().transition_distance_m == pytest.approx(expected, rel=1e-12)


def test_bernoulli_force_by_hand():
    # eq. (2) at 1 mm: 1.877778e-9 * 1000 * 1.129545 / (4 pi * 1e-6) = 0.168787 N
    force = bernoulli_force(Q_MAX_M3S, 1e-3, D1_M, D2_M)
    assert force == pytest.approx(0.168787, rel=1e-5)
    # Inverse square: ten times further, a hundredth of the force.
    assert bernoulli_force(Q_MAX_M3S, 1e-2, D1_M, D2_M) == pytest.approx(force / 100, rel=1e-12)


def test_continuity_at_transition():
    delta_t = transition_distance(**RSRX)
    bernoulli_branch = bernoulli_force(Q_MAX_M3S, delta_t, D1_M, D2_M, RHO)
    linear_branch = F_MAX_N * (1.0 - 2.0 * delta_t / (3.0 * delta_t))
    assert bernoulli_branch == pytest.approx(F_MAX_N / 3, rel=1e-12)
    assert linear_branch == pytest.approx(F_MAX_N / 3, rel=1e-12)
    assert suction_force(delta_t, **RSRX) == pytest.approx(F_MAX_N / 3, rel=1e-12)
    below = suction_force(delta_t * (1 - 1e-12), **RSRX)
    above = suction_force(delta_t * (1 + 1e-12), **RSRX)
    assert below == pytest.approx(F_MAX_N / 3, rel=1e-10)
    assert above == pytest.approx(F_MAX_N / 3, rel=1e-10)


def test_tangency_at_transition():
    delta_t = transition_distance(**RSRX)
    slope_expected = -2.0 * F_MAX_N / (3.0 * delta_t)  # d/d(delta) of the linear branch
    # Analytic slope of eq. (2): dF/d(delta) = -2 F / delta, at delta_t with F = F_max / 3.
    bernoulli_slope = -2.0 * bernoulli_force(Q_MAX_M3S, delta_t, D1_M, D2_M) / delta_t
    assert bernoulli_slope == pytest.approx(slope_expected, rel=1e-12)
    # One-sided finite differences of eq. (5) itself; curvature error ~ 3 h / delta_t = 3e-6.
    h = 1e-6 * delta_t
    f_t = suction_force(delta_t, **RSRX)
    left = (f_t - suction_force(delta_t - h, **RSRX)) / h
    right = (suction_force(delta_t + h, **RSRX) - f_t) / h
    assert left == pytest.approx(slope_expected, rel=1e-5)
    assert right == pytest.approx(slope_expected, rel=1e-5)


def test_blocked_orifice_gives_max_force():
    assert suction_force(0.0, **RSRX) == F_MAX_N
    assert suction_force(-1e-3, **RSRX) == F_MAX_N
    forces = suction_force(np.array([-1.0, -1e-9, 0.0]), **RSRX)
    np.testing.assert_array_equal(forces, [F_MAX_N] * 3)


def test_linear_branch_by_hand():
    delta_t = transition_distance(**RSRX)
    # Half-way to delta_t: F_max (1 - 2 * 0.5 / 3) = 1.2 * 2/3 = 0.8 N
    assert suction_force(0.5 * delta_t, **RSRX) == pytest.approx(0.8, rel=1e-12)


@pytest.mark.parametrize(
    "pump",
    [Pump().scaled(0.0), Pump(max_flow_m3s=0.0), Pump(max_force_n=0.0)],
    ids=["scaled-0", "no-flow", "no-force"],
)
def test_no_suction_gives_zero_force_without_nan(pump):
    model = SuctionModel(pump=pump)
    gap_m = np.array([-1e-3, 0.0, 1e-9, 6.5e-4, 1e-3, 1.0])
    forces = model.force(gap_m)
    np.testing.assert_array_equal(forces, np.zeros_like(gap_m))
    assert model.force(0.0) == 0.0


def test_transition_distance_degenerate_pumps():
    geometry = {"orifice_diameter_m": D1_M, "pad_width_m": D2_M}
    assert transition_distance(0.0, 1.2, **geometry) == 0.0
    assert transition_distance(Q_MAX_M3S, 0.0, **geometry) == np.inf
    assert transition_distance(0.0, 0.0, **geometry) == 0.0


def test_orifice_force_by_hand():
    p_pa = 5.0e4
    assert orifice_force(-p_pa, D1_M) == pytest.approx(math.pi / 4 * D1_M**2 * p_pa, rel=1e-15)
    # F_max = 1.2 N over the 21 mm^2 orifice is a blocked gauge pressure of -57.14 kPa.
    assert orifice_force(-1.2 / 21e-6, D1_M) == pytest.approx(1.2, rel=1e-12)
    assert orifice_force(p_pa, D1_M) < 0.0  # over-pressure pushes the object away


def test_invalid_inputs_raise():
    with pytest.raises(ValueError, match="pad_width_m"):
        suction_force(1e-3, Q_MAX_M3S, F_MAX_N, orifice_diameter_m=0.02, pad_width_m=0.016)
    with pytest.raises(ValueError, match="orifice_diameter_m"):
        bernoulli_force(Q_MAX_M3S, 1e-3, orifice_diameter_m=0.0, pad_width_m=0.016)
    with pytest.raises(ValueError, match="max_flow_m3s"):
        suction_force(1e-3, -Q_MAX_M3S, F_MAX_N, D1_M, D2_M)
    with pytest.raises(ValueError, match="max_force_n"):
        transition_distance(Q_MAX_M3S, -1.0, D1_M, D2_M)
    with pytest.raises(ValueError, match="density_kgm3"):
        suction_force(1e-3, Q_MAX_M3S, F_MAX_N, D1_M, D2_M, density_kgm3=0.0)


def test_pump_and_orifice_defaults():
    pump = Pump()
    assert pump.max_flow_m3s == pytest.approx(4.333333e-5, rel=1e-6)
    assert pump.max_flow_lpm == pytest.approx(2.6, rel=1e-12)
    assert pump.max_force_n == 1.2
    assert Pump.from_lpm(2.6, 1.2) == pump
    half = pump.scaled(0.5)
    assert half.max_flow_lpm == pytest.approx(1.3, rel=1e-12)
    assert half.max_force_n == pytest.approx(0.6, rel=1e-12)
    orifice = Orifice()
    assert orifice.diameter_m == pytest.approx(5.171e-3, abs=1e-6)
    assert orifice.area_m2 == pytest.approx(21e-6, rel=1e-12)
    assert orifice.pad_width_m == 0.016
    assert Orifice.from_area(21e-6, 0.016).diameter_m == pytest.approx(D1_M, rel=1e-15)
    with pytest.raises(ValueError, match="diameter_m < pad_width_m"):
        Orifice(diameter_m=0.02, pad_width_m=0.016)
    with pytest.raises(ValueError, match="max_flow_m3s"):
        Pump(max_flow_m3s=-1.0)
    with pytest.raises(ValueError, match="factor"):
        pump.scaled(-1.0)
    with pytest.raises(ValueError, match="area_m2"):
        Orifice.from_area(0.0)
    with pytest.raises(ValueError, match="density_kgm3"):
        SuctionModel(density_kgm3=-1.0)


def test_suction_model_forwards_to_eq5():
    model = SuctionModel(pump=Pump().scaled(2.0), orifice=Orifice.from_area(30e-6, 0.02))
    gap_m = np.linspace(-1e-3, 5e-3, 101)
    expected = suction_force(
        gap_m,
        max_flow_m3s=model.pump.max_flow_m3s,
        max_force_n=model.pump.max_force_n,
        orifice_diameter_m=model.orifice.diameter_m,
        pad_width_m=model.orifice.pad_width_m,
    )
    np.testing.assert_array_equal(model.force(gap_m), expected)
    assert hash(model) == hash(
        SuctionModel(pump=Pump().scaled(2.0), orifice=Orifice.from_area(30e-6, 0.02))
    )


@SETTINGS
@given(pump=pumps, geometry=geometries, gap_a=gaps, gap_b=gaps)
def test_suction_non_increasing_in_gap(pump, geometry, gap_a, gap_b):
    p = params(pump, geometry)
    near, far = sorted((gap_a, gap_b))
    assert suction_force(far, **p) <= suction_force(near, **p) * (1 + 1e-12)


@SETTINGS
@given(pump=pumps, geometry=geometries, eps=st.floats(1e-12, 1e-9))
def test_suction_continuous_across_transition(pump, geometry, eps):
    p = params(pump, geometry)
    delta_t = transition_distance(**p)
    below = suction_force(delta_t * (1 - eps), **p)
    above = suction_force(delta_t * (1 + eps), **p)
    # Slope magnitude is 2 F_max / (3 delta_t), so the jump over 2 eps delta_t is ~1.3 eps F_max.
    assert abs(below - above) <= 2 * eps * p["max_force_n"] + 1e-15
    assert suction_force(delta_t, **p) == pytest.approx(p["max_force_n"] / 3, rel=1e-12)


@SETTINGS
@given(q=flows, f=forces, geometry=geometries, gap=gaps)
def test_suction_matches_reference(q, f, geometry, gap):
    p = params((q, f), geometry)
    expected = reference_suction(gap, *p.values())
    assert suction_force(gap, **p) == pytest.approx(expected, rel=1e-9, abs=0.0)


@SETTINGS
@given(q=st.floats(-1e-3, 1e-3), geometry=geometries, gap=st.floats(1e-5, 0.2))
def test_bernoulli_matches_reference(q, geometry, gap):
    d1, ratio, rho = geometry
    expected = q**2 * rho * math.log(ratio) / (4 * math.pi * gap**2)
    assert bernoulli_force(q, gap, d1, d1 * ratio, rho) == pytest.approx(expected, rel=1e-9)


@SETTINGS
@given(st.lists(st.tuples(gaps, flows, forces, geometries), min_size=1, max_size=20))
def test_suction_vectorised_equals_elementwise(rows):
    gap = np.array([r[0] for r in rows])
    q = np.array([r[1] for r in rows])
    f = np.array([r[2] for r in rows])
    d1 = np.array([r[3][0] for r in rows])
    d2 = d1 * np.array([r[3][1] for r in rows])
    rho = np.array([r[3][2] for r in rows])
    vectorised = suction_force(gap, q, f, d1, d2, rho)
    assert isinstance(vectorised, np.ndarray)
    assert vectorised.shape == gap.shape
    elementwise = [suction_force(*args) for args in zip(gap, q, f, d1, d2, rho, strict=True)]
    np.testing.assert_allclose(vectorised, elementwise, rtol=1e-14, atol=0.0)


def test_suction_broadcasts_gap_against_pump_sweep():
    factors = np.array([0.0, 0.5, 1.0, 2.0])[:, None]
    gap_m = np.linspace(-1e-3, 1e-2, 7)[None, :]
    forces = suction_force(gap_m, Q_MAX_M3S * factors, F_MAX_N * factors, D1_M, D2_M, RHO)
    assert forces.shape == (4, 7)
    np.testing.assert_array_equal(forces[0], 0.0)
    np.testing.assert_array_equal(forces[2], SuctionModel().force(gap_m[0]))
