"""The sensitivity ensemble: how far each gated number moves when only the rounding does.

A run is bit-identical on one machine and not across machines: another CPU, another compiled
kernel, another BLAS round differently, and a grasp at a region's boundary is chaotic, so a
rounding difference can flip it (at the CI profile's 4 cm grid one cell is about 13 % of a
region). A baseline that allowed only its own machine's numbers would fail on every other
runner. So a baseline is accepted from a nominal run *and* its perturbed members
(``reproduce --perturb K``, `harness.trials.perturbation`: every free body starts 1 µm off,
which changes the arithmetic and nothing physical), and it stores what the members show:

- ``metric_spread``: per experiment × engine × metric, the largest deviation of a member
  from the nominal value. A metric's tolerance is ``SPREAD_FACTOR`` times it, never less
  than the baseline's 1 % nor than one step of the metric's resolution (`metric_tolerance`,
  `harness.scoring.baseline.metric_row`).
- ``verdicts``: the claim × engine rows whose verdict differs between the runs, with how
  many runs gave each verdict. Such a verdict is *unstable*: one run cannot say whether it
  regressed, so ``check`` accepts any verdict the ensemble gave and labels the row with its
  pass frequency (`describe`); its metric stays gated by its spread.
- ``discrimination``: the rows whose held-and-failed-under-control status differs.
- ``metric_absent``: metrics the nominal run computed and some members did not (one that
  exists only when a region crosses a threshold); a run without it is not a regression.
- ``held_out``: each member checked against the baseline accepted without it
  (`harness.scoring.baseline.held_out`): how many rows a run 1 µm away fails although
  nothing physical changed, and from that the *noise allowance* (`noise_allowance`).

Why an allowance: about 470 numbers and verdicts are at stake in a CI run, and a few of them
move only in one run of several (a contact pop that sets a maximum, a boundary cell that flips
once), so no finite ensemble bounds every one of them: with six runs, four of the six members
left out failed one to three rows. Each row is one test, and a run that fails a handful of
several hundred tests is what rounding alone does. So the gate's false alarms are controlled
as a family: a run fails when more rows leave their tolerance than rounding gives (a Poisson
tail at ``FREQUENCY_P_VALUE``, at the rate the held-out members show), or when any row fails
that rounding cannot explain (a missing claim, changed flags, another engine version). The
rows within the allowance are still listed, as ``noise``. A change that moves fewer rows than
the allowance is not told apart from another runner's rounding; each mutation the gate is
checked on moves more rows beyond their tolerance than that (results/baselines/mutations_ci.json,
its counts in results/baselines/README.md).

Why twice the largest deviation: of n runs drawn from the same distribution, the chance that
an unseen run exceeds the largest of them is 1 / (n + 1), a quarter with three members. The
factor 2 is the margin that makes that rare for the deviations seen here, which are
quantised (a region moves by whole cells, a ray by whole bisection steps): an unseen run that
flips one more cell than any member still falls inside. It is a chosen margin, not a fitted
one; results/baselines/README.md gives the runs it was checked on, which it never saw.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Mapping, Sequence
from typing import Any

from suctionbench.harness.scoring.metrics import scalar_metrics
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.trials.perturbation import START_PERTURBATION_M

__all__ = [
    "FREQUENCY_P_VALUE",
    "SPREAD_FACTOR",
    "absent_in",
    "describe",
    "frequency_p_value",
    "measure",
    "metric_tolerance",
    "noise_allowance",
    "rounding_can_explain",
    "unstable_discrimination",
    "unstable_verdicts",
]

SPREAD_FACTOR = 2.0
"""A metric's tolerance over the largest deviation seen in the ensemble (module docstring)."""
FREQUENCY_P_VALUE = 0.01
"""Several runs checked together fail an unstable verdict whose pass count is this improbable
under the ensemble's pass frequency (`frequency_p_value`)."""


