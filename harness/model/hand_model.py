"""The RSRX hand compiled from its one xacro, cached, and described by name.

`compile_urdf` turns `hand_description/rsrx_hand.urdf.xacro` into URDF with xacrodoc (no ROS)
and caches it under `hand_description/build/` (the user's cache folder when the package is not
writable, `harness.paths.hand_build_dir`), keyed by a hash of the xacro and its arguments,
written atomically so parallel workers never read half a file.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

from suctionbench.harness._files import readable_mode
from suctionbench.harness.model.scene import HandSpec
from suctionbench.harness.paths import HAND_DIR, hand_build_dir

XACRO_PATH = HAND_DIR / "rsrx_hand.urdf.xacro"
BUILD_DIR = hand_build_dir()
FINGERS = ("left_rear", "left_front", "right_rear", "right_front")


def xacro_defaults() -> dict[str, str]:
    """The xacro's arguments and their default values, read from the file."""
    root = ET.parse(XACRO_PATH).getroot()
    return {
        el.get("name"): el.get("default")
        for el in root
        if el.tag.endswith("arg") and el.get("default") is not None
    }


def _check_args(args: dict[str, str]) -> None:
    known = xacro_defaults()
    for name in args:
        if name not in known:
            raise ValueError(f"unknown hand argument {name!r}; valid: {', '.join(sorted(known))}")


def compile_urdf(args: dict[str, str | float | int] | None = None) -> Path:
    """Compile the hand with xacro arguments; returns the cached URDF path."""
    subargs = {k: str(v) for k, v in sorted((args or {}).items())}
    _check_args(subargs)
    return _compile(XACRO_PATH, subargs)


def _compile(xacro_path: Path, subargs: dict[str, str]) -> Path:
    """Compile a xacro with its arguments into the build folder, cached by content hash."""
    from xacrodoc import XacroDoc

    key = hashlib.sha256(
        xacro_path.read_bytes() + json.dumps(subargs, sort_keys=True).encode()
    ).hexdigest()[:16]
    stem = "rsrx_hand" if xacro_path == XACRO_PATH else xacro_path.name.split(".")[0]
    out = BUILD_DIR / f"{stem}_{key}.urdf"
    if out.exists():
        return out
    BUILD_DIR.mkdir(parents=True, exist_ok=True)
    text = XacroDoc.from_file(str(xacro_path), subargs=subargs).to_urdf_string()
    fd, tmp = tempfile.mkstemp(dir=BUILD_DIR, suffix=".urdf.tmp")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.chmod(tmp, readable_mode())
    os.replace(tmp, out)
    return out


@lru_cache(maxsize=16)
def _describe(urdf_path: str) -> HandSpec:
    root = ET.parse(urdf_path).getroot()
    links = tuple(el.get("name") for el in root.findall("link"))
    # The finger joints (revolute) and, with the skin, each pad's prismatic joint, in URDF order.
    movable = [el for el in root.findall("joint") if el.get("type") in ("revolute", "prismatic")]
    joints = tuple(el.get("name") for el in movable)
    skin = tuple(el.get("name") for el in movable if el.get("type") == "prismatic")
    frames = tuple(f"{finger}_orifice" for finger in FINGERS)
    parents = {
        el.find("child").get("link"): el.find("parent").get("link") for el in root.findall("joint")
    }
    distal = tuple(parents[frame] for frame in frames)
    return HandSpec(
        urdf_path=urdf_path,
        joint_names=joints,
        link_names=links,
        frame_names=frames,
        distal_link_names=distal,
        joint_lower_rad=tuple(float(el.find("limit").get("lower")) for el in movable),
        joint_upper_rad=tuple(float(el.find("limit").get("upper")) for el in movable),
        skin_joint_names=skin,
    )


def hand_spec(args: dict[str, str | float | int] | None = None) -> HandSpec:
    """The compiled hand: URDF path and its joint, link, orifice and distal-link names."""
    return _describe(str(compile_urdf(args)))


SKIN_PROBE_XACRO_PATH = HAND_DIR / "skin_probe.urdf.xacro"
SKIN_PROBE_STAGE = "probe_stage"
SKIN_PROBE_SKIN = "probe_skin"


def skin_probe_spec(surface_top_m: float, args: dict[str, str | float] | None = None) -> HandSpec:
    """The contact probe's rig with the skin (`hand_description/skin_probe.urdf.xacro`): a
    stage and a skin joint, one orifice frame on the pad."""
    subargs = {"surface_top_m": repr(float(surface_top_m))}
    subargs.update({k: str(v) for k, v in (args or {}).items()})
    path = _compile(SKIN_PROBE_XACRO_PATH, subargs)
    root = ET.parse(path).getroot()
    movable = [el for el in root.findall("joint") if el.get("type") == "prismatic"]
    return HandSpec(
        urdf_path=str(path),
        joint_names=tuple(el.get("name") for el in movable),
        link_names=tuple(el.get("name") for el in root.findall("link")),
        frame_names=("probe_orifice",),
        distal_link_names=("probe_pad",),
        joint_lower_rad=tuple(float(el.find("limit").get("lower")) for el in movable),
        joint_upper_rad=tuple(float(el.find("limit").get("upper")) for el in movable),
        skin_joint_names=(SKIN_PROBE_SKIN,),
    )


def export(fmt: str, out: Path, args: dict[str, str] | None = None) -> Path:
    """Write the compiled hand as `urdf` or `mjcf` (MuJoCo's own URDF importer, via xacrodoc)."""
    from xacrodoc import XacroDoc

    subargs = {k: str(v) for k, v in (args or {}).items()}
    _check_args(subargs)
    doc = XacroDoc.from_file(str(XACRO_PATH), subargs=subargs)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if fmt == "urdf":
        doc.to_urdf_file(str(out), compare_existing=False)
    elif fmt == "mjcf":
        doc.to_mjcf_file(str(out))
    else:
        raise ValueError(f"unknown format {fmt!r}; valid: urdf, mjcf")
    return out
