"""Adaptive sampling on a synthetic oracle (no engine): boundary search and ray bisection.

The oracle is a known region on the PVC tube's 5 mm lattice (x 0-14 cm mirrored, y 0-12 cm):
an ellipse touching the palm, with a hole, a spur narrower than the coarse step, and a small
island away from it. Measured here (and stated in `harness.runs.sampling`): from a 40 mm
coarse lattice the search finds the region exactly except the 15 mm island, which no coarse
point touches (3 % of the area), with 0.27x the dense grid's trials; from 20 mm it finds all
of it with 0.31x.
"""

from __future__ import annotations

import math

import pytest

from suctionbench.harness.runs.sampling import (
    RaySearch,
    RegionLattice,
    classify_region,
    lattice_coordinate_m,
    next_ray_radius,
    next_region_points,
    ray_reach_from_samples,
    region_truncated,
)

STEP_M = 0.005
NX, NY = 28, 24  # x 0..0.14 m, y 0..0.12 m at 5 mm


def oracle(x_m: float, y_m: float, island: bool = True) -> bool:
    """The known region: an ellipse with a hole and a spur, plus a small island."""
    main = (x_m / 0.10) ** 2 + ((y_m - 0.02) / 0.065) ** 2 <= 1.0
    hole = math.hypot(x_m - 0.04, y_m - 0.04) < 0.014
    spur = 0.09 <= x_m <= 0.13 and 0.025 <= y_m <= 0.04
    small = island and math.hypot(x_m - 0.12, y_m - 0.10) <= 0.0075
    return (main and not hole) or spur or small


def search(lattice: RegionLattice, inside) -> tuple[dict, int]:
    """Run a search to its end against `inside(x, y)`; (samples, rounds)."""
    samples: dict = {}
    rounds = 0
    while points := next_region_points(lattice, samples):
        assert not set(points) & set(samples), "a point is never sampled twice"
        rounds += 1
        for point in points:
            samples[point] = inside(*lattice.xy_m(point))
    return samples, rounds


def weighted_area_m2(points, mirror: bool = True) -> float:
    """Area of the region's points on the lattice, mirrored (x > 0 counts twice)."""
    return STEP_M**2 * sum(2 if (mirror and i > 0) else 1 for i, j in points)


def dense(inside, nx=NX, ny=NY) -> dict:
    return {
        (i, j): inside(lattice_coordinate_m(0.0, STEP_M, i), lattice_coordinate_m(0.0, STEP_M, j))
        for i in range(nx + 1)
        for j in range(ny + 1)
    }


def lattice(coarse: int, **kwargs) -> RegionLattice:
    return RegionLattice(0.0, 0.0, STEP_M, coarse, NX, NY, grow=("x_max", "y_max"), **kwargs)


@pytest.mark.parametrize("coarse", [4, 8])
def test_search_finds_the_oracle_with_fewer_trials_than_the_dense_grid(coarse):
    truth = dense(oracle)
    samples, rounds = search(lattice(coarse), oracle)
    found = classify_region(samples, coarse)
    assert set(truth) <= set(found)
    wrong = {p for p in truth if found[p] != truth[p]}
    island = {p for p, v in dense(lambda x, y: math.hypot(x - 0.12, y - 0.10) <= 0.0075).items()
              if v}  # fmt: skip
    if coarse == 4:  # the island holds the coarse point (0.12, 0.10): found
        assert wrong == set()
    else:  # no 40 mm lattice point touches it: lost, and nothing else
        assert wrong == island and len(island) == 9
    area_dense = weighted_area_m2(p for p, v in truth.items() if v)
    area_found = weighted_area_m2(p for p, v in found.items() if v)
    assert abs(area_found - area_dense) / area_dense <= (0.0 if coarse == 4 else 0.03)
    ratio = len(samples) / len(truth)
    assert ratio <= {4: 0.31, 8: 0.28}[coarse]
    assert rounds == {4: 3, 8: 4}[coarse]  # the coarse round, then one per level


