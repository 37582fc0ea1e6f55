"""The tendon motors: a closing profile a real motor could run, a tension cap, no windup."""

from __future__ import annotations

import numpy as np
import pytest

from suctionbench.adapters import ENGINES
from suctionbench.harness.model.closing_profile import ClosingProfile, quasi_static_path
from suctionbench.harness.model.hand import HandMechanics, TendonHand
from suctionbench.harness.model.hand_model import hand_spec
from suctionbench.harness.trials.acquisition import AcquisitionTrial, prepare, run_acquisition


@pytest.fixture(scope="module")
def hand():
    return hand_spec()


@pytest.fixture(scope="module")
def profile(hand):
    return TendonHand(hand).profile


def test_free_stroke_takes_the_closing_time_at_a_bounded_spool_speed(profile):
    # Sec. IV-A: "close the fingers completely in approximately 1 s"
    assert profile.excursion_at(1.0) == pytest.approx(profile.full_excursion_m, rel=1e-9)
    assert profile.excursion_at(0.999) < profile.full_excursion_m
    assert profile.full_excursion_m == pytest.approx(0.0321, rel=1e-9)
    # the no-load speed is 1.25 x the nominal 32.1 mm/s, and it bounds the profile
    assert profile.no_load_speed_ms == pytest.approx(1.25 * 0.0321, rel=1e-9)
    assert profile.max_rate_ms() == pytest.approx(profile.no_load_speed_ms, rel=1e-12)


def test_profile_holds_the_orifice_speed_along_the_quasi_static_path(hand, profile):
    path = quasi_static_path(hand, HandMechanics.load())
    # the open pose sweeps 2.95 rad of base joint: 0.317 m of orifice path in all
    assert path.length_m() == pytest.approx(0.3166, abs=5e-4)
    assert profile.fingertip_speed_ms == pytest.approx(0.351, abs=2e-3)
    # a constant rate over 1 s would move the orifice at 0.53 m/s while the base joint curls
    constant = ClosingProfile(path, 1.0, no_load_speed_ms=0.0321)
    assert constant.fingertip_speed_ms == pytest.approx(0.525, abs=3e-3)


def test_profile_rejects_a_motor_too_slow_for_the_closing_time(hand):
    path = quasi_static_path(hand, HandMechanics.load())
    with pytest.raises(ValueError, match="cannot shut the hand"):
        ClosingProfile(path, 1.0, no_load_speed_ms=0.03)


def test_blocked_motor_stalls_at_the_cap_without_windup(hand):
    tendon = TendonHand(hand)
    drive = tendon.drive
    s = np.full(4, 0.010)  # every finger blocked 10 mm into its stroke
    for _ in range(500):
        tension = drive.tension(s, np.zeros(4))
    np.testing.assert_allclose(tension, tendon.max_tension_n)
    # the spool waits one stretch ahead of the finger (plus the step it is about to try): no
    # lag builds while it is blocked, and the held motor restarts from rest at every step
    np.testing.assert_allclose(drive.max_stretch_m, tendon.max_tension_n / 65000.0)
    v0, dt = tendon.profile.no_load_speed_ms, drive.timestep_s
    ahead = drive.spool_m - s - drive.max_stretch_m
    assert np.all((ahead >= 0.0) & (ahead <= 0.05 * v0 * dt))
    assert np.all(drive.spool_speed_ms <= 0.05 * v0)


def test_blocked_finger_released_after_half_a_second_closes_no_faster_than_the_spool(hand):
    trial = AcquisitionTrial(engine="mujoco", condition="drag", x_m=0.0, y_m=0.5)
    adapter, hooks = prepare(trial)
    tendon = hooks.tendon
    q_open = np.asarray(hooks.q_open)
    held = [0, 1, 2]  # left_rear's three joints
    excursion = []
    for step in range(1500):
        if step < 500:  # held open for 0.5 s
            q, qd = adapter.joint_state()
            q[held], qd[held] = q_open[held], 0.0
            adapter.set_joint_state(q, qd)
        hooks(step * trial.timestep_s)
        adapter.step()
        excursion.append((tendon.routing @ (adapter.joint_state()[0] - q_open))[0])
    s = np.array(excursion)
    assert tendon.tension_n[0] > 0.0
    since = np.arange(1, len(s) - 499) * trial.timestep_s
    ahead = (s[500:] - s[499]) - tendon.profile.no_load_speed_ms * since
    # beyond the spool's no-load speed it gains at most the tendon's stretch at the cap
    assert ahead.max() <= tendon.drive.max_stretch_m
    assert ahead.max() > 0.5 * tendon.drive.max_stretch_m  # the stretch is taken up
    assert s[-1] == pytest.approx(tendon.full_excursion_m[0], abs=2e-3)


@pytest.mark.parametrize("engine", list(ENGINES))
def test_free_closing_in_water_peaks_near_the_papers_fingertip_speed(engine):
    # Sec. III-A: "fingertips move at a maximum speed of approximately 0.4 m/s"
    result = run_acquisition(AcquisitionTrial(engine=engine, condition="drag", x_m=0.0, y_m=0.5))
    assert result.outcome == "missed"
    assert result.peak_fingertip_speed_ms == pytest.approx(0.4, abs=0.15)
    assert result.closing_time_s == pytest.approx(1.0, abs=0.2)
