"""How the harness creates files."""

from __future__ import annotations

import os


def readable_mode() -> int:
    """The mode a plainly created file gets under this process's umask (0644 under 022):
    `tempfile.mkstemp` makes 0600 files, which other users of a shared result could not read."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask
