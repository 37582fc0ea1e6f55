"""Loads a script of `bench/` (scripts, not package modules) for the tests that check it."""

from __future__ import annotations

import importlib.util
import sys
from types import ModuleType

from suctionbench.harness.paths import REPO_DIR


def load_bench(name: str) -> ModuleType:
    """`bench/<name>.py` as a module, registered in `sys.modules` (dataclasses resolve their
    annotations through it)."""
    spec = importlib.util.spec_from_file_location(name, REPO_DIR / "bench" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module
