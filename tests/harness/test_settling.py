"""The early end of a settled grasp: the settle test, the loop that moves the final window
earlier, and a real trial whose outcome it keeps."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from suctionbench.harness.trials.settling import (
    SETTLE_WINDOW_S,
    SETTLED_SPEED_MS,
    SettleWatch,
)
from suctionbench.harness.trials.stepping import EndIn, Stop, run_steps

_GRIP = frozenset({"left_front", "right_front", "palm"})
_CAP_N = 78.0


def _at_rest(watch: SettleWatch, n: int, grip=_GRIP, tensions=(_CAP_N,) * 4, speed=0.0) -> list:
    return [watch.sample(speed, 0.0, 0.0, grip, True, list(tensions)) for _ in range(n)]


def test_a_grasp_is_settled_after_a_full_window_of_samples_at_rest():
    watch = SettleWatch(sample_interval_s=0.010, max_tension_n=_CAP_N)
    assert watch.samples_needed == round(SETTLE_WINDOW_S / 0.010) + 1 == 11
    decided = _at_rest(watch, 11)
    assert decided == [False] * 10 + [True]


def test_motion_a_changed_grip_or_one_side_restarts_the_window():
    watch = SettleWatch(0.010, _CAP_N)
    _at_rest(watch, 10)
    assert not watch.sample(2 * SETTLED_SPEED_MS, 0.0, 0.0, _GRIP, True, [_CAP_N] * 4)
    assert _at_rest(watch, 11)[-1]  # a full window again after the motion
    watch = SettleWatch(0.010, _CAP_N)
    _at_rest(watch, 10)
    assert _at_rest(watch, 10, grip=frozenset({"left_front", "right_front"})) == [False] * 10
    watch = SettleWatch(0.010, _CAP_N)
    assert not any(watch.sample(0.0, 0.0, 0.0, _GRIP, False, [_CAP_N] * 4) for _ in range(20))
    watch = SettleWatch(0.010, _CAP_N)  # a fingertip still moving
    assert not any(watch.sample(0.0, 0.0, 0.006, _GRIP, True, [_CAP_N] * 4) for _ in range(20))


def test_a_tension_still_rising_is_not_settled():
    watch = SettleWatch(0.010, _CAP_N)
    rising = [watch.sample(0.0, 0.0, 0.0, _GRIP, True, [10.0 + 0.2 * k] * 4) for k in range(30)]
    assert not any(rising)  # 2 N over the window, against 1 % of 78 N
    watch = SettleWatch(0.010, _CAP_N)
    steady = [watch.sample(0.0, 0.0, 0.0, _GRIP, True, [10.0 + 0.05 * k] * 4) for k in range(11)]
    assert steady[-1]  # 0.5 N over the window


class _Counter:
    def __init__(self):
        self.steps = 0

    def step(self):
        self.steps += 1


def test_end_in_runs_that_many_more_steps_each_sampled_and_records_when():
    adapter, sampled = _Counter(), []

    def after(step, t, inputs, state):
        sampled.append(step)
        return EndIn(5) if step == 40 else None

    run = run_steps(adapter, 100, 0.001, lambda t: None, after, sample_every=10, final_steps=3)
    assert adapter.steps == 46 and run.steps == 46 and run.stop is None
    assert sampled == [0, 10, 20, 30, 40, 41, 42, 43, 44, 45]
    assert run.decided_at_s == pytest.approx(0.041)


def test_end_in_never_lengthens_a_trial_and_a_stop_still_stops():
    adapter = _Counter()
    run = run_steps(
        adapter, 50, 0.001, lambda t: None, lambda s, t, i, x: EndIn(20) if s == 40 else None,
        sample_every=10,
    )  # fmt: skip
    assert run.steps == 50 and math.isnan(run.decided_at_s)
    adapter = _Counter()
    calls = iter([None, EndIn(30), None, Stop("diverged", "boom")])
    run = run_steps(adapter, 100, 0.001, lambda t: None, lambda *a: next(calls), sample_every=10)
    assert run.steps == 13 and run.diverged and run.decided_at_s == pytest.approx(0.011)


def test_a_settled_mujoco_grasp_ends_early_with_the_full_holds_outcome():
    from suctionbench.harness.trials.acquisition import AcquisitionTrial, run_acquisition

    trial = AcquisitionTrial(engine="mujoco", condition="drag_suction", x_m=0.0, y_m=0.0)
    early = run_acquisition(trial)
    full = run_acquisition(replace(trial, end_when_settled=False))
    assert early.outcome == full.outcome == "power_grasp"
    assert 0.5 < early.settled_at_s < 1.4  # decided after the close, before the hold's end
    assert early.sim_time_s == pytest.approx(early.settled_at_s + 0.1)
    assert full.sim_time_s == pytest.approx(1.5) and math.isnan(full.settled_at_s)
    assert early.final_palm_gap_m == pytest.approx(full.final_palm_gap_m, abs=1e-4)
    assert early.peak_fingertip_speed_ms == full.peak_fingertip_speed_ms
    assert early.closing_time_s == full.closing_time_s


def test_a_missed_object_runs_the_full_hold():
    from suctionbench.harness.trials.acquisition import AcquisitionTrial, run_acquisition

    result = run_acquisition(AcquisitionTrial(engine="mujoco", condition="drag", x_m=0.2, y_m=0.1))
    assert result.outcome == "missed"
    assert result.sim_time_s == pytest.approx(1.5) and math.isnan(result.settled_at_s)


def test_resume_withdraws_an_early_end_and_the_loop_runs_its_full_length():
    from suctionbench.harness.trials.stepping import RESUME

    adapter, sampled = _Counter(), []

    def after(step, t, inputs, state):
        sampled.append(step)
        if step == 40:
            return EndIn(5)
        return RESUME if step == 43 else None

    run = run_steps(adapter, 100, 0.001, lambda t: None, after, sample_every=10, final_steps=3)
    assert run.steps == 100 and math.isnan(run.decided_at_s)
    assert sampled == [0, 10, 20, 30, 40, 41, 42, 43, 50, 60, 70, 80, 90, 97, 98, 99]


def test_a_grasp_that_moves_after_settling_is_not_still_settled():
    watch = SettleWatch(0.010, _CAP_N)
    assert _at_rest(watch, 11)[-1]
    assert watch.still(0.0, 0.0, None, _GRIP)
    assert not watch.still(0.0, 0.0, None, frozenset({"left_front", "right_front"}))
    assert not watch.still(2 * SETTLED_SPEED_MS, 0.0, None, _GRIP)
    assert not watch.still(0.0, 0.0, 2 * SETTLED_SPEED_MS, _GRIP)
