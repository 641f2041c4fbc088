"""The one reader of users' files (scenes, missions, policies, vision contexts).

YAML is read with YAML 1.2 booleans: PyYAML follows YAML 1.1, where ``on``, ``off``, ``yes`` and
``no`` are booleans too; that turns a scene's ``relation: on`` into ``True``. Every saytree file
is read through :func:`read_data_file` (or :func:`load_yaml` for text already in hand), so that
words stay words and every file meets the same limits before a schema looks at it:

- at most :data:`MAX_FILE_BYTES`, UTF-8 text (a UTF-8 byte order mark is allowed);
- no duplicate keys in a mapping (YAML would keep the last one silently);
- nesting at most :data:`MAX_DEPTH` deep, at most :data:`MAX_VALUES` values once aliases expand;
- every number finite and within ±:data:`MAX_MAGNITUDE` (``.inf``, ``.nan``, a 400-digit integer
  are refused here, naming the field, whatever field they are in).

Ranges that depend on what a number means (a size, a speed, seconds) are the schemas' job.
"""

from __future__ import annotations

import difflib
import json
import math
import re
from collections.abc import Callable, Collection, Hashable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from robot_models.errors import FieldError

MAX_FILE_BYTES = 4 * 1024 * 1024  # [bytes] a scene at every count limit of primitives.world is ~1-2 MB
MAX_DEPTH = 16  # nesting levels; the deepest schema (a mission's vision step) needs 7
MAX_VALUES = 2_000_000  # values after anchors and aliases expand
MAX_MAGNITUDE = 2.0**53  # beyond this, integers do not survive the conversion to float
_MAX_DIGITS = 20  # an integer literal longer than this is refused before Python converts it

_Base: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when built with it


class DuplicateKeyError(yaml.YAMLError):
    """A mapping has the same key twice.

    Attributes:
        key: The key, as written.
        line: 1-based line of the second occurrence.
        first_line: 1-based line of the first.
    """

    def __init__(self, key: str, line: int, first_line: int) -> None:
        self.key = key
        self.line = line
        self.first_line = first_line
        super().__init__(f"duplicate key {key!r} on line {line} (first on line {first_line})")


class _TooLong:
    """An integer literal with too many digits to convert (reported with its field by the walk)."""

    def __init__(self, text: str) -> None:
        self.digits = len(text.lstrip("+-"))


class _Loader(_Base):  # type: ignore[valid-type,misc]
    """A safe loader with YAML 1.2 booleans that refuses duplicate keys and endless integers."""

    def construct_mapping(self, node: yaml.Node, deep: bool = False) -> dict[Hashable, Any]:
        if isinstance(node, yaml.MappingNode):
            first: dict[Hashable, int] = {}
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                if not isinstance(key, Hashable):
                    continue  # the base class reports it
                line = key_node.start_mark.line + 1
                if key in first:
                    raise DuplicateKeyError(str(key), line, first[key])
                first[key] = line
        mapping: dict[Hashable, Any] = super().construct_mapping(node, deep=deep)
        return mapping

    def construct_yaml_int(self, node: yaml.Node) -> int | _TooLong:
        text = str(self.construct_scalar(node))  # type: ignore[arg-type]
        if len(text.replace("_", "").lstrip("+-")) > _MAX_DIGITS:
            return _TooLong(text)
        value: int = super().construct_yaml_int(node)
        return value


_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)
_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)


def load_yaml(text: str) -> Any:
    """Parse YAML text with YAML 1.2 booleans.

    Raises:
        yaml.YAMLError: Bad syntax, or a duplicate key (:class:`DuplicateKeyError`).
    """
    return yaml.load(text, Loader=_Loader)


FileError = Callable[[str, str, str], Exception]
"""Builds the error for ``(file, field, problem)``: ``SceneError``, ``InputFileError``…"""


class _ContentError(Exception):
    """What is wrong with a file's content, before the file's name is attached."""

    def __init__(self, field: str, problem: str) -> None:
        super().__init__(problem)
        self.field = field
        self.problem = problem


