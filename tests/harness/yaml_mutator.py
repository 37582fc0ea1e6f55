"""A seeded mutator of experiment files, for the fuzz test (`test_fuzz_experiments`).

`mutate(text, rng)` applies one to three random edits to an experiment file's text: text edits
(characters, lines, indentation, truncation, bytes that are not UTF-8), hostile scalars and
keys, deep nesting, anchors, aliases and alias bombs, tags, several documents, oversized files;
edits of the parsed document (a key dropped, a value of another type, an unknown key) dumped
back; and edits of meaning (another kind or shape, a sweep axis dropped, a tiny step, other
engines, an orifice wider than its pad, many seeds). The same seed gives the same mutant, so a
failure is reproduced by its seed.
"""

from __future__ import annotations

import random
import re

import yaml

SPECIALS = "[]{}:,-?&*!|>'\"#%@`\t\n \\=~.0123456789abcxyz_"

HOSTILE_SCALARS = [
    "-1", "0", "-0.0", "1e309", "-1e309", ".nan", ".inf", "-.inf", "~", "null", "''", '""',
    "[]", "{}", "[{}]", "true", "no", "0x1F", "0o17", "0b101", "1_000", "2019-13-45",
    "2019-02-30", "2019-01-01", "12:30:00", "190:20:30", '"five"', "9" * 40, "1e-320",
    "!!binary aGVsbG8=", "!!binary ###", '!!python/object/apply:os.system ["true"]',
    "!!python/name:os.system", "!!set {a, b}", "!!omap [a: 1]", "!!float abc", "!!int 0x",
    "!!timestamp 2019-02-30", "!!str 5", "!custom 1", "<<", "=", "?", "|", ">", "'unterminated",
    '"bad \\x escape"', "&a 1", "*a", "*undefined", "%TAG", "@reserved", "`tick", "- - -",
    "{a: 1, a: 2}", "[1, [2, [3]]]", "x" * 10_000, "\u202e\u0000", "\ufeff", "\\", "#", ": :",
    "{? [a]: 1}", "[? a]", "!!null ''", "!!bool maybe", "0." + "0" * 400 + "1",
]  # fmt: skip

HOSTILE_KEYS = [
    "mass_g", "Name", "1", "null", "[a, b]", "{a: 1}", "? x", "<<", "''", "schema_version",
    "profiles", "kind", "engines", "sweep", "x" * 500, "-", "!!int 3", "&k key", "*k",
]  # fmt: skip

_VALUE = re.compile(r"(?<=: )[^\s,{}\[\]#][^,{}\[\]#\n]*|(?<=[\[, ])[A-Za-z0-9_.+-]+(?=[,\]])")
_KEY = re.compile(r"^(\s*)([A-Za-z_][A-Za-z0-9_]*)(?=:)", re.M)


def _random_value(rng: random.Random, depth: int = 0):
    kind = rng.randrange(9 if depth < 3 else 6)
    if kind == 0:
        return rng.choice([0, 1, -1, 10 ** rng.randrange(1, 30), -(10 ** rng.randrange(1, 30))])
    if kind == 1:
        return rng.choice([0.0, -0.5, 1e-12, 1e300, float("inf"), float("nan"), 0.005])
    if kind == 2:
        return rng.choice(["", "x", "mujoco", "cylinder", "quick", "acrylic", "a b", "é" * 50])
    if kind == 3:
        return None
    if kind == 4:
        return rng.choice([True, False])
    if kind == 5:
        return rng.choice(["static", "drag", "paper", "analytic", "gazebo"])
    if kind == 6:
        return [_random_value(rng, depth + 1) for _ in range(rng.randrange(4))]
    if kind == 7:
        return {str(_random_value(rng, 3)): _random_value(rng, depth + 1) for _ in range(3)}
    return {"start": _random_value(rng, 3), "stop": _random_value(rng, 3), "step": 0.01}


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, prefix + (key,))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _paths(value, prefix + (i,))


def _structural(text: str, rng: random.Random) -> str:
    """Parse, edit the document (drop, retype, add a key), dump back."""
    if len(text) > 20_000 or "&" in text:
        return text  # (the mutator's own parse stays quick)
    try:
        data = yaml.safe_load(text)
    except Exception:  # not YAML any more, or nested too deep for PyYAML (RecursionError)
        return text
    if not isinstance(data, dict):
        return text
    paths = [p for p in _paths(data) if p]
    if not paths:
        return text
    path = rng.choice(paths)
    parent = data
    for part in path[:-1]:
        parent = parent[part]
    op = rng.randrange(4)
    if op == 0:
        del parent[path[-1]]
    elif op in (1, 2):
        parent[path[-1]] = _random_value(rng)
    elif isinstance(parent, dict):
        parent[rng.choice(["colour", "mass_g", "Sweep", "profile", "extra"])] = _random_value(rng)
    else:
        parent.append(_random_value(rng))
    style, width = rng.choice([None, True, False]), rng.choice([80, 10**6])
    try:
        return yaml.safe_dump(data, default_flow_style=style, allow_unicode=True, width=width)
    except Exception:  # nested too deep for PyYAML's representer
        return text


def _deep(rng: random.Random) -> str:
    depth = rng.choice([13, 50, 1000, 3000, rng.randrange(1, 6000)])
    style = rng.randrange(4)
    if style == 0:
        return "[" * depth + "]" * depth
    if style == 1:
        return "[" * depth  # never closed
    if style == 2:
        return "{a: " * depth + "1" + "}" * depth
    return "\n" + "".join(" " * i + f"k{i}:\n" for i in range(min(depth, 400))) + "  " * 400 + "1"