def test_without_the_island_the_coarse_search_is_exact():
    def inside(x, y):
        return oracle(x, y, island=False)

    truth = dense(inside)
    samples, _ = search(lattice(8), inside)
    found = classify_region(samples, 8)
    assert all(found[p] == v for p, v in truth.items())


def test_an_island_between_coarse_points_is_missed_a_touching_one_is_found():
    """The stated limitation, measured: an island of success that no coarse point touches,
    inside a cell whose corners all fail, is never seen; moved onto a coarse point it is."""

    def off(x, y):
        return math.hypot(x - 0.06, y - 0.06) <= 0.008  # between the 40 mm points

    def on(x, y):
        return math.hypot(x - 0.04, y - 0.04) <= 0.008  # holds the point (0.04, 0.04)

    samples, _ = search(lattice(8), off)
    assert not any(classify_region(samples, 8).values())
    assert len(samples) == len(lattice(8).initial_points())  # nothing to refine
    samples, _ = search(lattice(8), on)
    found = classify_region(samples, 8)
    assert {p for p, v in found.items() if v} == {p for p, v in dense(on).items() if v}


def test_the_lattice_grows_where_success_touches_its_edge():
    def wide(x, y):  # reaches x = 0.185 m, past the grid's 0.14 m
        return (x / 0.185) ** 2 + (y / 0.05) ** 2 <= 1.0

    samples, _ = search(lattice(8), wide)
    found = classify_region(samples, 8)
    grid_dense = dense(wide, nx=48, ny=NY)
    assert max(i for i, _ in found) == 40  # grown by one 40 mm column: 0.20 m
    assert {p for p, v in found.items() if v} == {p for p, v in grid_dense.items() if v}
    assert not region_truncated(lattice(8), samples)
    capped = lattice(8, limit_m=0.16)
    samples, _ = search(capped, wide)
    assert max(i for i, _ in samples) == 32 and region_truncated(capped, samples)


def test_search_is_a_pure_function_of_the_outcomes():
    lat = lattice(8)
    samples, _ = search(lat, oracle)
    replay: dict = {}
    while points := next_region_points(lat, replay):
        for point in points:
            replay[point] = samples[point]
    assert replay == samples


def test_bad_lattices_are_refused():
    with pytest.raises(ValueError, match="power of two"):
        RegionLattice(0.0, 0.0, STEP_M, 6, NX, NY)
    with pytest.raises(ValueError, match="unknown sides"):
        RegionLattice(0.0, 0.0, STEP_M, 4, NX, NY, grow=("left",))


def bisect(search_: RaySearch, reach_m: float) -> dict:
    samples: dict = {}
    while (radius := next_ray_radius(search_, samples)) is not None:
        assert radius not in samples
        samples[radius] = radius <= reach_m
    return samples


@pytest.mark.parametrize("reach_m", [0.0, 0.0123, 0.0587, 0.1, 0.1549])
def test_bisection_brackets_the_reach_to_the_resolution_in_seven_trials(reach_m):
    ray = RaySearch(12.0, resolution_m=0.002, max_reach_m=0.16)
    samples = bisect(ray, reach_m)
    assert len(samples) == 7  # 0.16 m / 2^7 = 1.25 mm <= 2 mm
    found = ray_reach_from_samples(samples)
    assert found <= reach_m < found + 0.002
    assert max([r for r, ok in samples.items() if ok] + [0.0]) < min(
        [r for r, ok in samples.items() if not ok] + [math.inf]
    )  # every success below every failure


def test_bisection_past_the_bracket_extends_it():
    ray = RaySearch(30.0, resolution_m=0.002, max_reach_m=0.16, limit_m=0.3)
    samples = bisect(ray, 0.21)
    assert 0.16 in samples and samples[0.16]  # the top was tried, and held
    found = ray_reach_from_samples(samples)
    assert found <= 0.21 < found + 0.002
    capped = bisect(RaySearch(30.0, 0.002, 0.16, limit_m=0.16), 0.5)
    assert ray_reach_from_samples(capped) == pytest.approx(0.16 - 0.00125)
    x, y = ray.xy_m(0.1)
    assert (x, y) == (round(0.1 * math.cos(math.radians(30)), 9), 0.05)
