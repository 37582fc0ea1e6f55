"""MCAP logs: Foxglove's SDK schemas, the trial channels, valid files after resume and Ctrl-C."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from google.protobuf.descriptor import FieldDescriptor
from google.protobuf.descriptor_pb2 import FileDescriptorSet
from google.protobuf.message_factory import GetMessages
from google.protobuf.unknown_fields import UnknownFieldSet
from mcap.decoder import DecoderFactory
from mcap.reader import make_reader
from mcap.well_known import MessageEncoding
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory
from test_executors import (
    FAKE_SCENE,
    FakeTrial,
    _mujoco_works,
    fake_records,
    fake_run,
    mujoco_trials,
)

from suctionbench.harness.logs.frames import FrameBuffer, urdf_primitives
from suctionbench.harness.logs.mcap import McapLog, TrialRecorder, select_recorded
from suctionbench.harness.model.geometry import matrix_to_quat
from suctionbench.harness.runs.runner import run_records_to_store
from suctionbench.harness.runs.store import RunStore
from suctionbench.harness.trials.records import record_key

PROTOBUF_TOPICS = {"tf": "foxglove.FrameTransforms", "scene": "foxglove.SceneUpdate"}


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")


class JsonDecoderFactory(DecoderFactory):
    """`json` messages for the `mcap` reader, parsed with `json.loads`."""

    def decoder_for(self, message_encoding, schema):
        return json.loads if message_encoding == MessageEncoding.JSON else None


def log_decoders() -> list[DecoderFactory]:
    """Fresh decoder factories for one reader (mcap-protobuf-support caches by schema id)."""
    return [ProtobufDecoderFactory(), JsonDecoderFactory()]


def read_log(path: Path):
    """(summary, {topic: [decoded messages]}, {topic: schema name}).

    tf and scene are the SDK's protobuf messages (decoded by mcap-protobuf-support from the
    schema's FileDescriptorSet), the rest JSON dicts.
    """
    topics: dict[str, list] = {}
    schemas: dict[str, str] = {}
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=log_decoders())
        summary = reader.get_summary()
        for schema, channel, _message, decoded in reader.iter_decoded_messages():
            topics.setdefault(channel.topic, []).append(decoded)
            schemas[channel.topic] = schema.name
            kind = channel.topic.rsplit("/", 1)[1]
            if kind in PROTOBUF_TOPICS:
                assert schema.name == PROTOBUF_TOPICS[kind]
                assert channel.message_encoding == "protobuf" and schema.encoding == "protobuf"
                assert decoded.DESCRIPTOR.full_name == schema.name
            else:
                assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
                json.loads(schema.data)
    return summary, topics, schemas


def schema_types(data: bytes) -> dict:
    """The message types of a serialized FileDescriptorSet: full name -> protobuf Descriptor."""
    files = FileDescriptorSet.FromString(data).file
    return {name: cls.DESCRIPTOR for name, cls in GetMessages(files).items()}


def descriptors(summary, name: str) -> dict:
    """The message types of the file's schema `name` (its FileDescriptorSet)."""
    (schema,) = [s for s in summary.schemas.values() if s.name == name]
    return schema_types(schema.data)


def sub(message, name: str) -> dict:
    """The sub-message `name` of `message`, which must be set, as {field: value}."""
    assert message.HasField(name), f"{name}: not set"
    value = getattr(message, name)
    return {f.name: getattr(value, f.name) for f in value.DESCRIPTOR.fields}


_TYPES = {FieldDescriptor.CPPTYPE_DOUBLE: float, FieldDescriptor.CPPTYPE_FLOAT: float,
          FieldDescriptor.CPPTYPE_BOOL: bool, FieldDescriptor.CPPTYPE_STRING: str}  # fmt: skip


def _shape(descriptor) -> set:
    return {(f.name, f.number, f.type, f.is_repeated) for f in descriptor.fields}


