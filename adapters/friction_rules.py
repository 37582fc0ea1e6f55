"""Per-body friction from a pair table: inverses of engines' friction-combination rules.

The harness gives Coulomb μ per pair of bodies (`harness.model.scene.PairFriction`); some
engines only store one μ per body and combine two bodies' values when they touch. To make
every pair see its table μ, an adapter for such an engine solves for per-body values whose
combination is the table: the inverse of the engine's combination rule. Each rule's inverse is
one pure function here (no engine import, no adapter state):

    * `per_body_mu_for_product_rule`: μ_pair = μ_a · μ_b (Bullet's lateral friction);
    * `per_body_mu_for_harmonic_rule`: μ_pair = c · 2/(1/μ_a + 1/μ_b) (Klamp't: the harmonic
      mean times its "pyramid correction" c = 0.707, measured in ENGINE_NOTES).

An engine with another rule adds its own inverse beside them.

A pair missing from the table has μ 1.0 (as `Scene.pair_mu`). Pairs of two fixed bodies are
left out: a static body never collides with another.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np


def per_body_mu_for_product_rule(
    entities: Sequence[str],
    pair_mu: Mapping[frozenset[str], float],
    fixed: Mapping[str, bool],
    anchor: str | None,
    max_mu: float,
    *,
    engine: str = "the engine",
) -> dict[str, float]:
    """Per-body μ whose pairwise products are the pair μ (the inverse of μ_pair = μ_a · μ_b).

    `entities` are the friction partners in order, `pair_mu` maps `frozenset((a, b))` to the
    pair's μ (missing: 1.0), `fixed` says which entities are static (missing: not fixed), and
    `max_mu` is the engine's clamp on a pair's combined μ. The anchor (`anchor`, else the
    first fixed entity, else the first entity) gets μ 1.0 and each other entity the μ of its
    pair with the anchor ("partner 1.0"). When the remaining pairs disagree, the values are
    solved for by least squares in log space (three entities always have a solution).

    Raises `ValueError` for a pair μ outside [0, `max_mu`], and for a table that no per-body
    values reproduce (within 1e-9 relative), naming the table; `engine` names the engine in
    both messages.
    """
    ents = list(entities)
    is_fixed = {n: fixed.get(n, False) for n in ents}

    def mu(a: str, b: str) -> float:
        return pair_mu.get(frozenset((a, b)), 1.0)

    pairs = [
        (a, b)
        for i, a in enumerate(ents)
        for b in ents[i + 1 :]
        if not (is_fixed[a] and is_fixed[b])  # two static bodies never collide
    ]
    for a, b in pairs:
        m = mu(a, b)
        if not 0.0 <= m <= max_mu:
            raise ValueError(f"pair ({a}, {b}) μ={m}: {engine} clamps friction to [0, {max_mu}]")
    if len(ents) == 1:
        return {ents[0]: 1.0}
    if anchor is None:
        fixed_bodies = [n for n in ents if is_fixed[n]]
        anchor = fixed_bodies[0] if fixed_bodies else ents[0]
    values = {n: (1.0 if n == anchor else mu(anchor, n)) for n in ents}

    def consistent(v: dict[str, float]) -> bool:
        return all(
            math.isclose(v[a] * v[b], mu(a, b), rel_tol=1e-12, abs_tol=1e-15) for a, b in pairs
        )

    if consistent(values):
        return values
    targets = np.array([mu(a, b) for a, b in pairs])
    if np.all(targets > 0.0):
        col = {n: i for i, n in enumerate(ents)}
        a_mat = np.zeros((len(pairs), len(ents)))
        for k, (a, b) in enumerate(pairs):
            a_mat[k, col[a]] = a_mat[k, col[b]] = 1.0
        x = np.linalg.lstsq(a_mat, np.log(targets), rcond=None)[0]
        values = {n: float(np.exp(x[col[n]])) for n in ents}
        if all(math.isclose(values[a] * values[b], mu(a, b), rel_tol=1e-9) for a, b in pairs):
            return values
    table = {f"{a}-{b}": mu(a, b) for a, b in pairs}
    raise ValueError(
        f"{engine} multiplies per-body friction: no per-body μ reproduces the pair table {table}"
    )


def per_body_mu_for_harmonic_rule(
    entities: list[str],
    fixed: set[str],
    pair_mu: Mapping[frozenset[str], float],
    factor: float,
    *,
    engine: str = "the engine",
) -> dict[str, float]:
    """Per-body μ whose combination factor · 2/(1/μa + 1/μb) is every pair's μ.

    Linear in u = 1/μ: u_a + u_b = 2 · factor / μ_ab for every pair that can touch (two fixed
    bodies never do; an unlisted pair has μ 1), solved by least squares (the minimum-norm
    solution gives two bodies the same μ). A table no positive per-body values reproduce is a
    `ValueError`.
    """
    if len(entities) == 1:
        return {entities[0]: 1.0}
    pairs = [
        (a, b)
        for i, a in enumerate(entities)
        for b in entities[i + 1 :]
        if not (a in fixed and b in fixed)
    ]
    mu = np.array([pair_mu.get(frozenset(p), 1.0) for p in pairs])
    if not np.all(mu > 0.0):
        raise ValueError(f"{engine}'s harmonic-mean friction needs every pair μ > 0: {pairs}")
    col = {n: k for k, n in enumerate(entities)}
    a_mat = np.zeros((len(pairs), len(entities)))
    for k, (a, b) in enumerate(pairs):
        a_mat[k, col[a]] = a_mat[k, col[b]] = 1.0
    rhs = 2.0 * factor / mu
    u = np.linalg.lstsq(a_mat, rhs, rcond=None)[0]
    if not (np.all(u > 0.0) and np.allclose(a_mat @ u, rhs, rtol=1e-12, atol=0.0)):
        table = {f"{a}-{b}": float(m) for (a, b), m in zip(pairs, mu, strict=True)}
        raise ValueError(
            f"{engine} combines per-body friction by a harmonic mean: no per-body μ "
            f"reproduces the pair table {table}"
        )
    return {n: float(1.0 / u[col[n]]) for n in entities}
