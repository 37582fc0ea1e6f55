"""MCAP logs of recorded trials that Foxglove opens: transforms, primitives, inputs, forces.

Written with Foxglove's own SDK (`foxglove-sdk`). Each recorded trial, with key `<key>`
(`harness.trials.records.record_key`), has the channels

    /trial/<key>/tf        foxglove.FrameTransforms: world -> every hand link, world -> object
    /trial/<key>/scene     foxglove.SceneUpdate at t = 0: the hand's collision primitives (from
                           the URDF's <collision> elements) and the object's (`BodySpec`)
    /trial/<key>/inputs    JSON: the record's input columns (`record_columns`)
    /trial/<key>/outcome   JSON: the result row, at the end of the trial
    /trial/<key>/forces    JSON per sample: t_s, suction_n and gap_m per finger, drag_n

`tf` and `scene` are the SDK's typed messages (`foxglove.messages`), protobuf-encoded, with the
SDK's well-known schemas (names exactly `foxglove.FrameTransforms` and `foxglove.SceneUpdate`, a
`FileDescriptorSet` each); the other three are JSON, with small project JSON Schemas. Each
`McapLog` logs through its own `foxglove.Context`, so the channels of another open log (or of
the SDK's global context) never reach its file; nothing here starts a WebSocket server. Any
MCAP reader with protobuf support reads it back (the tests use `mcap` + mcap-protobuf-support).

Frames are named `<key>/<link>` and `<key>/object` under the shared parent `world`: Foxglove
merges the transforms of every topic into one tree, so trials in one file need their own frame
names (toggle a trial's topics in the 3D panel to see it alone). Log times are simulated times,
so every trial of a file starts at 0.

Samples are taken every 20 ms of simulated time by a `FrameBuffer` (`harness.logs.frames`, the
recorder that `harness.trials.acquisition.run_acquisition` calls each step); it keeps plain
lists, so workers return it pickled and only the main process writes the file.

The file is always valid: `McapLog` writes to a temporary file next to its path and moves it into
place when closed (context manager, `close()`, or at interpreter exit, so Ctrl-C still closes it
properly). A process killed with `kill -9` leaves the earlier `log.mcap` untouched and a
temporary `.log.mcap.*.tmp`, which the store removes when the run finishes (its trials' results
are kept; only their frames are lost). A resumed run copies the earlier log's trials into the new
one (`merge_from`: read with the `mcap` reader, re-logged byte for byte on channels with the
same topics, schemas and log times), so `log.mcap` holds every recorded trial of the run.
"""

from __future__ import annotations

import atexit
import contextlib
import json
import math
import os
import sys
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import foxglove
import foxglove.channel
from foxglove.channels import FrameTransformsChannel, SceneUpdateChannel
from foxglove.mcap import MCAPWriteOptions
from foxglove.messages import (
    Color,
    CubePrimitive,
    CylinderPrimitive,
    Duration,
    FrameTransform,
    FrameTransforms,
    Pose,
    Quaternion,
    SceneEntity,
    SceneUpdate,
    SpherePrimitive,
    Timestamp,
    Vector3,
)

from suctionbench.harness._files import readable_mode
from suctionbench.harness.logs.frames import FrameBuffer, scene_description
from suctionbench.harness.trials.records import record_columns, record_key, to_jsonable

RECORD_MODES = ("default", "all", "failures", "none")
WORLD_FRAME = "world"
TOPICS = ("tf", "scene", "inputs", "outcome", "forces")

# The project's own channels (JSON). The SDK names a JSON Schema after its "title".
_TIME_SCHEMA = {
    "type": "object",
    "title": "time",
    "properties": {
        "sec": {"type": "integer", "minimum": 0},
        "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999},
    },
    "description": "Simulated time of the sample",
}
JSON_SCHEMAS: dict[str, dict[str, Any]] = {
    "inputs": {"title": "suctionbench.TrialInputs", "type": "object"},
    "outcome": {"title": "suctionbench.TrialOutcome", "type": "object"},
    "forces": {
        "title": "suctionbench.Forces",
        "type": "object",
        "properties": {
            "timestamp": _TIME_SCHEMA,
            "t_s": {"type": "number", "description": "Simulated time (s)"},
            "suction_n": {"type": "object", "description": "Suction force per finger (N)"},
            "gap_m": {"type": "object", "description": "Orifice-to-surface gap per finger (m)"},
            "drag_n": {"type": "number", "description": "Drag force magnitude on the object (N)"},
        },
    },
}

# ---------------------------------------------------------------------------------------------
# Messages (the SDK's typed Foxglove messages)


def _ns(t_s: float) -> int:
    return max(0, int(round(t_s * 1e9)))


