"""Reading an experiment file within fixed bounds, before any Python object is built.

`read_document(path)` answers within a fraction of a second for any file: it refuses, as an
`ExperimentError` (`file:line: field: what is wrong`), anything that is not a regular file, a
file over `MAX_FILE_BYTES`, and then walks PyYAML's event stream (the SafeLoader's parser, which
does not recurse) and refuses anchors and aliases (experiment files do not need them; an alias
bomb grows exponentially), nesting deeper than `MAX_DEPTH` levels (PyYAML's composer and
constructor recurse, so `[[[[...` a few thousand deep would end in a `RecursionError`) and more
than `MAX_NODES` values (the composer costs ~50 us a node in pure Python). Only then are the
checked events composed and constructed by the SafeLoader's own composer and constructor (no tag
runs code; the text is parsed once); a key given twice in one mapping (PyYAML would keep the
last without a word) and a value the constructor cannot read (`2019-13-45` as a date) are named
with their line.
"""

from __future__ import annotations

import stat
from pathlib import Path
from typing import Any

import yaml

MAX_FILE_BYTES = 32 * 1024
"""The largest experiment file read (the shipped ones are under 2 KiB; PyYAML's pure-Python
scanner reads ~150 KiB/s)."""
MAX_DEPTH = 12
"""The deepest nesting of mappings and lists (the shipped files nest 6 deep)."""
MAX_NODES = 2000
"""The most YAML values (scalars, mappings, lists) in one file (the shipped ones have < 200)."""


class ExperimentError(Exception):
    """Bad experiment input; `str()` is `file:line: field: what is wrong`, one per line."""

    def __init__(self, problems: list[tuple[str, int | None, str, str]]):
        self.problems = problems
        super().__init__("\n".join(format_problem(*p) for p in problems))


def format_problem(file: str, line: int | None, field: str, message: str) -> str:
    """One problem as `file:line: field: message` (line 1 when the line is not known)."""
    return f"{file}:{line if line is not None else 1}: {field}: {message}"


def _fail(name: str, line: int | None, field: str, message: str) -> ExperimentError:
    return ExperimentError([(name, line, field, message)])


