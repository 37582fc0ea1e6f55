"""Water, once, for every engine: drag (eq. 1) and fingertip suction (eq. 5) on one object.

Buoyancy is the adapters' job (neutral buoyancy is a per-engine switch); the forces here are
computed from harness geometry only and reach the engine through `apply_force`, so all the
engines see identical hydrodynamic forces for identical states.

Suction (Sec. IV-A): from each orifice centre to the closest point of the object's surface, the
analytic gap `harness.model.geometry.ClosestPoint` gives. That gap is between the true
surfaces, whatever an engine does at contact: Klamp't's collision padding keeps bodies 5 mm
apart without preshrink (`adapters.klampt`), and the suction then sees those 5 mm, as the
fingertips do; it is never the engine's own distance query. The force of eq. (5) pulls the
object at that point towards the orifice, and pulls the distal phalanx equally and oppositely
at the orifice. Suction behind the pad is ignored: the orifice opens on the pad's front face
only, so a closest point with a negative component along the pad normal (the object behind or
beside the finger's back) gets no force, which also keeps the flat-plate model of Fig. 4 within
its domain. A gap <= 0 (the orifice pressed into the surface, blocked) gives F_max along the
pad normal. The fingers' own hydrodynamics are neglected, as in the paper (Sec. III).

Drag (Sec. III-A): F_d = 1/2 rho |v| v C_d A(v) opposite the object's velocity in still water,
A the object's area projected normal to v. Angular drag is not modelled (the paper has none).
"""

from __future__ import annotations

import math

import numpy as np

from suctionbench.harness.model.geometry import ClosestPoint
from suctionbench.harness.model.scene import BodySpec, BodyState
from suctionbench.harness.physics import CYLINDER_DRAG_COEFFICIENT, WATER_DENSITY_KGM3, SuctionModel

BLOWN_UP_SPEED_MS = 1e3
"""An object faster than this (summed axis speeds) has blown up: 50 times the runaway speed the
trials' sampled checks use (`harness.trials.divergence`), so it decides no trial those checks
would not, but it is checked at every step the drag is computed, before a non-finite force
reaches the engine (an overflowing velocity makes Klamp't's ODE abort the whole process). The
step raises `FloatingPointError`, which the stepping loop records as `diverged`."""


