"""Foxglove, live: a Foxglove WebSocket server publishing a running executive's channels.

:class:`FoxgloveLive` starts foxglove-sdk's WebSocket server (``127.0.0.1:8765`` unless told
otherwise: loopback, so nothing outside the machine sees the robot unless asked) and publishes,
as they happen, the channels a recording has: the recording table's topics (``/joint_states``,
``/robot/base``, ``/tree/snapshot``, ...) and the ones Foxglove's own panels draw (``/tf``,
``/robot_description``, ``/scene``, ``/log``), JSON with the same schemas and the same
timestamps (the run's epoch plus sim time). Foxglove's "Open connection" → "Foxglove WebSocket"
→ ``ws://127.0.0.1:8765`` then shows the robot moving; the layout
``examples/foxglove/saytree.json`` arranges the panels.

Publishing never waits for a client: the server queues each client's messages and drops the
oldest when a slow client falls behind, so connecting, subscribing and disconnecting never
disturb the executive's ticks. A client that subscribes to ``/scene`` or ``/robot_description``
gets the latest of them at the next tick (they are sent when they change, not every tick), and
the server advertises the ``time`` capability with the sim clock on the run's epoch.

Needs the optional ``foxglove-sdk`` package (``pip install -e ".[viz]"``).
"""

from __future__ import annotations

import ipaddress
import json
import time
from types import TracebackType
from typing import TYPE_CHECKING, Any, Self

from executive.defaults import FOXGLOVE_ADDRESS, FOXGLOVE_HOST, FOXGLOVE_PORT
from executive.errors import UsageError
from executive.foxglove_scene import FoxgloveFeed
from executive.recording import RECORDED_TOPICS

if TYPE_CHECKING:
    from executive.runtime import Executive

DEFAULT_HOST, DEFAULT_PORT, DEFAULT_ADDRESS = FOXGLOVE_HOST, FOXGLOVE_PORT, FOXGLOVE_ADDRESS
LATCHED = ("/scene", "/robot_description")  # sent on change: a new subscriber gets them again
TIME_RATE = 30.0  # [1/wall s] most server-clock updates a second
# [wall s] the whole scene again at least this often: the server drops a slow client's oldest
# messages when its backlog fills, and a /scene it lost would otherwise stay lost until a change.
SCENE_REFRESH = 1.0


def parse_address(text: str | None) -> tuple[str, int]:
    """Read ``HOST:PORT``, ``PORT``, ``HOST`` or ``[IPV6]:PORT`` (``None`` or empty: the default).

    Raises:
        UsageError: Not an address (the message says what was expected).
    """
    if text is None or not text.strip():
        return DEFAULT_HOST, DEFAULT_PORT
    text = text.strip()
    host, port = DEFAULT_HOST, str(DEFAULT_PORT)
    if text.startswith("["):
        inner, _, rest = text[1:].partition("]")
        host = inner
        if rest:
            if not rest.startswith(":"):
                raise UsageError(f"--foxglove {text!r}: expected [IPV6]:PORT")
            port = rest[1:]
    elif text.isdigit():
        port = text
    elif text.count(":") == 1:
        host, port = text.split(":")
        host = host or DEFAULT_HOST
    elif ":" in text:  # a bare IPv6 address
        host = text
    else:
        host = text
    if not port.isdigit() or not 0 <= int(port) <= 65535:
        raise UsageError(f"--foxglove {text!r}: the port must be a number 0..65535 (0: any free port)")
    if not host or any(c.isspace() for c in host):
        raise UsageError(f"--foxglove {text!r}: expected HOST:PORT, e.g. {DEFAULT_ADDRESS}")
    return host, int(port)


