"""When a grasp-acquisition trial's outcome is decided before its hold ends: the grasp is at rest.

A trial's inputs are a function of its state alone: the tendon motors run on their excursion,
not on a clock (`harness.model.tendon_drive`), and drag and suction on the object's state
(`harness.model.water`). A state in which nothing moves and the tendon tensions are steady is
therefore a fixed point: the rest of the hold would only repeat it. Such a grasp is `settled`
when, at every contact sample (10 ms) of a window of `SETTLE_WINDOW_S`:

    fingers of both sides touch the object, and neither the set of touching fingers nor
        whether the palm touches changes (what the outcome is decided by: a grasp, whose only
        outcomes are `power_grasp`, `two_finger_grasp` and `pinch`, `harness.trials.outcome`;
        a link of a held finger touching in one sample and not the next, as DART's phalanges
        do at zero distance, moves no outcome);
    the object's COM moves slower than `SETTLED_SPEED_MS` and turns slower than
        `SETTLED_ANGULAR_SPEED_RADS`;
    every fingertip moves slower than `SETTLED_SPEED_MS` (over the 10 ms of a sample);
    no tendon's tension moved by more than `SETTLED_TENSION_FRACTION` of the motor's cap.

The trial then runs its final window (`_FINAL_WINDOW_S` of `harness.trials.acquisition`, every
step sampled) at once and is classified at its end, exactly as at the end of a full hold: the
outcome rule and its inputs are the same; only the time at which they are read moves earlier.
The grasp must stay settled through that window too (`SettleWatch.still`, at every step: the
same grip, object and fingertips under the same speeds). If it does not (a DART contact pop
sets the tube moving, say), the early end is withdrawn and the trial runs its full hold, with
no second early end: a grasp is ended early only after 0.2 s at rest.

The speed threshold is a tenth of the outcome's own (`REST_SPEED_MS`, 5 cm/s): an object or a
fingertip moving at 5 mm/s for the at most 0.4 s an early end skips goes 2 mm, under half the
5 mm `PULLED_IN_GAP_M` and of the paper's 5 mm grid. DART's NSGS grasps creep at 1-4 mm/s
through the hold (probed on the PVC tube), so a tighter bound would end none of them; a grasp
that slides faster, chatters (Klamp't's contact-set flicker) or pops (DART's one-step fingertip
jumps) fails the test and runs its full hold. Misses and pushed-away objects run in full:
ending them needs a test that the object is out of every fingertip's reach for good.

`bench/early_end_identity.py` runs the same trials with and without the early end and counts
the outcomes that change.
"""

from __future__ import annotations

from collections import deque

SETTLE_WINDOW_S = 0.1
"""How long the grasp must stay at rest (11 contact samples 10 ms apart)."""

SETTLED_SPEED_MS = 5e-3
"""At rest: the object's COM and every fingertip move slower than 5 mm/s."""

SETTLED_ANGULAR_SPEED_RADS = 0.05
"""At rest: the object turns slower than 0.05 rad/s (1.2 mm/s at the 48 mm tube's surface)."""

SETTLED_TENSION_FRACTION = 0.01
"""Steady tendons: no tension moves by more than 1 % of the motor's cap over the window (a
motor stalled at the cap, or fully wound, holds its tension; one still winding does not)."""


def _slow(speed_ms: float, angular_speed_rads: float, fingertip_speed_ms: float | None) -> bool:
    """The object and the fingertips under the settle speeds (`fingertip_speed_ms` None: no
    fingertip reading at this step)."""
    return (
        speed_ms < SETTLED_SPEED_MS
        and angular_speed_rads < SETTLED_ANGULAR_SPEED_RADS
        and (fingertip_speed_ms is None or fingertip_speed_ms < SETTLED_SPEED_MS)
    )


class SettleWatch:
    """Tracks the settle test over a trial's contact samples (module docstring).

    `sample(...)` is called once per contact sample, in time order, and returns True on the
    first sample that completes a window of `SETTLE_WINDOW_S` at rest.
    """

    def __init__(self, sample_interval_s: float, max_tension_n: float):
        self.samples_needed = int(round(SETTLE_WINDOW_S / sample_interval_s)) + 1
        self.tension_tolerance_n = SETTLED_TENSION_FRACTION * max_tension_n
        self._window: deque[tuple[float, ...]] = deque(maxlen=self.samples_needed)
        self._grip: frozenset[str] | None = None

    def still(
        self,
        speed_ms: float,
        angular_speed_rads: float,
        fingertip_speed_ms: float | None,
        grip: frozenset[str],
    ) -> bool:
        """After `sample` said settled: the grasp is still at rest with the grip it settled
        in (`fingertip_speed_ms` None on a step with no fingertip reading)."""
        return grip == self._grip and _slow(speed_ms, angular_speed_rads, fingertip_speed_ms)

    def sample(
        self,
        speed_ms: float,
        angular_speed_rads: float,
        fingertip_speed_ms: float,
        grip: frozenset[str],
        both_sides: bool,
        tensions_n: list[float],
    ) -> bool:
        """Add one sample; True when the last `samples_needed` samples are all at rest.

        Args:
            speed_ms, angular_speed_rads: the object's linear and angular speed.
            fingertip_speed_ms: the fastest fingertip's speed over the last sample interval.
            grip: the fingers touching the object, and "palm" when the palm does.
            both_sides: fingers of both sides touch it.
            tensions_n: the tendon tensions.
        """
        at_rest = both_sides and _slow(speed_ms, angular_speed_rads, fingertip_speed_ms)
        if not at_rest or grip != self._grip:
            self._window.clear()
            self._grip = grip if at_rest else None
            if not at_rest:
                return False
        self._window.append(tuple(tensions_n))
        if len(self._window) < self.samples_needed:
            return False
        tol = self.tension_tolerance_n
        return all(max(column) - min(column) <= tol for column in zip(*self._window, strict=True))
