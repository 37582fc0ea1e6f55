"""Klamp't's model conversions, with no engine import: the hand URDF copy, the body meshes, the
per-body friction of Klamp't's combination rule, rotations in its column-major form, and a
twist written through its serialised state.

Klamp't (0.10.1) reads the URDF the other engines read, with three differences corrected here,
once, into a cached copy beside the compiled hand (`<stem>.klampt-<hash>.urdf`):
    * a root link named `world` with a fixed joint at the origin welds the palm to the world
      (without it the palm floats on five virtual base joints; `freeze_root_link` keeps that
      22-link layout);
    * the frame-only orifice links are declared virtual (`<klampt><link physical="0"/>`): as
      physical links each became an ODE body on a fixed joint and cost 80 % more per step;
      their 1e-4 kg inertial is folded into the parent (distal) link, so the rigid body the
      fingertip forms has the mass, COM and inertia it has in the other engines;
    * `<dynamics>` tags are dropped: Klamp't turns damping and friction into Coulomb joint
      friction, and the harness's hand law owns every damping term.
The harness adds no other tag: joint limits, efforts (Klamp't clamps torques to them) and
inertials stay as compiled.

Bodies: Klamp't has no cylinder primitive and its box primitive gets no contacts with a box and
one or two rocking points with a mesh, so boxes, cylinders and prisms become closed triangle
meshes (`body_mesh`); spheres stay primitives (they collide correctly).

Preshrink: Klamp't's contacts act where the padded shapes meet. With preshrink the padded shape
must be the true one, so each mesh is the body moved in by the padding: every face of the
convex body moves in by it, exactly (`inset_m`; the edges come back rounded). Klamp't's own
`setCollisionPreshrink` does that for boxes only: it moved a 16 deg wedge's apex by 0.2 mm
instead of 2.5 mm, tilting its side faces by 2.4 deg, and a pinch on them blew up. A half
extent never drops below `MIN_CORE_M`: a body thinner than twice the padding (the 5 mm plate of
the suction curve) is then proud of its true surface by the difference (0.1 mm there).
"""

from __future__ import annotations

import base64
import hashlib
import math
import os
import struct
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from suctionbench.harness.model.geometry import prism_vertices_2d, quat_to_matrix
from suctionbench.harness.model.scene import BodySpec, HandSpec

CYLINDER_SIDES = 32
"""Sides of the prism that stands for a cylinder (13 contacts in a grasp, ~1.3 ms per step)."""
MIN_CORE_M = 1e-4
"""Smallest half extent of an inset mesh: a 5 mm plate inset by 2.5 mm keeps a 0.2 mm core."""
_CONVERTER_VERSION = b"klampt-urdf-1"
PAIR_FRICTION_FACTOR = 0.707
"""Klamp't's pair μ = 0.707 · 2 / (1/μa + 1/μb) (the μ column of `getContacts` reads it)."""


def _floats(text: str | None, n: int = 3) -> np.ndarray:
    return np.array([float(x) for x in text.split()]) if text else np.zeros(n)


def rpy_matrix(rpy) -> np.ndarray:
    """URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp = math.cos(r), math.sin(r), math.cos(p), math.sin(p)
    cy, sy = math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _inertial(link: ET.Element) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, COM and inertia tensor about the COM, in the link frame."""
    el = link.find("inertial")
    if el is None:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    origin = el.find("origin")
    com = _floats(origin.get("xyz") if origin is not None else None)
    rot = rpy_matrix(_floats(origin.get("rpy") if origin is not None else None))
    i = el.find("inertia").attrib
    tensor = np.array(
        [
            [float(i["ixx"]), float(i.get("ixy", 0)), float(i.get("ixz", 0))],
            [float(i.get("ixy", 0)), float(i["iyy"]), float(i.get("iyz", 0))],
            [float(i.get("ixz", 0)), float(i.get("iyz", 0)), float(i["izz"])],
        ]
    )
    return float(el.find("mass").get("value")), com, rot @ tensor @ rot.T


def _set_inertial(link: ET.Element, mass: float, com: np.ndarray, tensor: np.ndarray) -> None:
    old = link.find("inertial")
    if old is not None:
        link.remove(old)
    el = ET.Element("inertial")
    ET.SubElement(el, "origin", xyz=" ".join(repr(float(v)) for v in com), rpy="0 0 0")
    ET.SubElement(el, "mass", value=repr(float(mass)))
    keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
    upper = zip((0, 0, 0, 1, 1, 2), (0, 1, 2, 1, 2, 2), strict=True)
    values = {k: repr(float(tensor[a, b])) for k, (a, b) in zip(keys, upper, strict=True)}
    ET.SubElement(el, "inertia", values)
    link.insert(0, el)


