"""MCAP logs of recorded trials that Foxglove opens: transforms, primitives, inputs, forces.

Written with the plain `mcap` writer, JSON message encoding, and Foxglove's well-known schemas
(`foxglove.FrameTransforms`, `foxglove.SceneUpdate`, jsonschema encoding, names exact). Each
recorded trial, with key `<key>` (`harness.trials.records.record_key`), has the channels

    /trial/<key>/tf        foxglove.FrameTransforms: world -> every hand link, world -> object
    /trial/<key>/scene     foxglove.SceneUpdate at t = 0: the hand's collision primitives (from
                           the URDF's <collision> elements) and the object's (`BodySpec`)
    /trial/<key>/inputs    JSON: the record's input columns (`record_columns`)
    /trial/<key>/outcome   JSON: the result row, at the end of the trial
    /trial/<key>/forces    JSON per sample: t_s, suction_n and gap_m per finger, drag_n

Frames are named `<key>/<link>` and `<key>/object` under the shared parent `world`: Foxglove
merges the transforms of every topic into one tree, so trials in one file need their own frame
names (toggle a trial's topics in the 3D panel to see it alone). Log times are simulated times,
so every trial of a file starts at 0.

Samples are taken every 20 ms of simulated time by a `FrameBuffer` (the recorder that
`harness.trials.acquisition.run_acquisition` calls each step); it keeps plain lists, so workers
return it
pickled and only the main process writes the file.

The file is always valid: `McapLog` writes to a temporary file next to its path and moves it into
place when closed (context manager, `close()`, or at interpreter exit, so Ctrl-C still closes it
properly). A process killed with `kill -9` leaves the earlier `log.mcap` untouched and a
temporary `.log.mcap.*.tmp`, which the store removes when the run finishes (its trials' results
are kept; only their frames are lost). A resumed run copies the earlier log's trials into the new
one (`merge_from`), so `log.mcap` holds every recorded trial of the run.
"""

from __future__ import annotations

import atexit
import contextlib
import json
import math
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from suctionbench.harness.trials.records import record_columns, record_key, to_jsonable

SAMPLE_PERIOD_S = 0.02
RECORD_MODES = ("default", "all", "failures", "none")
WORLD_FRAME = "world"
TOPICS = ("tf", "scene", "inputs", "outcome", "forces")

# ---------------------------------------------------------------------------------------------
# Foxglove's published JSON Schemas (https://github.com/foxglove/foxglove-sdk, schemas/jsonschema)


def _obj(title: str | None, description: str, properties: dict, required=None) -> dict:
    out: dict[str, Any] = {}
    if title:
        out["title"] = title
    out.update(description=description, type="object", properties=properties)
    out["required"] = list(properties) if required is None else list(required)
    return out


def _number(description: str) -> dict:
    return {"type": "number", "description": description}


def _time(description: str) -> dict:
    return {
        "type": "object",
        "title": "time",
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999},
        },
        "description": description,
    }


def _duration(description: str) -> dict:
    return {
        "type": "object",
        "title": "duration",
        "properties": {
            "sec": {"type": "integer"},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999},
        },
        "description": description,
    }


def _vector3(description: str) -> dict:
    return _obj(
        "foxglove.Vector3",
        description,
        {a: _number(f"{a} coordinate length") for a in "xyz"},
    )


def _point3(description: str) -> dict:
    return _obj(
        "foxglove.Point3",
        description,
        {a: _number(f"{a} coordinate position") for a in "xyz"},
    )


def _quaternion(description: str) -> dict:
    return _obj("foxglove.Quaternion", description, {a: _number(f"{a} value") for a in "xyzw"})


def _pose(description: str) -> dict:
    return _obj(
        "foxglove.Pose",
        description,
        {
            "position": _vector3("Point denoting position in 3D space"),
            "orientation": _quaternion("Quaternion denoting orientation in 3D space"),
        },
    )


def _color(description: str) -> dict:
    names = {"r": "Red", "g": "Green", "b": "Blue", "a": "Alpha"}
    return _obj(
        "foxglove.Color",
        description,
        {k: _number(f"{v} value between 0 and 1") for k, v in names.items()},
    )


def _array(items: dict, description: str) -> dict:
    return {"type": "array", "items": items, "description": description}


def _enum(title: str, description: str, values: list[tuple[str, int, str]]) -> dict:
    return {
        "title": title,
        "description": description,
        "oneOf": [{"title": n, "const": c, "description": d} for n, c, d in values],
    }


_FRAME_TRANSFORM = _obj(
    "foxglove.FrameTransform",
    "A transform between two reference frames in 3D space",
    {
        "timestamp": _time("Timestamp of transform"),
        "parent_frame_id": {"type": "string", "description": "Name of the parent frame"},
        "child_frame_id": {"type": "string", "description": "Name of the child frame"},
        "translation": _vector3("Translation component of the transform"),
        "rotation": _quaternion("Rotation component of the transform"),
    },
)

FRAME_TRANSFORMS_SCHEMA: dict[str, Any] = {
    "title": "foxglove.FrameTransforms",
    "description": "An array of FrameTransform messages",
    "type": "object",
    "properties": {"transforms": _array(_FRAME_TRANSFORM, "Array of transforms")},
    "required": ["transforms"],
}

_LINE_TYPE = _enum(
    "foxglove.LineType",
    "An enumeration indicating how input points should be interpreted to create lines",
    [
        ("LINE_STRIP", 0, "Connected line segments: 0-1, 1-2, ..., (n-1)-n"),
        ("LINE_LOOP", 1, "Closed polygon: 0-1, 1-2, ..., (n-1)-n, n-0"),
        ("LINE_LIST", 2, "Individual line segments: 0-1, 2-3, 4-5, ..."),
    ],
)

_PRIMITIVES: dict[str, dict] = {
    "arrows": _obj(
        "foxglove.ArrowPrimitive",
        "A primitive representing an arrow",
        {
            "pose": _pose("Position of the arrow's tail and orientation of the arrow"),
            "shaft_length": _number("Length of the arrow shaft"),
            "shaft_diameter": _number("Diameter of the arrow shaft"),
            "head_length": _number("Length of the arrow head"),
            "head_diameter": _number("Diameter of the arrow head"),
            "color": _color("Color of the arrow"),
        },
    ),
    "cubes": _obj(
        "foxglove.CubePrimitive",
        "A primitive representing a cube or rectangular prism",
        {
            "pose": _pose("Position of the center of the cube and orientation of the cube"),
            "size": _vector3("Size of the cube along each axis"),
            "color": _color("Color of the cube"),
        },
    ),
    "spheres": _obj(
        "foxglove.SpherePrimitive",
        "A primitive representing a sphere or ellipsoid",
        {
            "pose": _pose("Position of the center of the sphere and orientation of the sphere"),
            "size": _vector3("Size (diameter) of the sphere along each axis"),
            "color": _color("Color of the sphere"),
        },
    ),
    "cylinders": _obj(
        "foxglove.CylinderPrimitive",
        "A primitive representing a cylinder, elliptic cylinder, or truncated cone",
        {
            "pose": _pose("Position of the center of the cylinder and orientation of the cylinder"),
            "size": _vector3("Size of the cylinder's bounding box"),
            "bottom_scale": _number("0-1, ratio of the diameter of the bottom face (min z)"),
            "top_scale": _number("0-1, ratio of the diameter of the top face (max z)"),
            "color": _color("Color of the cylinder"),
        },
    ),
    "lines": _obj(
        "foxglove.LinePrimitive",
        "A primitive representing a series of points connected by lines",
        {
            "type": _LINE_TYPE,
            "pose": _pose("Origin of lines relative to reference frame"),
            "thickness": _number("Line thickness"),
            "scale_invariant": {"type": "boolean", "description": "Thickness in pixels"},
            "points": _array(_point3("A point in 3D space"), "Points along the line"),
            "color": _color("Solid color to use for the whole line"),
            "colors": _array(_color("A color"), "Per-point colors"),
            "indices": _array({"type": "integer", "minimum": 0}, "Indices into points"),
        },
    ),
    "triangles": _obj(
        "foxglove.TriangleListPrimitive",
        "A primitive representing a set of triangles or a surface tiled by triangles",
        {
            "pose": _pose("Origin of triangles relative to reference frame"),
            "points": _array(_point3("A point in 3D space"), "Vertices to use for triangles"),
            "color": _color("Solid color to use for the whole shape"),
            "colors": _array(_color("A color"), "Per-vertex colors"),
            "indices": _array({"type": "integer", "minimum": 0}, "Indices into points"),
        },
    ),
    "texts": _obj(
        "foxglove.TextPrimitive",
        "A primitive representing a text label",
        {
            "pose": _pose("Position of the center of the text box and orientation of the text"),
            "billboard": {"type": "boolean", "description": "Whether the text faces the camera"},
            "font_size": _number("Font size (height of one line of text)"),
            "scale_invariant": {"type": "boolean", "description": "Font size in pixels"},
            "color": _color("Color of the text"),
            "text": {"type": "string", "description": "Text"},
        },
    ),
    "models": _obj(
        "foxglove.ModelPrimitive",
        "A primitive representing a 3D model file loaded from an external URL or embedded data",
        {
            "pose": _pose("Origin of model relative to reference frame"),
            "scale": _vector3("Scale factor to apply to the model along each axis"),
            "color": _color("Solid color to use for the whole model"),
            "override_color": {"type": "boolean", "description": "Whether to use the color"},
            "url": {"type": "string", "description": "URL pointing to model file"},
            "media_type": {"type": "string", "description": "Model type, e.g. model/gltf-binary"},
            "data": {"type": "string", "contentEncoding": "base64", "description": "Model data"},
        },
    ),
}

