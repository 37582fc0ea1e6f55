"""Analytic closest points (the suction gap) against brute-force surface sampling."""

from __future__ import annotations

import math

import numpy as np
import pytest

from suctionbench.harness.model.geometry import (
    ClosestPoint,
    inertia_diag,
    make_body,
    prism_vertices_2d,
)


def _surface_samples(body, n=200_000, seed=0):
    """Dense random points on the body's surface, body frame."""
    rng = np.random.default_rng(seed)
    d = dict(body.dims)
    if body.shape == "cylinder":
        r, h = d["radius_m"], d["length_m"]
        k = n // 2
        th = rng.uniform(0, 2 * math.pi, k)
        wall = np.column_stack([r * np.cos(th), r * np.sin(th), rng.uniform(-h / 2, h / 2, k)])
        rr = r * np.sqrt(rng.uniform(0, 1, k))
        th2 = rng.uniform(0, 2 * math.pi, k)
        z = np.where(rng.uniform(size=k) < 0.5, -h / 2, h / 2)
        caps = np.column_stack([rr * np.cos(th2), rr * np.sin(th2), z])
        return np.vstack([wall, caps])
    if body.shape == "prism":
        c = prism_vertices_2d(d["vertex_angle_rad"], d["side_length_m"])
        h = d["length_m"]
        pts = []
        for i in range(3):
            a, b = c[i], c[(i + 1) % 3]
            t = rng.uniform(0, 1, n // 3)
            xy = a + t[:, None] * (b - a)
            pts.append(np.column_stack([xy, rng.uniform(-h / 2, h / 2, n // 3)]))
        u, v = rng.uniform(0, 1, (2, n // 3))
        flip = u + v > 1
        u, v = np.where(flip, 1 - u, u), np.where(flip, 1 - v, v)
        xy = c[0] + u[:, None] * (c[1] - c[0]) + v[:, None] * (c[2] - c[0])
        z = np.where(rng.uniform(size=n // 3) < 0.5, -h / 2, h / 2)
        pts.append(np.column_stack([xy, z]))
        return np.vstack(pts)
    raise NotImplementedError


@pytest.mark.parametrize(
    "shape,dims",
    [
        ("cylinder", {"radius_m": 0.024, "length_m": 0.1}),
        ("prism", {"vertex_angle_rad": 0.5, "side_length_m": 0.06, "length_m": 0.05}),
    ],
)
def test_closest_point_matches_brute_force_outside(shape, dims):
    body = make_body("object", shape, dims, 0.1)
    surface = _surface_samples(body)
    rng = np.random.default_rng(1)
    queries = rng.uniform(-0.08, 0.08, size=(40, 3))
    signed, closest = ClosestPoint(body).query(queries)
    for q, s, c in zip(queries, signed, closest, strict=True):
        brute = np.min(np.linalg.norm(surface - q, axis=1))
        assert abs(abs(s) - brute) < 1.5e-3  # sampling resolution
        assert abs(np.linalg.norm(c - q) - abs(s)) < 1e-12
        if s > 0:
            assert abs(s - brute) < 1.5e-3


def test_cylinder_signed_distance_exact_cases():
    body = make_body("object", "cylinder", {"radius_m": 0.024, "length_m": 0.1}, 0.11)
    points = np.array([[0.03, 0.0, 0.0], [0.0, 0.0, 0.06], [0.01, 0.0, 0.0], [0.0, 0.03, 0.07]])
    signed, closest = ClosestPoint(body).query(points)
    np.testing.assert_allclose(signed, [0.006, 0.01, -0.014, math.hypot(0.006, 0.02)], atol=1e-15)
    np.testing.assert_allclose(closest[0], [0.024, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(closest[2], [0.024, 0.0, 0.0], atol=1e-15)


def test_box_signed_distance_inside_and_outside():
    body = make_body("plate", "box", {"half_extents_m": (0.05, 0.02, 0.01)}, 1.0)
    signed, closest = ClosestPoint(body).query(np.array([[0.0, 0.0, 0.03], [0.0, 0.0, 0.005]]))
    np.testing.assert_allclose(signed, [0.02, -0.005], atol=1e-15)
    np.testing.assert_allclose(closest, [[0, 0, 0.01], [0, 0, 0.01]], atol=1e-15)


def test_cylinder_inertia_is_the_solid_formula():
    ixx, iyy, izz = inertia_diag("cylinder", {"radius_m": 0.03, "length_m": 0.1}, 2.0)
    assert izz == pytest.approx(0.5 * 2.0 * 0.03**2)
    assert ixx == iyy == pytest.approx(2.0 * (3 * 0.03**2 + 0.1**2) / 12)


def test_prism_faces_make_the_vertex_angle():
    corners = prism_vertices_2d(math.radians(20), 0.05)
    apex, right = corners[0], corners[1]
    side = right - apex
    angle_from_y = math.atan2(abs(side[0]), abs(side[1]))
    assert angle_from_y == pytest.approx(math.radians(20))
    np.testing.assert_allclose(corners.mean(axis=0), 0.0, atol=1e-15)


@pytest.mark.parametrize(
    "shape,dims",
    [
        ("cylinder", {"radius_m": 0.024, "length_m": 0.1}),
        ("sphere", {"radius_m": 0.025}),
        ("box", {"half_extents_m": (0.03, 0.02, 0.01)}),
        ("prism", {"vertex_angle_rad": 0.4, "side_length_m": 0.06, "length_m": 0.03}),
    ],
)
def test_float_query_equals_the_vectorised_reference(shape, dims):
    closest = ClosestPoint(make_body("object", shape, dims, 0.1))
    points = np.random.default_rng(3).uniform(-0.1, 0.1, size=(200, 3))
    signed, reference = closest.query(points)
    for p, s, c in zip(points, signed, reference, strict=True):
        gap, cx, cy, cz = closest.query_point(*p.tolist())
        assert gap == pytest.approx(s, abs=1e-12)
        np.testing.assert_allclose((cx, cy, cz), c, atol=1e-12)


@pytest.mark.parametrize("dims", [(0.024, 0.1), (0.03, 0.02)])  # the 48 mm tube; a short disc
def test_point_pressed_into_a_cylinder_gets_the_array_answer_to_the_bit(dims):
    # MuJoCo's soft contacts press orifices into the tube: the float path of that case must
    # round as the array code it replaced (`_extruded`), wall and end cap alike
    radius_m, length_m = dims
    body = make_body("object", "cylinder", {"radius_m": radius_m, "length_m": length_m}, 0.1)
    closest = ClosestPoint(body)
    scale = np.array((radius_m, radius_m, 0.5 * length_m))
    points = np.random.default_rng(5).uniform(-0.99, 0.99, size=(2500, 3)) * scale
    points = points[np.hypot(points[:, 0], points[:, 1]) < radius_m]  # inside, not just in a box
    points[0] = (0.0, 0.0, 0.3 * scale[2])  # on the axis
    caps = 0
    for p in points:
        x, y, z = p.tolist()
        signed, reference = closest.query(p[None, :])
        assert closest.query_point(x, y, z) == (float(signed[0]), *reference[0].tolist())
        caps += abs(reference[0][2]) == 0.5 * length_m
    assert caps > 100  # both faces are exercised: end caps ...
    assert caps < len(points) - 100  # ... and the wall
