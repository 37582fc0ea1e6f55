"""Water on the fingers: drag on every phalanx, a recorded switch (`finger_hydrodynamics`).

The paper's simulation puts drag "on the object" only (Sec. IV-A: "Drag was also implemented
on the object using (1)") and assumes that "flow disturbances arising from the slender fingers
are negligible" (Sec. III), so this is off by default; it exists to measure what that
assumption costs.

Each phalanx is its collision box (thickness t along link x, length L along link y from the
joint, width w along link z), cut into `SEGMENTS` equal pieces along its length. At each
piece's centre, eq. (1)'s form with the piece's own velocity v (still water):

    F = -1/2 rho C_d A(v) |v| v,   A(v) = A_x |v_x| + A_y |v_y| + A_z |v_z| (unit v, link axes)

with A_x = L w / n, A_z = t L / n (the faces) and A_y = t w / n (the end faces, shared), and
C_d = 1.2, a finite flat plate normal to the flow (`FLAT_PLATE_DRAG_COEFFICIENT`). The hand's
base is welded, so the forces act as joint torques tau_j = a_j . ((p - o_j) x F) summed over
the pieces distal to joint j: one torque vector, no per-link force call.

Added mass is not modelled: for a plate moving normal to its face it is about rho pi (w/2)^2
per unit length (a 16 mm wide phalanx: 0.2 kg/m, as much as the phalanx itself), it acts along
one direction only, which a link's isotropic mass cannot carry, and an explicit -m_a a force
at that ratio is unstable at a 1 ms step.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from suctionbench.harness.model.hand_model import FINGERS
from suctionbench.harness.model.scene import HandSpec
from suctionbench.harness.physics import FLAT_PLATE_DRAG_COEFFICIENT, WATER_DENSITY_KGM3

SEGMENTS = 4
"""Pieces per phalanx: the drag torque of a plate rotating about its joint is 3 % below the
exact integral of v^2 along its length with four pieces (one piece: 50 % low)."""


def _phalanges(hand: HandSpec) -> list[tuple[str, str, np.ndarray, np.ndarray, np.ndarray]]:
    """(link, joint, box size, box centre, joint axis) of each phalanx, from the URDF."""
    root = ET.parse(hand.urdf_path).getroot()
    joint_of = {j.find("child").get("link"): j for j in root.findall("joint")}
    out = []
    for finger in FINGERS:
        k = 1
        while f"{finger}_p{k}" in joint_of:
            link = f"{finger}_p{k}"
            joint = joint_of[link]
            element = next(el for el in root.findall("link") if el.get("name") == link)
            collision = element.find("collision")
            size = np.array([float(v) for v in collision.find("geometry/box").get("size").split()])
            centre = np.array([float(v) for v in collision.find("origin").get("xyz").split()])
            axis = np.array([float(v) for v in joint.find("axis").get("xyz").split()])
            out.append((link, joint.get("name"), size, centre, axis))
            k += 1
    return out


class FingerWater:
    """Per-step drag on the phalanges as joint torques, vectorised over every piece.

    Args:
        hand: the compiled hand.
        density_kgm3: the water's density.
        drag_coefficient: the phalanx's C_d.
    """

    def __init__(
        self,
        hand: HandSpec,
        density_kgm3: float = WATER_DENSITY_KGM3,
        drag_coefficient: float = FLAT_PLATE_DRAG_COEFFICIENT,
    ):
        phalanges = _phalanges(hand)
        index = {name: i for i, name in enumerate(hand.joint_names)}
        self.links = tuple(p[0] for p in phalanges)
        n_links = len(phalanges)
        self.half_rho_cd = 0.5 * density_kgm3 * drag_coefficient
        self._joint = np.array([index[p[1]] for p in phalanges])
        self._axis_local = np.array([p[4] for p in phalanges])
        frac = (np.arange(SEGMENTS) + 0.5) / SEGMENTS
        points, areas = [], []
        for _, _, (t, length, w), centre, _ in phalanges:
            base = centre - np.array([0.0, 0.5 * length, 0.0])
            points.append(base + np.outer(frac * length, (0.0, 1.0, 0.0)))
            piece = length / SEGMENTS
            areas.append((piece * w, t * w / SEGMENTS, t * piece))
        self._points_local = np.array(points)  # (links, pieces, 3)
        self._areas = np.array(areas)  # (links, 3): faces normal to link x, y, z
        # (link k, joint of link j) for every link j at or proximal to k on the same finger
        pairs = [
            (k, j)
            for k in range(n_links)
            for j in range(n_links)
            if self.links[j].rsplit("_p", 1)[0] == self.links[k].rsplit("_p", 1)[0]
            and int(self.links[j].rsplit("_p", 1)[1]) <= int(self.links[k].rsplit("_p", 1)[1])
        ]
        self._pair_link = np.array([k for k, _ in pairs])
        self._pair_joint = np.array([j for _, j in pairs])
        self.torque_nm = np.zeros(len(hand.joint_names))
        self.drag_n = np.zeros(n_links)

    def torques(self, positions: np.ndarray, rotations: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Joint torques (N m, `hand.joint_names` order; a reused buffer) of the phalanx drag.

        Args:
            positions: world positions (links, 3) of the phalanx frames (`self.links` order),
                which are their joints' positions.
            rotations: their world rotations (links, 3, 3).
            qd: joint velocities (rad/s), `hand.joint_names` order.
        """
        axes = np.einsum("lij,lj->li", rotations, self._axis_local)  # world joint axes
        points = positions[:, None, :] + np.einsum("lij,lpj->lpi", rotations, self._points_local)
        omega = axes * qd[self._joint][:, None]  # (links, 3)
        k, j = self._pair_link, self._pair_joint
        arms = points[k] - positions[j][:, None, :]  # (pairs, pieces, 3)
        contrib = np.cross(omega[j][:, None, :], arms)
        velocity = np.zeros_like(points)
        np.add.at(velocity, k, contrib)
        speed = np.linalg.norm(velocity, axis=2)  # (links, pieces)
        local = np.einsum("lji,lpj->lpi", rotations, velocity)
        with np.errstate(invalid="ignore", divide="ignore"):
            direction = np.where(speed[..., None] > 0.0, np.abs(local) / speed[..., None], 0.0)
        area = np.einsum("lpi,li->lp", direction, self._areas)
        force = velocity * (-self.half_rho_cd * area * speed)[..., None]  # (links, pieces, 3)
        self.drag_n = np.linalg.norm(force.sum(axis=1), axis=1)
        moment = np.einsum("qpi,qi->q", np.cross(arms, force[k]), axes[j])
        self.torque_nm[:] = 0.0
        np.add.at(self.torque_nm, self._joint[j], moment)
        return self.torque_nm
