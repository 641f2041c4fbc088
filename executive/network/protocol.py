"""What travels over the network: key expressions, command validation, JSON encoding.

Nothing here imports Zenoh, so the protocol can be checked (and tested) without it.

Every key expression of one robot starts with ``saytree/<robot id>/``; the rest mirrors the
recording topics of ``DESIGN.md`` (``/language/action_status`` becomes
``saytree/r1/language/action_status``). A command is the JSON object
``{id?, text, source?, client?}``; :func:`decode_command` turns a payload into a
:class:`Command` or a :class:`Rejection` that names the problem, and never raises, whatever the
bytes.

Command ids belong to their client: ``client`` (a console's session id) namespaces ``id``, so
two consoles can both number their commands from 1. Every status message carries both.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from executive.errors import UsageError
from executive.recording import finite, json_default
from primitives.actions import FINAL as FINAL  # re-exported: the network speaks the same statuses

PREFIX = "saytree"
DEFAULT_PORT = 7447
DEFAULT_ENDPOINT = f"tcp/127.0.0.1:{DEFAULT_PORT}"
"""Where ``serve`` listens and ``send``/``fleet`` connect when told nothing: loopback only."""

QUEUE_LIMIT = 100
"""Commands that may wait in a robot's queue (the running one not counted); more are refused."""
INBOX_LIMIT = 64
"""Commands received but not yet handed to the executive; more are refused at once."""
MAX_PAYLOAD_BYTES = 64 * 1024
"""Larger command payloads are refused without being decoded (a command is at most a few kB)."""
MAX_TEXT_CHARS = 2000
"""Longest command text accepted (the parser's own limit too: nobody says 10 kB to a robot)."""
MAX_ID_CHARS = 128
MAX_SOURCE_CHARS = 64
MAX_NUMBER_DIGITS = 100
"""Longest integer read from a payload: Python refuses to convert past 4,300 digits (and takes
quadratic time to get there); no field of a command needs more than a few."""


_ROBOT_ID = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,63}")
_CLIENT_ID = re.compile(r"[A-Za-z0-9_.:-]{1,64}")


def check_robot_id(robot_id: str) -> str:
    """Return ``robot_id`` if it can be one chunk of a key expression.

    Raises:
        UsageError: It is empty, too long, or holds a character that Zenoh reserves (``/ * $ ? #``)
            or that would make the robot hard to address from a shell.
    """
    if not isinstance(robot_id, str) or not _ROBOT_ID.fullmatch(robot_id):
        raise UsageError(
            f"robot id {robot_id!r} must be 1..64 characters of letters, digits, '_', '.' or '-' "
            "(not starting with '.' or '-')"
        )
    return robot_id


@dataclass(frozen=True)
class Keys:
    """The key expressions of one robot (``saytree/<id>/...``)."""

    robot_id: str

    @property
    def root(self) -> str:
        """``saytree/<id>``."""
        return f"{PREFIX}/{self.robot_id}"

    @property
    def commands(self) -> str:
        """Subscribed by the robot: ``{id?, text, source?}``."""
        return f"{self.root}/language/commands"

    @property
    def action_status(self) -> str:
        """Published: ``{id, status, message, step, ...}`` for every status change."""
        return f"{self.root}/language/action_status"

    @property
    def parse(self) -> str:
        """Published: ``{id, ...ParseResult}`` once a command is parsed."""
        return f"{self.root}/language/parse"

    @property
    def tree_snapshot(self) -> str:
        """Published: ``{tick, nodes}`` when a status changed (rate-limited)."""
        return f"{self.root}/tree/snapshot"

    @property
    def joint_states(self) -> str:
        """Published: ``{name, position, velocity}`` (decimated)."""
        return f"{self.root}/joint_states"

    @property
    def base(self) -> str:
        """Published: ``{x, y, yaw, vx, vy, vyaw}`` (decimated)."""
        return f"{self.root}/robot/base"

    @property
    def world_objects(self) -> str:
        """Published: ``{objects: [{id, position, held_by}]}`` when anything moved (decimated)."""
        return f"{self.root}/world/objects"

    @property
    def speech(self) -> str:
        """Published: ``{text, to}``."""
        return f"{self.root}/speech"

    @property
    def safety_event(self) -> str:
        """Published: ``{guard, verdict, message}``."""
        return f"{self.root}/safety/event"

    @property
    def status(self) -> str:
        """Queryable: the robot's state, running command and queue."""
        return f"{self.root}/status"

    @property
    def tree(self) -> str:
        """Queryable: a dump of the live tree, ``?format=`` any ``saytree dump`` format."""
        return f"{self.root}/tree"

    @property
    def alive(self) -> str:
        """Liveliness token, present while the robot's server runs."""
        return f"{self.root}/alive"


ALL_ALIVE = f"{PREFIX}/*/alive"
ALL_STATUS = f"{PREFIX}/*/status"


def robot_of(key_expr: str) -> str:
    """Return the robot id in a ``saytree/<id>/...`` key expression (``""`` if it is not one)."""
    parts = str(key_expr).split("/")
    return parts[1] if len(parts) > 2 and parts[0] == PREFIX else ""


@dataclass(frozen=True, kw_only=True)
class Command:
    """A well-formed command received from the network.

    Attributes:
        id: The client's id (or one the server made up when the client sent none).
        text: What was said.
        source: Who said it (``tablet``, ``voice``, ``send``...).
        client: The console that sent it (its session id), ``None`` when it did not say.
        received_at: Wall time it arrived [s, ``time.monotonic()``].
        received_tick: The tick running when it arrived, or the last one when none was
            (``None``: not stamped): the next tick is the first that can act on it.
    """

    id: str
    text: str
    source: str
    client: str | None = None
    received_at: float = 0.0
    received_tick: int | None = None


