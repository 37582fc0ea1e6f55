"""`suctionbench drift`: environments with one engine pin replaced, and a release that cannot
run recorded as one `unsupported` row, never a traceback."""

from __future__ import annotations

from suctionbench.harness.drift import drift, pinned_requirements
from suctionbench.harness.scoring.history import read_history


def test_the_environment_pins_everything_as_shipped_but_the_engine():
    shipped = pinned_requirements("mujoco", "4.0.1")
    other = pinned_requirements("mujoco", "3.3.7")
    assert "mujoco==3.3.7" in other and "mujoco==4.0.1" not in other
    assert [r for r in other if not r.startswith("mujoco==")] == [
        r for r in shipped if not r.startswith("mujoco==")
    ]
    assert "dartpy==2.0" in pinned_requirements("dart", "2.0")


def test_a_release_that_does_not_install_is_one_unsupported_row(tmp_path, capsys):
    history = tmp_path / "verdicts.csv"
    results = drift("mujoco", ["0.0.1"], "ci", tmp_path / "drift", history=history)
    assert [r.status for r in results] == ["unsupported"]
    assert results[0].note.startswith("does not install")
    table = read_history(history)
    assert table[["engine", "engine_version", "claim", "verdict"]].values.tolist() == [
        ["mujoco", "0.0.1", "*", "unsupported"]
    ]
    out = capsys.readouterr().out
    assert "mujoco 0.0.1: unsupported: does not install" in out
    assert (tmp_path / "drift" / "mujoco_moved.csv").is_file()


def test_a_release_whose_engine_does_not_import_is_unsupported_in_one_line(tmp_path):
    import os
    import sys
    from pathlib import Path

    from suctionbench.harness.drift import _adapter_loads

    env = dict(os.environ)
    assert _adapter_loads(Path(sys.executable), "mujoco", env) == ""
    # a wheel built against another numpy ABI fails at import, as pybullet 3.2.6's does
    (tmp_path / "mujoco.py").write_text(
        'raise ImportError("numpy.core.multiarray failed to import")\n', encoding="utf-8"
    )
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    why = _adapter_loads(Path(sys.executable), "mujoco", env)
    assert why == "the adapter does not load: ImportError: numpy.core.multiarray failed to import"