def _fold_inertial(parent: ET.Element, child: ET.Element, joint: ET.Element) -> None:
    """Give `parent` the inertial of parent + welded child (parallel-axis theorem)."""
    m1, c1, i1 = _inertial(parent)
    m2, c2_local, i2_local = _inertial(child)
    if m2 == 0.0:
        return
    origin = joint.find("origin")
    p = _floats(origin.get("xyz") if origin is not None else None)
    r = rpy_matrix(_floats(origin.get("rpy") if origin is not None else None))
    c2 = p + r @ c2_local
    i2 = r @ i2_local @ r.T
    m = m1 + m2
    com = (m1 * c1 + m2 * c2) / m
    tensor = np.zeros((3, 3))
    for mk, ck, ik in ((m1, c1, i1), (m2, c2, i2)):
        d = ck - com
        tensor += ik + mk * (float(d @ d) * np.eye(3) - np.outer(d, d))
    _set_inertial(parent, m, com, tensor)


def klampt_urdf(hand: HandSpec) -> Path:
    """The Klamp't copy of the hand URDF (module docstring), cached by content hash."""
    source = Path(hand.urdf_path)
    data = source.read_bytes()
    key = hashlib.sha256(data + _CONVERTER_VERSION).hexdigest()[:16]
    out = source.with_name(f"{source.stem}.klampt-{key}.urdf")
    if out.exists():
        return out
    root = ET.fromstring(data)
    links = {el.get("name"): el for el in root.findall("link")}
    joints = root.findall("joint")
    for joint in joints:
        for dyn in joint.findall("dynamics"):
            joint.remove(dyn)
    by_child = {j.find("child").get("link"): j for j in joints}
    for frame in hand.frame_names:
        joint = by_child[frame]
        if joint.get("type") != "fixed":
            raise ValueError(f"orifice frame {frame!r} is not on a fixed joint")
        _fold_inertial(links[joint.find("parent").get("link")], links[frame], joint)
        inertial = links[frame].find("inertial")
        if inertial is not None:
            links[frame].remove(inertial)
    roots = [name for name in links if name not in by_child]
    if len(roots) != 1:
        raise ValueError(f"the hand URDF needs one root link, found {roots}")
    ET.SubElement(root, "link", name="world")
    weld = ET.SubElement(root, "joint", name="world_to_" + roots[0], type="fixed")
    ET.SubElement(weld, "origin", xyz="0 0 0", rpy="0 0 0")  # urdfdom warns without it
    ET.SubElement(weld, "parent", link="world")
    ET.SubElement(weld, "child", link=roots[0])
    tag = ET.SubElement(root, "klampt")
    for frame in hand.frame_names:
        ET.SubElement(tag, "link", name=frame, physical="0")
    fd, tmp = tempfile.mkstemp(dir=out.parent, suffix=".urdf.tmp")
    with os.fdopen(fd, "wb") as f:
        f.write(ET.tostring(root, encoding="utf-8", xml_declaration=True))
    os.replace(tmp, out)
    return out


def _core(extent: float, inset: float) -> float:
    """A half extent moved in by `inset`, never below `MIN_CORE_M` (module docstring)."""
    return max(float(extent) - inset, MIN_CORE_M)


