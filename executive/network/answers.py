"""Status and tree queries, answered off the control loop from what it last made.

The control loop owns the executive; queries must not reach it. Instead the loop leaves on a
:class:`Board` what a query may want — the status (encoded, remade at most a few times a
second and whenever a command's status changed), the latest tree snapshot, and the BT.CPP XML
when someone asked for it — and two threads answer from the board.

Zenoh holds each queryable's waiting queries in a ring of :data:`RING` (the oldest are
dropped in Zenoh itself, without Python, and their askers get an empty answer at once); each
thread answers at most :attr:`AnswerLimits.rate` queries a second, and one client (a query's
``client`` parameter) at most :attr:`AnswerLimits.client_rate`, past which it gets an error
reply. A query flood therefore costs the robot a bounded amount of work, however fast it comes.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from executive.display import FORMATS, render
from executive.errors import SaytreeError
from executive.network.inbox import TokenBucket

RING = 32
"""Queries each queryable holds for its thread; older ones are dropped (answered empty)."""
XML_WAIT = 5.0  # [s] how long a tree?format=xml query waits for the control loop to render it

TREE_ENCODINGS = {
    "ascii": "text/plain;charset=utf-8",
    "unicode": "text/plain;charset=utf-8",
    "dot": "text/vnd.graphviz",
    "svg": "image/svg+xml",
    "png": "image/png",
    "xml": "application/xml",
    "json": "application/json",
}


@dataclass(frozen=True, kw_only=True)
class AnswerLimits:
    """How many queries of one kind a robot answers.

    Attributes:
        rate: Queries answered per second, all clients together [1/s].
        burst: Queries answered at once.
        client_rate: Queries answered per second to one client [1/s].
        client_burst: Queries answered at once to one client.
        clients: Clients remembered; the least recently heard is forgotten.
    """

    rate: float = 500.0  # [1/s]
    burst: int = 100
    client_rate: float = 100.0  # [1/s]
    client_burst: int = 100
    clients: int = 256


STATUS_LIMITS = AnswerLimits()
TREE_LIMITS = AnswerLimits(rate=50.0, burst=20, client_rate=20.0, client_burst=20)


class Board:
    """What the control loop last made for queries (written by the loop, read by the answerers)."""

    def __init__(self, status: bytes, tree: dict[str, Any]) -> None:
        self.status = status
        self.tree = tree
        self.tree_version = 0
        self._xml: tuple[int, str | SaytreeError] | None = None  # (serial, xml or the error)
        self._xml_serial = 0
        self._xml_wanted = threading.Event()
        self._xml_made = threading.Condition()

    def set_tree(self, tree: dict[str, Any]) -> None:
        """Publish a new tree snapshot (the loop)."""
        self.tree = tree
        self.tree_version += 1

    @property
    def xml_wanted(self) -> bool:
        """Whether a query waits for the loop to render the live tree as XML."""
        return self._xml_wanted.is_set()

    def set_xml(self, xml: str | SaytreeError) -> None:
        """Hand over the XML asked for, or why it could not be made (the loop)."""
        with self._xml_made:
            self._xml_serial += 1
            self._xml = (self._xml_serial, xml)
            self._xml_wanted.clear()
            self._xml_made.notify_all()

    def wait_xml(self, timeout: float) -> str | SaytreeError | None:
        """Ask the loop for the XML of the live tree and wait for it (``None``: not in time)."""
        with self._xml_made:
            asked = self._xml_serial
            self._xml_wanted.set()
            self._xml_made.wait_for(lambda: self._xml_serial > asked, timeout)
            if self._xml is None or self._xml[0] <= asked:
                return None
            return self._xml[1]

    def close(self) -> None:
        """Release whoever waits for XML."""
        self.set_xml(SaytreeError("the robot's server shut down"))


class Answerer:
    """One queryable and the thread that answers it.

    Args:
        zenoh: The Zenoh module.
        session: The robot's session.
        key: The queryable's key expression.
        answer: Turn a query into ``(payload, encoding)`` or an error message.
        limits: How many queries it answers.
        warn: Report a problem.
    """

    def __init__(
        self,
        zenoh: Any,
        session: Any,
        key: str,
        answer: Callable[[Any], tuple[bytes, str] | str],
        *,
        limits: AnswerLimits,
        warn: Callable[[str], None],
    ) -> None:
        self.zenoh = zenoh
        self.key = key
        self.answer = answer
        self.limits = limits
        self.warn = warn
        self.answered = 0
        self.refused = 0
        now = time.monotonic()
        self._total = TokenBucket(limits.rate, limits.burst, now)
        self._clients: OrderedDict[str, TokenBucket] = OrderedDict()
        self._closing = False
        self.queryable = session.declare_queryable(key, zenoh.handlers.RingChannel(RING))
        self._thread = threading.Thread(target=self._run, name=f"saytree-answer {key}", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while True:
            try:
                query = self.queryable.handler.recv()
            except self.zenoh.ZError:
                return  # undeclared: the channel is closed
            except Exception as exc:  # Zenoh's own RuntimeError ("Already borrowed") when closing
                if self._closing:
                    return
                self.warn(f"receiving on {self.key}: {exc!r}")
                time.sleep(0.01)
                continue
            try:
                self._serve(query)
            except Exception as exc:  # one bad query must not stop the answers
                self.warn(f"answering {self.key}: {exc!r}")
            finally:
                _finalise(query)

    def _serve(self, query: Any) -> None:
        now = time.monotonic()
        while not self._total.take(now):
            time.sleep(1.0 / self.limits.rate)  # meanwhile Zenoh drops the oldest of the ring
            now = time.monotonic()
        client = str(query.parameters.get("client") or "")[:64]
        bucket = self._clients.get(client)
        if bucket is None:
            bucket = self._clients[client] = TokenBucket(
                self.limits.client_rate, self.limits.client_burst, now
            )
            if len(self._clients) > self.limits.clients:
                self._clients.popitem(last=False)
        else:
            self._clients.move_to_end(client)
        if not bucket.take(now):
            self.refused += 1
            self._reply_err(
                query, f"rate limit: at most {self.limits.client_rate:g} queries a second on {self.key}"
            )
            return
        result = self.answer(query)
        if isinstance(result, str):
            self._reply_err(query, result)
            return
        payload, encoding = result
        try:
            query.reply(self.key, payload, encoding=encoding)
            self.answered += 1
        except self.zenoh.ZError as exc:
            self.warn(f"cannot reply on {self.key}: {exc}")

    def _reply_err(self, query: Any, message: str) -> None:
        with contextlib.suppress(self.zenoh.ZError):
            query.reply_err(message.encode("utf-8"), encoding="text/plain;charset=utf-8")

    def close(self, timeout: float = 1.0) -> None:
        """Undeclare the queryable and let the thread end."""
        self._closing = True
        with contextlib.suppress(Exception):  # the answering thread may hold the channel: never raise here
            self.queryable.undeclare()
        self._thread.join(timeout)


def answer_status(board: Board) -> Callable[[Any], tuple[bytes, str] | str]:
    """Answer ``saytree/<id>/status`` with the status on the board."""
    return lambda query: (board.status, "application/json")


class TreeAnswers:
    """Answer ``saytree/<id>/tree?format=F`` from the board's snapshot (XML: the loop's).

    A rendering is kept until the snapshot changes, so a flood of ``png`` queries runs Graphviz
    once a snapshot, not once a query.
    """

    def __init__(self, board: Board) -> None:
        self.board = board
        self._cache: dict[str, tuple[bytes, str] | str] = {}
        self._cache_version = -1

    def __call__(self, query: Any) -> tuple[bytes, str] | str:
        fmt = query.parameters.get("format") or "json"
        if fmt not in FORMATS:
            return f"unknown format {fmt!r} (choose from {', '.join(FORMATS)})"
        if fmt == "xml":
            xml = self.board.wait_xml(XML_WAIT)
            if xml is None:
                return "the robot did not render its tree in time; try again"
            if isinstance(xml, SaytreeError):
                return str(xml)
            return xml.encode("utf-8"), TREE_ENCODINGS[fmt]
        version, tree = self.board.tree_version, self.board.tree
        if version != self._cache_version:
            self._cache = {}
            self._cache_version = version
        result = self._cache.get(fmt)
        if result is None:
            try:
                content = render(tree, fmt)
                payload = content if isinstance(content, bytes) else content.encode("utf-8")
                result = (payload, TREE_ENCODINGS[fmt])
            except SaytreeError as exc:  # no Graphviz for svg/png
                result = str(exc)
            self._cache[fmt] = result
        return result


def _finalise(query: Any) -> None:
    """Tell Zenoh a query is answered (``drop()``; older releases finalise on garbage collection)."""
    drop = getattr(query, "drop", None)
    if callable(drop):
        with contextlib.suppress(Exception):
            drop()
