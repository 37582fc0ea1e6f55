"""Pinch security with fingertip suction, eqs. (7)-(8) of Stuart et al., T-RO 2019, Sec. V-B.

Two straight fingers pinch a triangular object of vertex angle ``alpha`` on flat
fingertip contacts (Fig. 13a). At each contact act the normal force ``N``, friction
``F_f = mu N`` and the suction force ``F_s``; the external pull ``F_e`` points away from
the palm. The vertical force balance is eq. (7)::

    F_e = 2 [F_s sin(alpha) + N (mu cos(alpha) - sin(alpha))]

with eq. (8) ``N = F_a + F_sc``, ``F_sc in [0, F_s]``. ``F_a`` is the squeeze from the
hand's actuation and ``F_sc`` the share of the normal force supplied by suction. The
suction force on the object stays ``F_s`` while the orifice is sealed, but the contact
force it produces is statically indeterminate: as the external load grows ``F_sc``
drops from ``F_s`` towards 0 (Fig. 13b, 1-D case with ``F_a = 0``); once it is 0 the
contact can give no more and the grasp fails. Suction adds no adhesive contact force.

The critical angle ``alpha_c = atan(mu)`` is where ``mu cos(alpha) - sin(alpha)`` changes
sign: below it normal force holds the object (squeeze hard), above it normal force ejects
it (squeeze as little as possible). Angles are meant in ``[0, pi/2]``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suctionbench.harness.physics._util import as_float, result


def critical_angle(mu: ArrayLike) -> np.float64 | NDArray[np.float64]:
    """Critical vertex angle ``alpha_c = atan(mu)`` [rad] (Sec. V-B, Fig. 14).

    Args:
        mu: Friction coefficient [-].

    Returns:
        Angle [rad] below which squeezing harder raises the pull a pinch resists.
    """
    return result(np.arctan(as_float(mu)))


def pinch_max_pullout(
    alpha_rad: ArrayLike,
    mu: ArrayLike,
    suction_force_n: ArrayLike,
    max_squeeze_n: ArrayLike,
) -> np.float64 | NDArray[np.float64]:
    """Largest external pull a pinch resists with the best squeeze, eqs. (7)-(8) (Fig. 14).

    Maximises eq. (7) over the admissible ``F_a in [0, max_squeeze_n]`` and
    ``F_sc in [0, F_s]``. The objective is linear in ``N = F_a + F_sc`` with slope
    ``2 (mu cos(alpha) - sin(alpha))``:

    * below ``alpha_c`` (slope > 0) squeeze hardest, ``N = max_squeeze_n + F_s``:
      ``F_e = 2 [F_s sin(alpha) + (max_squeeze_n + F_s)(mu cos(alpha) - sin(alpha))]``;
    * at or above ``alpha_c`` squeeze least, ``F_a = 0``; the load then drains
      ``F_sc`` to 0 before the grasp fails, so ``N = 0`` and ``F_e = 2 F_s sin(alpha)``.
      Without suction nothing holds above ``alpha_c``.

    The result is clipped at 0 (a pinch cannot push the object out against no load).

    Args:
        alpha_rad: Object vertex angle alpha [rad], in ``[0, pi/2]``.
        mu: Friction coefficient between fingertip and object [-] (Table I).
        suction_force_n: Suction force F_s at each sealed fingertip [N].
        max_squeeze_n: Largest actuator squeeze force F_a the hand can apply [N].

    Returns:
        Maximum external pull-out force F_e [N], >= 0.
    """
    alpha, mu = as_float(alpha_rad), as_float(mu)
    f_s, f_a_max = as_float(suction_force_n), as_float(max_squeeze_n)
    squeeze_hard = alpha < np.arctan(mu)
    normal_n = np.where(squeeze_hard, f_a_max + f_s, 0.0)
    pullout = 2.0 * (f_s * np.sin(alpha) + normal_n * (mu * np.cos(alpha) - np.sin(alpha)))
    return result(np.maximum(pullout, 0.0))


def pinch_squeeze_limit(
    alpha_rad: ArrayLike,
    mu: ArrayLike,
    suction_force_n: ArrayLike,
) -> np.float64 | NDArray[np.float64]:
    """Largest squeeze F_a before the object is ejected with no external pull (Fig. 15).

    Derivation from eq. (7): with no pull the object stays iff some admissible
    ``F_sc in [0, F_s]`` makes the pull the contacts can resist non-negative,
    ``F_s sin(alpha) + (F_a + F_sc)(mu cos(alpha) - sin(alpha)) >= 0``. Above
    ``alpha_c`` the bracket ``mu cos(alpha) - sin(alpha)`` is negative, so the most
    favourable share is ``F_sc = 0`` (the suction's contact share exhausted) and::

        F_s sin(alpha) - F_a (sin(alpha) - mu cos(alpha)) >= 0
        F_a <= F_s sin(alpha) / (sin(alpha) - mu cos(alpha))

    At or below ``alpha_c`` the bracket is >= 0 and any squeeze holds: the limit is
    ``inf``. As ``alpha -> pi/2`` the limit tends to ``F_s``; without suction (``F_s =
    0``) it is 0 above ``alpha_c`` (nothing holds).

    Args:
        alpha_rad: Object vertex angle alpha [rad], in ``[0, pi/2]``.
        mu: Friction coefficient between fingertip and object [-] (Table I).
        suction_force_n: Suction force F_s at each sealed fingertip [N].

    Returns:
        Largest actuator squeeze force F_a [N] that does not eject the object; ``inf``
        at or below the critical angle.
    """
    alpha, mu, f_s = as_float(alpha_rad), as_float(mu), as_float(suction_force_n)
    ejecting = np.sin(alpha) - mu * np.cos(alpha)
    # Also require ejecting > 0 so that rounding just above alpha_c cannot divide by <= 0.
    above = (alpha > np.arctan(mu)) & (ejecting > 0.0)
    limit = f_s * np.sin(alpha) / np.where(above, ejecting, 1.0)
    return result(np.where(above, limit, np.inf))
