"""The console side: find robots, send them commands, follow statuses, query state and trees.

:class:`RobotClient` is what ``saytree send`` and ``saytree fleet`` use, and what a tablet or
voice front-end written in Python can use too::

    with RobotClient(connect=["tcp/robot1.local:7447"]) as client:
        client.wait_for("r1", timeout=10.0)
        watch = client.send("r1", "go to the kitchen")
        final = watch.wait()          # the final action_status message, or None on timeout

Every command carries the client's id (:attr:`RobotClient.client_id`, its Zenoh session id), and
a :class:`CommandWatch` follows the statuses of its own ``(client, id)`` only: another console
using the same command id is another command.
"""

from __future__ import annotations

import contextlib
import itertools
import json
import os
import queue
import threading
import time
import uuid
from collections.abc import Callable, Sequence
from types import TracebackType
from typing import Any, Self

from executive.network.protocol import (
    ALL_ALIVE,
    ALL_STATUS,
    DEFAULT_ENDPOINT,
    FINAL,
    Keys,
    check_robot_id,
    decode,
    encode,
    robot_of,
)
from executive.network.session import NetworkError, make_config, open_session, require_zenoh, zenoh_message
from executive.network.tls import SECURE_ENDPOINT, console_settings, credentials

LINK_TIMEOUT = 2.0  # [s] how long a client waits for its connections to come up
_ids = itertools.count(1)
_session_tag = f"{os.getpid():x}{uuid.uuid4().hex[:6]}"


def new_command_id(prefix: str = "send") -> str:
    """Return a command id unique across processes (``send-1a2b3c4d5e-1``)."""
    return f"{prefix}-{_session_tag}-{next(_ids)}"


class Stream:
    """Messages of one key expression, decoded from JSON, in arrival order.

    Args:
        accept: Keep only the messages this returns true for (all when ``None``).
    """

    def __init__(self, accept: Callable[[Any], bool] | None = None) -> None:
        self.accept = accept
        self.messages: queue.Queue[Any] = queue.Queue()
        self.subscriber: Any = None

    def _on_sample(self, sample: Any) -> None:
        message = decode(sample.payload.to_bytes())
        if message is not None and (self.accept is None or self.accept(message)):
            self.messages.put(message)

    def get(self, timeout: float | None = None) -> Any:
        """Return the next message, or ``None`` when none came within ``timeout`` [s]."""
        try:
            return self.messages.get(timeout=timeout)
        except queue.Empty:
            return None

    def drain(self) -> list[Any]:
        """Return every message received so far."""
        out = []
        while True:
            try:
                out.append(self.messages.get_nowait())
            except queue.Empty:
                return out

    def close(self) -> None:
        """Stop receiving."""
        if self.subscriber is not None:
            with contextlib.suppress(Exception):  # the session may be gone already
                self.subscriber.undeclare()
            self.subscriber = None


class CommandWatch:
    """The statuses of one command sent to one robot.

    Attributes:
        robot_id: The robot.
        id: The command's id.
        client: The client that sent it.
        statuses: The ``action_status`` messages for this client's id, as they arrive.
        parse: The ``parse`` messages for this client's id.
    """

    def __init__(self, robot_id: str, command_id: str, client: str | None = None) -> None:
        self.robot_id = robot_id
        self.id = command_id
        self.client = client

        def mine(message: Any) -> bool:
            return (
                isinstance(message, dict)
                and message.get("id") == command_id
                and message.get("client") == client
            )

        def status(message: Any) -> bool:  # not whatever else someone put on the key
            return (
                mine(message)
                and isinstance(message.get("status"), str)
                and isinstance(message.get("message"), str)
            )

        self.statuses = Stream(status)
        self.parse = Stream(mine)
        self.history: list[dict[str, Any]] = []

    def next(self, timeout: float | None = None) -> dict[str, Any] | None:
        """Return the next status message, or ``None`` after ``timeout`` [s]."""
        message: dict[str, Any] | None = self.statuses.get(timeout)
        if message is not None:
            self.history.append(message)
        return message

    def wait(self, timeout: float | None = None) -> dict[str, Any] | None:
        """Return the final status message, or ``None`` if none came within ``timeout`` [s]."""
        if self.history and self.history[-1]["status"] in FINAL:
            return self.history[-1]
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = None if deadline is None else max(0.0, deadline - time.monotonic())
            message = self.next(left)
            if message is None:
                return None
            if message.get("status") in FINAL:
                return message

    @property
    def is_stop(self) -> bool:
        """Whether the robot understood the command as a stop (known once parsed)."""
        for message in list(self.parse.messages.queue):
            steps = message.get("steps") or []
            return bool(steps) and steps[0].get("action") == "stop"
        return False

    def close(self) -> None:
        """Stop following the command."""
        self.statuses.close()
        self.parse.close()


