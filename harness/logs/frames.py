"""What a recorded trial's log shows, gathered in the worker: primitives and 20 ms samples.

`scene_description(scene)` lists the collision primitives of a `harness.model.scene.Scene` (the
hand's from its URDF's <collision> elements, the bodies' from their `BodySpec`) as plain dicts;
`FrameBuffer` is the trial recorder that `harness.trials.acquisition.run_acquisition` calls each
step: it keeps a sample every 20 ms of simulated time (link and body poses; each finger's suction
force, eq. (5), and gap; the drag on the object, eq. (1)) in plain lists, so it pickles and its
`to_payload()` travels back from a worker. Nothing here writes a file (`harness.logs.mcap` does,
in the main process only) or imports the Foxglove SDK.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from suctionbench.harness.model.geometry import matrix_to_quat

SAMPLE_PERIOD_S = 0.02


def _rpy_to_quat_wxyz(roll: float, pitch: float, yaw: float) -> list[float]:
    """URDF's fixed-axis roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) as (w, x, y, z)."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    return [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]


def _floats(text: str | None, n: int) -> list[float]:
    return [float(v) for v in text.split()] if text else [0.0] * n


@lru_cache(maxsize=16)
def _urdf_primitives_cached(urdf_path: str) -> str:
    root = ET.parse(urdf_path).getroot()
    links: dict[str, list[dict[str, Any]]] = {}
    for link in root.findall("link"):
        prims = []
        for collision in link.findall("collision"):
            origin = collision.find("origin")
            xyz = _floats(origin.get("xyz") if origin is not None else None, 3)
            rpy = _floats(origin.get("rpy") if origin is not None else None, 3)
            geometry = collision.find("geometry")
            if geometry is None:
                continue
            prim: dict[str, Any] | None = None
            for shape in geometry:
                if shape.tag == "box":
                    prim = {"kind": "box", "size_m": _floats(shape.get("size"), 3)}
                elif shape.tag == "cylinder":
                    r, length = float(shape.get("radius")), float(shape.get("length"))
                    prim = {"kind": "cylinder", "size_m": [2 * r, 2 * r, length]}
                elif shape.tag == "sphere":
                    r = float(shape.get("radius"))
                    prim = {"kind": "sphere", "size_m": [2 * r] * 3}
            if prim is not None:
                prim.update(position_m=xyz, quat_wxyz=_rpy_to_quat_wxyz(*rpy))
                prims.append(prim)
        links[link.get("name")] = prims
    return json.dumps(links)


def urdf_primitives(urdf_path: str | Path) -> dict[str, list[dict[str, Any]]]:
    """Box, cylinder and sphere `<collision>` primitives of every URDF link, in link frames.

    Each primitive is `{"kind", "size_m" (bounding box, full extents), "position_m",
    "quat_wxyz"}`; links without collision geometry map to an empty list.
    """
    return json.loads(_urdf_primitives_cached(str(urdf_path)))


def body_primitives(body) -> list[dict[str, Any]]:
    """The primitives of a `harness.model.scene.BodySpec`, in its body (COM) frame, as plain
    dicts."""
    prims = []
    for p in body.primitives:
        if p.kind == "box":
            size = [2.0 * h for h in p.half_extents_m]
        elif p.kind == "cylinder":
            size = [2.0 * p.radius_m, 2.0 * p.radius_m, p.length_m]
        else:
            size = [2.0 * p.radius_m] * 3
        prims.append(
            {
                "kind": p.kind,
                "size_m": [float(s) for s in size],
                "position_m": [float(v) for v in p.position_m],
                "quat_wxyz": [float(v) for v in p.quat_wxyz],
            }
        )
    return prims


def scene_description(scene) -> dict[str, Any]:
    """The primitives of a `Scene`, as plain lists.

    Returns:
        `{"links": {link: [primitive]}, "bodies": {body: [primitive]}, "body_poses": {body:
        {"position_m", "quat_wxyz"}}}`, the last the bodies' initial poses (used for a body
        whose state the engine does not report, such as a fixed plate).
    """
    links = urdf_primitives(scene.hand.urdf_path) if scene.hand is not None else {}
    return {
        "links": links,
        "bodies": {b.name: body_primitives(b) for b in scene.bodies},
        "body_poses": {
            b.name: {
                "position_m": [float(v) for v in b.position_m],
                "quat_wxyz": [float(v) for v in b.quat_wxyz],
            }
            for b in scene.bodies
        },
    }


