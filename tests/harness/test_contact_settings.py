"""Contact settings as named solver settings (issue 13): validated per engine by the schema,
sweepable with `sweep.solver`, selectable as `contact: matched` / `--contact matched`, recorded
in every row."""

from __future__ import annotations

import json
import math

import pytest

from suctionbench.adapters import make_adapter
from suctionbench.adapters.contact_profiles import contact_settings
from suctionbench.harness.cli import main
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand, run_record
from suctionbench.harness.runs.schema import ExperimentError, load_experiment
from suctionbench.harness.trials.records import result_columns

PROBE = (EXPERIMENTS_DIR / "contact_compliance.yaml").read_text()


def _write(tmp_path, text: str):
    path = tmp_path / "exp.yaml"
    path.write_text(text)
    return path


def test_unknown_solver_setting_is_a_schema_error_naming_the_valid_ones(tmp_path):
    path = _write(tmp_path, PROBE + "solver:\n  pybullet:\n    contact_erp: 0.2\n")
    with pytest.raises(ExperimentError) as err:
        load_experiment(path)
    text = str(err.value)
    assert "solver: unknown pybullet solver setting(s) 'contact_erp'" in text
    assert "valid: num_solver_iterations, " in text
    assert "contact_stiffness_n_per_m, contact_damping_ns_per_m" in text
    assert text.startswith(f"{path}:")


