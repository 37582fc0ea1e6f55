"""Water, once, for every engine: drag (eq. 1) and fingertip suction (eq. 5) on one object.

Buoyancy is the adapters' job (neutral buoyancy is a per-engine switch); the forces here are
computed from harness geometry only and reach the engine through `apply_force`, so all three
engines see identical hydrodynamic forces for identical states.

Suction (Sec. IV-A): from each orifice centre to the closest point of the object's surface,
the analytic gap `harness.geometry.ClosestPoint` gives. The force of eq. (5) pulls the object
at that point towards the orifice, and pulls the distal phalanx equally and oppositely at the
orifice. Suction behind the pad is ignored: the orifice opens on the pad's front face only, so
a closest point with a negative component along the pad normal (the object behind or beside
the finger's back) gets no force, which also keeps the flat-plate model of Fig. 4 within its
domain. A gap <= 0 (the orifice pressed into the surface, blocked) gives F_max along the pad
normal. The fingers' own hydrodynamics are neglected, as in the paper (Sec. III).

Drag (Sec. III-A): F_d = 1/2 rho |v| v C_d A(v) opposite the object's velocity in still water,
A the object's area projected normal to v. Angular drag is not modelled (the paper has none).
"""

from __future__ import annotations

import math

import numpy as np

from harness.geometry import ClosestPoint
from harness.physics import CYLINDER_DRAG_COEFFICIENT, WATER_DENSITY_KGM3, SuctionModel
from harness.scene import BodySpec, BodyState


def projected_area_m2(body: BodySpec, direction_local: np.ndarray) -> float:
    """Area (m^2) of the body projected on the plane normal to a unit body-frame direction."""
    d = body.dim
    if body.shape == "cylinder":
        c = abs(direction_local[2])
        s = np.sqrt(max(0.0, 1.0 - c * c))
        return 2.0 * d("radius_m") * d("length_m") * s + np.pi * d("radius_m") ** 2 * c
    if body.shape == "sphere":
        return np.pi * d("radius_m") ** 2
    if body.shape == "box":
        hx, hy, hz = d("half_extents_m")
        faces = 4.0 * np.array([hy * hz, hx * hz, hx * hy])
        return float(faces @ np.abs(direction_local))
    if body.shape == "prism":
        from harness.geometry import prism_vertices_2d

        corners = prism_vertices_2d(d("vertex_angle_rad"), d("side_length_m"))
        width = np.ptp(corners, axis=0)
        faces = np.array(
            [width[1] * d("length_m"), width[0] * d("length_m"), 0.5 * width[0] * width[1]]
        )
        return float(faces @ np.abs(direction_local))
    raise ValueError(f"unknown shape {body.shape!r}")


class WaterForces:
    """Per-step drag and suction on one object, with the suction reactions on the fingers.

    Args:
        body: the object.
        distal_links: hand link carrying each orifice frame, in frame order.
        suction: the fingertip suction law, or None for no suction.
        drag: whether eq. (1) acts on the object.
        density_kgm3, drag_coefficient: of the water and the object (Sec. III-A: 1.17).
    """

    def __init__(
        self,
        body: BodySpec,
        distal_links: tuple[str, ...],
        suction: SuctionModel | None,
        drag: bool,
        density_kgm3: float = WATER_DENSITY_KGM3,
        drag_coefficient: float = CYLINDER_DRAG_COEFFICIENT,
    ):
        self.body = body
        self.distal_links = distal_links
        self.suction = suction
        self.drag = drag
        self.half_rho_cd = 0.5 * density_kgm3 * drag_coefficient
        self.closest = ClosestPoint(body)
        n = len(distal_links)
        self.suction_n = np.zeros(n)
        self.gap_m = np.full(n, np.inf)
        self.drag_n = 0.0
        self.net_force_n = np.zeros(3)
        self._law = suction.law() if suction is not None else None

    def _apply_suction(self, adapter, com, rotation, frames) -> np.ndarray:
        """Eq. (5) at each orifice, applied to the object and the distal links; net force.

        Plain float arithmetic over the few orifices: on 4-element arrays every numpy call
        costs more than the arithmetic it does (see `bench/step_overhead.py`).
        """
        positions, rotations = frames
        cx, cy, cz = com.tolist()
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rotation.tolist()
        normals = rotations[:, :, 2].tolist()
        law, query = self._law, self.closest.query_point
        name, links = self.body.name, self.distal_links
        suction_n, gap_m = self.suction_n, self.gap_m
        fx = fy = fz = 0.0
        for i, (px, py, pz) in enumerate(positions.tolist()):
            dx, dy, dz = px - cx, py - cy, pz - cz
            gap, qx, qy, qz = query(
                r00 * dx + r10 * dy + r20 * dz,
                r01 * dx + r11 * dy + r21 * dz,
                r02 * dx + r12 * dy + r22 * dz,
            )
            # orifice -> closest surface point, world axes; its length is the gap when open
            tx = r00 * qx + r01 * qy + r02 * qz - dx
            ty = r10 * qx + r11 * qy + r12 * qz - dy
            tz = r20 * qx + r21 * qy + r22 * qz - dz
            nx, ny, nz = normals[i]
            gap_m[i] = gap
            if gap > 0.0:
                if tx * nx + ty * ny + tz * nz <= 0.0:  # behind the pad: no suction
                    suction_n[i] = 0.0
                    continue
                magnitude = law.scalar(gap)
                scale = -magnitude / gap
                ux, uy, uz = tx * scale, ty * scale, tz * scale
            else:  # blocked: F_max along the pad normal, towards the pad
                magnitude = law.max_force_n
                ux, uy, uz = -magnitude * nx, -magnitude * ny, -magnitude * nz
            suction_n[i] = magnitude
            if magnitude == 0.0:
                continue
            fx, fy, fz = fx + ux, fy + uy, fz + uz
            adapter.apply_force(name, np.array((ux, uy, uz)), np.array((px + tx, py + ty, pz + tz)))
            adapter.apply_force(links[i], np.array((-ux, -uy, -uz)), positions[i])
        return np.array((fx, fy, fz))

    def apply(self, adapter, state: BodyState, rotation: np.ndarray, frames=None) -> None:
        """Compute this step's forces from the object state and orifice frames, apply them.

        Args:
            adapter: the engine adapter (`apply_force` is called on it).
            state: the object's state this step.
            rotation: the object's rotation matrix (3, 3), body to world.
            frames: (positions (F, 3), rotations (F, 3, 3)) of the orifices, needed for suction.
        """
        com = state.position_m
        name = self.body.name
        force = np.zeros(3)
        if self.drag:
            v = state.linear_velocity_ms
            speed = math.sqrt(v @ v)
            if speed > 0.0:
                area = projected_area_m2(self.body, (v / speed) @ rotation)
                self.drag_n = self.half_rho_cd * area * speed * speed
                force = v * (-self.half_rho_cd * area * speed)
                adapter.apply_force(name, force, com)
            else:
                self.drag_n = 0.0
        if self._law is not None and frames is not None:
            force = force + self._apply_suction(adapter, com, rotation, frames)
        self.net_force_n = force
