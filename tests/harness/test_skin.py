"""The orifice's skin (harness.model.skin, docs/skin.md): a pad on a spring-damper that leaves
the hand without it as it was, holds at the step it is given, and is exact in every engine."""

from __future__ import annotations

import importlib.util
import math
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml

from suctionbench.harness.cli import main
from suctionbench.harness.model.hand import HandMechanics, max_tension_n
from suctionbench.harness.model.hand_model import FINGERS, hand_spec
from suctionbench.harness.model.kinematics import ReferenceKinematics
from suctionbench.harness.model.skin import (
    STEP_SAFETY,
    Skin,
    pad_masses_kg,
    skin_timestep_s,
    stable_timestep_s,
)
from suctionbench.harness.paths import EXPERIMENTS_DIR, REPO_DIR
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import load_experiment

SKIN = {"skin": "true"}


def test_the_hand_without_the_skin_has_no_pad_joint():
    hand = hand_spec()
    assert len(hand.joint_names) == 12 and hand.skin_joint_names == ()
    root = ET.parse(hand.urdf_path).getroot()
    assert not [j for j in root.findall("joint") if j.get("type") == "prismatic"]
    assert not [link for link in root.findall("link") if link.get("name").endswith("_pad")]
    np.testing.assert_array_equal(hand.open_pose(), hand.joint_lower_rad)


def test_the_skin_adds_one_pad_joint_per_finger_and_opens_relaxed():
    hand = hand_spec(SKIN)
    assert hand.skin_joint_names == tuple(f"{f}_skin" for f in FINGERS)
    assert len(hand.joint_names) == 16
    assert hand.distal_link_names == tuple(f"{f}_pad" for f in FINGERS)
    pose = hand.open_pose()
    for name, q, lower in zip(hand.joint_names, pose, hand.joint_lower_rad, strict=True):
        assert q == (0.0 if name.endswith("_skin") else lower)
    skin = [hand.joint_names.index(n) for n in hand.skin_joint_names]
    assert [hand.joint_lower_rad[i] for i in skin] == [-0.002] * 4  # one thickness in
    # 1100 kg/m^3 x 2 mm x 30 mm (the distal phalanx) x 16 mm
    assert pad_masses_kg(hand) == pytest.approx([1100 * 0.002 * 0.030 * 0.016] * 4, rel=1e-12)


def test_the_skin_keeps_the_orifice_pose_and_the_fingers_mass():
    plain, skinned = hand_spec(), hand_spec(SKIN)
    frames = plain.frame_names
    q = {f"{f}_j{k}": 0.3 * k for f in FINGERS for k in (1, 2, 3)}
    p0, r0 = ReferenceKinematics(plain.urdf_path).frame_poses(q, frames)
    p1, r1 = ReferenceKinematics(skinned.urdf_path).frame_poses(q, frames)
    np.testing.assert_allclose(p1, p0, atol=1e-15)
    np.testing.assert_allclose(r1, r0, atol=1e-15)

    def mass(urdf, names):
        root = ET.parse(urdf).getroot()
        return sum(
            float(link.find("inertial/mass").get("value"))
            for link in root.findall("link")
            if link.get("name") in names
        )

    distal = mass(plain.urdf_path, {"left_rear_p3"})
    core_and_pad = mass(skinned.urdf_path, {"left_rear_p3", "left_rear_pad"})
    # the skin (1100 kg/m^3) replaces 2 mm of the phalanx (1150 kg/m^3)
    assert core_and_pad == pytest.approx(distal - (1150 - 1100) * 0.002 * 0.030 * 0.016)


def test_the_tendon_cap_is_sized_through_a_locked_skin():
    mechanics = HandMechanics.load()
    assert max_tension_n(hand_spec(SKIN).urdf_path, mechanics) == pytest.approx(
        max_tension_n(hand_spec().urdf_path, mechanics), rel=1e-12
    )


def test_the_skin_force_is_minus_k_q_minus_c_qd_on_the_skin_joints_only():
    hand = hand_spec(SKIN)
    mechanics = HandMechanics.load(skin_stiffness_n_per_m=7900.0, skin_damping_ratio=0.1)
    skin = Skin(hand, mechanics)
    m = pad_masses_kg(hand)[0]
    c = 2 * 0.1 * math.sqrt(7900.0 * m)
    assert skin.damping_ns_per_m == pytest.approx([c] * 4)
    q = np.linspace(-1e-3, 1e-3, 16)
    qd = np.linspace(0.2, -0.2, 16)
    tau = np.ones(16)
    skin.add_to(tau, q, qd)
    for i, name in enumerate(hand.joint_names):
        expected = 1.0 - (7900.0 * q[i] + c * qd[i]) if name.endswith("_skin") else 1.0
        assert tau[i] == pytest.approx(expected, rel=1e-14)