def conforms(message, types: dict, type_name: str, path="$") -> None:
    """A decoded message has exactly its descriptor's fields (as in the file's schema), nothing
    unknown, every message field set, scalars of their declared type, recursively (what
    `required` checked in the JSON Schemas)."""
    descriptor = types[type_name]
    assert message.DESCRIPTOR.full_name == type_name, path
    assert _shape(message.DESCRIPTOR) == _shape(descriptor), f"{path}: fields differ"
    assert len(UnknownFieldSet(message)) == 0, f"{path}: unknown fields"
    for f in descriptor.fields:
        if f.is_repeated:
            items = list(getattr(message, f.name))
        else:
            assert f.message_type is None or message.HasField(f.name), f"{path}.{f.name}: not set"
            items = [getattr(message, f.name)]
        for i, item in enumerate(items):
            where = f"{path}.{f.name}[{i}]" if f.is_repeated else f"{path}.{f.name}"
            if f.message_type is not None:
                conforms(item, types, f.message_type.full_name, where)
            else:
                kind = bytes if f.type == f.TYPE_BYTES else _TYPES.get(f.cpp_type, int)
                assert isinstance(item, kind), f"{where}: {item!r} is not {kind.__name__}"
                assert kind is bool or not isinstance(item, bool), where


def trial_keys(topics) -> set[str]:
    return {t.split("/")[2] for t in topics}


def test_schemas_are_foxglove_well_known():
    from foxglove.messages import FrameTransforms, SceneUpdate

    tf_schema = FrameTransforms.get_schema()
    scene_schema = SceneUpdate.get_schema()
    assert (tf_schema.name, tf_schema.encoding) == ("foxglove.FrameTransforms", "protobuf")
    assert (scene_schema.name, scene_schema.encoding) == ("foxglove.SceneUpdate", "protobuf")

    def fields(types, name):
        return {f.name for f in types[name].fields}

    tf = schema_types(tf_schema.data)
    assert fields(tf, "foxglove.FrameTransforms") == {"transforms"}
    assert fields(tf, "foxglove.FrameTransform") == {
        "timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"
    }  # fmt: skip
    assert fields(tf, "foxglove.Quaternion") == set("xyzw")
    scene = schema_types(scene_schema.data)
    assert fields(scene, "foxglove.SceneUpdate") == {"deletions", "entities"}
    assert fields(scene, "foxglove.SceneEntity") == {
        "timestamp", "frame_id", "id", "lifetime", "frame_locked", "metadata", "arrows",
        "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models",
    }  # fmt: skip
    assert fields(scene, "foxglove.CylinderPrimitive") == {
        "pose", "size", "bottom_scale", "top_scale", "color"
    }  # fmt: skip
    assert fields(scene, "foxglove.Pose") == {"position", "orientation"}
    assert fields(scene, "foxglove.Color") == set("rgba")


def test_quaternions_from_matrices():
    from suctionbench.harness.model.geometry import quat_about_x, quat_to_matrix

    for angle in (0.0, 0.3, 2.0, 3.1):
        q = quat_about_x(angle)
        assert matrix_to_quat(quat_to_matrix(q)) == pytest.approx(q, abs=1e-12)
    flip = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]  # 180 degrees about x: trace -1
    assert matrix_to_quat(flip) == pytest.approx((0, 1, 0, 0))


