"""Foxglove, live: a real WebSocket client speaking Foxglove's protocol against the executive's server.

The client is written here from the WebSocket framing (RFC 6455) and the Foxglove WebSocket
protocol (``serverInfo`` and ``advertise`` as JSON text; ``subscribe`` from the client; binary
message data: opcode 1, subscription id u32, log time u64, payload; opcode 2: the server's time).
It connects to :class:`executive.foxglove_live.FoxgloveLive` on loopback, subscribes to ``/tf``
and ``/scene`` (and the rest), and checks what arrives against the advertised schemas. The
executive ticks on the sim clock throughout; the waits are bounded loops of ticks and socket
reads, never a sleep a slow machine could outrun.
"""

from __future__ import annotations

import base64
import hashlib
import itertools
import json
import os
import select
import socket
import struct
import time
from collections import defaultdict
from typing import Any

import pytest

from executive import Executive
from executive.errors import UsageError
from executive.foxglove_live import DEFAULT_ADDRESS, FoxgloveLive, describe, is_loopback, parse_address
from executive.recording import RECORDED_TOPICS
from executive.speech import QuietSpeaker
from tests.surfaces.test_foxglove_schemas import check_message, validate

pytest.importorskip("foxglove")

WEBSOCKET_GUID = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"
PROTOCOLS = ("foxglove.sdk.v1", "foxglove.websocket.v1")
PATIENCE = 60.0  # [s] the most any wait may take before the test fails (a bound, never a pace)


class FoxgloveClient:
    """A minimal Foxglove WebSocket client over a plain socket."""

    def __init__(self, host: str, port: int) -> None:
        self.sock = socket.create_connection((host, port), timeout=PATIENCE)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall(
            (
                f"GET / HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
                f"Sec-WebSocket-Protocol: {', '.join(PROTOCOLS)}\r\n\r\n"
            ).encode()
        )
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            assert chunk, "closed during the handshake"
            head += chunk
        head, self._buffer = head.split(b"\r\n\r\n", 1)
        status, *lines = head.decode().split("\r\n")
        assert status.startswith("HTTP/1.1 101"), status
        headers = {
            name.strip().lower(): value.strip() for name, value in (line.split(":", 1) for line in lines)
        }
        expected = base64.b64encode(hashlib.sha1((key + WEBSOCKET_GUID).encode()).digest()).decode()
        assert headers["sec-websocket-accept"] == expected
        self.protocol = headers.get("sec-websocket-protocol")
        self.channels: dict[str, dict[str, Any]] = {}
        self.by_subscription: dict[int, str] = {}
        self.received: dict[str, list[tuple[int, bytes]]] = defaultdict(list)
        self.times: list[int] = []
        self.server_info: dict[str, Any] = {}

    def _fill(self, size: int, deadline: float) -> bool:
        while len(self._buffer) < size:
            ready, _, _ = select.select([self.sock], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                return False
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                raise ConnectionError("the server closed the connection")
            self._buffer += chunk
        return True

    def frame(self, timeout: float) -> tuple[int, bytes] | None:
        """The next whole message (opcode 1 text, 2 binary), or ``None`` if none starts in time."""
        deadline = time.monotonic() + timeout
        parts: list[bytes] = []
        kind = 0
        while True:
            if not self._fill(2, deadline):
                if not parts:
                    return None
                deadline = time.monotonic() + PATIENCE  # a message has begun: wait for all of it
                continue
            first, second = self._buffer[0], self._buffer[1]
            assert not second & 0x80, "a server's frames are not masked"
            length, offset = second & 0x7F, 2
            whole = time.monotonic() + PATIENCE
            if length == 126:
                assert self._fill(4, whole)
                length, offset = struct.unpack(">H", self._buffer[2:4])[0], 4
            elif length == 127:
                assert self._fill(10, whole)
                length, offset = struct.unpack(">Q", self._buffer[2:10])[0], 10
            assert self._fill(offset + length, whole), "a frame never finished"
            payload, self._buffer = self._buffer[offset : offset + length], self._buffer[offset + length :]
            opcode = first & 0x0F
            if opcode == 0x9:  # ping
                self._send(0xA, payload)
                continue
            if opcode == 0xA:
                continue
            if opcode == 0x8:
                code = struct.unpack(">H", payload[:2])[0] if len(payload) >= 2 else None
                raise ConnectionError(
                    f"the server closed the connection ({code}: {payload[2:].decode(errors='replace')})"
                )
            if opcode in (1, 2):
                kind, parts = opcode, [payload]
            else:
                parts.append(payload)
            if first & 0x80:
                return kind, b"".join(parts)

    def _send(self, opcode: int, payload: bytes) -> None:
        mask = os.urandom(4)
        size = len(payload)
        if size < 126:
            head = struct.pack(">BB", 0x80 | opcode, 0x80 | size)
        elif size < 1 << 16:
            head = struct.pack(">BBH", 0x80 | opcode, 0x80 | 126, size)
        else:
            head = struct.pack(">BBQ", 0x80 | opcode, 0x80 | 127, size)
        self.sock.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))

    def send(self, message: dict[str, Any]) -> None:
        self._send(1, json.dumps(message).encode())

    def pump(self, timeout: float = 0.0) -> int:
        """Read every message that is there (waiting up to ``timeout`` for the first); return how many."""
        count = 0
        while (frame := self.frame(timeout if count == 0 else 0.0)) is not None:
            count += 1
            kind, data = frame
            if kind == 1:
                message = json.loads(data)
                if message["op"] == "serverInfo":
                    self.server_info = message
                elif message["op"] == "advertise":
                    self.channels.update({channel["topic"]: channel for channel in message["channels"]})
            elif data[0] == 1:
                subscription, log_time = struct.unpack_from("<IQ", data, 1)
                self.received[self.by_subscription[subscription]].append((log_time, data[13:]))
            elif data[0] == 2:
                self.times.append(struct.unpack_from("<Q", data, 1)[0])
        return count

    def subscribe(self, topics: list[str]) -> None:
        subscriptions = []
        for topic in topics:
            number = len(self.by_subscription) + 1
            self.by_subscription[number] = topic
            subscriptions.append({"id": number, "channelId": self.channels[topic]["id"]})
        self.send({"op": "subscribe", "subscriptions": subscriptions})

    def total(self) -> int:
        """Messages received on every subscribed topic so far."""
        return sum(len(messages) for messages in self.received.values())

    def close(self) -> None:
        self.sock.close()  # abruptly: no close frame, as a crashed viewer would