@dataclass(frozen=True, kw_only=True)
class Rejection:
    """A payload that is not a command, and why.

    Attributes:
        id: The client's id when one could be read, else ``None``.
        message: The problem, for a person to act on.
        client: The sender's client id when one could be read, else ``None``.
    """

    id: str | None
    message: str
    client: str | None = None


def _type_name(value: Any) -> str:
    return {
        dict: "an object",
        list: "an array",
        str: "a string",
        bool: "a boolean",
        int: "a number",
        float: "a number",
        type(None): "null",
    }.get(type(value), type(value).__name__)


def decode_command(payload: bytes, *, default_id: str, received_at: float = 0.0) -> Command | Rejection:
    """Read a command payload, ``{"id": ..., "text": ..., "source": ..., "client": ...}`` as UTF-8 JSON.

    ``id``, ``source`` and ``client`` are optional; keys beyond these are ignored (the format
    may grow), but must be readable JSON all the same.

    Args:
        payload: The raw bytes received.
        default_id: The id to use when the client sent none.
        received_at: Stamped on the command [s].

    Returns:
        The command, or a rejection naming the problem (never raises).
    """
    if len(payload) > MAX_PAYLOAD_BYTES:
        return Rejection(
            id=None, message=f"payload too large: {len(payload)} bytes (limit {MAX_PAYLOAD_BYTES})"
        )
    data, problem, huge = _read_json(payload)
    if problem:
        return Rejection(id=None, message=problem)
    if not isinstance(data, dict):
        return Rejection(
            id=None,
            message=f'a command is a JSON object {{"id", "text", "source", "client"}}, got {_type_name(data)}',
        )
    raw_client = data.get("client")
    client: str | None = None
    if isinstance(raw_client, str) and _CLIENT_ID.fullmatch(raw_client):
        client = raw_client
    elif raw_client is not None:
        shown = f"{raw_client[:80]!r}" if isinstance(raw_client, str) else _type_name(raw_client)
        return Rejection(
            id=None,
            message="'client' must be 1..64 letters, digits, '_', '.', ':' or '-', got " + shown,
        )
    raw_id = data.get("id")
    if raw_id is None:
        command_id = default_id
    elif isinstance(raw_id, str) and 0 < len(raw_id) <= MAX_ID_CHARS:
        command_id = raw_id
    else:
        shown = f"{len(raw_id)} characters" if isinstance(raw_id, str) else _type_name(raw_id)
        return Rejection(
            id=None,
            client=client,
            message=f"'id' must be a string of 1..{MAX_ID_CHARS} characters, got {shown}",
        )
    if huge:
        return Rejection(
            id=command_id,
            client=client,
            message=f"a number in the payload has {huge} digits (limit {MAX_NUMBER_DIGITS})",
        )
    if "text" not in data:
        return Rejection(id=command_id, client=client, message="missing 'text': the command to carry out")
    text = data["text"]
    if not isinstance(text, str):
        return Rejection(
            id=command_id, client=client, message=f"'text' must be a string, got {_type_name(text)}"
        )
    if not text.strip():
        return Rejection(id=command_id, client=client, message="'text' is empty")
    if len(text) > MAX_TEXT_CHARS:
        return Rejection(
            id=command_id,
            client=client,
            message=f"'text' is too long: {len(text)} characters (limit {MAX_TEXT_CHARS})",
        )
    source = data.get("source", "network")
    if not isinstance(source, str) or not 0 < len(source) <= MAX_SOURCE_CHARS:
        shown = f"{len(source)} characters" if isinstance(source, str) else _type_name(source)
        return Rejection(
            id=command_id,
            client=client,
            message=f"'source' must be a string of 1..{MAX_SOURCE_CHARS} characters, got {shown}",
        )
    return Command(id=command_id, text=text, source=source, client=client, received_at=received_at)


def _read_json(payload: bytes) -> tuple[Any, str, int]:
    """Decode UTF-8 JSON, never raising.

    Returns:
        ``(data, "", digits)``, where ``digits`` counts the digits of the longest integer that
        was too long to read (read as 0; 0 when there was none), or ``(None, the problem, 0)``.
    """
    longest = 0

    def parse_int(digits: str) -> int:
        nonlocal longest
        count = len(digits) - digits.startswith("-")
        if count <= MAX_NUMBER_DIGITS:
            return int(digits)
        longest = max(longest, count)
        return 0

    try:
        return json.loads(payload.decode("utf-8"), parse_int=parse_int), "", longest
    except UnicodeDecodeError as exc:
        return None, f"payload is not UTF-8 text: {exc.reason} at byte {exc.start}", 0
    except json.JSONDecodeError as exc:
        return None, f"payload is not JSON: {exc.msg} at character {exc.pos}", 0
    except RecursionError:
        return None, "payload is not JSON: nested too deeply", 0
    except (ValueError, OverflowError, MemoryError) as exc:  # whatever else the decoder refuses
        return None, f"payload is not JSON: {exc}", 0


def encode(message: Mapping[str, Any]) -> bytes:
    """Encode a message as compact UTF-8 JSON (NaN and infinities become ``null``)."""
    try:
        text = json.dumps(message, separators=(",", ":"), allow_nan=False, default=json_default)
    except ValueError:
        text = json.dumps(finite(message), separators=(",", ":"), default=json_default)
    return text.encode("utf-8")


def decode(payload: bytes) -> Any:
    """Decode a JSON payload (``None`` when it is not JSON, or holds an integer too long to read)."""
    data, problem, huge = _read_json(payload)
    return None if problem or huge else data