def test_unknown_solver_setting_exits_2_with_one_line(tmp_path, capsys):
    path = _write(tmp_path, PROBE + "solver:\n  dart:\n    erp: 0.2\n")
    assert main(["run", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    line = err[0]
    assert line.startswith(f"suctionbench: error: {path}:")
    assert "solver: unknown dart solver setting(s) 'erp'" in line
    assert "valid: collision_detector, lcp_solver, split_impulse" in line


def test_unknown_swept_solver_setting_exits_2(tmp_path, capsys):
    text = PROBE.replace(
        "  surfaces: [plate, tube]\n",
        "  surfaces: [plate, tube]\n  solver:\n    klampt: {stiffness: [1.0e5]}\n",
    )
    path = _write(tmp_path, text)
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr()
    assert "sweep.solver: unknown klampt solver setting(s) 'stiffness'" in err.out + err.err


def test_solver_sweep_is_a_per_engine_product(tmp_path):
    text = PROBE.replace(
        "  surfaces: [plate, tube]\n",
        "  surfaces: [plate]\n  solver:\n    mujoco:\n      contact_solref: [[0.01, 1.0], "
        "[0.02, 1.0]]\n      iterations: [50, 100, 200]\n",
    ).replace("engines: [mujoco, pybullet, dart, klampt]", "engines: [mujoco, pybullet]")
    exp = load_experiment(_write(tmp_path, text), "ci")
    records = expand(exp)
    mujoco = [r for r in records if r.engine == "mujoco"]
    assert len(mujoco) == 6  # 2 solref x 3 iterations, one force, one surface
    assert len([r for r in records if r.engine == "pybullet"]) == 1
    points = {(dict(r.solver)["contact_solref"], dict(r.solver)["iterations"]) for r in mujoco}
    assert points == {(s, i) for s in ((0.01, 1.0), (0.02, 1.0)) for i in (50, 100, 200)}


def test_matched_contact_reaches_every_engines_records(tmp_path):
    exp = load_experiment(_write(tmp_path, PROBE + "contact: matched\n"), "ci")
    solver = {r.engine: dict(r.solver) for r in expand(exp)}
    assert solver["mujoco"]["contact_solref"] == (0.0053, 1.0)
    assert solver["pybullet"]["contact_stiffness_n_per_m"] == 2.5e4
    assert solver["dart"] == {} and solver["klampt"] == {}
    # the experiment's own solver: wins over the profile's
    text = PROBE + "contact: matched\nsolver:\n  mujoco: {contact_solref: [0.01, 1.0]}\n"
    exp = load_experiment(_write(tmp_path, text), "ci")
    mujoco = next(dict(r.solver) for r in expand(exp) if r.engine == "mujoco")
    assert mujoco["contact_solref"] == (0.01, 1.0)
    assert mujoco["contact_solimp"] == (0.99, 0.99, 0.001, 0.5, 2.0)


def test_unknown_contact_profile_names_the_valid_ones():
    with pytest.raises(ValueError, match="valid: default, matched"):
        contact_settings("soft", "mujoco")


@pytest.mark.parametrize(
    ("engine", "keys"),
    [
        ("mujoco", ("contact_solref", "contact_solimp")),
        ("pybullet", ("contact_stiffness_n_per_m", "contact_damping_ns_per_m")),
        ("klampt", ("collision_padding_m", "preshrink", "contact_stiffness_n_per_m")),
        ("dart", ("split_impulse",)),
    ],
)
def test_contact_settings_are_recorded_in_every_row(engine, keys, tmp_path):
    exp = load_experiment(_write(tmp_path, PROBE), "ci")
    record = next(r for r in expand(exp) if r.engine == engine)
    row, _ = run_record(record)
    settings = json.loads(result_columns(row)["solver_settings_json"])
    for key in keys:
        assert key in settings


def test_contact_defaults_are_the_engines_rigid_or_soft_contacts():
    assert make_adapter("pybullet").solver_settings()["contact_stiffness_n_per_m"] is None
    klampt = make_adapter("klampt").solver_settings()
    assert klampt["contact_stiffness_n_per_m"] == math.inf
    assert klampt["contact_damping_ns_per_m"] == math.inf
    assert make_adapter("mujoco").solver_settings()["contact_solref"] == (0.02, 1.0)


def test_pybullet_contact_stiffness_and_damping_go_together():
    with pytest.raises(ValueError, match="set together"):
        make_adapter("pybullet", {"contact_stiffness_n_per_m": 1e5})
    with pytest.raises(ValueError, match="must be > 0"):
        make_adapter(
            "pybullet", {"contact_stiffness_n_per_m": 0.0, "contact_damping_ns_per_m": 1.0}
        )


def test_a_solver_sweep_on_a_pooled_kind_is_rejected_naming_the_points(tmp_path, capsys):
    # An acquisition's regions pool all of an engine's trials: two solver points would be
    # scored as one region, so the schema refuses them (exit 2, one line).
    text = (EXPERIMENTS_DIR / "pvc_tube_grid.yaml").read_text().replace(
        "  rays: {", "  solver:\n    mujoco: {iterations: [50, 100]}\n  rays: {", 1
    )
    path = _write(tmp_path, text)
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert "sweep.solver: the metrics of acquisition experiments pool" in err[0]
    assert "(2 for mujoco)" in err[0]


def _pvc_without_solver(tmp_path, extra: str = "") -> object:
    text = (EXPERIMENTS_DIR / "pvc_tube_grid.yaml").read_text()
    head, rest = text.split("\nsolver:\n", 1)
    rest = rest.split("\n", 1)[1]  # the shipped file's `  dart: {lcp_solver: nsgs}` line
    return load_experiment(_write(tmp_path, head + "\n" + rest + extra), profile="ci")


def test_a_users_grasp_experiment_runs_dart_on_the_harnesss_grasp_solver(tmp_path):
    dart = [r for r in expand(_pvc_without_solver(tmp_path)) if r.engine == "dart"]
    assert dart and {dict(r.solver).get("lcp_solver") for r in dart} == {"nsgs"}
    shipped = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", profile="ci")
    assert [r.solver for r in expand(shipped) if r.engine == "dart"] == [r.solver for r in dart]
    others = [r for r in expand(_pvc_without_solver(tmp_path)) if r.engine == "mujoco"]
    assert others and all(r.solver == () for r in others)


def test_a_solver_the_user_writes_wins_over_the_grasp_default(tmp_path):
    exp = _pvc_without_solver(tmp_path, "solver:\n  dart: {lcp_solver: dantzig}\n")
    dart = [r for r in expand(exp) if r.engine == "dart"]
    assert {dict(r.solver)["lcp_solver"] for r in dart} == {"dantzig"}
