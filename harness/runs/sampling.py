"""Adaptive sampling in the grasping plane: regions by boundary search, ray reach by bisection.

Pure geometry on outcomes, no engine and no experiment (`harness.runs.rounds` turns an
experiment into rounds of trial records with it). Every function here is a pure function of
the outcomes seen so far, so a run killed between rounds recomputes the same next round from
its stored trials.

Regions (Sec. IV, Figs. 7-11): `RegionLattice` is the experiment's grid at its resolution
``step_m`` (5 mm PVC, 1 cm elsewhere), indexed ``(i, j)`` from its start ``(x0_m, y0_m)``.
Round 0 samples the coarse lattice (every ``coarse``-th point, ``coarse = 2^k``) covering the
grid's range. Each next round (`next_region_points`):

* grows the lattice by one coarse row or column on every side where a success lies on its
  edge (sides in ``grow``, never past ``limit_m``), so that a region is never truncated by
  the range it was given;
* subdivides every leaf cell of the quadtree whose closed boundary holds both classes (its
  corners, or a point a neighbour's refinement put on its edge), sampling its centre and its
  edge midpoints, down to cells of one step. A cell of two steps (finer than a coarse cell)
  samples only the midpoints of the edges whose two ends disagree; the midpoint of an edge
  whose ends agree takes their class (edges classified by their ends, the cell rule below
  applied to an edge of two steps), which saves about a quarter of the trials.

The search ends when no cell disagrees and no success touches a growing edge.
`classify_region` then gives every lattice point inside the lattice a class: the sampled
points their own, an inferred midpoint its ends', every other point the common class of the
corners of the smallest known cell holding it (**cells classified by their corners**, not
marching squares). So the refined region is counted exactly as the dense grid counts its
points; the two differ only where a feature of the region fits between the samples of a cell
whose corners agree, or is one step wide and crosses a two-step edge whose ends agree.

Limitation (measured by `tests/harness/test_sampling.py` on a synthetic oracle): an island
of success, or a hole, that touches no sampled point of the coarse lattice is missed
entirely when it is smaller than the coarse step, and a spur one step wide that leaves the
region through the middle of a two-step edge whose ends agree is missed beyond it. The
oracle (an ellipse with a hole, a 15 mm spur and a 15 mm island, at 5 mm) is found exactly
from a 20 mm coarse lattice with 0.31x the dense trials; from 40 mm with 0.27x, where the
island, which touches no 40 mm point, is lost (3 % of the area).

Rays (Sec. IV-A, Fig. 7): `next_ray_radius` bisects the distance along a ray from the palm
centre for the reach of the region: ``r = 0`` (touching the palm) is taken as inside and
``max_reach_m`` as outside until sampled; when the bracket is narrower than
``resolution_m`` and its top was never sampled, the top is sampled, and a success there
extends the bracket by ``max_reach_m`` (up to ``limit_m``). Bisection assumes one crossing
along the ray; every success it samples lies below every failure, so the reach is the
largest successful radius (`ray_reach_from_samples`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

SIDES = ("x_min", "x_max", "y_min", "y_max")
"""The edges of a region lattice that may grow."""

Point = tuple[int, int]
_DECIMALS = 9  # coordinates are rounded to 1e-9 m, as `harness.runs.schema.Range.values` does


def lattice_coordinate_m(start_m: float, step_m: float, index: int) -> float:
    """The coordinate of lattice index ``index``: ``start + index step``, rounded to 1e-9 m."""
    return round(start_m + index * step_m, _DECIMALS)


@dataclass(frozen=True)
class RegionLattice:
    """The lattice a region is searched on.

    Attributes:
        x0_m: x of index 0 (the grid's x start) [m].
        y0_m: y of index 0 (the grid's y start) [m].
        step_m: The resolution: the finest step, in x and y [m].
        coarse: Steps per coarse cell, a power of two >= 2.
        nx: Steps of the grid's x range (its stop is at index ``nx``).
        ny: Steps of the grid's y range.
        grow: The sides that grow when a success lies on them (`SIDES`).
        limit_m: No lattice point lies farther than this from the origin along x or y [m].
    """

    x0_m: float
    y0_m: float
    step_m: float
    coarse: int
    nx: int
    ny: int
    grow: tuple[str, ...] = ("x_min", "x_max", "y_max")
    limit_m: float = 0.3

    def __post_init__(self):
        if self.coarse < 2 or self.coarse & (self.coarse - 1):
            raise ValueError(f"coarse must be a power of two >= 2, got {self.coarse}")
        unknown = set(self.grow) - set(SIDES)
        if unknown:
            raise ValueError(f"unknown sides {sorted(unknown)}; valid: {', '.join(SIDES)}")

    def xy_m(self, point: Point) -> tuple[float, float]:
        """The (x, y) of a lattice point [m], rounded to 1e-9 m."""
        i, j = point
        return (
            lattice_coordinate_m(self.x0_m, self.step_m, i),
            lattice_coordinate_m(self.y0_m, self.step_m, j),
        )

    def initial_points(self) -> list[Point]:
        """Round 0: the coarse lattice covering the grid's range (x outer, y inner)."""
        s = self.coarse
        i_hi = -(-self.nx // s) * s
        j_hi = -(-self.ny // s) * s
        return [(i, j) for i in range(0, i_hi + 1, s) for j in range(0, j_hi + 1, s)]


def _extent(points: Iterable[Point]) -> tuple[int, int, int, int]:
    pts = list(points)
    i_values = [p[0] for p in pts]
    j_values = [p[1] for p in pts]
    return min(i_values), max(i_values), min(j_values), max(j_values)


def _cell_boundary(i0: int, j0: int, s: int) -> list[Point]:
    edge = range(s + 1)
    return (
        [(i0 + k, j0) for k in edge]
        + [(i0 + k, j0 + s) for k in edge]
        + [(i0, j0 + k) for k in range(1, s)]
        + [(i0 + s, j0 + k) for k in range(1, s)]
    )


def _tree(samples: Mapping[Point, bool], extent, coarse: int):
    """The quadtree the samples describe: (subdivided cells, leaf cells), each ``(i0, j0, s)``,
    subdivided cells parents first.

    A cell is subdivided exactly when its centre was sampled (only a subdivision samples a
    centre), so the tree is read from the samples alone.
    """
    i_lo, i_hi, j_lo, j_hi = extent
    level = [(i, j, coarse) for i in range(i_lo, i_hi, coarse) for j in range(j_lo, j_hi, coarse)]
    split, leaves = [], []
    while level:
        below = []
        for i0, j0, size in sorted(level):
            h = size // 2
            if size > 1 and (i0 + h, j0 + h) in samples:
                split.append((i0, j0, size))
                below += [(i0, j0, h), (i0 + h, j0, h), (i0, j0 + h, h), (i0 + h, j0 + h, h)]
            else:
                leaves.append((i0, j0, size))
        level = below
    return split, sorted(leaves)


def _edges(i0: int, j0: int, size: int) -> list[tuple[Point, Point, Point]]:
    """(midpoint, end, end) of the four edges of a cell."""
    h, i1, j1 = size // 2, i0 + size, j0 + size
    return [
        ((i0 + h, j0), (i0, j0), (i1, j0)),
        ((i0, j0 + h), (i0, j0), (i0, j1)),
        ((i1, j0 + h), (i1, j0), (i1, j1)),
        ((i0 + h, j1), (i0, j1), (i1, j1)),
    ]


def _known(samples: Mapping[Point, bool], split, coarse: int) -> dict[Point, bool]:
    """The samples plus the edge midpoints a subdivision inferred (module docstring)."""
    known = dict(samples)
    for i0, j0, size in split:  # parents first: a cell's corners are known before its edges
        if size != 2 or size >= coarse:
            continue
        for mid, a, b in _edges(i0, j0, size):
            if mid not in known and a in known and known[a] == known.get(b):
                known[mid] = known[a]
    return known


def _mixed(known: Mapping[Point, bool], i0: int, j0: int, s: int) -> bool:
    seen = {known[p] for p in _cell_boundary(i0, j0, s) if p in known}
    return len(seen) > 1


def _grown_extent(lattice: RegionLattice, samples: Mapping[Point, bool], extent):
    """(the extent after one growth step, whether a success lies on an edge that may grow
    but would pass the limit)."""
    bounds = list(extent)  # i_lo, i_hi, j_lo, j_hi
    s = lattice.coarse
    success = [p for p, ok in samples.items() if ok]
    blocked = False
    for k, side in enumerate(SIDES):
        axis = k // 2
        if side not in lattice.grow or not any(p[axis] == extent[k] for p in success):
            continue
        index = extent[k] + (s if k % 2 else -s)
        start = lattice.x0_m if axis == 0 else lattice.y0_m
        if abs(lattice_coordinate_m(start, lattice.step_m, index)) <= lattice.limit_m + 1e-12:
            bounds[k] = index
        else:
            blocked = True
    return tuple(bounds), blocked


def next_region_points(lattice: RegionLattice, samples: Mapping[Point, bool]) -> list[Point]:
    """The points of the next round of a region search (module docstring); [] when done.

    Args:
        lattice: The lattice.
        samples: Every point sampled so far -> whether it is in the region (its trials
            succeeded). Empty for round 0.

    Returns:
        New points, sorted (x outer, y inner), none of them sampled yet.
    """
    if not samples:
        return lattice.initial_points()
    extent = _extent(samples)
    s = lattice.coarse
    new: set[Point] = set()
    grown, _ = _grown_extent(lattice, samples, extent)
    if grown != extent:
        i_lo, i_hi, j_lo, j_hi = grown
        new |= {(i, j) for i in range(i_lo, i_hi + 1, s) for j in range(j_lo, j_hi + 1, s)}
    split, leaves = _tree(samples, extent, s)
    known = _known(samples, split, s)
    for i0, j0, size in leaves:
        if size > 1 and _mixed(known, i0, j0, size):
            h = size // 2
            new.add((i0 + h, j0 + h))
            for mid, a, b in _edges(i0, j0, size):
                if size != 2 or size >= s or known.get(a) != known.get(b):
                    new.add(mid)
    return sorted(p for p in new if p not in known)


def region_truncated(lattice: RegionLattice, samples: Mapping[Point, bool]) -> bool:
    """Whether a finished search's region touches an edge it could not grow past."""
    return bool(samples) and _grown_extent(lattice, samples, _extent(samples))[1]


def classify_region(samples: Mapping[Point, bool], coarse: int) -> dict[Point, bool]:
    """Every lattice point inside the sampled lattice, classified (module docstring).

    A sampled point keeps its class, an edge midpoint a subdivision inferred takes its ends'
    class; every other point takes the class of the corners of the smallest aligned cell
    (``2, 4, ..., coarse`` steps, aligned to the sampled extent, which is coarse-aligned)
    whose four corners are known. Where those corners disagree (a search stopped before it
    converged) the point is in the region when at least half of them are.

    Args:
        samples: Sampled point -> in the region.
        coarse: Steps per coarse cell (a power of two).

    Returns:
        Point -> in the region, for every point of the sampled extent.
    """
    if not samples:
        return {}
    extent = _extent(samples)
    i_lo, i_hi, j_lo, j_hi = extent
    known = _known(samples, _tree(samples, extent, coarse)[0], coarse)
    state = np.full((i_hi - i_lo + 1, j_hi - j_lo + 1), -1, dtype=np.int8)
    for (i, j), ok in known.items():
        state[i - i_lo, j - j_lo] = 1 if ok else 0
    filled = state.copy()
    size = 2
    while size <= coarse:
        n_i, n_j = (state.shape[0] - 1) // size, (state.shape[1] - 1) // size
        for a in range(n_i):
            for b in range(n_j):
                block = filled[a * size : (a + 1) * size + 1, b * size : (b + 1) * size + 1]
                if not (block == -1).any():
                    continue
                corners = state[
                    [a * size, (a + 1) * size, a * size, (a + 1) * size],
                    [b * size, b * size, (b + 1) * size, (b + 1) * size],
                ]
                if (corners < 0).any():
                    continue
                block[block == -1] = 1 if corners.sum() * 2 >= 4 else 0
        size *= 2
    out: dict[Point, bool] = {}
    for a, b in zip(*np.nonzero(filled >= 0), strict=True):
        out[(int(a) + i_lo, int(b) + j_lo)] = bool(filled[a, b] == 1)
    return out


# ----------------------------------------------------------------------------- rays


@dataclass(frozen=True)
class RaySearch:
    """A bisection along one ray from the palm centre (Sec. IV-A, Fig. 7).

    Attributes:
        angle_deg: The ray's angle, anticlockwise from the palm plane (+x) [deg].
        resolution_m: The bracket width at which the bisection stops [m].
        max_reach_m: The initial bracket is ``[0, max_reach_m]`` [m].
        limit_m: The bracket never extends past this radius [m].
    """

    angle_deg: float
    resolution_m: float = 0.002
    max_reach_m: float = 0.16
    limit_m: float = 0.3

    def xy_m(self, radius_m: float) -> tuple[float, float]:
        """The (x, y) of a radius along the ray [m], rounded to 1e-9 m."""
        a = math.radians(self.angle_deg)
        return (
            round(radius_m * math.cos(a), _DECIMALS),
            round(radius_m * math.sin(a), _DECIMALS),
        )


def _bisect(search: RaySearch, samples: Mapping[float, bool]) -> tuple[float | None, float]:
    """(next radius or None when done, current reach) by replaying the bisection."""
    lo, hi, hi_sampled = 0.0, round(search.max_reach_m, _DECIMALS), False
    while True:
        if hi - lo <= search.resolution_m * (1 + 1e-9):
            if hi_sampled or hi >= search.limit_m * (1 - 1e-9):
                return None, lo
            radius = hi
        else:
            radius = round(0.5 * (lo + hi), _DECIMALS)
        if radius not in samples:
            return radius, lo
        if samples[radius]:
            lo = radius
            if radius == hi:  # the top succeeded: extend the bracket
                hi = round(min(hi + search.max_reach_m, search.limit_m), _DECIMALS)
        else:
            hi, hi_sampled = radius, True


def next_ray_radius(search: RaySearch, samples: Mapping[float, bool]) -> float | None:
    """The next radius to sample along the ray, or None when the bisection is done.

    Args:
        search: The ray.
        samples: Radius sampled so far [m] -> success.
    """
    return _bisect(search, samples)[0]


def ray_reach_from_samples(samples: Mapping[float, bool]) -> float:
    """The reach of a bisection: its largest successful radius [m]; 0 when none succeeded."""
    ok = [r for r, success in samples.items() if success]
    return float(max(ok)) if ok else 0.0