def read_data_file(path: str | Path, error: FileError) -> Any:
    """Read a user's YAML file (JSON when it ends in ``.json``) within the limits above.

    Raises:
        Exception: ``error(file, field, problem)`` when the file cannot be read, is too large, is
            not UTF-8, does not parse, or holds a value no saytree file may hold.
    """
    file = Path(path)
    try:
        with file.open("rb") as handle:
            raw = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise error(str(file), "", f"cannot read: {exc.strerror or exc}") from None
    is_json = file.suffix.lower() == ".json"
    try:
        if len(raw) > MAX_FILE_BYTES:
            raise _ContentError(
                "", f"larger than {MAX_FILE_BYTES // 2**20} MB, the most a saytree file may be"
            )
        text = _utf8(raw)
        data = _parse_json(text) if is_json else _parse_yaml(text)
        _check_values(data)
    except _ContentError as refused:
        raise error(str(file), refused.field, refused.problem) from None
    return data


def _utf8(raw: bytes) -> str:
    start = 3 if raw.startswith(b"\xef\xbb\xbf") else 0
    try:
        text = raw[start:].decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _ContentError("", f"not UTF-8 text at byte {start + exc.start}") from None
    nul = text.find("\x00")
    if nul >= 0:
        at = start + len(text[:nul].encode("utf-8"))
        raise _ContentError("", f"not UTF-8 text at byte {at} (a NUL byte: UTF-16 or a binary file?)")
    return text


def _parse_yaml(text: str) -> Any:
    try:
        return load_yaml(text)
    except DuplicateKeyError as exc:
        raise _ContentError(
            exc.key, f"duplicate key on line {exc.line} (first on line {exc.first_line})"
        ) from None
    except yaml.YAMLError as exc:
        raise _ContentError("", f"not valid YAML: {' '.join(str(exc).split())}") from None
    except RecursionError:
        raise _ContentError("", f"nested deeper than {MAX_DEPTH} levels") from None


def _parse_json(text: str) -> Any:
    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        mapping: dict[str, Any] = {}
        for key, value in items:
            if key in mapping:
                raise _ContentError(key, "duplicate key")
            mapping[key] = value
        return mapping

    def integer(literal: str) -> int | _TooLong:
        return _TooLong(literal) if len(literal.lstrip("-")) > _MAX_DIGITS else int(literal)

    try:
        return json.loads(text, object_pairs_hook=pairs, parse_int=integer)
    except json.JSONDecodeError as exc:
        raise _ContentError("", f"not valid JSON: {' '.join(str(exc).split())}") from None
    except RecursionError:
        raise _ContentError("", f"nested deeper than {MAX_DEPTH} levels") from None


def _check_values(data: Any) -> None:
    """Refuse the first value, in document order, that no saytree file may hold (see above)."""
    stack: list[tuple[str, Any, int]] = [("", data, 0)]
    count = 0
    while stack:
        path, value, depth = stack.pop()
        count += 1
        if count > MAX_VALUES:
            raise _ContentError("", f"more than {MAX_VALUES} values (once anchors and aliases expand)")
        if isinstance(value, dict | list):
            if depth >= MAX_DEPTH:
                raise _ContentError(path, f"nested deeper than {MAX_DEPTH} levels")
            entries = (
                [(field_path(path, str(k)), v) for k, v in value.items()]
                if isinstance(value, dict)
                else [(f"{path}[{i}]", v) for i, v in enumerate(value)]
            )
            stack.extend((p, v, depth + 1) for p, v in reversed(entries))
        elif isinstance(value, _TooLong):
            raise _ContentError(
                path, f"a {value.digits}-digit number is too large (at most ±{MAX_MAGNITUDE:.1e})"
            )
        elif isinstance(value, bool):
            continue
        elif isinstance(value, float) and not math.isfinite(value):
            raise _ContentError(path, f"expected a finite number, got {value}")
        elif isinstance(value, int | float) and abs(value) > MAX_MAGNITUDE:
            raise _ContentError(path, f"{value:g} is too large (at most ±{MAX_MAGNITUDE:.1e})")