# ---------------------------------------------------------------------------------------------
# Recording in the worker


class FrameBuffer:
    """A trial recorder (`run_acquisition(..., recorder=buf)`) that keeps a sample every 20 ms.

    Each sample holds the poses of every hand link (`adapter.link_poses(adapter.link_names())`)
    and of the scene's bodies, and the water forces. Everything is kept as plain lists, so the
    buffer pickles and its `to_payload()` travels back from a worker.

    Args:
        scene_info: `scene_description(scene)`, carried along in the payload (None: none).
        period_s: simulated time between samples.
    """

    def __init__(self, scene_info: dict[str, Any] | None = None, period_s: float = SAMPLE_PERIOD_S):
        if not period_s > 0.0:
            raise ValueError(f"period_s must be positive, got {period_s}")
        self.scene_info = scene_info
        self.period_s = float(period_s)
        self._next = 0
        self.link_names: list[str] | None = None
        self.body_names: list[str] = (
            list(scene_info["bodies"]) if scene_info and scene_info.get("bodies") else ["object"]
        )
        self.finger_names: list[str] = []
        self.t_s: list[float] = []
        self.link_position_m: list[list[list[float]]] = []
        self.link_quat_wxyz: list[list[list[float]]] = []
        self.body_position_m: list[list[list[float]]] = []
        self.body_quat_wxyz: list[list[list[float]]] = []
        self.suction_n: list[list[float]] = []
        self.gap_m: list[list[float]] = []
        self.drag_n: list[float] = []

    def record(self, t: float, adapter, state, water) -> None:
        """Called every step before `adapter.step()`; keeps a sample every `period_s`."""
        if t < self._next * self.period_s - 1e-9:
            return
        self._next = math.floor(t / self.period_s + 1e-9) + 1
        if self.link_names is None:
            self.link_names = list(adapter.link_names())
        positions, rotations = adapter.link_poses(tuple(self.link_names))
        self.t_s.append(float(t))
        self.link_position_m.append(np.asarray(positions, dtype=float).tolist())
        self.link_quat_wxyz.append([list(matrix_to_quat(r)) for r in rotations])
        body_pos, body_quat = [], []
        for name in self.body_names:
            position, quat = self._body_pose(name, adapter, state)
            body_pos.append(position)
            body_quat.append(quat)
        self.body_position_m.append(body_pos)
        self.body_quat_wxyz.append(body_quat)
        if water is not None:
            if not self.finger_names:
                self.finger_names = [_finger_name(link) for link in water.distal_links]
            self.suction_n.append(np.asarray(water.suction_n, dtype=float).tolist())
            self.gap_m.append(np.asarray(water.gap_m, dtype=float).tolist())
            self.drag_n.append(float(water.drag_n))
        else:
            self.suction_n.append([])
            self.gap_m.append([])
            self.drag_n.append(0.0)

    def _body_pose(self, name: str, adapter, state) -> tuple[list[float], list[float]]:
        if name == "object" and state is not None:
            s = state
        else:
            try:
                s = adapter.body_state(name)
            except Exception:  # a body the engine does not report: its initial pose
                pose = (self.scene_info or {}).get("body_poses", {}).get(name)
                if pose is None:
                    raise
                return list(pose["position_m"]), list(pose["quat_wxyz"])
        position = np.asarray(s.position_m, dtype=float).tolist()
        return position, np.asarray(s.quat_wxyz, dtype=float).tolist()

    def to_payload(self) -> dict[str, Any]:
        """The samples as a dict of plain lists (the `payload` of `McapLog.write_trial`)."""
        return {
            "period_s": self.period_s,
            "scene": self.scene_info,
            "link_names": list(self.link_names or []),
            "body_names": list(self.body_names),
            "finger_names": list(self.finger_names),
            "t_s": list(self.t_s),
            "link_position_m": self.link_position_m,
            "link_quat_wxyz": self.link_quat_wxyz,
            "body_position_m": self.body_position_m,
            "body_quat_wxyz": self.body_quat_wxyz,
            "suction_n": self.suction_n,
            "gap_m": self.gap_m,
            "drag_n": self.drag_n,
        }


def _finger_name(link: str) -> str:
    from suctionbench.harness.model.hand_model import FINGERS

    for finger in FINGERS:
        if link.startswith(finger + "_"):
            return finger
    return link
