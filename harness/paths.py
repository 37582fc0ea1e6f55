"""Where the repository's data lives: the hand description, experiments, published claims and
baselines. One place, so that moving a module never moves a path.

The same layout holds in a source tree and in an installed package (the data ships as
package data, `pyproject.toml`), so every path is relative to the package root.
"""

from __future__ import annotations

import os
from pathlib import Path

REPO_DIR = Path(__file__).resolve().parents[1]
HAND_DIR = REPO_DIR / "hand_description"
EXPERIMENTS_DIR = REPO_DIR / "experiments"
PUBLISHED_PATH = REPO_DIR / "results" / "published" / "stuart2019.yaml"
BASELINES_DIR = REPO_DIR / "results" / "baselines"


def hand_build_dir() -> Path:
    """Where the compiled hand is cached: ``hand_description/build`` when the package's folder
    is writable (a source tree, a user's virtual environment), else the user's cache folder
    (``$XDG_CACHE_HOME/suctionbench/hand``, by default ``~/.cache/suctionbench/hand``)."""
    if os.access(HAND_DIR, os.W_OK):
        return HAND_DIR / "build"
    cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(cache) / "suctionbench" / "hand"