def field_path(path: str, key: str) -> str:
    """Join a field path and a key: ``objects[3]`` + ``at`` → ``objects[3].at``."""
    if not path:
        return key
    return f"{path}{key}" if key.startswith("[") else f"{path}.{key}"


def unknown_key(key: object, allowed: Collection[str], where: str = "") -> str:
    """Say what is wrong with an unknown key: what is allowed, and the likely intended key.

    Args:
        key: The key as written.
        allowed: The keys allowed there.
        where: What the mapping is, for the message ("for a command step").
    """
    close = difflib.get_close_matches(str(key), list(allowed), n=1, cutoff=0.6)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    return f"unknown key{' ' + where if where else ''} (allowed: {', '.join(allowed)}){hint}"


def read_detections_file(path: str | Path, error: FileError) -> list[Any]:
    """Read a vision-context file: ``{detections: [...], timestamp: …}`` or a plain list.

    Returns:
        The detections as written (validated by ``Scene.set_detections``).

    Raises:
        Exception: ``error(file, field, problem)`` for an unreadable file or the wrong shape.
    """
    data = read_data_file(path, error)
    if isinstance(data, dict):
        allowed = ("detections", "timestamp")
        for key in data:
            if key not in allowed:
                raise error(str(path), str(key), unknown_key(key, allowed))
        if "detections" not in data:
            raise error(str(path), "detections", "required")
        data = data["detections"]
    if data is None:
        return []
    if not isinstance(data, list):
        raise error(str(path), "detections", "expected a list of detections, or {detections: [...]}")
    return data


@dataclass(frozen=True)
class Range:
    """The values a number field may take, and its unit (for the message)."""

    low: float
    high: float
    unit: str = ""
    above_low: bool = False  # the low end itself is excluded


