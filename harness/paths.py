"""Where the repository's data lives: the hand description, experiments, published claims and
baselines. One place, so that moving a module never moves a path."""

from __future__ import annotations

from pathlib import Path

REPO_DIR = Path(__file__).resolve().parents[1]
HAND_DIR = REPO_DIR / "hand_description"
EXPERIMENTS_DIR = REPO_DIR / "experiments"
PUBLISHED_PATH = REPO_DIR / "results" / "published" / "stuart2019.yaml"
BASELINES_DIR = REPO_DIR / "results" / "baselines"