_SCENE_ENTITY = _obj(
    "foxglove.SceneEntity",
    "A visual element in a 3D scene. An entity may be composed of multiple primitives which "
    "all share the same frame of reference.",
    {
        "timestamp": _time("Timestamp of the entity"),
        "frame_id": {"type": "string", "description": "Frame of reference"},
        "id": {"type": "string", "description": "Identifier for the entity"},
        "lifetime": _duration("Length of time after which the entity is removed; 0 = never"),
        "frame_locked": {"type": "boolean", "description": "Whether the entity follows frame_id"},
        "metadata": _array(
            _obj(
                "foxglove.KeyValuePair",
                "A key with its associated value",
                {
                    "key": {"type": "string", "description": "Key"},
                    "value": {"type": "string", "description": "Value"},
                },
            ),
            "Additional user-provided metadata associated with the entity",
        ),
        **{name: _array(item, f"{name.capitalize()[:-1]} primitives")
           for name, item in _PRIMITIVES.items()},
    },
)  # fmt: skip

_SCENE_ENTITY_DELETION = _obj(
    "foxglove.SceneEntityDeletion",
    "Command to remove previously published entities",
    {
        "timestamp": _time("Timestamp of the deletion"),
        "type": _enum(
            "foxglove.SceneEntityDeletionType",
            "An enumeration indicating which entities should match a SceneEntityDeletion command",
            [
                ("MATCHING_ID", 0, "Delete the existing entity on the same topic with the id"),
                ("ALL", 1, "Delete all existing entities on the same topic"),
            ],
        ),
        "id": {"type": "string", "description": "Identifier which must match if type is 0"},
    },
)

SCENE_UPDATE_SCHEMA: dict[str, Any] = {
    "title": "foxglove.SceneUpdate",
    "description": "An update to the entities displayed in a 3D scene",
    "type": "object",
    "properties": {
        "deletions": _array(_SCENE_ENTITY_DELETION, "Scene entities to delete"),
        "entities": _array(_SCENE_ENTITY, "Scene entities to add or replace"),
    },
    "required": ["deletions", "entities"],
}

_INPUTS_SCHEMA = {"title": "suctionbench.TrialInputs", "type": "object"}
_OUTCOME_SCHEMA = {"title": "suctionbench.TrialOutcome", "type": "object"}
_FORCES_SCHEMA = {
    "title": "suctionbench.Forces",
    "type": "object",
    "properties": {
        "timestamp": _time("Simulated time of the sample"),
        "t_s": _number("Simulated time (s)"),
        "suction_n": {"type": "object", "description": "Suction force per finger (N)"},
        "gap_m": {"type": "object", "description": "Orifice-to-surface gap per finger (m)"},
        "drag_n": _number("Drag force magnitude on the object (N)"),
    },
}

SCHEMAS: dict[str, dict[str, Any]] = {
    "tf": FRAME_TRANSFORMS_SCHEMA,
    "scene": SCENE_UPDATE_SCHEMA,
    "inputs": _INPUTS_SCHEMA,
    "outcome": _OUTCOME_SCHEMA,
    "forces": _FORCES_SCHEMA,
}

# ---------------------------------------------------------------------------------------------
# Geometry helpers