class FieldReader:
    """Typed access to one mapping of a user's file, naming the file and field path in every error.

    Every schema (scenes, policies, missions) reads its mappings through this one class, so a
    wrong field reads the same everywhere: ``home.yaml: objects[3].size[0]: must be ≤ 10 m, got
    40``. Unknown keys are refused when the reader is made (``keys``), or after the schema has
    read what it knows (:meth:`reject_unknown`).

    Args:
        source: The file (or ``<dict>``).
        path: Where this mapping is in it (``objects[3]``; empty for the top).
        data: The mapping.
        keys: The keys allowed here, checked at once; ``None`` to check later.
        error: The :class:`~robot_models.errors.FieldError` subclass to raise.

    Raises:
        FieldError: ``data`` is not a mapping, or has a key not in ``keys``.
    """

    def __init__(
        self,
        source: str,
        path: str,
        data: Any,
        keys: Sequence[str] | None = None,
        *,
        error: type[FieldError] = FieldError,
    ) -> None:
        self.source = source
        self.path = path
        self.error = error
        if not isinstance(data, Mapping):
            raise error(source, path, f"expected a mapping, got {type(data).__name__}")
        self.data: Mapping[str, Any] = data
        self.used: set[str] = set()
        if keys is not None:
            unknown = [k for k in data if k not in keys]
            if unknown:
                raise self.fail(str(unknown[0]), unknown_key(unknown[0], keys))

    def fail(self, key: str, problem: str) -> FieldError:
        """The error for ``key`` of this mapping (``""``: the mapping itself)."""
        return self.error(self.source, field_path(self.path, key) if key else self.path, problem)

    def reject_unknown(self, also: Collection[str] = (), where: str = "") -> None:
        """Refuse any key that was not read (nor in ``also``)."""
        allowed = sorted({*also, *self.used})
        for key in self.data:
            if key not in allowed:
                raise self.fail(str(key), unknown_key(key, allowed, where))

    def get(self, key: str) -> Any:
        """The raw value (``None`` when absent)."""
        self.used.add(key)
        return self.data.get(key)

    def has(self, key: str) -> bool:
        """Whether ``key`` is there and not null."""
        return self.get(key) is not None

    def text(
        self,
        key: str,
        default: str | None = None,
        *,
        required: bool = False,
        choices: Sequence[str] | None = None,
    ) -> str | None:
        """A non-empty string (stripped), one of ``choices`` when given."""
        value = self.get(key)
        if value is None:
            if required:
                raise self.fail(key, f"required (one of {', '.join(choices)})" if choices else "required")
            return default
        if not isinstance(value, str) or not value.strip():
            raise self.fail(key, f"expected a non-empty string, got {value!r}")
        value = value.strip()
        if choices is not None and value not in choices:
            raise self.fail(key, f"{value!r} is not one of {', '.join(choices)}")
        return value

    def req_str(self, key: str) -> str:
        """A required non-empty string."""
        value = self.text(key, required=True)
        assert value is not None  # required=True raised otherwise
        return value

    def words(self, key: str, *, required: bool = False, choices: Sequence[str] | None = None) -> list[str]:
        """A list of words (a single string is a list of one), lower-cased, spaces folded."""
        value = self.get(key)
        if value is None:
            if required:
                raise self.fail(key, "required")
            return []
        if isinstance(value, str):
            value = [value]
        if not isinstance(value, list):
            raise self.fail(key, f"expected a list of strings, got {value!r}")
        out: list[str] = []
        for i, item in enumerate(value):
            if not isinstance(item, str) or not item.strip():
                raise self.fail(f"{key}[{i}]", f"expected a non-empty string, got {item!r}")
            word = " ".join(item.lower().split())
            if choices is not None and word not in choices:
                raise self.fail(f"{key}[{i}]", f"{item!r} is not one of {', '.join(choices)}")
            out.append(word)
        return out

    def flag(self, key: str, default: bool = False) -> bool:
        """``true`` or ``false``."""
        value = self.get(key)
        if value is None:
            return default
        if not isinstance(value, bool):
            raise self.fail(key, f"expected true or false, got {value!r}")
        return value

    def checked(self, key: str, value: Any, limits: Range) -> float:
        """Check that ``value`` (found at ``key``) is a finite number within ``limits``."""
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(key, f"expected a finite number, got {value!r}")
        unit = f" {limits.unit}" if limits.unit else ""
        if value < limits.low or (limits.above_low and value == limits.low):
            raise self.fail(
                key, f"must be {'>' if limits.above_low else '≥'} {limits.low:g}{unit}, got {value!r}"
            )
        if value > limits.high:
            raise self.fail(key, f"must be ≤ {limits.high:g}{unit}, got {value!r}")
        return float(value)

    def number(self, key: str, default: float | None, limits: Range) -> float | None:
        """A number within ``limits`` (``default`` when absent)."""
        value = self.get(key)
        if value is None:
            return default
        return self.checked(key, value, limits)

    def vector(
        self, key: str, limits: tuple[Range, ...], *, required: bool = False, short: int | None = None
    ) -> tuple[float, ...] | None:
        """A list of numbers, one range each (``short``: the list may stop after that many)."""
        value = self.get(key)
        if value is None:
            if required:
                raise self.fail(key, "required")
            return None
        lengths = (len(limits),) if short is None else (short, len(limits))
        if not isinstance(value, list | tuple) or len(value) not in lengths:
            want = " or ".join(str(n) for n in lengths)
            raise self.fail(key, f"expected a list of {want} numbers, got {value!r}")
        return tuple(self.checked(f"{key}[{i}]", v, limits[i]) for i, v in enumerate(value))

    def items(self, key: str, most: int | None = None, what: str = "file") -> list[Any]:
        """A list (at most ``most`` entries)."""
        value = self.get(key)
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.fail(key, f"expected a list, got {type(value).__name__}")
        if most is not None and len(value) > most:
            raise self.fail(key, f"{len(value)} entries, more than the {most} a {what} may have")
        return value