def _box(half, inset: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    hx, hy, hz = (_core(v, inset) for v in half)
    corners = np.array(
        [[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    )
    # Outward-facing triangles (counter-clockwise seen from outside), two per face.
    faces = [
        (0, 1, 3, 2),  # -x
        (4, 6, 7, 5),  # +x
        (0, 4, 5, 1),  # -y
        (2, 3, 7, 6),  # +y
        (0, 2, 6, 4),  # -z
        (1, 5, 7, 3),  # +z
    ]
    tris = [t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))]
    return corners, np.array(tris, dtype=np.int32)


def _cylinder(radius: float, length: float, inset: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """A closed prism about local z whose faces and edges straddle the (inset) circle.

    The vertex radius r·2/(1 + cos(π/n)) puts the faces as far inside the circle as the edges
    are outside it: ±0.06 mm at r = 24 mm, n = 32 (an inscribed polygon would be 0.12 mm small).
    """
    sides = CYLINDER_SIDES
    rv = _core(radius, inset) * 2.0 / (1.0 + math.cos(math.pi / sides))
    angles = 2.0 * math.pi * np.arange(sides) / sides
    ring = np.stack([rv * np.cos(angles), rv * np.sin(angles)], axis=1)
    half = _core(0.5 * length, inset)
    verts = np.concatenate(
        [
            np.column_stack([ring, np.full(sides, -half)]),
            np.column_stack([ring, np.full(sides, half)]),
            [[0.0, 0.0, -half], [0.0, 0.0, half]],
        ]
    )
    tris = []
    for k in range(sides):
        n = (k + 1) % sides
        tris += [(k, n, sides + n), (k, sides + n, sides + k)]
        tris += [(2 * sides, n, k), (2 * sides + 1, sides + k, sides + n)]
    return verts, np.array(tris, dtype=np.int32)


def _prism(corners_2d, length: float, inset: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """A closed triangular prism extruded along local z from its cross-section (3, 2).

    Every side face moves in by `inset`: the triangle shrinks about its incentre by
    (r_in - inset) / r_in, which keeps each face parallel to the true one.
    """
    a, b, c = (np.asarray(p, dtype=float) for p in corners_2d)
    if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0.0:
        b, c = c, b  # counter-clockwise seen from +z
    la, lb, lc = np.linalg.norm(b - c), np.linalg.norm(c - a), np.linalg.norm(a - b)
    perimeter = la + lb + lc
    incentre = (la * a + lb * b + lc * c) / perimeter
    area = 0.5 * abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    r_in = 2.0 * area / perimeter
    scale = _core(r_in, inset) / r_in
    ring = incentre + scale * (np.array([a, b, c]) - incentre)
    half = _core(0.5 * length, inset)
    verts = np.concatenate(
        [np.column_stack([ring, np.full(3, -half)]), np.column_stack([ring, np.full(3, half)])]
    )
    tris = [(0, 2, 1), (3, 4, 5)]
    for k in range(3):
        n = (k + 1) % 3
        tris += [(k, n, 3 + n), (k, 3 + n, 3 + k)]
    return verts, np.array(tris, dtype=np.int32)


def body_mesh(body: BodySpec, inset_m: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """One closed triangle mesh (vertices (V, 3), triangles (T, 3)) of a body, in its frame,
    every face moved in by `inset_m` (module docstring: preshrink).

    A prism is one solid triangular prism here, not the three thin face boxes of
    `harness.model.geometry.primitives_for` (which DART needs), so that it can be inset.
    """
    if body.shape == "prism":
        corners = prism_vertices_2d(body.dim("vertex_angle_rad"), body.dim("side_length_m"))
        return _prism(corners, body.dim("length_m"), inset_m)
    all_verts, all_tris, offset = [], [], 0
    for prim in body.primitives:
        if prim.kind == "box":
            verts, tris = _box(prim.half_extents_m, inset_m)
        elif prim.kind == "cylinder":
            verts, tris = _cylinder(prim.radius_m, prim.length_m, inset_m)
        else:
            raise ValueError(f"primitive {prim.kind!r} has no Klamp't mesh; valid: box, cylinder")
        rot = quat_to_matrix(np.asarray(prim.quat_wxyz, dtype=float))
        all_verts.append(verts @ rot.T + np.asarray(prim.position_m, dtype=float))
        all_tris.append(tris + offset)
        offset += len(verts)
    return np.concatenate(all_verts), np.concatenate(all_tris).astype(np.int32)



def colmajor(rotation: np.ndarray) -> list[float]:
    """A rotation matrix as Klamp't's so3 element (9 floats, column-major)."""
    return np.asarray(rotation, dtype=float).T.reshape(9).tolist()


def quat_from_colmajor(r9) -> np.ndarray:
    """Unit quaternion (w, x, y, z), w >= 0, of a column-major so3 element (Shepperd)."""
    r00, r10, r20, r01, r11, r21, r02, r12, r22 = r9
    trace = r00 + r11 + r22
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = (0.25 * s, (r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s)
    elif r00 > r11 and r00 > r22:
        s = 2.0 * math.sqrt(1.0 + r00 - r11 - r22)
        q = ((r21 - r12) / s, 0.25 * s, (r01 + r10) / s, (r02 + r20) / s)
    elif r11 > r22:
        s = 2.0 * math.sqrt(1.0 + r11 - r00 - r22)
        q = ((r02 - r20) / s, (r01 + r10) / s, 0.25 * s, (r12 + r21) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + r22 - r00 - r11)
        q = ((r10 - r01) / s, (r02 + r20) / s, (r12 + r21) / s, 0.25 * s)
    w, x, y, z = q
    n = math.sqrt(w * w + x * x + y * y + z * z) * (1.0 if w >= 0.0 else -1.0)
    return np.array((w / n, x / n, y / n, z / n))


_MARKER = 1.2345678912345678e-300  # a placeholder ω component, found in the serialised state


def set_twist(sim, body, w, v) -> None:
    """Set a Simulator body's twist; `SimBody.setVelocity` sets ω = (w_y, w_y, w_z).

    When ω_x != ω_y, ω is written into the Simulator's serialised state instead: set with a
    marker value, found (once) in `getState()`, replaced, and read back by `setState()`.
    """
    w = [float(x) for x in w]
    v = [float(x) for x in v]
    if w[0] == w[1]:
        body.setVelocity(w, v)
        return
    body.setVelocity([_MARKER, _MARKER, w[2]], v)
    raw = bytearray(base64.b64decode(sim.getState()))
    key = struct.pack("<3d", _MARKER, _MARKER, w[2])
    at = raw.find(key)
    if at < 0 or raw.find(key, at + 1) >= 0:
        raise RuntimeError("Klamp't state layout not understood: cannot set ω")
    raw[at : at + len(key)] = struct.pack("<3d", *w)
    sim.setState(base64.b64encode(bytes(raw)).decode())
    if list(body.getVelocity()[0]) != w:
        raise RuntimeError(f"Klamp't did not take ω = {w}")