def matrix_to_quat_wxyz(rotation: np.ndarray) -> list[float]:
    """Unit quaternion (w, x, y, z), w >= 0, of a rotation matrix (Shepperd's method)."""
    m = np.asarray(rotation, dtype=float)
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(max(1.0 + m[0, 0] - m[1, 1] - m[2, 2], 0.0))
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(max(1.0 + m[1, 1] - m[0, 0] - m[2, 2], 0.0))
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * math.sqrt(max(1.0 + m[2, 2] - m[0, 0] - m[1, 1], 0.0))
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    norm = math.sqrt(sum(c * c for c in q)) or 1.0
    sign = -1.0 if q[0] < 0.0 else 1.0
    return [sign * c / norm for c in q]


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
        self.link_quat_wxyz.append([matrix_to_quat_wxyz(r) for r in rotations])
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


# ---------------------------------------------------------------------------------------------
# Writing (main process only)


def _stamp(t_s: float) -> dict[str, int]:
    ns = max(0, int(round(t_s * 1e9)))
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def _ns(t_s: float) -> int:
    return max(0, int(round(t_s * 1e9)))


def _xyz(v) -> dict[str, float]:
    return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])}


def _quat(q_wxyz) -> dict[str, float]:
    return {"x": float(q_wxyz[1]), "y": float(q_wxyz[2]), "z": float(q_wxyz[3]),
            "w": float(q_wxyz[0])}  # fmt: skip


_HAND_COLOR = {"r": 0.55, "g": 0.65, "b": 0.8, "a": 1.0}
_PAD_COLOR = {"r": 0.25, "g": 0.35, "b": 0.6, "a": 1.0}
_OBJECT_COLOR = {"r": 0.95, "g": 0.55, "b": 0.15, "a": 0.8}


def _entity(frame_id: str, entity_id: str, prims: list[dict[str, Any]], color) -> dict[str, Any]:
    cubes, spheres, cylinders = [], [], []
    for p in prims:
        pose = {"position": _xyz(p["position_m"]), "orientation": _quat(p["quat_wxyz"])}
        size = _xyz(p["size_m"])
        if p["kind"] == "box":
            cubes.append({"pose": pose, "size": size, "color": color})
        elif p["kind"] == "sphere":
            spheres.append({"pose": pose, "size": size, "color": color})
        elif p["kind"] == "cylinder":
            cylinders.append(
                {"pose": pose, "size": size, "bottom_scale": 1.0, "top_scale": 1.0, "color": color}
            )
    return {
        "timestamp": _stamp(0.0),
        "frame_id": frame_id,
        "id": entity_id,
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": True,
        "metadata": [],
        "arrows": [],
        "cubes": cubes,
        "spheres": spheres,
        "cylinders": cylinders,
        "lines": [],
        "triangles": [],
        "texts": [],
        "models": [],
    }


def scene_update(key: str, scene_info: dict[str, Any]) -> dict[str, Any]:
    """The `foxglove.SceneUpdate` of one trial: hand links' and bodies' primitives."""
    entities = []
    for link, prims in scene_info.get("links", {}).items():
        if prims:
            color = _PAD_COLOR if link.endswith("_p3") else _HAND_COLOR
            entities.append(_entity(f"{key}/{link}", f"{key}/{link}", prims, color))
    for body, prims in scene_info.get("bodies", {}).items():
        if prims:
            entities.append(_entity(f"{key}/{body}", f"{key}/{body}", prims, _OBJECT_COLOR))
    return {"deletions": [], "entities": entities}


def _dumps(message: Any) -> bytes:
    return json.dumps(to_jsonable(message), separators=(",", ":"), allow_nan=False).encode()