def fake_payload(n: int = 3) -> dict:
    """A `FrameBuffer.to_payload()` of `n` samples: palm and one pad, object and plate."""
    return {
        "period_s": 0.02,
        "scene": FAKE_SCENE,
        "link_names": ["palm", "left_rear_p3"],
        "body_names": ["object", "plate"],
        "finger_names": ["left_rear"],
        "t_s": [0.02 * i for i in range(n)],
        "link_position_m": [[[0.0, 0.0, 0.1 + 0.01 * i], [0.03, 0.0, 0.05]] for i in range(n)],
        "link_quat_wxyz": [[[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]] * n,
        "body_position_m": [[[0.0, 0.0, 0.0], [0.0, 0.2, 0.0]]] * n,
        "body_quat_wxyz": [[[1.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]]] * n,
        "suction_n": [[0.5]] * n,
        "gap_m": [[float("inf")]] * n,
        "drag_n": [0.0] * n,
    }


def test_sdk_written_log_decodes_with_its_own_descriptors(tmp_path):
    # written by foxglove-sdk, read by the plain `mcap` reader, decoded by mcap-protobuf-support
    # with the FileDescriptorSet each protobuf schema carries
    path = tmp_path / "sdk.mcap"
    with McapLog(path, metadata={"experiment": "x"}) as log:
        log.write_trial("k", FAKE_SCENE, {"x_m": 0.0}, {"outcome": "missed"}, fake_payload())
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=log_decoders())
        assert reader.get_header().library.startswith("foxglove-sdk-python/0.30.3")
        assert [(m.name, m.metadata) for m in reader.iter_metadata()] == [
            ("suctionbench", {"experiment": "x"})
        ]
        decoded: dict[str, list] = {}
        log_times: dict[str, list] = {}
        for schema, channel, message, value in reader.iter_decoded_messages():
            if channel.message_encoding != "protobuf":
                continue
            assert schema.encoding == "protobuf"
            assert value.DESCRIPTOR.full_name == schema.name
            decoded.setdefault(schema.name, []).append(value)
            log_times.setdefault(channel.topic, []).append(message.log_time)
    assert set(decoded) == {"foxglove.FrameTransforms", "foxglove.SceneUpdate"}
    assert log_times == {"/trial/k/scene": [0], "/trial/k/tf": [0, 20_000_000, 40_000_000]}
    last = decoded["foxglove.FrameTransforms"][-1].transforms
    palm = last[0]
    assert (palm.parent_frame_id, palm.child_frame_id) == ("world", "k/palm")
    assert sub(palm, "translation") == {"x": 0.0, "y": 0.0, "z": pytest.approx(0.12)}
    assert sub(palm, "timestamp") == {"seconds": 0, "nanos": 40_000_000}
    pad = last[1]
    assert sub(pad, "rotation") == {"x": 1.0, "y": 0.0, "z": 0.0, "w": 0.0}  # (w, x, y, z)
    assert [t.child_frame_id for t in last] == ["k/palm", "k/left_rear_p3", "k/object",
                                                "k/plate"]  # fmt: skip
    (scene,) = decoded["foxglove.SceneUpdate"]
    entities = {e.id: e for e in scene.entities}
    assert set(entities) == {"k/palm", "k/object", "k/plate"}  # no primitives: no entity
    palm = entities["k/palm"]
    assert palm.frame_id == "k/palm" and palm.frame_locked is True
    assert sub(palm, "lifetime") == {"seconds": 0, "nanos": 0}
    (cube,) = palm.cubes
    assert sub(cube, "size") == {"x": 0.1, "y": 0.02, "z": 0.08}
    assert cube.HasField("pose") and sub(cube.pose, "position") == {"x": 0.0, "y": -0.01,
                                                                    "z": 0.0}  # fmt: skip
    assert sub(cube, "color")["a"] == 1.0
    (cylinder,) = entities["k/object"].cylinders
    assert cylinder.bottom_scale == cylinder.top_scale == 1.0


def test_independent_logs_keep_their_channels(tmp_path):
    import foxglove
    import foxglove.channel

    before = dict(foxglove.channel._channels_by_id)
    a = McapLog(tmp_path / "a.mcap")
    b = McapLog(tmp_path / "b.mcap")  # open at the same time
    a.write_trial("ka", FAKE_SCENE, {}, {"outcome": "missed"}, fake_payload(2))
    b.write_trial("kb", None, {}, {"outcome": "missed"}, None)
    foxglove.log("/global", {"not": "in the logs"})  # the SDK's global context
    a.close()
    b.close()
    _summary, topics_a, _ = read_log(tmp_path / "a.mcap")
    _summary, topics_b, _ = read_log(tmp_path / "b.mcap")
    assert trial_keys(topics_a) == {"ka"} and trial_keys(topics_b) == {"kb"}
    assert set(topics_b) == {"/trial/kb/inputs", "/trial/kb/outcome"}
    # closed logs let their channels go; only the global channel stays registered
    after = {k: v.topic() for k, v in foxglove.channel._channels_by_id.items() if k not in before}
    assert list(after.values()) == ["/global"]


def test_frame_buffer_samples_every_20_ms_and_pickles():
    import pickle

    _row, payload = fake_run(FakeTrial(x_m=0.02), want_frames=True)
    assert payload["t_s"] == pytest.approx([0.0, 0.02, 0.04, 0.06, 0.08])
    assert payload["link_names"] == ["palm", "left_rear_p3"]
    assert payload["finger_names"] == ["left_rear"]
    assert len(payload["link_position_m"][0]) == 2
    assert pickle.loads(pickle.dumps(payload)) == payload
    assert isinstance(pickle.loads(pickle.dumps(FrameBuffer())), FrameBuffer)