def _spectral_radius(k, zeta, mass, h):
    """Semi-implicit Euler on m q'' = -k q - c q', both forces explicit."""
    c = 2 * zeta * math.sqrt(k * mass)
    step = np.array(
        [[1 - h * h * k / mass, h - h * h * c / mass], [-h * k / mass, 1 - h * c / mass]]
    )
    return max(abs(np.linalg.eigvals(step)))


@pytest.mark.parametrize("zeta", [0.0, 0.1, 1.0])
def test_the_stable_step_is_where_the_explicit_step_stops_holding(zeta):
    k, mass = 7900.0, 1.056e-3
    limit = stable_timestep_s(k, zeta, mass)
    assert _spectral_radius(k, zeta, mass, 0.99 * limit) <= 1.0 + 1e-12
    assert _spectral_radius(k, zeta, mass, 1.01 * limit) > 1.0


@pytest.mark.parametrize(
    ("stiffness_n_per_m", "step_s"), [(700.0, 1e-3), (7900.0, 5e-4), (2e4, 2.5e-4), (1e5, 1.25e-4)]
)
def test_a_trial_with_the_skin_runs_at_a_step_it_holds(stiffness_n_per_m, step_s):
    hand = hand_spec(SKIN)
    mechanics = HandMechanics.load(skin_stiffness_n_per_m=stiffness_n_per_m)
    assert skin_timestep_s(hand, mechanics) == pytest.approx(step_s)
    limit = stable_timestep_s(
        stiffness_n_per_m, mechanics.skin_damping_ratio, pad_masses_kg(hand)[0]
    )
    assert step_s <= STEP_SAFETY * limit


def _skin_experiment(tmp_path, **changes):
    data = yaml.safe_load((EXPERIMENTS_DIR / "pvc_tube_grid.yaml").read_text())
    data.pop("profiles")
    data["hand"] = {"skin": True}
    data["contact"] = "stiff"
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    path = tmp_path / "skin.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_the_skin_reaches_each_trial_with_its_step(tmp_path):
    trials = expand(load_experiment(_skin_experiment(tmp_path)))
    steps = {t.engine: t.timestep_s for t in trials}
    assert steps == {"mujoco": 5e-4, "pybullet": 5e-4, "dart": 5e-4, "klampt": 2.5e-4}
    assert all(dict(t.hand_args)["skin"] == "true" for t in trials)
    plain = expand(load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml"))
    assert all("skin" not in dict(t.hand_args) for t in plain)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"contact": None}, "contact: the skin needs the engines' stiff contacts under it"),
        (
            {"timing": {"close_time_s": 1.0, "hold_time_s": 0.5, "timestep_s": 0.001}},
            "timing.timestep_s: the skin (7900 N/m) holds only at steps below 0.000662 s",
        ),
        ({"hand": {"mechanics": {"skin_stiffness_n_per_m": 1e4}}}, "has no effect without skin"),
        ({"hand": {"skin": True, "args": {"skin": "true"}}}, "the skin is hand.skin"),
        (
            {"hand": {"skin": True, "mechanics": {"skin_stiffness_n_per_m": -5.0}}},
            "mechanics.skin_stiffness_n_per_m must be > 0",
        ),
    ],
)
def test_a_skin_it_cannot_run_is_one_line_and_exit_2(changes, message, tmp_path, capsys):
    path = _skin_experiment(tmp_path, **changes)
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err and all(line.startswith(f"{path}:") for line in err)
    assert message in err[0]


