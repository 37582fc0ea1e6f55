"""The one stepping loop of every trial kind: inputs, step, read-back, stop.

Step k, at t = k dt:
    inputs = before(t)     this step's torques and forces (hand law, drag, suction, a rig's push);
    adapter.step();
    on a sampled step (every `sample_every` steps, and each of the last `final_steps`):
        with `watch`, that body's state after the step, checked by
        `harness.trials.divergence.blew_up` (a blow-up stops the loop as `diverged`);
        stop = after(k, t, inputs, state)     read-back, records and stop conditions.
An engine exception (`ENGINE_FAILURES`) also stops it as `diverged`: a simulation that blows up is
an outcome, never an exception out of the harness. The loop itself adds no per-step work beyond
these calls (the acquisition trial's hot path, timed by `bench/step_overhead.py`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from suctionbench.harness.trials.divergence import blew_up

DIVERGED = "diverged"
ENGINE_FAILURES = (FloatingPointError, ValueError, RuntimeError)
"""What an engine raises when its state blows up (numpy errors, solver and binding failures)."""


@dataclass(frozen=True)
class Stop:
    """Why a trial stopped before its last step: the outcome and the row's message."""

    outcome: str
    message: str = ""


@dataclass(frozen=True)
class EndIn:
    """The outcome is decided: run `steps` more steps, each sampled, then end the loop."""

    steps: int


@dataclass(frozen=True)
class Resume:
    """An `EndIn` withdrawn: the loop runs to its full length again."""


RESUME = Resume()


def steps_in(interval_s: float, timestep_s: float) -> int:
    """The whole number of steps nearest to `interval_s` (at least one): the trials' sampling
    intervals are stated in seconds, so that they mean the same time at any `timestep_s`."""
    return max(1, round(interval_s / timestep_s))


def diverged_at(t_s: float) -> Stop:
    """The stop of a state that blew up, timed by that state [s]."""
    return Stop(DIVERGED, f"diverged at t = {t_s:.3f} s")


@dataclass(frozen=True)
class Stepped:
    """How a stepping loop ended.

    Attributes:
        last_step: index of the last step begun (-1: none).
        dt_s: the time step [s].
        stop: why it stopped early; None when it ran every step.
        decided_at_step: the step at which `after` returned `EndIn` (None: it never did).
    """

    last_step: int
    dt_s: float
    stop: Stop | None = None
    decided_at_step: int | None = None

    @property
    def decided_at_s(self) -> float:
        """Simulated time [s] at which the outcome was decided early; NaN when it was not."""
        return math.nan if self.decided_at_step is None else (self.decided_at_step + 1) * self.dt_s

    @property
    def steps(self) -> int:
        """Steps begun."""
        return self.last_step + 1

    @property
    def diverged(self) -> bool:
        """The state blew up or the engine failed."""
        return self.stop is not None and self.stop.outcome == DIVERGED

    @property
    def message(self) -> str:
        """The stop's message, "" without one."""
        return "" if self.stop is None else self.stop.message

    def outcome(self, otherwise: str) -> str:
        """The stop's outcome, `otherwise` when the loop ran every step."""
        return otherwise if self.stop is None else self.stop.outcome

    def columns(self, adapter, wall_start_s: float) -> dict[str, Any]:
        """The run's columns of a result row: simulated and wall time, engine, message."""
        return {
            "sim_time_s": self.steps * self.dt_s,
            "steps": self.steps,
            "wall_time_s": time.perf_counter() - wall_start_s,
            "engine_version": adapter.engine_version(),
            "solver_settings": adapter.solver_settings(),
            "message": self.message,
        }


def run_steps(
    adapter,
    n_steps: int,
    dt_s: float,
    before: Callable[[float], Any],
    after: Callable[[int, float, Any, Any], Stop | EndIn | Resume | None],
    *,
    watch: str | None = None,
    start_m: np.ndarray | None = None,
    sample_every: int = 1,
    final_steps: int = 0,
) -> Stepped:
    """Step `adapter` `n_steps` times under the hooks `before` and `after` (module docstring).

    Args:
        adapter: a built `adapters.base.EngineAdapter`.
        n_steps: steps to run at most.
        dt_s: the scene's time step [s].
        before: `before(t_s)` sets the step's inputs and returns what `after` needs of them.
        after: `after(step, t_s, inputs, state)` on sampled steps; a `Stop` ends the loop, an
            `EndIn(n)` ends it n steps later, sampling each of them, and `RESUME` withdraws
            that end.
        watch: a body whose state after each sampled step is checked for a blow-up and handed
            to `after` (None: no check here, `after` gets None).
        start_m: where `watch` started [m] (the runaway distance counts from there).
        sample_every: `after` runs on the steps k with k % sample_every == 0 ...
        final_steps: ... and on each of the last `final_steps` steps.
    """
    end = n_steps
    final_from = n_steps - final_steps
    decided = None
    step = -1
    try:
        while step + 1 < end:
            step += 1
            t = step * dt_s
            inputs = before(t)
            adapter.step()
            if step % sample_every == 0 or step >= final_from:
                state = None
                if watch is not None:
                    state = adapter.body_state(watch)
                    if blew_up(adapter, state, start_m):
                        return Stepped(step, dt_s, diverged_at(t + dt_s), decided)
                stop = after(step, t, inputs, state)
                if isinstance(stop, EndIn):
                    if decided is None and step + 1 + stop.steps < end:
                        decided, end, final_from = step, step + 1 + stop.steps, step + 1
                elif isinstance(stop, Resume):
                    decided, end, final_from = None, n_steps, n_steps - final_steps
                elif stop is not None:
                    return Stepped(step, dt_s, stop, decided)
    except ENGINE_FAILURES as exc:
        stop = Stop(DIVERGED, f"engine failure at step {step}: {exc}")
        return Stepped(step, dt_s, stop, decided)
    return Stepped(step, dt_s, None, decided)