class McapLog:
    """An MCAP file of recorded trials, always closed properly.

    Use as a context manager, or call `close()` (idempotent; also run at interpreter exit).

    Args:
        path: the file to write (written to a temporary file, moved into place on close).
        merge_from: an earlier log whose trials are copied in on close (those not written
            again here); an unreadable one is skipped with a warning.
        metadata: strings stored as the file's `suctionbench` metadata record.
    """

    def __init__(
        self,
        path: str | Path,
        merge_from: str | Path | None = None,
        metadata: dict[str, Any] | None = None,
    ):
        from mcap.writer import Writer

        self.path = Path(path)
        self.merge_from = Path(merge_from) if merge_from is not None else None
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(
            dir=self.path.parent, prefix=f".{self.path.name}.", suffix=".tmp"
        )
        self._tmp = Path(tmp)
        self._file = os.fdopen(fd, "wb")
        self._writer = Writer(self._file)
        self._writer.start(profile="", library="suctionbench")
        self._schema_ids: dict[tuple[str, bytes], int] = {}
        self._sequence = 0
        self.trial_keys: list[str] = []
        self._closed = False
        if metadata:
            self._writer.add_metadata("suctionbench", {str(k): str(v) for k, v in metadata.items()})
        atexit.register(self.close)

    def __enter__(self) -> McapLog:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _schema(self, name: str, data: bytes, encoding: str = "jsonschema") -> int:
        key = (name, data)
        if key not in self._schema_ids:
            self._schema_ids[key] = self._writer.register_schema(
                name=name, encoding=encoding, data=data
            )
        return self._schema_ids[key]

    def _channel(self, topic: str, kind: str) -> int:
        schema = SCHEMAS[kind]
        schema_id = self._schema(schema["title"], json.dumps(schema).encode())
        return self._writer.register_channel(
            topic=topic, message_encoding="json", schema_id=schema_id
        )

    def _add(self, channel_id: int, t_s: float, message: Any) -> None:
        ns = _ns(t_s)
        self._writer.add_message(
            channel_id=channel_id,
            log_time=ns,
            data=_dumps(message),
            publish_time=ns,
            sequence=self._sequence,
        )
        self._sequence += 1

    def write_trial(
        self,
        key: str,
        scene_info: dict[str, Any] | None,
        inputs: dict[str, Any],
        outcome: dict[str, Any],
        payload: dict[str, Any] | None,
    ) -> None:
        """Write one trial's channels (module docstring).

        Args:
            key: the trial key.
            scene_info: `scene_description(scene)` or None (no scene channel).
            inputs: the record's input columns.
            outcome: the result row.
            payload: `FrameBuffer.to_payload()` or None (inputs and outcome only).
        """
        if self._closed:
            raise RuntimeError(f"{self.path}: the log is closed")
        if key in self.trial_keys:
            raise ValueError(f"trial {key} is already in {self.path}")
        self.trial_keys.append(key)
        prefix = f"/trial/{key}"
        t0 = 0.0
        times = list(payload["t_s"]) if payload else []
        t_end = times[-1] if times else float(outcome.get("sim_time_s") or 0.0)
        if not (isinstance(t_end, float) and math.isfinite(t_end)):
            t_end = 0.0
        self._add(self._channel(f"{prefix}/inputs", "inputs"), t0, {"trial_key": key, **inputs})
        if scene_info:
            self._add(self._channel(f"{prefix}/scene", "scene"), t0, scene_update(key, scene_info))
        if times:
            tf = self._channel(f"{prefix}/tf", "tf")
            forces = self._channel(f"{prefix}/forces", "forces")
            links = payload["link_names"]
            bodies = payload["body_names"]
            fingers = payload.get("finger_names") or []
            for i, t in enumerate(times):
                stamp = _stamp(t)
                transforms = [
                    {
                        "timestamp": stamp,
                        "parent_frame_id": WORLD_FRAME,
                        "child_frame_id": f"{key}/{name}",
                        "translation": _xyz(p),
                        "rotation": _quat(q),
                    }
                    for names, positions, quats in (
                        (links, payload["link_position_m"][i], payload["link_quat_wxyz"][i]),
                        (bodies, payload["body_position_m"][i], payload["body_quat_wxyz"][i]),
                    )
                    for name, p, q in zip(names, positions, quats, strict=True)
                ]
                self._add(tf, t, {"transforms": transforms})
                suction = payload["suction_n"][i]
                gap = payload["gap_m"][i]
                self._add(
                    forces,
                    t,
                    {
                        "timestamp": stamp,
                        "t_s": t,
                        "suction_n": dict(zip(fingers, suction, strict=False)),
                        "gap_m": dict(zip(fingers, gap, strict=False)),
                        "drag_n": payload["drag_n"][i],
                    },
                )
        self._add(self._channel(f"{prefix}/outcome", "outcome"), t_end, {"trial_key": key,
                                                                         **outcome})  # fmt: skip

    def _merge(self) -> None:
        from mcap.reader import make_reader

        source = self.merge_from
        if source is None or not source.is_file():
            return
        ours = {f"/trial/{k}/" for k in self.trial_keys}
        channel_map: dict[int, int] = {}
        try:
            with open(source, "rb") as f:
                reader = make_reader(f)
                for schema, channel, message in reader.iter_messages(log_time_order=False):
                    if any(channel.topic.startswith(p) for p in ours):
                        continue
                    if channel.id not in channel_map:
                        schema_id = 0
                        if schema is not None:
                            schema_id = self._schema(schema.name, schema.data, schema.encoding)
                        channel_map[channel.id] = self._writer.register_channel(
                            topic=channel.topic,
                            message_encoding=channel.message_encoding,
                            schema_id=schema_id,
                            metadata=dict(channel.metadata),
                        )
                    self._writer.add_message(
                        channel_id=channel_map[channel.id],
                        log_time=message.log_time,
                        data=message.data,
                        publish_time=message.publish_time,
                        sequence=self._sequence,
                    )
                    self._sequence += 1
        except Exception as exc:  # a damaged earlier log must not lose this one
            print(f"suctionbench: warning: not merging {source}: {exc}", file=sys.stderr)

    def close(self) -> None:
        """Copy the merged log's trials, finish the file, move it into place (idempotent)."""
        if self._closed:
            return
        self._closed = True
        atexit.unregister(self.close)
        try:
            self._merge()
            self._writer.finish()
            self._file.flush()
            os.fsync(self._file.fileno())
        finally:
            self._file.close()
        os.replace(self._tmp, self.path)
        with contextlib.suppress(OSError):
            fd = os.open(self.path.parent, os.O_RDONLY)
            os.fsync(fd)
            os.close(fd)


