"""Experiment files: every shipped one validates; bad input gives one line, exit 2, no output."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from suctionbench.harness.cli import main
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.catalogue import DIAGNOSTIC_EXPERIMENTS, PAPER_EXPERIMENTS
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import load_experiment

SHIPPED = sorted(EXPERIMENTS_DIR.glob("*.yaml")) + sorted(EXPERIMENTS_DIR.glob("examples/*.yaml"))
GOOD = (EXPERIMENTS_DIR / "pvc_tube_grid.yaml").read_text()


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_every_shipped_experiment_validates(path, capsys):
    assert main(["validate", str(path)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == f"{path}: ok"
    assert [line.split(":")[0] for line in lines[1:]] == [
        f"  --profile {p}" for p in ("quick", "ci", "paper")
    ]
    assert all(" trials" in line for line in lines[1:])  # the trial count per engine


def test_tilted_sweep_covers_the_full_x_range_unmirrored():
    # the hand's half turn about y maps +5 deg at -x onto -5 deg at +x: nothing to mirror
    for profile in (None, "quick", "ci"):
        grid = load_experiment(EXPERIMENTS_DIR / "tilt_5deg.yaml", profile).sweep.grid
        assert not grid.mirror_x
        assert grid.x_m.start == -grid.x_m.stop


def test_every_paper_experiment_is_shipped():
    shipped = {p.stem for p in EXPERIMENTS_DIR.glob("*.yaml")}
    assert shipped == set(PAPER_EXPERIMENTS) | set(DIAGNOSTIC_EXPERIMENTS)
    assert not set(DIAGNOSTIC_EXPERIMENTS) & set(PAPER_EXPERIMENTS)


BAD = {
    "missing": (None, "no such file"),
    "empty": ("", "empty file"),
    "not_yaml": ("a: [1, 2\n", "not valid YAML"),
    "code_tag": ('!!python/object/apply:os.system ["touch pwned"]\n', "tag not allowed"),
    "unknown_key": (
        GOOD.replace("kind: acquisition", "kind: acquisition\ncolour: red"),
        "colour: unknown key",
    ),
    "negative_mass": (
        GOOD.replace("mass_kg: 0.110", "mass_kg: -0.110"),
        "object.mass_kg: Input should be greater than 0",
    ),
    "string_number": (
        GOOD.replace("step: 0.005}", 'step: "five"}', 1),
        "sweep.grid.x_m.step: input should be a valid number, got str 'five'",
    ),
    "unknown_engine": (
        GOOD.replace("engines: [mujoco, pybullet, dart, klampt]", "engines: [gazebo]"),
        "engines: unknown engine 'gazebo'",
    ),
    "mirror_with_tilt": (
        GOOD.replace("  rays: {", "  tilt_deg: [0.0, 5.0]\n  rays: {", 1),
        "sweep.grid.mirror_x: a tilt of 5 deg at -x is a tilt of -5 deg at +x",
    ),
    "key_given_twice": (
        GOOD.replace("timing:", "engines: [mujoco]\ntiming:", 1),
        "engines: given twice in one mapping (first on line 8); only one of them would be read",
    ),
    "nested_key_given_twice": (
        GOOD.replace("    mirror_x: true", "    mirror_x: true\n    mirror_x: false", 1),
        "sweep.grid.mirror_x: given twice in one mapping",
    ),
    "unknown_hand_argument": (
        GOOD.replace("timing:", "hand: {args: {finger_width_m: 0.02}}\ntiming:", 1),
        "hand.args: unknown hand argument 'finger_width_m'; valid: finger_length_m,",
    ),
    "hand_argument_not_a_number": (
        GOOD.replace("timing:", "hand: {args: {pad_width_m: wide}}\ntiming:", 1),
        "hand.args: hand argument 'pad_width_m' must be a finite number, got 'wide'",
    ),
    "unknown_mechanics_field": (
        GOOD.replace("timing:", "hand: {mechanics: {preload_n: 0.01}}\ntiming:", 1),
        "hand.mechanics: unknown hand mechanics field 'preload_n'; valid: closing_time_s,",
    ),
    "mechanics_list_of_the_wrong_length": (
        GOOD.replace("timing:", "hand: {mechanics: {preload_nm: [0.01, 0.02]}}\ntiming:", 1),
        "hand.mechanics: hand mechanics 'preload_nm' takes a list of 3 numbers",
    ),
    "field_with_no_effect": (
        GOOD.replace("hold_time_s: 0.5}", "hold_time_s: 0.5, ramp_rate_ns: 3.0}"),
        "timing.ramp_rate_ns: has no effect on an experiment of kind acquisition",
    ),
}


@pytest.mark.parametrize("case", BAD)
def test_bad_input_is_one_clear_line_exit_2_and_writes_nothing(case, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text, expected = BAD[case]
    path = tmp_path / f"{case}.yaml"
    if text is not None:
        path.write_text(text)
    before = sorted(p.name for p in tmp_path.rglob("*"))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith(f"{path}:")
    assert expected in err[0]
    assert "Traceback" not in err[0]
    assert sorted(p.name for p in tmp_path.rglob("*")) == before
    assert not (tmp_path / "pwned").exists()


def test_error_names_the_line_of_the_field(tmp_path, capsys):
    path = tmp_path / "neg.yaml"
    path.write_text(BAD["negative_mass"][0])
    main(["validate", str(path)])
    line = next(i + 1 for i, t in enumerate(path.read_text().splitlines()) if "mass_kg" in t)
    assert capsys.readouterr().err.startswith(f"{path}:{line}: ")


def test_schema_command_prints_the_json_schema(capsys):
    assert main(["schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert schema["additionalProperties"] is False
    assert "mass_kg" in json.dumps(schema)


def test_profiles_change_the_sweep_and_the_hash():
    quick = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "quick")
    paper = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "paper")
    assert paper.sweep.grid.x_m.step == 0.005 and quick.sweep.grid.x_m.step == 0.04
    # The quick profile samples a fixed 4 cm grid; the paper profile searches the boundary.
    assert quick.sweep.grid.refine is None and paper.sweep.grid.refine is not None
    assert quick.content_hash() != paper.content_hash()
    # The dense 5 mm grid the search refines to: x in [0, 0.14] mirrored (29 columns; the
    # search grows past it where a region reaches its edge), y in [0, 0.12] (25 rows), 3
    # conditions.
    assert len(expand(paper, engines=["mujoco"])) == 29 * 25 * 3


def test_expansion_is_pure_and_ordered():
    exp = load_experiment(EXPERIMENTS_DIR / "pump_sweep.yaml", "quick")
    a, b = expand(exp), expand(exp)
    assert a == b and len({hash(r) for r in a}) == len(a)
    # drag rows exist at pump scale 1 only: the baseline of every scale.
    assert {r.pump_scale for r in a if r.condition == "drag"} == {1.0}


def test_example_experiment_runs_unchanged(tmp_path):
    exp = load_experiment(Path(EXPERIMENTS_DIR / "examples/light_sphere.yaml"), "ci")
    records = expand(exp, engines=["mujoco"])
    assert records and all(r.object.shape == "sphere" for r in records)


HAND = (EXPERIMENTS_DIR / "triangle_pinch_hand.yaml").read_text()
FIXTURE = (EXPERIMENTS_DIR / "triangle_pinch.yaml").read_text()


def _validate_error(tmp_path, capsys, text: str) -> str:
    path = tmp_path / "exp.yaml"
    path.write_text(text)
    assert main(["validate", str(path)]) == 2
    return capsys.readouterr().err.strip()


def test_a_pinch_rig_defaults_to_the_fixture_and_the_hand_is_an_option():
    fixture = load_experiment(EXPERIMENTS_DIR / "triangle_pinch.yaml", "ci")
    assert fixture.rig == "fixture"
    records = expand(fixture, engines=["mujoco"])
    assert {type(r).__name__ for r in records} == {"PinchTrial"}
    # the default rig stays out of the hash: the fixture's hash, and its resumable runs, are
    # those of before the field (dump without `rig`)
    dump = fixture.model_dump(mode="json")
    assert dump.pop("rig") == "fixture"
    # (and without the unused options that came after it, as
    # tests/harness/test_rounds.py's hash test checks for the acquisition ones)
    assert dump.pop("contact") == "default" and dump["sweep"].pop("rays") is None
    assert dump["hand"].pop("skin") is False
    for key in ("solver", "normal_force_n", "surfaces", "skin_stiffness_n_per_m"):
        assert dump["sweep"].pop(key) is None
    text = json.dumps(dump, sort_keys=True)
    assert fixture.content_hash() == hashlib.sha256(text.encode()).hexdigest()[:16]
    hand = load_experiment(EXPERIMENTS_DIR / "triangle_pinch_hand.yaml", "ci")
    assert hand.rig == "hand" and hand.object.side_length_m is None
    records = expand(hand, engines=["mujoco"])
    assert {type(r).__name__ for r in records} == {"HandPinchTrial"}
    # ci: 5 angles x 2 conditions x dynamic μ only
    assert len(records) == 10
    assert sorted({r.vertex_angle_deg for r in records}) == [8.0, 11.0, 12.0, 16.0, 18.0]
    assert {(r.length_m, r.actuator_limit_n, r.ramp_rate_ns) for r in records} == {
        (0.03, 5.5, 2.0)
    }


@pytest.mark.parametrize(
    "text,expected",
    [
        (
            HAND.replace("length_m: 0.03,", "length_m: 0.03, side_length_m: 0.06,"),
            "object.side_length_m: the hand pinch sizes its prism",
        ),
        (
            HAND.replace("length_m: 0.03,", "length_m: 0.03, mass_kg: 0.03,"),
            "object.mass_kg: the hand pinch sizes its prism",
        ),
        (
            HAND.replace("[4, 6, 8,", "[4, 6, 8, 25,"),
            "the hand pinch takes angles in (0, 19.13] deg",
        ),
        (
            FIXTURE.replace("side_length_m: 0.06, ", ""),
            "object.side_length_m: the fixture pinch needs the prism's side",
        ),
        (FIXTURE.replace("mass_kg: 0.03, ", ""), "object.mass_kg is required"),
        (GOOD.replace("kind: acquisition", "kind: acquisition\nrig: hand"), "rig: has no effect"),
        (HAND.replace("rig: hand", "rig: glove"), "rig: Input should be 'fixture' or 'hand'"),
    ],
    ids=["hand-side", "hand-mass", "hand-angle", "fixture-side", "fixture-mass", "rig-kind", "rig"],
)
def test_each_rig_takes_its_own_object_fields(text, expected, tmp_path, capsys):
    assert expected in _validate_error(tmp_path, capsys, text)
