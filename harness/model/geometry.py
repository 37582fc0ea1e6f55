"""Object shapes: collision primitives, inertia, and the analytic closest point on the surface.

The suction law (eq. 5) needs the gap between each orifice centre and the closest point of the
object's surface (Sec. IV-A: "applied from the center of the finger-pad orifice to the closest
point on the object's surface"). It is computed here, analytically and identically for every
engine, so that all three engines see the same suction (ENGINE_NOTES: PyBullet's query reads
boxes 0.4 mm far, DART's is unsigned).

Local frames: a cylinder's axis is local z; a triangular prism is extruded along local z, its
cross-section an isosceles triangle with the apex on local +y, the vertex angle `alpha` being
the angle between each side face and the y axis (Fig. 13a), and its origin at the centroid.
"""

from __future__ import annotations

import math

import numpy as np

from suctionbench.harness.model.scene import BodySpec, Primitive, ShapeKind

_PRISM_FACE_THICKNESS_M = 0.002


def prism_vertices_2d(vertex_angle_rad: float, side_length_m: float) -> np.ndarray:
    """Cross-section corners (3, 2) of the prism, centroid at the origin: apex, right, left."""
    half_base = side_length_m * math.sin(vertex_angle_rad)
    height = side_length_m * math.cos(vertex_angle_rad)
    apex = np.array([0.0, height])
    corners = np.array([apex, [half_base, 0.0], [-half_base, 0.0]])
    return corners - corners.mean(axis=0)


def primitives_for(shape: ShapeKind, dims: dict[str, float]) -> tuple[Primitive, ...]:
    """Collision primitives of a shape. A prism is three thin boxes lying inside its faces.

    Every engine builds the prism from the same three boxes (DART 6.20 has no convex mesh), so
    the flat faces that the pads squeeze are exact in all three.
    """
    if shape == "cylinder":
        return (Primitive("cylinder", radius_m=dims["radius_m"], length_m=dims["length_m"]),)
    if shape == "sphere":
        return (Primitive("sphere", radius_m=dims["radius_m"]),)
    if shape == "box":
        return (Primitive("box", half_extents_m=tuple(dims["half_extents_m"])),)
    if shape == "prism":
        corners = prism_vertices_2d(dims["vertex_angle_rad"], dims["side_length_m"])
        half_z = 0.5 * dims["length_m"]
        t = _PRISM_FACE_THICKNESS_M
        boxes = []
        for i in range(3):
            a, b = corners[i], corners[(i + 1) % 3]
            edge = b - a
            length = float(np.linalg.norm(edge))
            outward = np.array([edge[1], -edge[0]]) / length
            if np.dot(outward, 0.5 * (a + b)) < 0.0:
                outward = -outward
            centre = 0.5 * (a + b) - 0.5 * t * outward
            angle = math.atan2(edge[1], edge[0])
            quat = (math.cos(0.5 * angle), 0.0, 0.0, math.sin(0.5 * angle))
            boxes.append(
                Primitive(
                    "box",
                    half_extents_m=(0.5 * length, 0.5 * t, half_z),
                    position_m=(float(centre[0]), float(centre[1]), 0.0),
                    quat_wxyz=quat,
                )
            )
        return tuple(boxes)
    raise ValueError(f"unknown shape {shape!r}; valid: cylinder, box, sphere, prism")


def inertia_diag(shape: ShapeKind, dims: dict[str, float], mass_kg: float) -> tuple[float, ...]:
    """Principal inertia about the COM of a uniform solid (kg m^2), body axes."""
    m = mass_kg
    if shape == "cylinder":
        r, h = dims["radius_m"], dims["length_m"]
        ixx = m * (3 * r * r + h * h) / 12.0
        return (ixx, ixx, 0.5 * m * r * r)
    if shape == "sphere":
        i = 0.4 * m * dims["radius_m"] ** 2
        return (i, i, i)
    if shape == "box":
        a, b, c = (2.0 * e for e in dims["half_extents_m"])
        return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)
    if shape == "prism":
        corners = prism_vertices_2d(dims["vertex_angle_rad"], dims["side_length_m"])
        # Area moments of a triangle about its centroid: (1/36)·b·h³ form, via corner coords.
        ixx_2d = m / 6.0 * float(np.sum(corners[:, 1] ** 2)) / 2.0
        iyy_2d = m / 6.0 * float(np.sum(corners[:, 0] ** 2)) / 2.0
        h = dims["length_m"]
        return (ixx_2d + m * h * h / 12, iyy_2d + m * h * h / 12, ixx_2d + iyy_2d)
    raise ValueError(f"unknown shape {shape!r}; valid: cylinder, box, sphere, prism")


