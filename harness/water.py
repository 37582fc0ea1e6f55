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
            positions, rotations = frames
            rel = positions - com
            gap, closest_local = self.closest.query(rel @ rotation)
            to_object = closest_local @ rotation.T - rel  # orifice -> closest surface point
            normals = rotations[:, :, 2]
            is_open = gap > 0.0
            magnitude = self._law(gap)
            magnitude[is_open & ((to_object * normals).sum(axis=1) <= 0.0)] = 0.0
            # On the object, towards each orifice; |to_object| is the gap when open.
            pull = np.where(
                is_open[:, None], to_object / np.where(is_open, gap, 1.0)[:, None], normals
            )
            pull *= -magnitude[:, None]
            self.suction_n = magnitude
            self.gap_m = gap
            force = force + pull.sum(axis=0)
            points = positions + to_object
            links = self.distal_links
            for i in np.flatnonzero(magnitude):
                adapter.apply_force(name, pull[i], points[i])
                adapter.apply_force(links[i], -pull[i], positions[i])
        self.net_force_n = force