def connect(live: FoxgloveLive) -> FoxgloveClient:
    client = FoxgloveClient("127.0.0.1", live.port)
    deadline = time.monotonic() + PATIENCE
    while not ({"/tf", "/scene"} <= set(client.channels)) and time.monotonic() < deadline:
        client.pump(timeout=1.0)
    return client


def catch_up(
    client: FoxgloveClient, live: FoxgloveLive | None, since: tuple[int, int] = (0, 0), slack: int = 50
) -> None:
    """Read until the client is within ``slack`` of what the server was handed since ``since``.

    ``since`` is (messages handed to the server, messages this client had) when the count began.
    The ticks then never run further ahead of the client than the server's backlog allows (it
    drops a slow client's oldest messages, which a test would see as lost ones). A bound, never
    a pace: a client that stops reading fails the test's own wait.
    """
    if live is None:
        client.pump()
        return
    deadline = time.monotonic() + PATIENCE
    while client.total() - since[1] < live.published - since[0] - slack and time.monotonic() < deadline:
        client.pump(timeout=0.05)


def tick_until(
    ex: Executive, client: FoxgloveClient, done: Any, most: int = 20_000, live: FoxgloveLive | None = None
) -> None:
    """Tick and read until ``done()``; fail after ``most`` ticks and PATIENCE seconds of reading."""
    since = (live.published if live is not None else 0, client.total())
    for _ in range(most):
        if done():
            return
        ex.tick()
        catch_up(client, live, since)
    deadline = time.monotonic() + PATIENCE
    while not done() and time.monotonic() < deadline:
        client.pump(timeout=1.0)
    assert done()


@pytest.fixture
def executive() -> Executive:
    return Executive(scene="home", speaker=QuietSpeaker())