def _timestamp(t_s: float) -> Timestamp:
    ns = _ns(t_s)
    return Timestamp(ns // 1_000_000_000, ns % 1_000_000_000)


def _vector3(v) -> Vector3:
    return Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _quaternion(q_wxyz) -> Quaternion:
    return Quaternion(x=float(q_wxyz[1]), y=float(q_wxyz[2]), z=float(q_wxyz[3]),
                      w=float(q_wxyz[0]))  # fmt: skip


_HAND_COLOR = Color(r=0.55, g=0.65, b=0.8, a=1.0)
_PAD_COLOR = Color(r=0.25, g=0.35, b=0.6, a=1.0)
_OBJECT_COLOR = Color(r=0.95, g=0.55, b=0.15, a=0.8)


def _entity(frame_id: str, entity_id: str, prims: list[dict[str, Any]], color) -> SceneEntity:
    cubes, spheres, cylinders = [], [], []
    for p in prims:
        pose = Pose(position=_vector3(p["position_m"]), orientation=_quaternion(p["quat_wxyz"]))
        size = _vector3(p["size_m"])
        if p["kind"] == "box":
            cubes.append(CubePrimitive(pose=pose, size=size, color=color))
        elif p["kind"] == "sphere":
            spheres.append(SpherePrimitive(pose=pose, size=size, color=color))
        elif p["kind"] == "cylinder":
            cylinders.append(
                CylinderPrimitive(pose=pose, size=size, bottom_scale=1.0, top_scale=1.0,
                                  color=color)  # fmt: skip
            )
    return SceneEntity(
        timestamp=_timestamp(0.0),
        frame_id=frame_id,
        id=entity_id,
        lifetime=Duration(0, 0),  # never removed
        frame_locked=True,
        cubes=cubes,
        spheres=spheres,
        cylinders=cylinders,
    )


def scene_update(key: str, scene_info: dict[str, Any]) -> SceneUpdate:
    """The `foxglove.SceneUpdate` of one trial: hand links' and bodies' primitives."""
    entities = []
    for link, prims in scene_info.get("links", {}).items():
        if prims:
            color = _PAD_COLOR if link.endswith(("_p3", "_pad")) else _HAND_COLOR
            entities.append(_entity(f"{key}/{link}", f"{key}/{link}", prims, color))
    for body, prims in scene_info.get("bodies", {}).items():
        if prims:
            entities.append(_entity(f"{key}/{body}", f"{key}/{body}", prims, _OBJECT_COLOR))
    return SceneUpdate(entities=entities)


def frame_transforms(key: str, payload: dict[str, Any], i: int) -> FrameTransforms:
    """The `foxglove.FrameTransforms` of sample `i` of a payload: world -> links and bodies."""
    stamp = _timestamp(payload["t_s"][i])
    names = [*payload["link_names"], *payload["body_names"]]
    positions = [*payload["link_position_m"][i], *payload["body_position_m"][i]]
    quats = [*payload["link_quat_wxyz"][i], *payload["body_quat_wxyz"][i]]
    return FrameTransforms(
        transforms=[
            FrameTransform(
                timestamp=stamp,
                parent_frame_id=WORLD_FRAME,
                child_frame_id=f"{key}/{name}",
                translation=_vector3(p),
                rotation=_quaternion(q),
            )
            for name, p, q in zip(names, positions, quats, strict=True)
        ]
    )


def _forces(payload: dict[str, Any], i: int) -> dict[str, Any]:
    t = payload["t_s"][i]
    ns = _ns(t)
    fingers = payload.get("finger_names") or []
    return {
        "timestamp": {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000},
        "t_s": t,
        "suction_n": dict(zip(fingers, payload["suction_n"][i], strict=False)),
        "gap_m": dict(zip(fingers, payload["gap_m"][i], strict=False)),
        "drag_n": payload["drag_n"][i],
    }


def _dumps(message: Any) -> bytes:
    """Compact JSON; non-finite floats become null (`to_jsonable`)."""
    return json.dumps(to_jsonable(message), separators=(",", ":"), allow_nan=False).encode()


# ---------------------------------------------------------------------------------------------
# Writing (main process only)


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
        self.path = Path(path)
        self.merge_from = Path(merge_from) if merge_from is not None else None
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(
            dir=self.path.parent, prefix=f".{self.path.name}.", suffix=".tmp"
        )
        os.close(fd)
        os.chmod(tmp, readable_mode())
        self._tmp = Path(tmp)
        # A context of its own: channels of other open logs, or of the SDK's global context,
        # never reach this file.
        self._context = foxglove.Context()
        try:
            self._writer = foxglove.open_mcap(
                self._tmp,
                allow_overwrite=True,  # the empty file mkstemp made
                context=self._context,
                writer_options=MCAPWriteOptions(profile=""),
            )
        except BaseException:
            self._tmp.unlink(missing_ok=True)
            raise
        self._channels: list[Any] = []
        self.trial_keys: list[str] = []
        self._closed = False
        if metadata:
            self._writer.write_metadata(
                "suctionbench", {str(k): str(v) for k, v in metadata.items()}
            )
        atexit.register(self.close)

    def __enter__(self) -> McapLog:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _channel(self, topic: str, kind: str):
        if kind == "tf":
            channel = FrameTransformsChannel(topic, context=self._context)
        elif kind == "scene":
            channel = SceneUpdateChannel(topic, context=self._context)
        else:
            channel = foxglove.Channel(topic, schema=JSON_SCHEMAS[kind], context=self._context)
        self._channels.append(channel)
        return channel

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
        times = list(payload["t_s"]) if payload else []
        t_end = times[-1] if times else float(outcome.get("sim_time_s") or 0.0)
        if not (isinstance(t_end, float) and math.isfinite(t_end)):
            t_end = 0.0
        inputs_channel = self._channel(f"{prefix}/inputs", "inputs")
        inputs_channel.log(_dumps({"trial_key": key, **inputs}), log_time=0)
        if scene_info:
            self._channel(f"{prefix}/scene", "scene").log(
                scene_update(key, scene_info), log_time=0
            )
        if times:
            tf = self._channel(f"{prefix}/tf", "tf")
            forces = self._channel(f"{prefix}/forces", "forces")
            for i, t in enumerate(times):
                tf.log(frame_transforms(key, payload, i), log_time=_ns(t))
                forces.log(_dumps(_forces(payload, i)), log_time=_ns(t))
        outcome_channel = self._channel(f"{prefix}/outcome", "outcome")
        outcome_channel.log(_dumps({"trial_key": key, **outcome}), log_time=_ns(t_end))

    def _merge(self) -> None:
        """Re-log every message of `merge_from` that is not of a trial written here."""
        from mcap.reader import make_reader

        source = self.merge_from
        if source is None or not source.is_file():
            return
        ours = {f"/trial/{k}/" for k in self.trial_keys}
        channels: dict[int, Any] = {}
        try:
            with open(source, "rb") as f:
                reader = make_reader(f)
                for schema, channel, message in reader.iter_messages(log_time_order=False):
                    if any(channel.topic.startswith(p) for p in ours):
                        continue
                    if channel.id not in channels:
                        channels[channel.id] = self._raw_channel(schema, channel)
                    if channels[channel.id] is not None:
                        channels[channel.id].log(message.data, log_time=message.log_time)
        except Exception as exc:  # a damaged earlier log must not lose this one
            print(f"suctionbench: warning: not merging {source}: {exc}", file=sys.stderr)

    def _raw_channel(self, schema, channel) -> foxglove.Channel | None:
        """A channel that logs already-encoded messages like `channel` (None: not copyable)."""
        sdk_schema = None
        if schema is not None:
            sdk_schema = foxglove.Schema(name=schema.name, encoding=schema.encoding,
                                         data=bytes(schema.data))  # fmt: skip
        elif channel.message_encoding != "json":  # the SDK wants a schema for other encodings
            print(f"suctionbench: warning: not merging {channel.topic}: no schema",
                  file=sys.stderr)  # fmt: skip
            return None
        raw = foxglove.Channel(
            channel.topic,
            schema=sdk_schema,
            message_encoding=channel.message_encoding,
            context=self._context,
            metadata=dict(channel.metadata) or None,
        )
        self._channels.append(raw)
        return raw

    def close(self) -> None:
        """Copy the merged log's trials, finish the file, move it into place (idempotent)."""
        if self._closed:
            return
        self._closed = True
        atexit.unregister(self.close)
        try:
            self._merge()
        finally:
            self._writer.close()
            _release(self._channels)
            self._channels = []
        fd = os.open(self._tmp, os.O_RDWR)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(self._tmp, self.path)
        with contextlib.suppress(OSError):
            fd = os.open(self.path.parent, os.O_RDONLY)
            os.fsync(fd)
            os.close(fd)


def _release(channels: Iterable[Any]) -> None:
    """Close a finished log's channels and let them go.

    The SDK keeps every `foxglove.Channel` in a module-level registry
    (`foxglove.channel._channels_by_id`, for `foxglove.log`); without this, a process that
    writes many logs (reproduce, resumed runs) would hold every trial's channels and schemas.
    """
    registry = getattr(foxglove.channel, "_channels_by_id", {})
    for channel in channels:
        channel.close()
        if registry.get(channel.id()) is channel:
            del registry[channel.id()]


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