def _alias_bomb(rng: random.Random) -> str:
    levels = rng.randrange(2, 10)
    lines = ["lol0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, levels):
        lines.append(f"lol{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]")
    return "\n".join(lines) + "\n"


KINDS = ["acquisition", "friction", "pinch", "suction_curve", "pinch_map", "grasp"]
SHAPES = ["cylinder", "sphere", "box", "prism", "plate", "cone"]


def _semantic(text: str, rng: random.Random) -> str:
    """An edit that keeps the YAML valid and changes what the experiment means."""
    op = rng.randrange(8)
    if op == 0:
        return re.sub(r"(?m)^kind: \w+", f"kind: {rng.choice(KINDS)}", text)
    if op == 1:
        return re.sub(r"shape: \w+", f"shape: {rng.choice(SHAPES)}", text)
    if op == 2:  # drop one line of the sweep (an axis, or a grid coordinate)
        lines = text.split("\n")
        sweep = [i for i, line in enumerate(lines) if line.startswith("  ") and i > 0
                 and any(lines[j].startswith("sweep:") for j in range(i))]  # fmt: skip
        if sweep:
            del lines[rng.choice(sweep)]
        return "\n".join(lines)
    if op == 3:
        step = rng.choice(["1e-7", "1e-300", "0.0001", "0.001", "5e-324"])
        return re.sub(r"step: [0-9.e-]+", f"step: {step}", text, count=rng.randrange(1, 4))
    if op == 4:
        engines = rng.choice(["[analytic]", "[]", "[mujoco, mujoco]", "[dart, analytic]"])
        return re.sub(r"(?m)^engines: .*", f"engines: {engines}", text)
    if op == 5:
        area = rng.choice(["500", "201", "1e-300", "21"])
        return text + f"orifice: {{area_mm2: {area}, pad_width_m: 0.016}}\n"
    if op == 6:
        n = rng.choice([2, 50, 500, 5000])
        return text + f"  seeds: [{', '.join(str(i) for i in range(n))}]\n"
    return re.sub(r"(?m)^conditions: .*", f"conditions: {rng.choice(['[]', '[drag]', '[x]'])}",
                  text)  # fmt: skip


def _text_edit(text: str, rng: random.Random) -> str:
    n = len(text)
    op = rng.randrange(16)
    pos = rng.randrange(n + 1) if n else 0
    lines = text.split("\n")
    li = rng.randrange(len(lines))
    if op == 0:
        return text[:pos] + text[pos + rng.randrange(1, 30) :]
    if op == 1:
        return (
            text[:pos]
            + "".join(rng.choice(SPECIALS) for _ in range(rng.randrange(1, 6)))
            + (text[pos:])
        )
    if op == 2:
        lines.insert(li, lines[li])
    elif op == 3:
        del lines[li]
    elif op == 4:
        lj = rng.randrange(len(lines))
        lines[li], lines[lj] = lines[lj], lines[li]
    elif op == 5:
        lines[li] = (
            " " * rng.randrange(1, 9) + lines[li] if rng.random() < 0.5 else (lines[li].lstrip())
        )
    elif op == 6:
        values = list(_VALUE.finditer(text))
        if values:
            m = rng.choice(values)
            return text[: m.start()] + rng.choice(HOSTILE_SCALARS) + text[m.end() :]
    elif op == 7:
        keys = list(_KEY.finditer(text))
        if keys:
            m = rng.choice(keys)
            return text[: m.start(2)] + rng.choice(HOSTILE_KEYS) + text[m.end(2) :]
    elif op == 8:
        values = list(_VALUE.finditer(text))
        if values:
            m = rng.choice(values)
            return text[: m.start()] + _deep(rng) + text[m.end() :]
    elif op == 9:
        return _alias_bomb(rng) + text if rng.random() < 0.5 else text + _alias_bomb(rng)
    elif op == 10:
        values = list(_VALUE.finditer(text))
        if len(values) >= 2:
            a, b = sorted(rng.sample(values, 2), key=lambda m: m.start())
            return (text[: a.start()] + "&v " + text[a.start() : b.start()] + "*v"
                    + text[b.end() :])  # fmt: skip
    elif op == 11:
        return text * rng.choice([2, 10, 60, 100])
    elif op == 12:
        lines.insert(li, rng.choice(["---", "...", "--- !!map", "%YAML 1.1", "%YAML 9.9"]))
    elif op == 13:
        return text[:pos]
    elif op == 14:
        return text.replace("\n", rng.choice(["\r\n", "\r", "\t\n", "\n\n"]))
    else:
        return text + "x: '" + "y" * rng.choice([100, 70_000]) + "'\n"
    return "\n".join(lines)


def mutate(text: str, rng: random.Random) -> bytes:
    """One mutant of `text`: one to three random edits, as the bytes of a file."""
    for _ in range(rng.choice([1, 1, 2, 3])):
        roll = rng.random()
        if roll < 0.2:
            text = _structural(text, rng)
        elif roll < 0.4:
            text = _semantic(text, rng)
        else:
            text = _text_edit(text, rng)
    data = text.encode("utf-8", errors="surrogatepass")
    if rng.random() < 0.05:
        pos = rng.randrange(len(data) + 1)
        data = (
            data[:pos] + rng.choice([b"\x00", b"\xff\xfe", b"\xef\xbb\xbf", b"\xc3"]) + (data[pos:])
        )
    return data