def _bench():
    spec = importlib.util.spec_from_file_location(
        "skin_mechanism", REPO_DIR / "bench" / "skin_mechanism.py"
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("engine", ["mujoco", "pybullet", "dart", "klampt"])
def test_a_pressed_pad_sinks_force_over_stiffness_in_every_engine(engine):
    row = _bench().press(engine, "harness", 7900.0)
    assert row["finite"]
    assert row["deflection_um"] == pytest.approx(-1e6 / 7900.0, rel=1e-3)


@pytest.mark.parametrize("engine", ["mujoco", "pybullet", "dart", "klampt"])
def test_the_skinned_probe_reads_the_skin_on_the_stiff_contact(engine):
    from suctionbench.adapters.contact_profiles import contact_settings
    from suctionbench.harness.trials.contact_probe import ContactProbeTrial, run_contact_probe

    trial = ContactProbeTrial(
        engine=engine,
        surface="plate",
        normal_force_n=1.0,
        timestep_s=2.5e-4 if engine == "klampt" else 5e-4,
        solver=tuple(sorted(contact_settings("stiff", engine).items())),
        skin_stiffness_n_per_m=7900.0,
        skin_damping_ratio=0.1,
    )
    result = run_contact_probe(trial)
    assert result.outcome == "static"
    # the skin in series with a contact far stiffer: within 1 % of the skin's 7900 N/m
    assert result.normal_stiffness_n_per_m == pytest.approx(7900.0, rel=0.01)
    assert abs(result.resting_gap_m) < 1.1e-5  # the orifice sealed on the plate


def test_a_contact_probe_experiment_takes_the_skin(tmp_path, capsys):
    data = yaml.safe_load((EXPERIMENTS_DIR / "contact_compliance.yaml").read_text())
    data.pop("profiles")
    data["hand"] = {"skin": True, "mechanics": {"skin_stiffness_n_per_m": 2e4}}
    data["contact"] = "stiff"
    path = tmp_path / "probe.yaml"
    path.write_text(yaml.safe_dump(data))
    trials = expand(load_experiment(path))
    assert {t.skin_stiffness_n_per_m for t in trials} == {2e4}
    assert {t.engine: t.timestep_s for t in trials}["dart"] == 2.5e-4
    data["hand"]["mechanics"]["preload_nm"] = [0.01, 0.015, 0.02]
    path.write_text(yaml.safe_dump(data))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "hand.mechanics.preload_nm: has no effect on a contact probe" in err


def _probe_experiment(tmp_path, hand, sweep=None):
    data = yaml.safe_load((EXPERIMENTS_DIR / "contact_compliance.yaml").read_text())
    data.pop("profiles")
    data["hand"] = hand
    data["contact"] = "stiff"
    data["sweep"].update(sweep or {})
    path = tmp_path / "probe.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_a_swept_skin_stiffness_reaches_each_probe_trial_with_the_step_it_holds(tmp_path):
    path = _probe_experiment(tmp_path, {"skin": True}, {"skin_stiffness_n_per_m": [700.0, 1e5]})
    exp = load_experiment(path)
    trials = expand(exp)
    one = expand(load_experiment(_probe_experiment(tmp_path, {"skin": True})))
    assert len(trials) == 2 * len(one)
    steps = {(t.engine, t.skin_stiffness_n_per_m): t.timestep_s for t in trials}
    # 1 ms at 700 N/m; 0.125 ms at 1e5 N/m (harness.model.skin.skin_timestep_s)
    assert steps[("mujoco", 700.0)] == pytest.approx(1e-3)
    assert steps[("mujoco", 1e5)] == pytest.approx(1.25e-4)
    assert steps[("klampt", 700.0)] == pytest.approx(2.5e-4)
    assert {t.skin_damping_ratio for t in trials} == {HandMechanics.load().skin_damping_ratio}


@pytest.mark.parametrize(
    ("hand", "sweep", "message"),
    [
        (
            {"skin": False},
            {"skin_stiffness_n_per_m": [700.0]},
            "sweep.skin_stiffness_n_per_m needs hand.skin: true",
        ),
        (
            {"skin": True, "mechanics": {"skin_stiffness_n_per_m": 2e4}},
            {"skin_stiffness_n_per_m": [700.0]},
            "replaces hand.mechanics.skin_stiffness_n_per_m: give one of them",
        ),
        ({"skin": True}, {"skin_stiffness_n_per_m": [0.0]}, "skin_stiffness_n_per_m"),
    ],
)
def test_a_skin_sweep_it_cannot_run_is_one_line_and_exit_2(hand, sweep, message, tmp_path, capsys):
    path = _probe_experiment(tmp_path, hand, sweep)
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"{path}:")
    assert message in err[0]


def test_a_grid_experiment_takes_one_skin_stiffness_and_names_the_study(tmp_path, capsys):
    data = yaml.safe_load(_skin_experiment(tmp_path).read_text())
    data["sweep"]["skin_stiffness_n_per_m"] = [700.0, 1e5]
    path = tmp_path / "grid.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert "belongs to a contact_probe experiment" in err[0]
    assert "suctionbench skin-study" in err[0]


def test_a_probe_with_the_skin_stiffness_swept_at_a_step_too_long_is_refused(tmp_path, capsys):
    path = _probe_experiment(tmp_path, {"skin": True}, {"skin_stiffness_n_per_m": [700.0, 1e5]})
    data = yaml.safe_load(path.read_text())
    data["timing"] = {"timestep_s": 5e-4}
    path.write_text(yaml.safe_dump(data))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "the skin (100000 N/m) holds only at steps below" in err
