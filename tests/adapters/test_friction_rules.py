"""The inverse of Bullet's product rule (`adapters.friction_rules`), with no engine: per-body μ
whose products are a pair table, exactly where the table is consistent, solved where not."""

from __future__ import annotations

import math
from itertools import combinations

import pytest

from suctionbench.adapters.friction_rules import per_body_mu_for_product_rule


def _table(**pairs: float) -> dict[frozenset[str], float]:
    return {frozenset(k.split("__")): v for k, v in pairs.items()}


def test_a_consistent_table_gives_the_anchor_values_exactly():
    ents = ["hand", "object", "plate", "floor"]
    fixed = {"plate": True, "floor": True}
    # plate-floor (1.0 by default) is not 0.5 * 0.25: two fixed bodies never touch, so ignored.
    table = _table(hand__object=0.8, hand__plate=0.5, object__plate=0.4, hand__floor=0.25)
    table[frozenset(("object", "floor"))] = 0.2
    values = per_body_mu_for_product_rule(ents, table, fixed, "hand", 10.0)
    assert values == {"hand": 1.0, "object": 0.8, "plate": 0.5, "floor": 0.25}


def test_without_an_anchor_the_first_fixed_body_is_the_partner_one():
    values = per_body_mu_for_product_rule(
        ["object", "plate"], _table(object__plate=0.3), {"plate": True}, None, 10.0
    )
    assert values == {"object": 0.3, "plate": 1.0}
    values = per_body_mu_for_product_rule(["a", "b"], _table(a__b=0.3), {}, None, 10.0)
    assert values == {"a": 1.0, "b": 0.3}
    assert per_body_mu_for_product_rule(["hand"], {}, {}, "hand", 10.0) == {"hand": 1.0}


def test_an_inconsistent_but_solvable_table_multiplies_out_within_1e_9():
    ents = ["hand", "object", "plate"]
    table = _table(hand__object=0.8, object__plate=0.3)  # hand-plate: 1.0 by default
    values = per_body_mu_for_product_rule(ents, table, {"plate": True}, "hand", 10.0)
    assert values["hand"] != 1.0  # solved, not the anchor values
    for a, b in combinations(ents, 2):
        mu = table.get(frozenset((a, b)), 1.0)
        assert math.isclose(values[a] * values[b], mu, rel_tol=1e-9)


def test_a_table_no_per_body_values_reproduce_is_refused_and_named():
    ents = ["hand", "object", "plate", "pad"]
    fixed = {"plate": True, "pad": True}
    table = _table(hand__object=0.8, object__plate=0.3, object__pad=0.6)
    with pytest.raises(ValueError, match="Bullet multiplies per-body friction") as err:
        per_body_mu_for_product_rule(ents, table, fixed, "hand", 10.0, engine="Bullet")
    assert "'object-pad': 0.6" in str(err.value) and "'hand-pad': 1.0" in str(err.value)
    assert "plate-pad" not in str(err.value)  # two fixed bodies: not in the table
    # A zero μ has no logarithm: an inconsistent table with one is refused as well.
    with pytest.raises(ValueError, match="no per-body μ reproduces the pair table"):
        per_body_mu_for_product_rule(["a", "b", "c"], _table(a__b=0.0), {}, "a", 10.0)


@pytest.mark.parametrize("mu", [-0.1, 10.5, math.nan])
def test_a_pair_mu_outside_zero_to_max_is_refused(mu):
    with pytest.raises(
        ValueError, match=r"pair \(a, b\) μ=.*: Bullet clamps friction to \[0, 10.0\]"
    ):
        per_body_mu_for_product_rule(["a", "b"], _table(a__b=mu), {}, "a", 10.0, engine="Bullet")


def test_the_harmonic_rule_inverse_gives_every_pair_its_mu():
    # Klamp't's rule: mu_ab = 0.707 * 2 / (1/mu_a + 1/mu_b); three bodies, a fixed plate.
    from suctionbench.adapters.friction_rules import per_body_mu_for_harmonic_rule

    table = _table(hand__tube=0.5, hand__plate=0.3, tube__plate=0.375)
    body = per_body_mu_for_harmonic_rule(["hand", "tube", "plate"], {"plate"}, table, 0.707)
    for a, b in combinations(body, 2):
        combined = 0.707 * 2.0 / (1.0 / body[a] + 1.0 / body[b])
        assert math.isclose(combined, table[frozenset((a, b))], rel_tol=1e-12)


def test_a_table_the_harmonic_rule_cannot_reproduce_is_refused_naming_the_engine():
    from suctionbench.adapters.friction_rules import per_body_mu_for_harmonic_rule

    # u_a + u_b = 2 c / mu: these three pair values need a negative 1/mu for one body
    table = _table(a__b=10.0, a__c=10.0, b__c=0.1)
    with pytest.raises(ValueError, match="Klamp't combines per-body friction"):
        per_body_mu_for_harmonic_rule(["a", "b", "c"], set(), table, 0.707, engine="Klamp't")