def test_a_client_subscribes_to_tf_and_scene_and_gets_messages_that_decode_against_the_schemas(
    executive: Executive,
) -> None:
    ex = executive
    with FoxgloveLive(ex, port=0) as live:
        assert live.loopback and live.url == f"ws://127.0.0.1:{live.port}"
        client = connect(live)
        assert client.protocol in PROTOCOLS
        assert "time" in client.server_info["capabilities"]
        # Every recorded channel is advertised, with the recording's schema.
        assert set(client.channels) == set(RECORDED_TOPICS)
        for topic, channel in client.channels.items():
            assert channel["encoding"] == "json" and channel["schemaEncoding"] == "jsonschema"
            assert json.loads(channel["schema"]) == RECORDED_TOPICS[topic]
            assert channel["schemaName"] == RECORDED_TOPICS[topic]["title"]
        client.subscribe(["/tf", "/scene", "/robot_description", "/log", "/robot/base"])
        ex.submit("go to the kitchen")
        tick_until(
            ex,
            client,
            lambda: (
                len(client.received["/tf"]) >= 200
                and _whole_scene(client) is not None
                and client.received["/robot_description"]
                and client.received["/log"]
            ),
            live=live,
        )
        client.close()
    for topic in ("/tf", "/scene", "/robot_description", "/log"):
        for log_time, payload in client.received[topic]:
            message = json.loads(payload)
            check_message(topic, message)
            if topic == "/tf":
                stamp = message["transforms"][0]["timestamp"]
                assert stamp["sec"] * 10**9 + stamp["nsec"] == log_time
    for _, payload in client.received["/robot/base"]:
        validate(json.loads(payload), RECORDED_TOPICS["/robot/base"])
    # The whole scene reaches the subscriber (under load it may first see an update sent before
    # its subscription was in place; the re-send on subscribing follows).
    scene = _whole_scene(client)
    assert scene is not None
    ids = {e["id"] for e in scene["entities"]}
    assert {"room/kitchen", "object/red_cup", "person/alice"} <= ids, (sorted(ids), scene["deletions"])
    # Log times are the wall clock: the run's epoch plus sim time, and they advance with the sim clock.
    tf_times = [t for t, _ in client.received["/tf"]]
    assert abs(tf_times[0] - time.time_ns()) < 3600 * 10**9
    # One a tick, 10 ms of sim time apart (a client that falls behind may miss some, never reorder).
    assert all(b > a and (b - a) % 10_000_000 == 0 for a, b in itertools.pairwise(tf_times))
    assert client.times and client.times[-1] >= tf_times[0]


def test_disconnecting_never_disturbs_the_ticks_and_a_new_client_gets_the_latest_scene(
    executive: Executive,
) -> None:
    ex = executive
    live = FoxgloveLive(ex, port=0).start()
    try:
        first = connect(live)
        first.subscribe(["/tf", "/scene", "/joint_states"])
        ex.submit("go to the kitchen")
        tick_until(ex, first, lambda: len(first.received["/tf"]) >= 50, live=live)
        first.close()  # gone mid-drive, without a goodbye
        ticks, now = ex.tick_count, ex.clock.now()
        for _ in range(300):
            ex.tick()
        assert ex.tick_count == ticks + 300
        assert ex.clock.now() == pytest.approx(now + 300 * ex.dt)
        # A viewer joining later gets the robot description and the whole scene at once.
        second = connect(live)
        second.subscribe(["/scene", "/robot_description", "/tf"])
        tick_until(
            ex,
            second,
            lambda: (
                second.received["/scene"] and second.received["/robot_description"] and second.received["/tf"]
            ),
            live=live,
        )
        scene = json.loads(second.received["/scene"][0][1])
        assert {"room/living_room", "furniture/kitchen_table", "person/operator"} <= {
            e["id"] for e in scene["entities"]
        }
        second.close()
        mark, now = ex.tick_count, ex.clock.now()
        for _ in range(100):
            ex.tick()
        assert ex.tick_count == mark + 100
        assert ex.clock.now() == pytest.approx(now + 100 * ex.dt)
    finally:
        live.close()
    live.close()  # idempotent
    assert not live.running
    before = ex.tick_count
    ex.run_for(0.5)  # a stopped server costs the executive nothing and breaks nothing
    assert ex.tick_count == before + 50


@pytest.mark.parametrize(
    ("text", "address"),
    [
        (None, ("127.0.0.1", 8765)),
        ("", ("127.0.0.1", 8765)),
        ("9000", ("127.0.0.1", 9000)),
        ("0.0.0.0:8766", ("0.0.0.0", 8766)),
        ("localhost", ("localhost", 8765)),
        (":8767", ("127.0.0.1", 8767)),
        ("[::1]:8768", ("::1", 8768)),
        ("::1", ("::1", 8765)),
    ],
)
def test_addresses(text: str | None, address: tuple[str, int]) -> None:
    assert parse_address(text) == address
    assert DEFAULT_ADDRESS == "127.0.0.1:8765"


@pytest.mark.parametrize("text", ["host:port", "127.0.0.1:70000", "[::1]x", "a b:1"])
def test_bad_addresses_are_usage_errors(text: str) -> None:
    with pytest.raises(UsageError, match="--foxglove"):
        parse_address(text)


def test_loopback() -> None:
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.2")


def test_a_port_in_use_is_a_usage_error(executive: Executive) -> None:
    with FoxgloveLive(executive, port=0) as live, pytest.raises(UsageError, match="cannot serve Foxglove"):
        FoxgloveLive(executive, port=live.port).start()