def is_loopback(host: str) -> bool:
    """Whether a host name or address stays on this machine."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


class FoxgloveLive:
    """A Foxglove WebSocket server publishing an executive's channels live.

    ``FoxgloveLive(ex, host, port).start()`` listens and publishes; :meth:`close` stops.

    Args:
        ex: The executive (its events are published from its ticking thread).
        host: Address to listen on (default loopback, ``127.0.0.1``; ``[::1]`` brackets allowed).
        port: Port (default 8765; 0 picks a free one, see :attr:`port` once started).
        name: Server name shown by Foxglove.

    Attributes:
        host: The address listened on.
        port: The port listened on (the one asked for until started).
        feed: The executive's :class:`~executive.foxglove_scene.FoxgloveFeed`.
    """

    def __init__(
        self, ex: Executive, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, *, name: str = "saytree"
    ) -> None:
        self.ex = ex
        self.host = host.strip("[]") or DEFAULT_HOST
        self.port = int(port)
        self.name = name
        self.resend = False  # set by the server's thread when a client subscribes to a latched topic
        self._started = self._stopped = False
        self.refresh = False  # set here when the scene is due again (SCENE_REFRESH)
        self.published = 0  # messages handed to the server (a client gets them unless it falls behind)
        self._next_time = 0.0  # [wall s, monotonic] when the server's clock may be sent again
        self._next_scene = 0.0  # [wall s, monotonic] when the whole scene is due again
        self._server: Any = None
        self._context: Any = None
        self._channels: dict[str, Any] = {}
        self.feed: FoxgloveFeed | None = None
        self._epoch = 0

    def start(self) -> FoxgloveLive:
        """Listen, and publish the executive's channels from its next tick on; return ``self``.

        Raises:
            UsageError: foxglove-sdk is not installed, the server cannot listen there, or it was
                started before.
        """
        if self._started:
            raise UsageError("the Foxglove server was started before")
        try:
            import foxglove
            from foxglove.websocket import Capability, ServerListener
        except ImportError as exc:
            raise UsageError(
                'the Foxglove live view needs the foxglove-sdk package: pip install -e ".[viz]"'
            ) from exc
        self._started = True
        # Our own context (nothing else logged in this process reaches the clients); kept, as
        # the channels and the server do not keep it alive.
        context = self._context = foxglove.Context()
        self._channels = {
            topic: foxglove.Channel(
                topic,
                schema=foxglove.Schema(
                    name=str(schema.get("title", topic)),
                    encoding="jsonschema",
                    data=json.dumps(schema, separators=(",", ":")).encode("utf-8"),
                ),
                message_encoding="json",
                context=context,
            )
            for topic, schema in RECORDED_TOPICS.items()
        }
        live = self

        class Listener(ServerListener):
            def on_subscribe(self, client: Any, channel: Any) -> None:
                del client
                if channel.topic in LATCHED:
                    live.resend = True  # one attribute set: no lock on the server's thread

        try:
            self._server = foxglove.start_server(
                name=self.name,
                host=self.host,
                port=self.port,
                capabilities=[Capability.Time],
                server_listener=Listener(),
                context=context,
            )
        except (RuntimeError, OSError, ValueError) as exc:
            self._stopped = True
            for channel in self._channels.values():
                channel.close()
            raise UsageError(f"cannot serve Foxglove on {self.host}:{self.port}: {exc}") from exc
        self.port = int(self._server.port)
        self.attach(self.ex)
        return self

    def attach(self, ex: Executive) -> None:
        """Publish another executive from now on (e.g. one the REPL made for a new scene).

        Connected clients are told to start afresh (a new session): the new run's sim clock starts
        again, its scene may differ.
        """
        if self.feed is not None:
            self.feed.remove_sink(self)
            if self._server is not None:
                self._server.clear_session()
        self.ex = ex
        self.feed = FoxgloveFeed.attach(ex)
        self._epoch = self.feed.epoch_ns
        self.feed.add_sink(self)

    @property
    def running(self) -> bool:
        """Whether the server is listening."""
        return self._started and not self._stopped

    @property
    def url(self) -> str:
        """The address to open in Foxglove (``ws://127.0.0.1:8765``)."""
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"ws://{host}:{self.port}"

    @property
    def loopback(self) -> bool:
        """Whether only this machine can connect."""
        return is_loopback(self.host)

    # -- the feed's sink

    @property
    def epoch_ns(self) -> int:
        """Wall-clock time of sim time 0 [ns] (the recording's, when one was open at the start)."""
        return self._epoch

    def wants(self, topic: str) -> bool:
        """Whether a client is subscribed to ``topic``."""
        channel = self._channels.get(topic)
        return channel is not None and not self._stopped and bool(channel.has_sinks())

    def publish(self, topic: str, data: bytes, sim_time: float) -> None:
        """Send one JSON message, stamped with the epoch plus ``sim_time``."""
        channel = self._channels.get(topic)
        if channel is None or self._stopped:
            return
        stamp = self._epoch + round(sim_time * 1e9)
        channel.log(data, log_time=stamp)
        self.published += 1
        if topic == "/scene":
            self._next_scene = time.monotonic() + SCENE_REFRESH
        elif topic == "/tf":
            # The server's clock goes on the control plane, which a client must keep up with:
            # at most TIME_RATE a wall-clock second, however fast the simulation runs.
            wall = time.monotonic()
            if wall >= self._next_time:
                self._next_time = wall + 1.0 / TIME_RATE
                self._server.broadcast_time(stamp)
            if wall >= self._next_scene and self.wants("/scene"):
                self._next_scene = wall + SCENE_REFRESH
                self.refresh = True

    # -- lifetime

    def close(self) -> None:
        """Stop publishing and close the server (idempotent)."""
        if self._stopped:
            return
        self._stopped = True
        if self.feed is not None:
            self.feed.remove_sink(self)
        if self._server is not None:
            self._server.stop()
        for channel in self._channels.values():
            channel.close()

    stop = close

    def __enter__(self) -> Self:
        if not self._started:
            self.start()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()


def describe(server: FoxgloveLive) -> str:
    """One line telling a user how Foxglove connects (for the command line)."""
    where = "" if server.loopback else " (reachable from other machines)"
    return (
        f"Foxglove: Open connection → Foxglove WebSocket → {server.url}{where}; "
        "layout: examples/foxglove/saytree.json"
    )


def start_foxglove(ex: Executive, address: str | None = None) -> FoxgloveLive:
    """Start the live Foxglove server for ``ex`` on ``address`` (``HOST:PORT``, ``PORT`` or ``HOST``).

    Raises:
        UsageError: A bad address, no foxglove-sdk, or the server cannot listen there.
    """
    host, port = parse_address(address)
    return FoxgloveLive(ex, host, port).start()


__all__ = [
    "DEFAULT_ADDRESS",
    "DEFAULT_HOST",
    "DEFAULT_PORT",
    "FoxgloveLive",
    "describe",
    "is_loopback",
    "parse_address",
    "start_foxglove",
]