def _finite(value: Any) -> float | None:
    if value is None:
        return None
    try:
        value = float(value)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def measure(
    nominal: CheckReport, members: Sequence[CheckReport], names: Sequence[str]
) -> dict[str, Any]:
    """The ``sensitivity`` entry of a baseline from its nominal run's report and its members'.

    Args:
        nominal: The report of the run being accepted.
        members: The reports of its perturbed runs (same profile, same claims scored).
        names: How the baseline names each member (its run directory, described).

    Returns:
        ``{"perturbation_m", "runs", "members", "spread_factor", "metric_spread",
        "verdicts", "discrimination"}`` (module docstring); the last three hold only what
        moved.
    """
    spread: dict[str, dict[str, dict[str, float]]] = {}
    absent: dict[str, dict[str, dict[str, int]]] = {}
    for experiment, per_engine in nominal.metrics.items():
        for engine, values in per_engine.items():
            base = scalar_metrics(values)
            for metric, raw in sorted(base.items()):
                old = _finite(raw)
                if old is None:
                    continue
                deviations = []
                missing = 0
                for member in members:
                    new = _finite(
                        scalar_metrics(member.metrics.get(experiment, {}).get(engine, {})).get(
                            metric
                        )
                    )
                    if new is not None:
                        deviations.append(abs(new - old))
                    else:
                        missing += 1
                largest = max(deviations, default=0.0)
                if largest > 0.0:
                    spread.setdefault(experiment, {}).setdefault(engine, {})[metric] = largest
                if missing:
                    absent.setdefault(experiment, {}).setdefault(engine, {})[metric] = missing
    verdicts: dict[tuple[str, str], Counter] = {}
    held: dict[tuple[str, str], list[bool | None]] = {}
    for report in (nominal, *members):
        for row in report.claim_rows():
            key = (row.claim, row.engine)
            verdicts.setdefault(key, Counter())[row.verdict] += 1
            held.setdefault(key, []).append(row.discriminating)
    runs = 1 + len(members)
    unstable: dict[str, dict[str, dict[str, int]]] = {}
    for (claim, engine), counts in sorted(verdicts.items()):
        if len(counts) > 1 or sum(counts.values()) < runs:
            counts = Counter(counts)
            if sum(counts.values()) < runs:
                counts["missing"] += runs - sum(counts.values())
            unstable.setdefault(claim, {})[engine] = dict(sorted(counts.items()))
    discrimination: dict[str, dict[str, dict[str, int]]] = {}
    for (claim, engine), seen in sorted(held.items()):
        if len(set(seen)) > 1:
            discrimination.setdefault(claim, {})[engine] = {
                "discriminating": sum(1 for s in seen if s is True),
                "runs": runs,
            }
    return {
        "perturbation_m": START_PERTURBATION_M,
        "runs": runs,
        "members": list(names),
        "spread_factor": SPREAD_FACTOR,
        "metric_spread": spread,
        "metric_absent": absent,
        "verdicts": unstable,
        "discrimination": discrimination,
    }


_STRUCTURAL_ROWS = (
    "baseline.missing.",
    "baseline.flags.",
    "baseline.engine_version",
    "baseline.frequency.",
    "baseline.inputs.",
)
_VERDICT_ROWS = ("baseline.verdict.", "baseline.control.")


def rounding_can_explain(claim: str, metric: str) -> bool:
    """Whether a failing baseline row of this kind can come from rounding alone: a metric
    beyond its tolerance or not computed, a changed verdict, a control that no longer fails;
    not a claim that is gone, changed flags, another engine version, or a whole experiment or
    engine without metrics."""
    if claim.startswith(_VERDICT_ROWS):
        return True
    if claim.startswith(_STRUCTURAL_ROWS) or not claim.startswith("baseline."):
        return False
    return metric != "*"


def _poisson_tail(rate: float, k: int) -> float:
    """P(X > k) for X ~ Poisson(rate)."""
    term = math.exp(-rate)
    below = term
    for i in range(1, k + 1):
        term *= rate / i
        below += term
    return max(0.0, 1.0 - below)


