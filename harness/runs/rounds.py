"""An experiment as rounds of trial records: a fixed sweep in one round, searches in several.

A plan hands out one round at a time: `plan.next_round(outcomes)` returns the records of the
next round, given the outcome of every record it returned before (record key -> success, or
None for a trial that ended in an error), and ``[]`` when it is done. What a round holds
depends on those outcomes only, so a run killed with ``kill -9`` recomputes the same rounds
from its stored trials, and any executor or number of workers gives the same records.

* `FixedPlan`: the records of `harness.runs.experiments.expand`, all in round 0.
* `RegionSlice`: one slice of an acquisition sweep (engine x condition x mass x pump scale x
  tilt) searched for its region's boundary (`sweep.grid.refine`,
  `harness.runs.sampling.next_region_points`), one record per lattice point and seed.
* `RaySlice`: the reach along one ray of one slice, by bisection (`sweep.rays`,
  `harness.runs.sampling.next_ray_radius`); its records are `RayTrial`.

A point with several seeds is in the region when at least half of its trials succeeded (as
`harness.scoring.metrics.regions.region_cells` counts it). A slice with a trial that ended in
an error stops there (`stalled`): the next invocation runs that trial again and goes on.
`experiment_plan` puts an experiment's slices together; a round holds, in order, the fixed
records, then each region slice's, then each ray slice's (slices in expansion order, points
x outer and y inner, seeds innermost).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields, replace
from typing import Any

from suctionbench.harness.runs.experiments import _acquisition, acquisition_slices, expand
from suctionbench.harness.runs.sampling import (
    RaySearch,
    RegionLattice,
    next_ray_radius,
    next_region_points,
)
from suctionbench.harness.runs.schema import Experiment, Grid
from suctionbench.harness.trials.acquisition import AcquisitionTrial
from suctionbench.harness.trials.records import record_key

Outcomes = Mapping[str, bool | None]
"""Record key -> success of every record a plan returned so far; None: ended in an error."""


@dataclass(frozen=True)
class RayTrial(AcquisitionTrial):
    """An acquisition trial started on a ray from the palm centre (Sec. IV-A, Fig. 7).

    ``(x_m, y_m)`` is ``ray_radius_m (cos a, sin a)`` with ``a = ray_angle_deg``, rounded to
    1e-9 m; the two extra fields mark the trial as a ray sample in the table.
    """

    ray_angle_deg: float = 0.0
    ray_radius_m: float = 0.0


class FixedPlan:
    """Every record in round 0 (a sweep without searches)."""

    stalled = False

    def __init__(self, records: Sequence[Any]):
        self.records = list(records)
        self._given = False

    def next_round(self, outcomes: Outcomes) -> list[Any]:
        """Round 0: the records; then nothing."""
        if self._given:
            return []
        self._given = True
        return list(self.records)


class _Search:
    """One slice's search: points sampled with every seed, a point's class the majority."""

    def __init__(self, seeds: Sequence[int]):
        self.seeds = list(seeds)
        self.samples: dict[Any, bool] = {}
        self.stalled = False
        self._pending: dict[Any, list[str]] = {}

    def _record(self, point: Any, seed: int) -> Any:
        raise NotImplementedError

    def _next_points(self) -> list[Any]:
        raise NotImplementedError

    def next_round(self, outcomes: Outcomes) -> list[Any]:
        """The records of the next round of this slice; [] when done or stalled."""
        if self.stalled:
            return []
        for point, keys in self._pending.items():
            values = [outcomes.get(key) for key in keys]
            if any(v is None for v in values):
                self.stalled = True
                return []
            self.samples[point] = 2 * sum(bool(v) for v in values) >= len(values)
        self._pending = {}
        records = []
        for point in self._next_points():
            batch = [self._record(point, seed) for seed in self.seeds]
            self._pending[point] = [record_key(r) for r in batch]
            records += batch
        return records


class RegionSlice(_Search):
    """The boundary search of one slice's region (`harness.runs.sampling`)."""

    def __init__(self, lattice: RegionLattice, template: AcquisitionTrial, seeds: Sequence[int]):
        super().__init__(seeds)
        self.lattice = lattice
        self.template = template

    def _record(self, point, seed: int) -> AcquisitionTrial:
        x, y = self.lattice.xy_m(point)
        return replace(self.template, x_m=x, y_m=y, seed=seed)

    def _next_points(self) -> list:
        return next_region_points(self.lattice, self.samples)