def _read_text(path: Path) -> str:
    """The file's text, at most `MAX_FILE_BYTES`; refuses directories, devices, pipes."""
    name = str(path)
    try:
        info = path.stat()
    except (FileNotFoundError, NotADirectoryError):
        raise _fail(name, None, "<file>", "no such file") from None
    except OSError as exc:
        raise _fail(name, None, "<file>", f"cannot read: {exc.strerror or exc}") from None
    if stat.S_ISDIR(info.st_mode):
        raise _fail(name, None, "<file>", "is a directory, not a YAML file")
    if not stat.S_ISREG(info.st_mode):
        raise _fail(name, None, "<file>", "not a regular file (a device, pipe or socket)")
    too_big = (
        f"over the limit of {MAX_FILE_BYTES} bytes for an experiment file "
        "(the shipped ones are under 2 KiB)"
    )
    if info.st_size > MAX_FILE_BYTES:
        raise _fail(name, None, "<file>", f"{info.st_size} bytes, {too_big}")
    try:
        with open(path, "rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise _fail(name, None, "<file>", f"cannot read: {exc.strerror or exc}") from None
    if len(raw) > MAX_FILE_BYTES:  # it grew since stat()
        raise _fail(name, None, "<file>", f"more than {MAX_FILE_BYTES} bytes, {too_big}")
    return raw.decode("utf-8", errors="replace")


def _yaml_problem(name: str, exc: yaml.YAMLError) -> ExperimentError:
    mark = getattr(exc, "problem_mark", None)
    line = mark.line + 1 if mark else None
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    if isinstance(exc, yaml.constructor.ConstructorError) and "for the tag" in problem:
        return _fail(name, line, "<yaml>", f"tag not allowed (YAML is loaded safely): {problem}")
    return _fail(name, line, "<yaml>", f"not valid YAML: {problem}")


def check_events(text: str, name: str) -> list[yaml.Event]:
    """The event stream, checked: no anchor, no alias, at most `MAX_DEPTH` deep, `MAX_NODES`
    values.

    Raises:
        ExperimentError: at the first event over a bound, or at the first syntax error.
    """
    depth = 0
    nodes = 0
    events: list[yaml.Event] = []
    try:
        for event in yaml.parse(text, Loader=yaml.SafeLoader):
            events.append(event)
            if not isinstance(event, yaml.NodeEvent):
                if isinstance(event, yaml.CollectionEndEvent):
                    depth -= 1
                continue
            line = event.start_mark.line + 1
            if isinstance(event, yaml.AliasEvent):
                raise _fail(
                    name, line, "<yaml>",
                    f"alias *{event.anchor} not allowed: experiment files take no anchors or "
                    "aliases; write the value out",
                )  # fmt: skip
            if event.anchor is not None:
                raise _fail(
                    name, line, "<yaml>",
                    f"anchor &{event.anchor} not allowed: experiment files take no anchors or "
                    "aliases; write the value out",
                )  # fmt: skip
            nodes += 1
            if nodes > MAX_NODES:
                raise _fail(name, line, "<yaml>", f"more than {MAX_NODES} values in one file")
            if isinstance(event, yaml.CollectionStartEvent):
                depth += 1
                if depth > MAX_DEPTH:
                    raise _fail(
                        name, line, "<yaml>",
                        f"nested deeper than {MAX_DEPTH} levels of mappings and lists",
                    )  # fmt: skip
    except yaml.YAMLError as exc:
        raise _yaml_problem(name, exc) from None
    return events


class _Replay(yaml.composer.Composer, yaml.constructor.SafeConstructor, yaml.resolver.Resolver):
    """The SafeLoader's composer, constructor and resolver, fed with events already parsed."""

    def __init__(self, events: list[yaml.Event]):
        self._events = events
        self._next = 0
        yaml.composer.Composer.__init__(self)
        yaml.constructor.SafeConstructor.__init__(self)
        yaml.resolver.Resolver.__init__(self)

    def check_event(self, *choices) -> bool:
        if self._next >= len(self._events):
            return False
        return not choices or isinstance(self._events[self._next], choices)

    def peek_event(self) -> yaml.Event | None:
        return self._events[self._next] if self._next < len(self._events) else None

    def get_event(self) -> yaml.Event:
        self._next += 1
        return self._events[self._next - 1]


def _line_map(root: yaml.Node | None) -> tuple[dict[tuple, int], tuple[tuple, int, int] | None]:
    """(key path) -> 1-based line, from the YAML node tree (at most `MAX_DEPTH` deep), and the
    first key given twice in one mapping, as (its path, its line, the first one's line), or
    None: PyYAML keeps the last without a word, so the first would be read by no one."""
    lines: dict[tuple, int] = {}
    duplicates: list[tuple[tuple, int, int]] = []

    def walk(node, path):
        lines[path] = node.start_mark.line + 1
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                if not isinstance(key, yaml.ScalarNode):  # a list or mapping as a key
                    continue
                key_path, line = path + (key.value,), key.start_mark.line + 1
                if key_path in lines:  # only this mapping writes its keys' paths
                    duplicates.append((key_path, line, lines[key_path]))
                lines[key_path] = line
                walk(value, key_path)
                lines[key_path] = line
        elif isinstance(node, yaml.SequenceNode):
            for i, item in enumerate(node.value):
                walk(item, path + (i,))

    if root is not None:
        walk(root, ())
    return lines, (duplicates[0] if duplicates else None)


def _unreadable_value(name: str, root: yaml.Node, exc: Exception) -> ExperimentError:
    """The first scalar the constructor cannot read (`exc` came from constructing `root`)."""
    probe = yaml.SafeLoader("")
    stack = [root]
    try:
        while stack:
            node = stack.pop()
            if isinstance(node, yaml.ScalarNode):
                try:
                    probe.construct_object(node, deep=True)
                except Exception as inner:  # any constructor failure is bad input
                    value = node.value if len(node.value) <= 40 else node.value[:37] + "..."
                    return _fail(
                        name, node.start_mark.line + 1, "<yaml>",
                        f"cannot read the value {value!r}: {inner}",
                    )  # fmt: skip
            elif isinstance(node, yaml.SequenceNode):
                stack.extend(reversed(node.value))
            elif isinstance(node, yaml.MappingNode):
                for key, value in reversed(node.value):
                    stack.extend((value, key))
    finally:
        probe.dispose()
    return _fail(name, root.start_mark.line + 1, "<yaml>", f"cannot read this YAML: {exc}")


def read_document(path: Path) -> tuple[Any, dict[tuple, int]]:
    """Read an experiment file within the bounds; (the document, key path -> line).

    Raises:
        ExperimentError: the file cannot be read, is over a bound, is not valid YAML, or is
            empty. The document may be any YAML value; the caller checks it is a mapping.
    """
    name = str(path)
    text = _read_text(path)
    if not text.strip():
        raise _fail(name, None, "<file>", "empty file, expected an experiment")
    loader = _Replay(check_events(text, name))
    try:
        root = loader.get_single_node()
        lines, duplicate = _line_map(root)
        if duplicate is not None:
            key_path, line, first_line = duplicate
            raise _fail(
                name, line, ".".join(str(p) for p in key_path),
                f"given twice in one mapping (first on line {first_line}); "
                "only one of them would be read",
            )  # fmt: skip
        try:
            data = loader.construct_document(root) if root is not None else None
        except yaml.YAMLError:
            raise
        except Exception as exc:  # e.g. ValueError for the date 2019-13-45
            raise _unreadable_value(name, root, exc) from None
    except yaml.YAMLError as exc:
        raise _yaml_problem(name, exc) from None
    return data, lines