def test_select_recorded():
    records = fake_records(16)
    default = select_recorded(records)
    assert len(default) == 8  # 2 per (engine, condition), 4 groups
    assert record_key(records[0]) in default and record_key(records[-1]) not in default
    assert select_recorded(records, "all") == select_recorded(records, "failures")
    assert len(select_recorded(records, "all")) == 16
    assert select_recorded(records, "none") == set()
    with pytest.raises(ValueError, match="valid: default, all, failures, none"):
        select_recorded(records, "some")


def test_run_log_has_foxglove_channels_and_merges_on_resume(tmp_path):
    records = fake_records(6)
    run_records_to_store("fake", "h", records[:3], fake_run, tmp_path, workers=1, record="all",
                         progress=False)  # fmt: skip
    summary, topics, schemas = read_log(tmp_path / "log.mcap")
    assert summary is not None and summary.statistics.message_count > 0  # properly closed
    key = record_key(records[0])
    assert schemas[f"/trial/{key}/tf"] == "foxglove.FrameTransforms"
    assert schemas[f"/trial/{key}/scene"] == "foxglove.SceneUpdate"
    assert {s.name for s in summary.schemas.values()} >= {
        "foxglove.FrameTransforms", "foxglove.SceneUpdate"
    }  # fmt: skip
    tf = topics[f"/trial/{key}/tf"]
    assert len(tf) == 5
    conforms(tf[0], descriptors(summary, "foxglove.FrameTransforms"), "foxglove.FrameTransforms")
    scene_types = descriptors(summary, "foxglove.SceneUpdate")
    conforms(topics[f"/trial/{key}/scene"][0], scene_types, "foxglove.SceneUpdate")
    names = {t.child_frame_id for t in tf[0].transforms}
    assert names == {f"{key}/palm", f"{key}/left_rear_p3", f"{key}/object", f"{key}/plate"}
    plate = next(t for t in tf[0].transforms if t.child_frame_id == f"{key}/plate")
    assert sub(plate, "translation") == {"x": 0.0, "y": 0.2, "z": 0.0}
    assert {t.parent_frame_id for t in tf[0].transforms} == {"world"}
    assert set(sub(tf[0].transforms[0], "rotation")) == set("xyzw")
    (scene,) = topics[f"/trial/{key}/scene"]
    frames = {e.frame_id: e for e in scene.entities}
    assert sub(frames[f"{key}/palm"].cubes[0], "size") == {"x": 0.1, "y": 0.02, "z": 0.08}
    assert frames[f"{key}/object"].cylinders[0].top_scale == 1.0
    (inputs,) = topics[f"/trial/{key}/inputs"]
    assert inputs["x_m"] == 0.0 and inputs["sub_radius_m"] == 0.03
    (outcome,) = topics[f"/trial/{key}/outcome"]
    assert outcome["outcome"] in ("power_grasp", "missed") and "final_position_m" in outcome
    forces = topics[f"/trial/{key}/forces"]
    assert set(forces[0]) == {"timestamp", "t_s", "suction_n", "gap_m", "drag_n"}
    assert forces[0]["suction_n"] == {"left_rear": 0.5}
    assert forces[0]["gap_m"] == {"left_rear": None}  # inf is not JSON: null

    run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=1, record="all",
                         progress=False)  # fmt: skip
    _summary, topics, _schemas = read_log(tmp_path / "log.mcap")
    assert trial_keys(topics) == {record_key(r) for r in records}
    assert len(topics[f"/trial/{key}/tf"]) == 5  # merged once, not duplicated
    assert not list(tmp_path.glob(".*.tmp"))


def test_failures_mode_logs_only_failed_trials(tmp_path):
    records = fake_records(8) + [FakeTrial(x_m=0.5, fail=True)]
    table = run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=2,
                                 record="failures", progress=False)  # fmt: skip
    failed = set(table.loc[~table["success"].astype(bool), "trial_key"])
    _summary, topics, _schemas = read_log(tmp_path / "log.mcap")
    assert trial_keys(topics) == failed and record_key(records[-1]) in failed
    error_topics = {t for t in topics if t.startswith(f"/trial/{record_key(records[-1])}/")}
    assert {t.rsplit("/", 1)[1] for t in error_topics} == {"inputs", "outcome"}


