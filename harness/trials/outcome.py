"""The outcome of a grasp-acquisition trial, and the paper's success test, in one place.

Sec. IV: "A grasp acquisition region is the area around a hand in which objects will be pulled
into a stable grasp". Sec. IV-D: "For each possible starting location, the simulation
determines whether the cylinder will be pulled into the palm." "Interestingly, for the
perturbed initial conditions, the grasp can evolve to a stable asymmetric two-fingered grasp,
highlighted with red asterisks". Sec. IV-A: "At times, suction on only one finger engaged with
the object, pulling it into the hand but not into a power grasp."

So, at the end of the hold (`classify`, checked in this order):

    diverged          the state held NaN/inf or ran away;
    pulled in         the object touches the palm, or its surface is within
                      `PULLED_IN_GAP_M` of the palm's face (`palm_gap_m`);
    held              fingers of both sides touch it and it is at rest: linear speed below
                      `REST_SPEED_MS` and angular speed below `REST_ANGULAR_SPEED_RADS`;
    power_grasp       held and pulled in, by three or more fingers or against the palm;
    two_finger_grasp  held and pulled in by exactly two opposing fingers, off the palm
                      (Fig. 11's red asterisks);
    pinch             held away from the palm: not pulled in, so not a success;
    unsettled         fingers of both sides touch it, but it is not at rest: a grasp that
                      did not settle, not a success (Klamp't's contact-set flicker leaves 18 %
                      of its 5 mm PVC grid trials chattering in the palm, docs/engine_findings.md);
    pushed_away       the fingers touched the object but it is not held;
    missed            no finger ever touched the object.

A trial whose object starts inside the open hand (`harness.model.placement`: overlapping a
finger or the palm) is no "possible starting location" and is not run: `starts_inside_hand`,
decided before the first step, the same in every engine.

Success (the grasp region of Figs. 7-11) is `power_grasp` or `two_finger_grasp`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache

import numpy as np

OUTCOMES = (
    "power_grasp", "two_finger_grasp", "pinch", "unsettled", "pushed_away", "missed", "diverged",
    "starts_inside_hand",
)
SUCCESS = frozenset({"power_grasp", "two_finger_grasp"})

PULLED_IN_GAP_M = 0.005
"""An object whose surface is within 5 mm of the palm's face is pulled into the palm: one step
of the paper's 5 mm grid, a tenth of the 48 mm tube, and clear of a fingertip hold, which keeps
the object a finger's length (tens of mm) away from the palm."""

REST_SPEED_MS = 0.05
"""At rest: the object's COM moves slower than 5 cm/s at the end of the hold..."""

REST_ANGULAR_SPEED_RADS = 1.0
"""...and it turns slower than 1 rad/s (2.4 cm/s at the surface of the 48 mm tube)."""


@lru_cache(maxsize=8)
def palm_face(urdf_path: str) -> tuple[float, float, float]:
    """(y of the palm's face, half-width along x, half-width along z) from the palm's box (m)."""
    root = ET.parse(urdf_path).getroot()
    palm = next(el for el in root.findall("link") if el.get("name") == "palm")
    collision = palm.find("collision")
    sx, sy, sz = (float(v) for v in collision.find("geometry/box").get("size").split())
    _, oy, _ = (float(v) for v in collision.find("origin").get("xyz").split())
    return oy + 0.5 * sy, 0.5 * sx, 0.5 * sz


def _face_distance(points: np.ndarray, face: tuple) -> np.ndarray:
    """Distance (m) of world points to the palm's face rectangle; negative below it."""
    y_face, half_x, half_z = face
    dx = np.maximum(np.abs(points[:, 0]) - half_x, 0.0)
    dz = np.maximum(np.abs(points[:, 2]) - half_z, 0.0)
    dy = points[:, 1] - y_face
    beside = np.sqrt(dx * dx + dz * dz + np.maximum(dy, 0.0) ** 2)
    return np.where((dx == 0.0) & (dz == 0.0), dy, beside)


_SAMPLES = np.linspace(-1.0, 1.0, 21)


def palm_gap_m(
    shape: str, dims: dict, centre: np.ndarray, rotation: np.ndarray, face: tuple
) -> float:
    """Distance (m) from the object's surface to the palm's face; negative when it presses in.

    A sphere: its centre's distance less the radius; a cylinder: the least distance of its axis
    (sampled every 5 % of its length) less the radius; a box: the least distance of points
    on its surface (a 5 x 5 grid on each face). An object beside the palm is as far as it
    really is, and a tube longer than the palm is measured where it lies over it.
    """
    centre = np.asarray(centre, dtype=float)
    if shape == "sphere":
        return float(_face_distance(centre[None, :], face)[0]) - dims["radius_m"]
    if shape == "cylinder":
        axis = rotation[:, 2] * (0.5 * dims["length_m"])
        points = centre + np.outer(_SAMPLES, axis)
        return float(_face_distance(points, face).min()) - dims["radius_m"]
    if shape == "box":
        half = np.asarray(dims["half_extents_m"], dtype=float)
        u, v = np.meshgrid(_SAMPLES[::5], _SAMPLES[::5])
        local = []
        for k in range(3):
            for sign in (-1.0, 1.0):
                p = np.zeros((u.size, 3))
                p[:, k] = sign
                p[:, (k + 1) % 3], p[:, (k + 2) % 3] = u.ravel(), v.ravel()
                local.append(p * half)
        points = centre + np.concatenate(local) @ rotation.T
        return float(_face_distance(points, face).min())
    raise ValueError(f"no palm distance for a {shape!r}")


def classify(
    diverged: bool,
    speed_ms: float,
    angular_speed_rads: float,
    touching: dict[str, set[str]],
    palm: bool,
    palm_gap: float,
    ever_touched: bool,
) -> str:
    """The outcome of a trial from its final contacts, motion and place (module docstring).

    Args:
        diverged: the simulation blew up.
        speed_ms: the object's final linear speed.
        angular_speed_rads: its final angular speed.
        touching: finger -> set of its links touching the object at the end of the hold.
        palm: the palm touches the object at the end.
        palm_gap: the object's final distance to the palm's face (`palm_gap_m`).
        ever_touched: a finger touched the object at some time.
    """
    if diverged:
        return "diverged"
    sides = {finger.split("_")[0] for finger in touching}
    at_rest = speed_ms < REST_SPEED_MS and angular_speed_rads < REST_ANGULAR_SPEED_RADS
    if len(sides) == 2:
        if not at_rest:
            return "unsettled"
        if not (palm or palm_gap <= PULLED_IN_GAP_M):
            return "pinch"
        if len(touching) >= 3 or palm:
            return "power_grasp"
        return "two_finger_grasp"
    return "pushed_away" if ever_touched else "missed"