class ProjectedArea:
    """Area (m^2) of a body projected on the plane normal to a unit body-frame direction.

    The shape's face areas are worked out once; a call is a few float operations.
    Cylinder: side 2 r L |sin|, end pi r^2 |cos| (the angle to the axis). Box: the sum of its
    three face areas times |cos| to each face normal (exact). Prism: its bounding box (an
    approximation, stated). Sphere: pi r^2.
    """

    def __init__(self, body: BodySpec):
        d = body.dim
        self.shape = body.shape
        if body.shape == "cylinder":
            self._side = 2.0 * d("radius_m") * d("length_m")
            self._end = math.pi * d("radius_m") ** 2
        elif body.shape == "sphere":
            self._end = math.pi * d("radius_m") ** 2
        elif body.shape == "box":
            hx, hy, hz = d("half_extents_m")
            self._faces = (4.0 * hy * hz, 4.0 * hx * hz, 4.0 * hx * hy)
        elif body.shape == "prism":
            from suctionbench.harness.model.geometry import prism_vertices_2d

            corners = prism_vertices_2d(d("vertex_angle_rad"), d("side_length_m"))
            wx, wy = np.ptp(corners, axis=0).tolist()
            length = d("length_m")
            self._faces = (wy * length, wx * length, 0.5 * wx * wy)
        else:
            raise ValueError(f"unknown shape {body.shape!r}")

    def __call__(self, direction_local) -> float:
        """The projected area for a unit direction (body frame)."""
        return self.of(*np.asarray(direction_local, dtype=float).tolist())

    def of(self, x: float, y: float, z: float) -> float:
        """`__call__` for a direction given as three floats."""
        if self.shape == "sphere":
            return self._end
        x, y, z = abs(x), abs(y), abs(z)
        if self.shape == "cylinder":
            return self._side * math.sqrt(max(0.0, 1.0 - z * z)) + self._end * z
        fx, fy, fz = self._faces
        return fx * x + fy * y + fz * z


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
        self.projected_area = ProjectedArea(body)
        n = len(distal_links)
        self.suction_n = np.zeros(n)
        self.gap_m = np.full(n, np.inf)
        self.drag_n = 0.0
        self.net_force_n = np.zeros(3)
        self.step_peak_suction_n = 0.0
        self.blocked = False
        self._law = suction.law() if suction is not None else None

    def _apply_suction(self, adapter, com, rotation, positions, normals) -> tuple[float, ...]:
        """Eq. (5) at each orifice: the reactions go to the distal links; returns the net force
        and torque about the COM on the object, (fx, fy, fz, mx, my, mz).

        Plain float arithmetic over the few orifices: on 4-element arrays every numpy call
        costs more than the arithmetic it does (see `bench/step_overhead.py`). Also kept, for
        the per-step callers: the step's largest orifice force `step_peak_suction_n` and
        whether any orifice is `blocked` (gap <= 0).
        """
        cx, cy, cz = com.tolist()
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rotation
        law, query = self._law, self.closest.query_point
        scalar, max_force = law.scalar, law.max_force_n
        links = self.distal_links
        apply_force = adapter.apply_force
        suction_n, gap_m = self.suction_n, self.gap_m
        fx = fy = fz = mx = my = mz = 0.0
        peak = 0.0
        blocked = False
        for i, ((px, py, pz), (nx, ny, nz)) in enumerate(
            zip(positions.tolist(), normals, strict=True)
        ):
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
            gap_m[i] = gap
            if gap > 0.0:
                if tx * nx + ty * ny + tz * nz <= 0.0:  # behind the pad: no suction
                    suction_n[i] = 0.0
                    continue
                magnitude = scalar(gap)
                scale = -magnitude / gap
                ux, uy, uz = tx * scale, ty * scale, tz * scale
            else:  # blocked: F_max along the pad normal, towards the pad
                blocked = blocked or gap <= 0.0  # (a NaN gap lands here, blocking nothing)
                magnitude = max_force
                ux, uy, uz = -magnitude * nx, -magnitude * ny, -magnitude * nz
            suction_n[i] = magnitude
            if magnitude > peak:
                peak = magnitude
            if magnitude == 0.0:
                continue
            fx, fy, fz = fx + ux, fy + uy, fz + uz
            ax, ay, az = dx + tx, dy + ty, dz + tz  # the closest point, from the COM
            mx += ay * uz - az * uy
            my += az * ux - ax * uz
            mz += ax * uy - ay * ux
            apply_force(links[i], np.array((-ux, -uy, -uz)), positions[i])
        self.step_peak_suction_n = peak
        self.blocked = blocked
        return fx, fy, fz, mx, my, mz

    def apply(self, adapter, state: BodyState, rotation: np.ndarray, frames=None) -> None:
        """Compute this step's forces from the object state and orifice frames, apply them.

        Args:
            adapter: the engine adapter (`apply_force` is called on it).
            state: the object's state this step.
            rotation: the object's rotation matrix (3, 3), body to world.
            frames: (positions (F, 3), rotations (F, 3, 3)) of the orifices, needed for suction.
        """
        if frames is None:
            self.apply_at(adapter, state, rotation, None, None)
        else:
            positions, rotations = frames
            self.apply_at(adapter, state, rotation, positions, rotations[:, :, 2].tolist())

    def apply_at(self, adapter, state: BodyState, rotation: np.ndarray, positions, normals):
        """`apply` with the orifices given by their positions (F, 3) and pad normals (the
        frames' z axes, F float triples), as `EngineAdapter.read_state` gives them; None and
        None: no suction this step.

        The dot products `v . v` and `v R` stay numpy's (BLAS rounds them its own way); the
        rest is float arithmetic that rounds as the element-wise array expressions did.
        """
        com = state.position_m
        force = None
        if self.drag:
            v = state.linear_velocity_ms
            vx, vy, vz = v.tolist()
            if not abs(vx) + abs(vy) + abs(vz) < BLOWN_UP_SPEED_MS:  # NaN lands here too
                raise FloatingPointError(
                    f"object speed {abs(vx) + abs(vy) + abs(vz):.3g} m/s: the state has blown up"
                )
            speed = math.sqrt(v @ v)
            if speed > 0.0:
                lx, ly, lz = (v @ rotation).tolist()
                area = self.projected_area.of(lx / speed, ly / speed, lz / speed)
                self.drag_n = self.half_rho_cd * area * speed * speed
                scale = -self.half_rho_cd * area * speed
                force = (vx * scale, vy * scale, vz * scale)
            else:
                self.drag_n = 0.0
                force = (0.0, 0.0, 0.0)
        torque = None
        if self._law is not None and positions is not None:
            px, py, pz, mx, my, mz = self._apply_suction(
                adapter, com, rotation.tolist(), positions, normals
            )
            fx, fy, fz = (0.0, 0.0, 0.0) if force is None else force
            force = (fx + px, fy + py, fz + pz)
            torque = np.array((mx, my, mz))
        self.net_force_n = np.zeros(3) if force is None else np.array(force)
        if self.drag or torque is not None:
            adapter.apply_force(self.body.name, self.net_force_n, com, torque)