def noise_allowance(rate: float, p_value: float = FREQUENCY_P_VALUE) -> int:
    """How many rows a run may fail by rounding alone (module docstring): the smallest k that
    a Poisson count at `rate` (the held-out members' mean, scaled to the rows the run puts at
    stake) exceeds with probability below `p_value`. The rate is measured with one member
    fewer than the baseline has, so it overstates the baseline's own."""
    k = 0
    while _poisson_tail(max(rate, 0.0), k) >= p_value:
        k += 1
    return k


def _section(baseline: Mapping[str, Any]) -> Mapping[str, Any]:
    section = baseline.get("sensitivity")
    return section if isinstance(section, Mapping) else {}


def metric_tolerance(
    baseline: Mapping[str, Any], experiment: str, engine: str, metric: str
) -> tuple[float, float]:
    """``(tolerance from the spread, the spread)`` of one metric; (0, 0) when it did not move
    in the ensemble or the baseline has none."""
    section = _section(baseline)
    spread = _finite(
        ((section.get("metric_spread") or {}).get(experiment) or {}).get(engine, {}).get(metric)
    )
    if spread is None:
        return 0.0, 0.0
    factor = _finite(section.get("spread_factor")) or SPREAD_FACTOR
    return factor * spread, spread


def absent_in(baseline: Mapping[str, Any], experiment: str, engine: str, metric: str) -> int:
    """In how many of the ensemble's perturbed runs the metric was not computed (a metric
    that exists only when, say, a gain crosses a threshold); 0 when it always was."""
    section = _section(baseline)
    per = ((section.get("metric_absent") or {}).get(experiment) or {}).get(engine) or {}
    return int(per.get(metric, 0))


def unstable_verdicts(baseline: Mapping[str, Any]) -> dict[tuple[str, str], dict[str, int]]:
    """``(claim, engine) -> {verdict: runs}`` of the verdicts the ensemble saw flip."""
    out: dict[tuple[str, str], dict[str, int]] = {}
    for claim, per_engine in (_section(baseline).get("verdicts") or {}).items():
        for engine, counts in (per_engine or {}).items():
            out[(str(claim), str(engine))] = {str(k): int(v) for k, v in counts.items()}
    return out


def unstable_discrimination(baseline: Mapping[str, Any]) -> dict[tuple[str, str], dict[str, int]]:
    """``(claim, engine) -> {"discriminating": k, "runs": n}`` where the control's verdict
    flipped in the ensemble."""
    out: dict[tuple[str, str], dict[str, int]] = {}
    for claim, per_engine in (_section(baseline).get("discrimination") or {}).items():
        for engine, counts in (per_engine or {}).items():
            out[(str(claim), str(engine))] = {str(k): int(v) for k, v in counts.items()}
    return out


def describe(counts: Mapping[str, int]) -> str:
    """``unstable: passes in 2 of 4 perturbed runs`` for a verdict's counts."""
    runs = sum(counts.values())
    return f"unstable: passes in {counts.get('pass', 0)} of {runs} runs 1 um apart"


def frequency_p_value(passes: int, runs: int, accepted: Mapping[str, int]) -> float:
    """How probable `passes` of `runs` is for a verdict the ensemble saw pass with
    ``accepted`` counts: the two-sided exact binomial p-value at the ensemble's pass
    frequency, shrunk as ``(k + 1/2) / (n + 1)`` so that a frequency the ensemble saw as 0 or
    1 is not taken as certain. A handful of runs can only fail a verdict that flipped
    completely (every run fails a claim the ensemble saw pass nearly always)."""
    n0 = sum(accepted.values())
    p = (accepted.get("pass", 0) + 0.5) / (n0 + 1.0)
    probs = [math.comb(runs, i) * p**i * (1.0 - p) ** (runs - i) for i in range(runs + 1)]
    seen = probs[passes]
    return min(1.0, sum(q for q in probs if q <= seen * (1.0 + 1e-12)))