def test_the_server_moves_to_a_new_executive_and_says_where_it_listens(executive: Executive) -> None:
    with FoxgloveLive(executive, port=0) as live:
        assert describe(live) == (
            f"Foxglove: Open connection → Foxglove WebSocket → ws://127.0.0.1:{live.port}; "
            "layout: examples/foxglove/saytree.json"
        )
        client = connect(live)
        client.subscribe(["/tf"])
        tick_until(executive, client, lambda: len(client.received["/tf"]) >= 5, live=live)
        catch_up(client, live, slack=0)  # everything sent before the move has arrived (one client)
        other = Executive(scene="flat", speaker=QuietSpeaker())
        live.attach(other)  # a new scene in the REPL
        count = len(client.received["/tf"])
        for _ in range(50):
            executive.tick()  # the old executive is not published any more
        client.pump(timeout=0.5)
        assert len(client.received["/tf"]) <= count + 5  # what was on its way before the move
        for _ in range(5000):
            other.tick()
            if client.pump() and len(client.received["/tf"]) > count + 10:
                break
        assert len(client.received["/tf"]) > count + 10
        client.close()
    assert not live.running


def _whole_scene(client: Any) -> dict[str, Any] | None:
    """The first /scene message the client received that holds the room, the cup and Alice."""
    for _, payload in client.received["/scene"]:
        scene = json.loads(payload)
        if {"room/kitchen", "object/red_cup", "person/alice"} <= {e["id"] for e in scene["entities"]}:
            return scene
    return None


class _Sink:
    """A feed's sink that keeps what it is sent (as a live server would, without the network)."""

    epoch_ns = 1_700_000_000_000_000_000

    def __init__(self) -> None:
        self.resend = self.refresh = False
        self.sent: list[str] = []
        self.scenes: list[dict[str, Any]] = []

    def wants(self, topic: str) -> bool:
        return topic in ("/scene", "/robot_description", "/tf")

    def publish(self, topic: str, data: bytes, sim_time: float) -> None:
        self.sent.append(topic)
        if topic == "/scene":
            self.scenes.append(json.loads(data))


def test_a_sink_that_may_have_lost_the_scene_gets_the_whole_scene_again_and_nothing_else(
    executive: Executive,
) -> None:
    from executive.foxglove_scene import FoxgloveFeed

    sink = _Sink()
    FoxgloveFeed.attach(executive).add_sink(sink, forward=False)
    for _ in range(20):
        executive.tick()
    assert sink.sent.count("/robot_description") == 1 and sink.scenes
    sink.sent.clear()
    sink.scenes.clear()
    for _ in range(20):
        executive.tick()
    assert not sink.scenes  # a still world: no scene to send
    sink.refresh = True
    executive.tick()
    assert not sink.refresh and "/robot_description" not in sink.sent
    assert len(sink.scenes) == 1
    assert {"room/kitchen", "object/red_cup", "person/alice"} <= {e["id"] for e in sink.scenes[0]["entities"]}


def test_the_live_server_asks_for_the_whole_scene_again_after_a_refresh_period(
    executive: Executive, monkeypatch: pytest.MonkeyPatch
) -> None:
    import executive.foxglove_live as foxglove_live

    with FoxgloveLive(executive, port=0) as live:
        client = connect(live)
        client.subscribe(["/scene", "/tf"])
        tick_until(executive, client, lambda: _whole_scene(client) is not None, live=live)
        monkeypatch.setattr(foxglove_live, "SCENE_REFRESH", 0.0)
        count = len(client.received["/scene"])
        tick_until(executive, client, lambda: len(client.received["/scene"]) >= count + 3, live=live)
        for _, payload in client.received["/scene"][count:]:
            assert {"room/kitchen", "object/red_cup"} <= {e["id"] for e in json.loads(payload)["entities"]}
        client.close()


def test_a_sink_added_between_scene_checks_gets_the_people_and_objects_at_once(
    executive: Executive,
) -> None:
    from executive.foxglove_scene import SCENE_CHECK, FoxgloveFeed

    feed = FoxgloveFeed.attach(executive)
    tf_only = _Sink()
    tf_only.wants = lambda topic: topic == "/tf"  # type: ignore[method-assign]
    feed.add_sink(tf_only, forward=False)
    executive.tick()  # a check with nobody wanting /scene: people and objects not looked at
    sink = _Sink()
    feed.add_sink(sink, forward=False)
    assert executive.dt < SCENE_CHECK
    executive.tick()  # not a check tick
    assert sink.scenes
    assert {"object/red_cup", "person/alice", "person/operator"} <= {
        e["id"] for e in sink.scenes[0]["entities"]
    }