class RaySlice(_Search):
    """The bisection for one slice's reach along one ray (`harness.runs.sampling`)."""

    def __init__(self, search: RaySearch, template: AcquisitionTrial, seeds: Sequence[int]):
        super().__init__(seeds)
        self.search = search
        self.template = template

    def _record(self, radius: float, seed: int) -> RayTrial:
        x, y = self.search.xy_m(radius)
        base = {f.name: getattr(self.template, f.name) for f in fields(AcquisitionTrial)}
        base.update(x_m=x, y_m=y, seed=seed)
        return RayTrial(**base, ray_angle_deg=self.search.angle_deg, ray_radius_m=radius)

    def _next_points(self) -> list:
        radius = next_ray_radius(self.search, self.samples)
        return [] if radius is None else [radius]


class SlicedPlan:
    """Several plans advanced together: a round is each one's next round, in order."""

    def __init__(self, parts: Sequence[Any]):
        self.parts = list(parts)

    @property
    def stalled(self) -> bool:
        """Whether a slice stopped at a trial that ended in an error."""
        return any(part.stalled for part in self.parts)

    def next_round(self, outcomes: Outcomes) -> list[Any]:
        """The next round of every part that is not done, concatenated."""
        records: list[Any] = []
        for part in self.parts:
            records += part.next_round(outcomes)
        return records


def region_lattice(grid: Grid) -> RegionLattice:
    """The search lattice of a refined grid (`harness.runs.schema.Refine`)."""
    refine = grid.refine
    if refine is None:
        raise ValueError("the grid has no refine section")
    step = grid.x_m.step
    grow = ("x_max", "y_max") if grid.mirror_x else ("x_min", "x_max", "y_max")
    return RegionLattice(
        x0_m=grid.x_m.start,
        y0_m=grid.y_m.start,
        step_m=step,
        coarse=int(round(refine.coarse_step_m / step)),
        nx=len(grid.x_m.values()) - 1,
        ny=len(grid.y_m.values()) - 1,
        grow=grow,
        limit_m=refine.grow_limit_m,
    )


def experiment_plan(exp: Experiment, engines: list[str] | None = None):
    """The rounds of an experiment (module docstring); `engines` narrows the experiment's.

    An experiment without `sweep.grid.refine` and `sweep.rays` is one round holding exactly
    `harness.runs.experiments.expand`'s records, in its order.
    """
    sweep = exp.sweep
    searching = exp.kind == "acquisition" and (
        sweep.rays is not None or (sweep.grid is not None and sweep.grid.refine is not None)
    )
    if not searching:
        return FixedPlan(expand(exp, engines))
    chosen = [e for e in exp.engines if engines is None or e in engines]
    templates = acquisition_slices(exp, chosen)
    parts: list[Any] = []
    if sweep.grid.refine is None:
        parts.append(FixedPlan(_acquisition(exp, chosen)))
    else:
        lattice = region_lattice(sweep.grid)
        parts += [RegionSlice(lattice, t, sweep.seeds) for t in templates]
    rays = sweep.rays
    if rays is not None:
        for template in templates:
            mass = template.object.mass_kg
            if rays.mass_kg and not any(math.isclose(mass, m, rel_tol=1e-9) for m in rays.mass_kg):
                continue
            for angle in rays.angles_deg:
                search = RaySearch(angle, rays.resolution_m, rays.max_reach_m, rays.limit_m)
                parts.append(RaySlice(search, template, sweep.seeds))
    return SlicedPlan(parts)
