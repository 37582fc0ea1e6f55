"""The fingertip-skin probe (bench/skin_spring_stability.py): which engine mechanism holds a
1e5 N/m spring on a 2 g pad at the shipped 1 ms step, and which does not."""

from __future__ import annotations

import pytest
from bench_scripts import load_bench


def _bench():
    return load_bench("skin_spring_stability")


@pytest.fixture(scope="module")
def stiff_results(tmp_path_factory):
    bench = _bench()
    cases = [bench.Case(1e5, c, 1e-3, 0.002) for c in (5.0, 60.0)]
    results = bench.run_all(
        ["mujoco", "dart", "pybullet", "klampt"], cases, 4, tmp_path_factory.mktemp("skin")
    )
    return {(r.engine, r.mechanism, r.damping_n_s_per_m): r for r in results}


def test_implicit_springs_hold_1e5_n_per_m_on_2_g_at_1_ms_exactly(stiff_results):
    for key in (("mujoco", "discrete", 5.0), ("dart", "joint_spring", 5.0)):
        result = stiff_results[key]
        assert result.bounded, key
        assert result.stiffness_rel_error == pytest.approx(0.0, abs=1e-9), key


def test_explicit_stiffness_needs_damping_past_the_stability_bound(stiff_results):
    # k h^2 = 0.1 against 4 m + 2 c h: 0.018 at c = 5 (unstable), 0.128 at c = 60 (stable)
    for mechanism in (("mujoco", "implicitfast"), ("pybullet", "position_motor")):
        assert not stiff_results[(*mechanism, 5.0)].bounded, mechanism
        held = stiff_results[(*mechanism, 60.0)]
        assert held.bounded, mechanism
        assert held.stiffness_rel_error == pytest.approx(0.0, abs=1e-9), mechanism


def test_klampts_explicit_pid_diverges_at_1e5_n_per_m_even_at_a_quarter_step(stiff_results):
    # both explicit at h/4 = 0.25 ms: k h^2 + 2 c h = 6.25e-3 + 2.5e-3 > 4 m = 8e-3
    for c in (5.0, 60.0):
        assert not stiff_results[("klampt", "pid", c)].bounded
        assert not stiff_results[("klampt", "pid/sub4", c)].bounded
    for result in stiff_results.values():
        assert result.bounded == result.predicted_stable, (result.engine, result.mechanism)
