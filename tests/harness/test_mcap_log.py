"""MCAP logs: Foxglove's schemas, the trial channels, valid files after resume and Ctrl-C."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from mcap.reader import make_reader
from test_executors import (
    FakeTrial,
    _mujoco_works,
    fake_records,
    fake_run,
    mujoco_trials,
)

from suctionbench.harness.logs.mcap import (
    FRAME_TRANSFORMS_SCHEMA,
    SCENE_UPDATE_SCHEMA,
    FrameBuffer,
    McapLog,
    TrialRecorder,
    matrix_to_quat_wxyz,
    select_recorded,
    urdf_primitives,
)
from suctionbench.harness.runs.runner import run_records_to_store
from suctionbench.harness.runs.store import RunStore
from suctionbench.harness.trials.records import record_key


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setenv("SUCTIONBENCH_GIT", "0")


def read_log(path: Path):
    """(summary, {topic: [decoded JSON messages]}, {topic: schema name})."""
    topics: dict[str, list] = {}
    schemas: dict[str, str] = {}
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        for schema, channel, message in reader.iter_messages():
            topics.setdefault(channel.topic, []).append(json.loads(message.data))
            schemas[channel.topic] = schema.name
            assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
            json.loads(schema.data)
    return summary, topics, schemas


_TYPES = {"number": (int, float), "integer": int, "string": str, "boolean": bool,
          "array": list, "object": dict}  # fmt: skip


def conforms(value, schema, path="$") -> None:
    """A small JSON Schema check: types, required keys, array items, recursively."""
    kind = schema.get("type")
    if kind is not None:
        assert isinstance(value, _TYPES[kind]), f"{path}: {value!r} is not {kind}"
        assert kind in ("boolean", "object", "array", "string") or not isinstance(value, bool)
    if "oneOf" in schema:
        assert value in [c["const"] for c in schema["oneOf"]], path
    if isinstance(value, dict):
        for key in schema.get("required", []):
            assert key in value, f"{path}: missing {key}"
        for key, item in value.items():
            assert key in schema.get("properties", {}), f"{path}: unknown field {key}"
            conforms(item, schema["properties"][key], f"{path}.{key}")
    if isinstance(value, list) and "items" in schema:
        for i, item in enumerate(value):
            conforms(item, schema["items"], f"{path}[{i}]")


def trial_keys(topics) -> set[str]:
    return {t.split("/")[2] for t in topics}


def test_schemas_are_foxglove_well_known():
    assert FRAME_TRANSFORMS_SCHEMA["title"] == "foxglove.FrameTransforms"
    item = FRAME_TRANSFORMS_SCHEMA["properties"]["transforms"]["items"]
    assert set(item["properties"]) == {
        "timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"
    }  # fmt: skip
    assert set(item["properties"]["rotation"]["properties"]) == set("xyzw")
    entity = SCENE_UPDATE_SCHEMA["properties"]["entities"]["items"]
    assert set(entity["required"]) == {
        "timestamp", "frame_id", "id", "lifetime", "frame_locked", "metadata", "arrows",
        "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models",
    }  # fmt: skip
    cylinder = entity["properties"]["cylinders"]["items"]
    assert set(cylinder["required"]) == {"pose", "size", "bottom_scale", "top_scale", "color"}
    cube = entity["properties"]["cubes"]["items"]
    assert set(cube["properties"]["pose"]["properties"]) == {"position", "orientation"}
    assert set(cube["properties"]["color"]["required"]) == set("rgba")


def test_quaternions_from_matrices():
    from suctionbench.harness.model.geometry import quat_about_x, quat_to_matrix

    for angle in (0.0, 0.3, 2.0, 3.1):
        q = quat_about_x(angle)
        assert matrix_to_quat_wxyz(quat_to_matrix(q)) == pytest.approx(q, abs=1e-12)
    flip = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]  # 180 degrees about x: trace -1
    assert matrix_to_quat_wxyz(flip) == pytest.approx([0, 1, 0, 0])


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
    conforms(tf[0], FRAME_TRANSFORMS_SCHEMA)
    conforms(topics[f"/trial/{key}/scene"][0], SCENE_UPDATE_SCHEMA)
    names = {t["child_frame_id"] for t in tf[0]["transforms"]}
    assert names == {f"{key}/palm", f"{key}/left_rear_p3", f"{key}/object", f"{key}/plate"}
    plate = next(t for t in tf[0]["transforms"] if t["child_frame_id"] == f"{key}/plate")
    assert plate["translation"] == {"x": 0.0, "y": 0.2, "z": 0.0}
    assert {t["parent_frame_id"] for t in tf[0]["transforms"]} == {"world"}
    assert set(tf[0]["transforms"][0]["rotation"]) == set("xyzw")
    (scene,) = topics[f"/trial/{key}/scene"]
    frames = {e["frame_id"]: e for e in scene["entities"]}
    assert frames[f"{key}/palm"]["cubes"][0]["size"] == {"x": 0.1, "y": 0.02, "z": 0.08}
    assert frames[f"{key}/object"]["cylinders"][0]["top_scale"] == 1.0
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
    for message in tf:
        conforms(message, FRAME_TRANSFORMS_SCHEMA)
    conforms(topics[f"/trial/{key}/scene"][0], SCENE_UPDATE_SCHEMA)
    children = {t["child_frame_id"] for t in tf[0]["transforms"]}
    assert f"{key}/palm" in children and f"{key}/object" in children
    (scene,) = topics[f"/trial/{key}/scene"]
    assert any(e["cubes"] for e in scene["entities"] if e["frame_id"] == f"{key}/palm")
    assert any(e["cylinders"] for e in scene["entities"] if e["frame_id"] == f"{key}/object")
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