def test_ctrl_c_leaves_a_closed_log_and_resumes(tmp_path):
    records = fake_records(4)
    records.insert(2, FakeTrial(x_m=0.7, interrupt=True))
    with pytest.raises(KeyboardInterrupt):
        run_records_to_store("fake", "h", records, fake_run, tmp_path, workers=1,
                             record="all", progress=False)  # fmt: skip
    summary, topics, _ = read_log(tmp_path / "log.mcap")
    assert summary is not None
    assert trial_keys(topics) == {record_key(r) for r in records[:2]}
    assert not (tmp_path / "trials.parquet").exists()
    assert len(RunStore(tmp_path, "fake", "h").done_keys()) == 2


def test_mcap_log_close_is_idempotent(tmp_path):
    log = McapLog(tmp_path / "x.mcap")
    log.write_trial("k", None, {"a": 1}, {"outcome": "missed"}, None)
    log.close()
    log.close()
    _summary, topics, _ = read_log(tmp_path / "x.mcap")
    assert set(topics) == {"/trial/k/inputs", "/trial/k/outcome"}
    with pytest.raises(RuntimeError, match="closed"):
        log.write_trial("k2", None, {}, {}, None)


def test_urdf_collision_primitives():
    from suctionbench.harness.model.hand_model import hand_spec

    hand = hand_spec()
    prims = urdf_primitives(hand.urdf_path)
    assert set(prims) == set(hand.link_names)
    assert prims["palm"][0]["kind"] == "box" and len(prims["palm"][0]["size_m"]) == 3
    assert any(prims[link] for link in hand.distal_link_names)


@pytest.mark.skipif(not _mujoco_works(), reason="the MuJoCo adapter is not available")
def test_real_mujoco_trials_logged(tmp_path):
    from suctionbench.harness.runs.runner import acquisition_run_fn
    from suctionbench.harness.trials.acquisition import run_acquisition

    records = mujoco_trials()[2:]  # drag_suction: suction forces are logged
    table = run_records_to_store("mj", "h", records, acquisition_run_fn, tmp_path, workers=1,
                                 progress=False)  # fmt: skip
    summary, topics, schemas = read_log(tmp_path / "log.mcap")
    key = record_key(records[0])
    assert trial_keys(topics) == {record_key(r) for r in records}  # 2 per condition by default
    tf = topics[f"/trial/{key}/tf"]
    assert len(tf) == 13  # 0.25 s at 20 ms
    tf_types = descriptors(summary, "foxglove.FrameTransforms")
    for message in tf:
        conforms(message, tf_types, "foxglove.FrameTransforms")
    scene_types = descriptors(summary, "foxglove.SceneUpdate")
    conforms(topics[f"/trial/{key}/scene"][0], scene_types, "foxglove.SceneUpdate")
    children = {t.child_frame_id for t in tf[0].transforms}
    assert f"{key}/palm" in children and f"{key}/object" in children
    (scene,) = topics[f"/trial/{key}/scene"]
    assert any(e.cubes for e in scene.entities if e.frame_id == f"{key}/palm")
    assert any(e.cylinders for e in scene.entities if e.frame_id == f"{key}/object")
    forces = topics[f"/trial/{key}/forces"]
    assert max(max(f["suction_n"].values()) for f in forces) > 0.0
    assert len(forces[0]["suction_n"]) == 4
    (outcome,) = topics[f"/trial/{key}/outcome"]
    assert outcome["outcome"] == table.iloc[0]["outcome"]

    # one trial from the command line: TrialRecorder, finish(result), close()
    path = tmp_path / "one.mcap"
    recorder = TrialRecorder.for_single_trial(path, records[0])
    try:
        result = run_acquisition(records[0], recorder=recorder)
        recorder.finish(result)
    finally:
        recorder.close()
    recorder.close()
    _summary, one, schemas = read_log(path)
    assert trial_keys(one) == {key}
    assert schemas[f"/trial/{key}/scene"] == "foxglove.SceneUpdate"
    assert one[f"/trial/{key}/outcome"][0]["outcome"] == result.outcome
    assert len(one[f"/trial/{key}/tf"]) == len(tf)