def make_body(
    name: str,
    shape: ShapeKind,
    dims: dict[str, float],
    mass_kg: float,
    position_m=(0.0, 0.0, 0.0),
    quat_wxyz=(1.0, 0.0, 0.0, 0.0),
    fixed: bool = False,
    neutrally_buoyant: bool = True,
) -> BodySpec:
    """A `BodySpec` with primitives and inertia derived from the shape."""
    flat_dims = tuple(
        (k, tuple(v) if isinstance(v, (list, tuple)) else float(v)) for k, v in dims.items()
    )
    return BodySpec(
        name=name,
        shape=shape,
        primitives=primitives_for(shape, dims),
        mass_kg=float(mass_kg),
        inertia_diag_kgm2=inertia_diag(shape, dims, mass_kg),
        position_m=tuple(float(x) for x in position_m),
        quat_wxyz=tuple(float(x) for x in quat_wxyz),
        fixed=fixed,
        neutrally_buoyant=neutrally_buoyant,
        dims=flat_dims,
    )


class ClosestPoint:
    """Vectorised signed distance and closest surface point for one body's shape.

    `query(points_local)` takes (N, 3) points in the body frame and returns the signed distance
    (N,) (negative inside) and the closest surface points (N, 3), in the body frame.
    """

    def __init__(self, body: BodySpec):
        self.shape = body.shape
        dims = dict(body.dims)
        self._dims = dims
        # the float path's constants (`query_point`), as `query` computes them
        self._radius_m = dims.get("radius_m")
        self._half_length_m = 0.5 * dims["length_m"] if "length_m" in dims else None
        if body.shape == "prism":
            corners = prism_vertices_2d(dims["vertex_angle_rad"], dims["side_length_m"])
            self._a = corners
            self._edge = np.roll(corners, -1, axis=0) - corners
            self._edge_len2 = np.sum(self._edge**2, axis=1)
            normals = np.stack([self._edge[:, 1], -self._edge[:, 0]], axis=1)
            self._normals = normals / np.sqrt(self._edge_len2)[:, None]

    def query(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distances (N,) and closest surface points (N, 3) for body-frame points."""
        if self.shape == "sphere":
            r = self._dims["radius_m"]
            n = np.linalg.norm(p, axis=1)
            safe = np.where(n > 0.0, n, 1.0)
            direction = np.where((n > 0.0)[:, None], p / safe[:, None], [0.0, 0.0, 1.0])
            return n - r, direction * r
        if self.shape == "box":
            return _box_query(p, np.asarray(self._dims["half_extents_m"]))
        if self.shape == "cylinder":
            return self._cylinder(p)
        if self.shape == "prism":
            return self._extruded(p, *self._triangle_2d(p[:, :2]))
        raise ValueError(f"unknown shape {self.shape!r}")

    def query_point(self, x: float, y: float, z: float) -> tuple[float, float, float, float]:
        """Signed distance and closest surface point of one body-frame point, in floats.

        The per-step loop asks for four points; plain float arithmetic is several times
        faster than numpy on such small inputs. The common cases (a point outside a sphere,
        beside a cylinder's wall, in front of one box face) are computed here; every other
        case falls back to `query`. Tested equal to `query` to 1e-12.
        """
        shape = self.shape
        if shape == "cylinder":
            r, half = self._radius_m, self._half_length_m
            rho = math.hypot(x, y)
            if rho > r and abs(z) <= half:
                s = r / rho
                return rho - r, x * s, y * s, z
            inside = self._cylinder_inside(x, y, z)
            if inside is not None:
                return inside
        elif shape == "sphere":
            r = self._radius_m
            n = math.sqrt(x * x + y * y + z * z)
            if n > 0.0:
                s = r / n
                return n - r, x * s, y * s, z * s
        signed, closest = self.query(np.array([[x, y, z]]))
        cx, cy, cz = closest[0].tolist()
        return float(signed[0]), cx, cy, cz

    def _cylinder_inside(self, x: float, y: float, z: float) -> tuple[float, ...] | None:
        """`query` of a point inside the cylinder (an orifice pressed into the wall by a soft
        contact), in floats: what `_extruded` on `_disc_2d` computes there, operation for
        operation; None elsewhere (and where `_cylinder`'s np.hypot test would take its own
        fast branch)."""
        r, half = self._radius_m, self._half_length_m
        rho = math.sqrt(x * x + y * y)  # `_disc_2d`'s radius, not hypot
        d2, dz = rho - r, abs(z) - half
        if not (d2 <= 0.0 and dz <= 0.0) or not np.hypot(x, y) <= r:
            return None
        if dz > d2:  # the end cap is nearer
            return dz, x, y, (1.0 if z > 0.0 else -1.0 if z < 0.0 else 0.0) * half
        if rho > 0.0:
            return d2, x / rho * r, y / rho * r, z
        return d2, 1.0 * r, 0.0 * r, z

    def _cylinder(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cylinder: the common case of the per-step loop, in as few array operations as
        possible (the general extrusion below gives the same answer)."""
        r = self._dims["radius_m"]
        half = 0.5 * self._dims["length_m"]
        rho = np.hypot(p[:, 0], p[:, 1])
        d_wall = rho - r
        d_cap = np.abs(p[:, 2]) - half
        if np.all((d_wall > 0.0) & (d_cap <= 0.0)):  # beside the wall: nearly always
            closest = p * (r / rho)[:, None]
            closest[:, 2] = p[:, 2]
            return d_wall, closest
        return self._extruded(p, *self._disc_2d(p[:, :2]))

    def _disc_2d(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        r = self._dims["radius_m"]
        rho = np.sqrt(np.sum(q * q, axis=1))
        safe = np.where(rho > 0.0, rho, 1.0)
        direction = np.where((rho > 0.0)[:, None], q / safe[:, None], [1.0, 0.0])
        return rho - r, direction * r

    def _triangle_2d(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        rel = q[:, None, :] - self._a[None, :, :]
        t = np.clip(np.sum(rel * self._edge[None], axis=2) / self._edge_len2[None], 0.0, 1.0)
        foot = self._a[None] + t[..., None] * self._edge[None]
        d2 = np.sum((q[:, None, :] - foot) ** 2, axis=2)
        nearest = np.argmin(d2, axis=1)
        rows = np.arange(q.shape[0])
        dist = np.sqrt(d2[rows, nearest])
        # Inside when the point is behind every edge (edges run anticlockwise or clockwise:
        # orient the normals outward by the sign against the centroid, which is the origin).
        side = np.einsum("nkj,kj->nk", rel, self._normals)
        outward_sign = -np.sign(np.einsum("kj,kj->k", -self._a, self._normals))
        inside = np.all(side * outward_sign[None] <= 0.0, axis=1)
        return np.where(inside, -dist, dist), foot[rows, nearest]

    def _extruded(
        self, p: np.ndarray, d2: np.ndarray, boundary_2d: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        half = 0.5 * self._dims["length_m"]
        dz = np.abs(p[:, 2]) - half
        z_clamped = np.clip(p[:, 2], -half, half)
        outside = np.sqrt(np.maximum(d2, 0.0) ** 2 + np.maximum(dz, 0.0) ** 2)
        inside = np.maximum(d2, dz)
        signed = np.where((d2 > 0.0) | (dz > 0.0), outside, inside)
        xy = np.where((d2 > 0.0)[:, None], boundary_2d, p[:, :2])
        closest = np.column_stack([xy, z_clamped])
        cap_nearer = (d2 <= 0.0) & (dz <= 0.0) & (dz > d2)
        wall_nearer = (d2 <= 0.0) & (dz <= 0.0) & ~cap_nearer
        closest[cap_nearer, 2] = np.sign(p[cap_nearer, 2]) * half
        closest[wall_nearer, :2] = boundary_2d[wall_nearer]
        return signed, closest


def _box_query(p: np.ndarray, half: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    q = np.abs(p) - half
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
    inside = np.minimum(np.max(q, axis=1), 0.0)
    signed = outside + inside
    closest = np.clip(p, -half, half)
    is_inside = np.all(q <= 0.0, axis=1)
    if np.any(is_inside):
        idx = np.nonzero(is_inside)[0]
        axis = np.argmax(q[idx], axis=1)
        closest[idx, axis] = np.sign(p[idx, axis]) * half[axis]
    return signed, closest


def quat_to_matrix(quat_wxyz: np.ndarray) -> np.ndarray:
    """Rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = np.asarray(quat_wxyz, dtype=float).tolist()  # floats: numpy scalars are slow
    return np.array(
        (
            (1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)),
        )
    )


def matrix_to_quat(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method, any rotation)."""
    r = np.asarray(rotation, dtype=float)
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = (0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s)
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2])
        q = ((r[2, 1] - r[1, 2]) / s, 0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s)
    elif r[1, 1] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2])
        q = ((r[0, 2] - r[2, 0]) / s, (r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1])
        q = ((r[1, 0] - r[0, 1]) / s, (r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s)
    q = np.asarray(q)
    q = q / np.linalg.norm(q)
    if q[0] < 0.0:
        q = -q
    return tuple(float(x) for x in q)


def quat_about_x(angle_rad: float) -> tuple[float, float, float, float]:
    """Quaternion (w, x, y, z) of a rotation about +x (the Sec. IV-D tilt)."""
    return (math.cos(0.5 * angle_rad), math.sin(0.5 * angle_rad), 0.0, 0.0)
