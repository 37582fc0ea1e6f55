"""The installed distribution: one namespace for both import packages, a working `--version`,
and a layering in which no subpackage imports one above it."""

from __future__ import annotations

import ast
import importlib.util
import subprocess
import sys
from importlib.metadata import version
from pathlib import Path

import pytest

from suctionbench.adapters import ENGINES, engine_version

REPO = Path(__file__).resolve().parents[1]

# Lower index = lower layer; a module may import its own layer and the ones below it. `base` is
# harness/paths.py, _text.py (words for messages) and _files.py; `top` is the CLI and
# reproduce.py.
LAYERS = ("base", "physics", "model", "adapters", "trials", "logs", "runs", "scoring", "top")
BASE_MODULES = {
    "suctionbench.harness.paths",
    "suctionbench.harness._text",
    "suctionbench.harness._files",
}


def test_import_packages_live_under_the_suctionbench_namespace():
    assert importlib.util.find_spec("suctionbench.harness") is not None
    assert importlib.util.find_spec("suctionbench.adapters") is not None
    harness = importlib.util.find_spec("suctionbench.harness")
    assert Path(harness.origin).parent == REPO / "harness"


def test_version_prints_the_package_and_every_engine_version():
    out = subprocess.run(
        [sys.executable, "-m", "suctionbench.harness.cli", "--version"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.splitlines()
    assert out[0] == f"suctionbench {version('suctionbench')}"
    assert out[1:] == [f"  {engine} {engine_version(engine)}" for engine in ENGINES]
    assert all(engine_version(engine) != "not installed" for engine in ENGINES)


def _layer(module: str) -> str:
    parts = module.split(".")
    if module in BASE_MODULES:
        return "base"
    if parts[:2] != ["suctionbench", "harness"]:
        return "adapters" if parts[:2] == ["suctionbench", "adapters"] else "external"
    return parts[2] if len(parts) >= 3 and parts[2] in LAYERS else "top"


def _own_layer(path: Path) -> str:
    rel = path.relative_to(REPO)
    if rel.parts[0] == "adapters":
        return "adapters"
    module = ".".join(("suctionbench", *rel.with_suffix("").parts))
    if module in BASE_MODULES:
        return "base"
    inner = rel.parts[1:]
    return inner[0] if len(inner) > 1 and inner[0] in LAYERS else "top"


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


@pytest.mark.parametrize(
    "path",
    sorted((REPO / "harness").rglob("*.py")) + sorted((REPO / "adapters").rglob("*.py")),
    ids=lambda p: str(p.relative_to(REPO)),
)
def test_no_module_imports_a_layer_above_its_own(path):
    own = _own_layer(path)
    upward = [
        name
        for name in _imports(path)
        if _layer(name) in LAYERS and LAYERS.index(_layer(name)) > LAYERS.index(own)
    ]
    assert upward == [], f"{path.name} ({own}) imports upwards: {upward}"


SHIPPED_DATA = ("hand_description", "experiments", "results/published", "results/baselines")


@pytest.mark.slow
def test_the_wheel_ships_every_data_file_the_harness_reads(tmp_path):
    """An installed package finds the hand, the experiments, the claims and the baselines
    beside its code (`harness/paths.py`), as a source tree does."""
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(REPO), "--no-deps", "-q", "-w", str(tmp_path)],
        check=True,
        capture_output=True,
    )
    import zipfile

    (wheel,) = tmp_path.glob("suctionbench-*.whl")
    shipped = set(zipfile.ZipFile(wheel).namelist())
    tracked = subprocess.run(
        ["git", "-C", str(REPO), "ls-files", *SHIPPED_DATA],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    wanted = [
        path
        for path in tracked
        if path.endswith((".yaml", ".xacro", ".json")) and "other_machines" not in path
    ]
    assert len(wanted) >= 15
    assert [p for p in wanted if f"suctionbench/{p}" not in shipped] == []
    assert "suctionbench/results/history/verdicts.csv" in shipped


def test_the_hand_is_compiled_into_the_users_cache_when_the_package_is_read_only(
    monkeypatch, tmp_path
):
    from suctionbench.harness import paths

    monkeypatch.setattr(paths.os, "access", lambda path, mode: False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert paths.hand_build_dir() == tmp_path / "suctionbench" / "hand"
    monkeypatch.undo()
    assert paths.hand_build_dir() == REPO / "hand_description" / "build"