# ---------------------------------------------------------------------------------------------
# One trial from the command line, and which trials of a run to record


class TrialRecorder(FrameBuffer):
    """A `FrameBuffer` that writes its one trial to an MCAP file when closed.

    `suctionbench trial --mcap FILE` makes one with `for_single_trial`, passes it to
    `run_acquisition`, calls `finish(result)` when the trial returns and `close()` in a
    `finally`. Closed without `finish` (an exception, Ctrl-C), it still writes a valid file,
    with the outcome `incomplete`.
    """

    def __init__(self, path: str | Path, record: Any, scene_info: dict[str, Any] | None = None):
        super().__init__(scene_info=scene_info)
        self.path = Path(path)
        self.record_ = record
        self._outcome: dict[str, Any] | None = None
        self._closed = False
        atexit.register(self.close)

    @classmethod
    def for_single_trial(cls, path: str | Path, trial) -> TrialRecorder:
        """A recorder for one `AcquisitionTrial` (its scene rebuilt with `build_scene`)."""
        from suctionbench.harness.trials.acquisition import build_scene

        scene, _hand = build_scene(trial)
        return cls(path, trial, scene_description(scene))

    def finish(self, result) -> None:
        """Keep the trial's outcome: a `TrialResult` or its `to_dict()`."""
        self._outcome = result.to_dict() if hasattr(result, "to_dict") else dict(result)

    def close(self) -> None:
        """Write the MCAP file (idempotent)."""
        if self._closed:
            return
        self._closed = True
        atexit.unregister(self.close)
        outcome = self._outcome or {
            "outcome": "incomplete",
            "success": False,
            "message": "the trial did not finish",
        }
        key = record_key(self.record_)
        with McapLog(self.path, metadata={"trial_key": key}) as log:
            log.write_trial(
                key, self.scene_info, record_columns(self.record_), outcome, self.to_payload()
            )


def select_recorded(
    records: Iterable[Any], mode: str = "default", per_condition: int = 2
) -> set[str]:
    """Keys of the trials to record.

    Args:
        records: the trial records in expansion order.
        mode: `default` — the first `per_condition` records of each (engine, condition);
            `all` and `failures` — every record (`failures` keeps only the frames of trials
            that do not succeed, dropped in the worker); `none` — no record.
        per_condition: trials per (engine, condition) in the default mode.
    """
    if mode not in RECORD_MODES:
        raise ValueError(f"unknown record mode {mode!r}; valid: {', '.join(RECORD_MODES)}")
    records = list(records)
    if mode == "none":
        return set()
    if mode in ("all", "failures"):
        return {record_key(r) for r in records}
    counts: dict[tuple[Any, Any], int] = {}
    keys: set[str] = set()
    for r in records:
        group = (getattr(r, "engine", None), getattr(r, "condition", None))
        if counts.get(group, 0) < per_condition:
            key = record_key(r)
            if key not in keys:
                keys.add(key)
                counts[group] = counts.get(group, 0) + 1
    return keys
