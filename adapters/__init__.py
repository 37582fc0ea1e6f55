"""Engine adapters behind one Protocol (`adapters.base.EngineAdapter`).

`ENGINES` is the one registry, read by the CLI, the schema and the tests. Entries are lazy
`"module:Class"` strings so that importing it imports no engine. Adding an engine touches its
adapter module, one line in `ENGINES` and one in `DISTRIBUTIONS` here, and one dependency line in
`pyproject.toml`.
"""

from __future__ import annotations

from typing import Any

ENGINES: dict[str, str] = {
    "mujoco": "suctionbench.adapters.mujoco:MujocoAdapter",
    "pybullet": "suctionbench.adapters.pybullet:PybulletAdapter",
    "dart": "suctionbench.adapters.dart:DartAdapter",
    "klampt": "suctionbench.adapters.klampt:KlamptAdapter",
}

REPRODUCE_ENGINES: tuple[str, ...] = ("mujoco", "pybullet", "dart")
"""What `suctionbench reproduce` runs unless `--engines` says otherwise. Klamp't runs every
experiment too, but its 1-4 ms contact steps take the quick profile past its time aim on 2
cores (README): `--engines mujoco,pybullet,dart,klampt`."""

DISTRIBUTIONS: dict[str, str] = {
    "mujoco": "mujoco",
    "pybullet": "pybullet",
    "dart": "dartpy",
    "klampt": "klampt",
}
"""The PyPI distribution of each engine, whose installed version `engine_version` reads without
importing the engine."""


def engine_version(engine: str) -> str:
    """The installed version of `engine`'s distribution, or ``"not installed"``."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(DISTRIBUTIONS[engine])
    except PackageNotFoundError:
        return "not installed"


def make_adapter(engine: str, solver: dict[str, Any] | None = None):
    """A fresh adapter for `engine`, with solver overrides; `ValueError` for an unknown name."""
    from suctionbench.adapters.base import resolve

    if engine not in ENGINES:
        raise ValueError(f"unknown engine {engine!r}; valid: {', '.join(ENGINES)}")
    return resolve(ENGINES[engine])(solver=solver)
