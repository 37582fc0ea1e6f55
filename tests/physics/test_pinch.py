"""Pinch security, eqs. (7)-(8) of Stuart et al., T-RO 2019, with Table I friction."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from suctionbench.harness.physics import (
    FRICTION_TABLE,
    critical_angle,
    friction_coefficient,
    pinch_max_pullout,
    pinch_squeeze_limit,
)

pytestmark = pytest.mark.filterwarnings("error")

SETTINGS = settings(deadline=None, max_examples=300)

alphas = st.floats(0.0, math.pi / 2)
mus = st.floats(0.05, 2.0)
suctions = st.one_of(st.just(0.0), st.floats(0.0, 10.0))
squeezes = st.floats(0.0, 50.0)


def eq7(alpha, mu, f_s, f_a, f_sc):
    """External force of eq. (7) with N = F_a + F_sc (eq. (8))."""
    normal = f_a + f_sc
    return 2.0 * (f_s * math.sin(alpha) + normal * (mu * math.cos(alpha) - math.sin(alpha)))


def reference_max_pullout(alpha, mu, f_s, f_a_max):
    """Eq. (7) is linear in F_a and F_sc: its maximum over the box is at a corner."""
    corners = [(f_a, f_sc) for f_a in (0.0, f_a_max) for f_sc in (0.0, f_s)]
    return max(0.0, *(eq7(alpha, mu, f_s, f_a, f_sc) for f_a, f_sc in corners))


def held_without_pull(alpha, mu, f_s, f_a):
    """Some admissible F_sc in [0, F_s] lets the contacts resist a zero pull."""
    return max(eq7(alpha, mu, f_s, f_a, 0.0), eq7(alpha, mu, f_s, f_a, f_s)) >= 0.0


@pytest.mark.parametrize("key", sorted(FRICTION_TABLE), ids="-".join)
def test_critical_angle_for_every_table_i_coefficient(key):
    mu = friction_coefficient(*key)
    assert critical_angle(mu) == pytest.approx(math.atan(mu), rel=1e-15)
    # At alpha_c, mu cos(alpha) - sin(alpha) vanishes.
    alpha_c = critical_angle(mu)
    assert mu * math.cos(alpha_c) - math.sin(alpha_c) == pytest.approx(0.0, abs=1e-15)


def test_critical_angle_by_hand():
    # Acrylic with suction, dynamic: atan(0.23) = 12.95 deg; sandpaper in air, static:
    # atan(0.85) = 40.36 deg.
    assert math.degrees(critical_angle(0.23)) == pytest.approx(12.9528, abs=1e-4)
    assert math.degrees(critical_angle(0.85)) == pytest.approx(40.3645, abs=1e-4)


def test_pullout_small_angle_limit():
    mu, f_s, f_a = 0.4, 1.2, 5.0
    # alpha -> 0: F_e -> 2 mu (F_a + F_s) = 2 * 0.4 * 6.2 = 4.96 N
    assert pinch_max_pullout(0.0, mu, f_s, f_a) == pytest.approx(4.96, rel=1e-12)
    assert pinch_max_pullout(1e-9, mu, f_s, f_a) == pytest.approx(4.96, rel=1e-8)


def test_pullout_right_angle_limit():
    # alpha -> 90 deg: squeeze least, F_e -> 2 F_s = 2.4 N, whatever the friction.
    for mu in (0.2, 0.93, 1.16):
        assert pinch_max_pullout(math.pi / 2, mu, 1.2, 5.0) == pytest.approx(2.4, rel=1e-12)
        assert pinch_max_pullout(math.pi / 2 - 1e-9, mu, 1.2, 5.0) == pytest.approx(2.4, rel=1e-8)


def test_pullout_by_hand_above_critical_angle():
    # alpha = 30 deg > atan(0.23): F_e = 2 F_s sin(30 deg) = 2 * 1.2 * 0.5 = 1.2 N
    assert pinch_max_pullout(math.radians(30), 0.23, 1.2, 5.0) == pytest.approx(1.2, rel=1e-12)


def test_squeeze_limit_limits():
    mu, f_s = 0.23, 1.2
    assert pinch_squeeze_limit(0.0, mu, f_s) == np.inf
    assert pinch_squeeze_limit(critical_angle(mu), mu, f_s) == np.inf
    assert pinch_squeeze_limit(math.pi / 2, mu, f_s) == pytest.approx(f_s, rel=1e-12)
    assert pinch_squeeze_limit(math.pi / 2 - 1e-9, mu, f_s) == pytest.approx(f_s, rel=1e-8)
    # 60 deg: 1.2 * sin60 / (sin60 - 0.23 cos60) = 1.03923 / 0.75103 = 1.38375 N
    assert pinch_squeeze_limit(math.radians(60), mu, f_s) == pytest.approx(1.38375, rel=1e-5)
    # No suction: nothing holds above alpha_c.
    assert pinch_squeeze_limit(math.radians(60), mu, 0.0) == 0.0


@SETTINGS
@given(alpha=alphas, mu=mus, f_s=suctions, f_a=squeezes)
def test_pullout_never_negative_and_matches_reference(alpha, mu, f_s, f_a):
    pullout = pinch_max_pullout(alpha, mu, f_s, f_a)
    assert pullout >= 0.0
    expected = reference_max_pullout(alpha, mu, f_s, f_a)
    assert pullout == pytest.approx(expected, rel=1e-9, abs=1e-12)


@SETTINGS
@given(alpha=alphas, mu=mus, f_a=squeezes)
def test_without_suction_nothing_holds_above_critical_angle(alpha, mu, f_a):
    assume(alpha > math.atan(mu))
    assert pinch_max_pullout(alpha, mu, 0.0, f_a) == 0.0
    assert pinch_squeeze_limit(alpha, mu, 0.0) == 0.0


@SETTINGS
@given(alpha=alphas, mu=mus, f_s=st.floats(0.01, 10.0))
def test_squeeze_limit_matches_eq7_with_exhausted_suction_share(alpha, mu, f_s):
    limit = pinch_squeeze_limit(alpha, mu, f_s)
    ejecting = math.sin(alpha) - mu * math.cos(alpha)
    if alpha <= math.atan(mu) or ejecting <= 0.0:
        assert limit == np.inf
        assert held_without_pull(alpha, mu, f_s, 1e6)
        return
    assert limit == pytest.approx(f_s * math.sin(alpha) / ejecting, rel=1e-9)
    # Eq. (7) with F_sc = 0 and F_a = limit: the zero pull is exactly the most it resists.
    assert eq7(alpha, mu, f_s, limit, 0.0) == pytest.approx(0.0, abs=1e-9 * (f_s + limit))
    assume(ejecting > 1e-6)  # keep the margin below well above rounding
    assert held_without_pull(alpha, mu, f_s, limit * (1 - 1e-6))
    assert not held_without_pull(alpha, mu, f_s, limit * (1 + 1e-6))


@SETTINGS
@given(st.lists(st.tuples(alphas, mus, suctions, squeezes), min_size=1, max_size=20))
def test_pinch_vectorised_equals_elementwise(rows):
    alpha, mu, f_s, f_a = (np.array(column) for column in zip(*rows, strict=True))
    pullout = pinch_max_pullout(alpha, mu, f_s, f_a)
    limit = pinch_squeeze_limit(alpha, mu, f_s)
    assert pullout.shape == limit.shape == alpha.shape
    np.testing.assert_allclose(
        pullout, [pinch_max_pullout(*row) for row in rows], rtol=1e-14, atol=1e-15
    )
    np.testing.assert_allclose(
        limit, [pinch_squeeze_limit(*row[:3]) for row in rows], rtol=1e-14, atol=0.0
    )
    np.testing.assert_allclose(critical_angle(mu), [math.atan(m) for m in mu], rtol=1e-15)