def _connect_count(config: Any) -> int:
    """How many endpoints a Zenoh configuration connects to."""
    try:
        endpoints = json.loads(config.get_json("connect/endpoints"))
    except Exception:  # a ZError, or not JSON: then do not wait for links at all
        return 0
    return len(endpoints) if isinstance(endpoints, list) else 0


class RobotClient:
    """A Zenoh peer that talks to saytree robots.

    Args:
        connect: Endpoints to connect to (default ``tcp/127.0.0.1:7447``, ``tls/...`` with
            ``secure``; several for robots that each listen on their own).
        zenoh_config: A Zenoh JSON5 configuration file to start from.
        secure: A directory with ``ca.pem``, ``console.pem`` and ``console.key``: mutual TLS
            (:mod:`executive.network.tls`); not with ``zenoh_config``.
        link_timeout: How long to wait for the connections to ``connect`` to come up [s].

    Attributes:
        client_id: This client's id on every command it sends (its Zenoh session id).

    Raises:
        NetworkError: Zenoh is missing, an endpoint is malformed, the file is bad, a
            certificate is missing.
    """

    def __init__(
        self,
        *,
        connect: Sequence[str] = (),
        zenoh_config: str | None = None,
        secure: str | None = None,
        link_timeout: float = LINK_TIMEOUT,
    ) -> None:
        self.zenoh = require_zenoh()
        if not connect and zenoh_config is None:
            connect = (SECURE_ENDPOINT if secure is not None else DEFAULT_ENDPOINT,)
        self.connect = tuple(connect)
        settings = console_settings(credentials(secure, "console")) if secure is not None else None
        config = make_config(listen=(), connect=self.connect, config_file=zenoh_config, settings=settings)
        self.session = open_session(config)
        self.client_id = str(self.session.info.zid())
        self._lock = threading.Lock()
        self._entities: list[Any] = []
        self._await_links(_connect_count(config), link_timeout)

    def _await_links(self, expected: int, timeout: float) -> None:
        """Wait until ``expected`` peers or routers are connected (or ``timeout`` [s] passes).

        Opening a session may return before every connection is up; a query sent then would
        miss the robots behind the late ones.
        """
        deadline = time.monotonic() + timeout
        info = self.session.info
        while len(info.peers_zid()) + len(info.routers_zid()) < expected and time.monotonic() < deadline:
            time.sleep(0.01)

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def close(self) -> None:
        """Undeclare everything and leave the network (idempotent)."""
        with self._lock:
            entities, self._entities = self._entities, []
        for entity in entities:
            with contextlib.suppress(Exception):  # already undeclared
                entity.undeclare()
        with contextlib.suppress(Exception):  # closed already
            self.session.close()

    def _keep(self, entity: Any) -> Any:
        with self._lock:
            self._entities.append(entity)
        return entity

    # ------------------------------------------------------------------ discovery and queries

    def robots(self, timeout: float = 2.0) -> list[str]:
        """Return the ids of the robots alive (their liveliness tokens), sorted."""
        replies = self.session.liveliness().get(ALL_ALIVE, timeout=timeout)
        found = {robot_of(str(reply.ok.key_expr)) for reply in replies if reply.ok is not None}
        return sorted(found - {""})

    def watch_robots(self, callback: Callable[[str, bool], None]) -> None:
        """Call ``callback(robot_id, alive)`` for every robot there now and every change later."""
        z = self.zenoh

        def on_sample(sample: Any) -> None:
            robot_id = robot_of(str(sample.key_expr))
            if robot_id:
                callback(robot_id, sample.kind == z.SampleKind.PUT)

        self._keep(self.session.liveliness().declare_subscriber(ALL_ALIVE, on_sample, history=True))

    def _query(self, selector: str, timeout: float) -> list[Any]:
        z = self.zenoh
        replies = self.session.get(
            selector, target=z.QueryTarget.ALL, consolidation=z.ConsolidationMode.NONE, timeout=timeout
        )
        return list(replies)

    def status(self, robot_id: str, timeout: float = 2.0) -> dict[str, Any] | None:
        """Return a robot's status (``None`` when it did not answer within ``timeout`` [s])."""
        selector = f"{Keys(check_robot_id(robot_id)).status}?client={self.client_id}"
        for reply in self._query(selector, timeout):
            if reply.ok is not None:
                answer = decode(reply.ok.payload.to_bytes())
                if isinstance(answer, dict):
                    return answer
        return None

    def statuses(self, timeout: float = 2.0) -> dict[str, dict[str, Any]]:
        """Return the status of every robot that answers within ``timeout`` [s], by id."""
        out: dict[str, dict[str, Any]] = {}
        for reply in self._query(f"{ALL_STATUS}?client={self.client_id}", timeout):
            if reply.ok is not None:
                answer = decode(reply.ok.payload.to_bytes())
                robot_id = robot_of(str(reply.ok.key_expr))
                if robot_id and isinstance(answer, dict):
                    out[robot_id] = answer
        return out

    def wait_for(self, robot_id: str, timeout: float = 10.0) -> dict[str, Any] | None:
        """Ask a robot for its status until it answers or ``timeout`` [s] passes.

        An answer also means that the robot knows this client's subscriptions declared before
        the call, so statuses of commands sent afterwards are not missed.
        """
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            answer = self.status(robot_id, timeout=max(0.1, min(1.0, left)))
            if answer is not None or time.monotonic() >= deadline:
                return answer
            time.sleep(min(0.1, max(0.0, deadline - time.monotonic())))

    def tree(self, robot_id: str, fmt: str = "json", timeout: float = 5.0) -> str | bytes | None:
        """Return a dump of a robot's live tree (bytes for ``png``; ``None`` if no answer).

        Raises:
            NetworkError: The robot refused (an unknown format, no Graphviz for svg/png).
        """
        selector = f"{Keys(check_robot_id(robot_id)).tree}?format={fmt};client={self.client_id}"
        for reply in self._query(selector, timeout):
            if reply.ok is not None:
                data: bytes = reply.ok.payload.to_bytes()
                return data if fmt == "png" else data.decode("utf-8")
            if reply.err is not None:
                raise NetworkError(f"robot {robot_id}: {reply.err.payload.to_string()}")
        return None

    # ------------------------------------------------------------------ commands and streams

    def subscribe(self, robot_id: str, topic: str, accept: Callable[[Any], bool] | None = None) -> Stream:
        """Follow one of a robot's published key expressions (``action_status``, ``robot/base``...).

        Args:
            robot_id: The robot.
            topic: A :class:`~executive.network.protocol.Keys` attribute name (``action_status``,
                ``parse``, ``tree_snapshot``, ``joint_states``, ``base``, ``speech``,
                ``safety_event``).
            accept: Keep only the messages this returns true for.
        """
        key = getattr(Keys(check_robot_id(robot_id)), topic)
        stream = Stream(accept)
        stream.subscriber = self._keep(self.session.declare_subscriber(key, stream._on_sample))
        return stream

    def publish_raw(self, robot_id: str, payload: bytes) -> None:
        """Publish raw bytes as a command (what a misbehaving client would send)."""
        z = self.zenoh
        try:
            self.session.put(
                Keys(check_robot_id(robot_id)).commands,
                payload,
                encoding=z.Encoding.APPLICATION_JSON,
                congestion_control=z.CongestionControl.BLOCK,
                priority=z.Priority.INTERACTIVE_HIGH,
                express=True,
            )
        except z.ZError as exc:
            raise NetworkError(f"cannot publish a command: {zenoh_message(exc)}") from None

    def publish_command(
        self, robot_id: str, text: str, *, command_id: str | None = None, source: str = "send"
    ) -> str:
        """Publish ``{id, text, source, client}`` without following it; return the id."""
        command_id = command_id or new_command_id()
        self.publish_raw(
            robot_id, encode({"id": command_id, "text": text, "source": source, "client": self.client_id})
        )
        return command_id

    def send(
        self, robot_id: str, text: str, *, command_id: str | None = None, source: str = "send"
    ) -> CommandWatch:
        """Subscribe to a command's statuses, then publish it.

        Call :meth:`wait_for` first (once) so that the robot knows the subscriptions before the
        first status goes out.
        """
        watch = CommandWatch(robot_id, command_id or new_command_id(), self.client_id)
        keys = Keys(check_robot_id(robot_id))
        watch.statuses.subscriber = self._keep(
            self.session.declare_subscriber(keys.action_status, watch.statuses._on_sample)
        )
        watch.parse.subscriber = self._keep(
            self.session.declare_subscriber(keys.parse, watch.parse._on_sample)
        )
        self.publish_command(robot_id, text, command_id=watch.id, source=source)
        return watch
