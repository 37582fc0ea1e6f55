"""`suctionbench reproduce --skin`: the orifice's skin on every grasp-acquisition experiment, on
stiff contact, recorded in the run; bad values exit 2 before anything is written."""

from __future__ import annotations

import json

import pytest

from suctionbench.harness import reproduce as reproduce_module
from suctionbench.harness.cli import main
from suctionbench.harness.model.hand import HandMechanics
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.catalogue import PAPER_EXPERIMENTS
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import load_experiment


def test_the_skin_option_skins_acquisition_experiments_and_leaves_the_others():
    grid = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "ci")
    assert grid.contact == "default" and not grid.hand.skin
    skinned = reproduce_module.with_skin_option(grid, 7900.0)
    assert skinned.contact == "stiff" and skinned.hand.skin
    assert skinned.hand.mechanics["skin_stiffness_n_per_m"] == 7900.0
    # the default skin holds at 0.5 ms in MuJoCo, PyBullet and DART (Klamp't keeps 0.25 ms)
    steps = {t.engine: t.timestep_s for t in expand(skinned)}
    assert steps == {"mujoco": 5e-4, "pybullet": 5e-4, "dart": 5e-4, "klampt": 2.5e-4}
    pinch = load_experiment(EXPERIMENTS_DIR / "triangle_pinch_hand.yaml", "ci")
    assert reproduce_module.with_skin_option(pinch, 7900.0) is pinch
    assert reproduce_module.with_skin_option(grid, None) is grid


class _Stop(Exception):
    pass


def test_reproduce_runs_every_acquisition_experiment_and_its_controls_with_the_skin(
    tmp_path, monkeypatch
):
    ran: dict[str, tuple[bool, str]] = {}

    def fake_run(experiment, out, **kwargs):
        ran[experiment.name] = (bool(getattr(experiment.hand, "skin", False)), experiment.contact)

    def fake_controls(experiment, out, *args, **kwargs):
        ran[f"{experiment.name}/controls"] = (
            bool(getattr(experiment.hand, "skin", False)),
            experiment.contact,
        )
        return []

    def stop(*args, **kwargs):
        raise _Stop

    monkeypatch.setattr(reproduce_module, "run_experiment", fake_run)
    monkeypatch.setattr(reproduce_module, "run_controls_of", fake_controls)
    monkeypatch.setattr("suctionbench.harness.scoring.report.write_report", stop)
    with pytest.raises(_Stop):
        reproduce_module.reproduce(profile="ci", out=tmp_path, skin_n_per_m=2e4)
    kinds = {
        load_experiment(EXPERIMENTS_DIR / f"{n}.yaml", "ci").name: load_experiment(
            EXPERIMENTS_DIR / f"{n}.yaml", "ci"
        ).kind
        for n in PAPER_EXPERIMENTS
    }
    acquisition = {n for n, k in kinds.items() if k == "acquisition"}
    assert acquisition == {"pvc_tube_grid", "mass_sweep", "pump_sweep", "tilt_5deg"}
    for name, kind in kinds.items():
        expected = (True, "stiff") if kind == "acquisition" else (False, "default")
        assert ran[name] == expected, name
        assert ran[f"{name}/controls"] == expected, name
    assert json.loads((tmp_path / "run.json").read_text())["skin_n_per_m"] == 2e4


def test_the_skin_flag_rejects_a_soft_contact_under_it_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["reproduce", "--skin", "7900", "--contact", "matched", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--skin 7900" in err[0] and "not --contact matched" in err[0]
    assert not out.exists()


def test_the_skin_flag_rejects_a_stiffness_no_step_holds(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["reproduce", "--skin", "1e9", "--profile", "ci", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--skin 1e+09: pvc_tube_grid: the skin at 1e+09 N/m needs" in err[0]
    assert not out.exists()


@pytest.mark.parametrize("value", ["abc", "-5", "0", "nan", "inf"])
def test_the_skin_flag_takes_a_positive_stiffness_or_default(value, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["reproduce", "--skin", value])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "argument --skin: takes a" in err[0]


def test_the_default_skin_is_the_hands_stiffness(monkeypatch, tmp_path):
    seen = {}

    def fake_reproduce(**kwargs):
        seen.update(kwargs)
        return 0

    monkeypatch.setattr(reproduce_module, "reproduce", fake_reproduce)
    assert main(["reproduce", "--skin", "default", "--out", str(tmp_path / "o")]) == 0
    assert seen["skin_n_per_m"] == HandMechanics.load().skin_stiffness_n_per_m == 7900.0
    assert seen["contact"] is None
