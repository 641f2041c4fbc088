"""Groot2 live monitoring: the executive's tree over the protocol of BehaviorTree.CPP's ``Groot2Publisher``.

Groot2 watches a running tree (its monitor mode) through two ZeroMQ sockets the executor binds: a
request-reply server on the port (1667 by default) that answers Groot2's requests, and a PUB
socket on the port + 1 (1668) where an executor announces reached breakpoints.
:class:`Groot2Server` speaks that protocol for saytree's py_trees tree.

The protocol, as laid out in BehaviorTree.CPP's ``loggers/groot2_protocol.h`` and served by its
``loggers/groot2_publisher.cpp`` (protocol id 2). Every message is a ZeroMQ multipart message;
integers are little-endian (BT.CPP copies them from memory, and every platform Groot2 runs on is
little-endian).

- Request, first part, 6 bytes: ``protocol`` (u8, 2), ``type`` (u8, an ASCII letter), ``unique_id``
  (u32, the client's random request id). Some requests carry a second part.
- Reply, first part, 22 bytes: the request's header echoed (protocol 2, same type and id),
  then the 16-byte id of the tree being served (a UUID). More parts follow per request type.
- Error reply: two parts, ``b"error"`` and a message.

Request types and what this server answers:

==================  ====  =========================================================================
FULLTREE            'T'   the tree as BehaviorTree.CPP v4 XML (:func:`executive.btcpp_xml.to_btcpp_xml`)
                          with ``_uid`` on every node element and ``_fullpath`` on the tree
STATUS              'S'   3 bytes a node, in ``_uid`` order: uid (u16), status (u8): 0 IDLE,
                          1 RUNNING, 2 SUCCESS, 3 FAILURE; 10 + the old status for a node gone
                          back to IDLE (BT.CPP's "idle from success" etc.)
BLACKBOARD          'B'   second part ``name;name…``: a MessagePack map ``{name: {key: value}}``
                          for the names it knows (``MainTree``: py_trees' blackboard)
HOOKS_DUMP          'D'   ``[]`` (JSON): no hooks are ever set
REMOVE_ALL_HOOKS    'A'   header only (there is nothing to remove)
DISABLE_ALL_HOOKS   'X'   header only (likewise)
TOGGLE_RECORDING    'r'   second part ``start`` (reply: wall-clock epoch [µs] as text) or ``stop``
GET_TRANSITIONS     't'   9 bytes a status change since the last call, oldest first, at most 1000:
                          time since ``start`` [µs] (u48), uid (u16), new status (u8)
HOOK_INSERT         'I'   refused: an error reply (breakpoints and status replacement would have
HOOK_REMOVE         'R'   to block or rewrite the control loop's ticks; saytree only watches)
BREAKPOINT_UNLOCK   'U'   refused likewise
==================  ====  =========================================================================

Anything else — a first part that is not 6 bytes, another protocol id, an unknown type, a
missing second part — gets an error reply, and the server carries on. The PUB socket is bound so
that Groot2 can connect to it, and never sends anything (no breakpoints are ever reached).

BT.CPP answers on a REP socket; this server uses a ROUTER socket (what REP is built on; the same
on the wire to Groot2's REQ client) and addresses every reply to the peer that asked, because
libzmq's REP can send the next reply to the wrong peer after a connection that spoke no ZeroMQ.

Threads: the executive is single-threaded, and this server never touches the tree from its own
thread. After every tick, on the ticking thread (through :meth:`Executive.on_event`: the
executive emits ``/robot/base`` once a tick, after the tree has ticked), the server walks the
tree (some µs) and hands over an immutable :class:`TreeView` under a lock; its thread answers
from the latest view only. The node uids are the nodes' pre-order positions from 1 in the tree
as it is: when the executive swaps the task subtree for the next command, the XML is written
again (a millisecond or two) under a new tree id, by which a client knows to fetch the tree again.
Transition times are sim time, the clock the tree ticks on.
"""

from __future__ import annotations

import contextlib
import logging
import math
import struct
import threading
import time
import uuid
import xml.etree.ElementTree as ET
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from enum import IntEnum
from typing import TYPE_CHECKING, Any

import py_trees
from py_trees.common import Status

from executive.btcpp_xml import to_btcpp_xml
from executive.defaults import GROOT2_PORT
from executive.errors import SaytreeError, UsageError

try:
    import zmq
except ModuleNotFoundError as exc:  # the ``viz`` extra is optional
    _ZMQ_MISSING: ModuleNotFoundError | None = exc
else:
    _ZMQ_MISSING = None

if TYPE_CHECKING:
    from executive.runtime import Executive

LOG = logging.getLogger("saytree.groot2")

PROTOCOL_ID = 2
DEFAULT_PORT = GROOT2_PORT  # Groot2Publisher's default; the PUB socket takes the next port
DEFAULT_HOST = "127.0.0.1"
REQUEST_HEADER = struct.Struct("<BBI")  # protocol, request type, unique id: 6 bytes
REPLY_HEADER = struct.Struct("<BBI16s")  # the request header, then the tree id: 22 bytes
NODE_STATUS = struct.Struct("<HB")  # uid, status: 3 bytes
TRANSITION_BYTES = 9  # time [µs] as 6 bytes, uid (u16), status (u8)
MAX_TRANSITIONS = 1000  # BT.CPP keeps the last 1000 transitions too
IDLE_FROM = 10  # status code of a node gone back to IDLE: IDLE_FROM + the status it had
MAIN_TREE = "MainTree"  # the one BehaviorTree in the XML, and the name of its blackboard
POLL_MS = 50  # the server thread checks for close() at least this often
MAX_REQUEST_BYTES = 1 << 20  # a larger message makes ZeroMQ drop that client
BLACKBOARD_INTEREST = 5.0  # [s, wall] blackboards are copied at ticks this long after a request
BLACKBOARD_VALUE_CHARS = 200  # longer value texts are cut

_USED_PORTS: set[int] = set()  # request ports of the servers running in this process
_USED_PORTS_LOCK = threading.Lock()


class RequestType(IntEnum):
    """Request types of ``groot2_protocol.h`` (the ASCII letter on the wire)."""

    FULLTREE = ord("T")
    STATUS = ord("S")
    BLACKBOARD = ord("B")
    HOOK_INSERT = ord("I")
    HOOK_REMOVE = ord("R")
    BREAKPOINT_REACHED = ord("N")
    BREAKPOINT_UNLOCK = ord("U")
    HOOKS_DUMP = ord("D")
    REMOVE_ALL_HOOKS = ord("A")
    DISABLE_ALL_HOOKS = ord("X")
    TOGGLE_RECORDING = ord("r")
    GET_TRANSITIONS = ord("t")


class NodeStatus(IntEnum):
    """BehaviorTree.CPP's ``NodeStatus`` values, as the status buffer carries them."""

    IDLE = 0
    RUNNING = 1
    SUCCESS = 2
    FAILURE = 3
    SKIPPED = 4


_STATUS_CODES = {
    Status.RUNNING: NodeStatus.RUNNING,
    Status.SUCCESS: NodeStatus.SUCCESS,
    Status.FAILURE: NodeStatus.FAILURE,
    Status.INVALID: NodeStatus.IDLE,
}


class Groot2Error(SaytreeError):
    """The Groot2 server cannot start: pyzmq is missing, or a port is taken."""


@dataclass(frozen=True)
class TreeView:
    """What the server answers from: the tree at the end of one tick.

    Attributes:
        tree_id: 16 bytes, new whenever the tree's shape changes.
        xml: The FULLTREE reply (UTF-8 BehaviorTree.CPP v4 XML with ``_uid`` attributes).
        statuses: The STATUS reply: (uid u16, status u8) per node, uids 1, 2, … in pre-order.
        tick: The executive's tick count when the view was taken.
        sim_time: The executive's clock then [s].
    """

    tree_id: bytes
    xml: bytes
    statuses: bytes
    tick: int
    sim_time: float


def status_code(status: Status, previous: int) -> int:
    """Map a py_trees status to the STATUS byte, given the node's byte at the previous tick.

    An ``INVALID`` node that was running, succeeded or failed is "idle from" that status
    (``10 + status``), as BT.CPP reports a node reset to IDLE; it stays so until it runs again.
    """
    code = int(_STATUS_CODES[status])
    if code != NodeStatus.IDLE:
        return code
    if NodeStatus.RUNNING <= previous <= NodeStatus.FAILURE:
        return IDLE_FROM + previous
    return previous if previous >= IDLE_FROM else int(NodeStatus.IDLE)


def _preorder(root: py_trees.behaviour.Behaviour) -> tuple[list[py_trees.behaviour.Behaviour], list[int]]:
    """Return the nodes in pre-order and their depths (which together fix the tree's shape)."""
    nodes: list[py_trees.behaviour.Behaviour] = []
    depths: list[int] = []
    stack = [(root, 0)]
    while stack:
        node, depth = stack.pop()
        nodes.append(node)
        depths.append(depth)
        stack.extend((child, depth + 1) for child in reversed(node.children))
    return nodes, depths


def _plain_xml(nodes: Sequence[py_trees.behaviour.Behaviour], depths: Sequence[int]) -> str:
    """Write the tree's shape as BT.CPP XML when the full dump cannot express a node.

    Every node is ``<ClassName name="…"/>``, modelled in ``<TreeNodesModel>`` by its kind.
    """
    document = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": MAIN_TREE})
    main = ET.SubElement(document, "BehaviorTree", ID=MAIN_TREE)
    models: dict[str, str] = {}
    parents: list[ET.Element] = [main]
    for node, depth in zip(nodes, depths, strict=True):
        tag = type(node).__name__
        if isinstance(node, py_trees.decorators.Decorator):
            models.setdefault(tag, "Decorator")
        elif isinstance(node, py_trees.composites.Composite):
            models.setdefault(tag, "Control")
        else:
            models.setdefault(tag, "Action")
        del parents[depth + 1 :]
        parents.append(ET.SubElement(parents[depth], tag, name=node.name))
    model = ET.SubElement(document, "TreeNodesModel")
    for tag in sorted(models):
        ET.SubElement(model, models[tag], ID=tag)
    return ET.tostring(document, encoding="unicode")


def tree_xml(root: py_trees.behaviour.Behaviour) -> bytes:
    """Write the FULLTREE reply: the tree's XML dump with ``_uid`` 1, 2, … on its nodes in pre-order.

    Pre-order is the order of the STATUS buffer: uid ``k`` is the ``k``-th node met walking down
    from ``root`` (a node, then its children in order, each with its own subtree).
    """
    nodes, depths = _preorder(root)
    try:
        text = to_btcpp_xml(root)
    except SaytreeError:
        text = _plain_xml(nodes, depths)
    document = ET.fromstring(text)
    main = document.find("BehaviorTree")
    if main is None or len(list(main.iter())) != len(nodes) + 1:
        # not one element a node: fall back on the plain shape
        document = ET.fromstring(_plain_xml(nodes, depths))
        main = document.find("BehaviorTree")
        assert main is not None
    elements = list(main.iter())[1:]
    main.set("_fullpath", "")
    for uid, element in enumerate(elements, 1):
        element.set("_uid", str(uid))
    ET.indent(document, space="  ")
    return ET.tostring(document, encoding="unicode").encode("utf-8")


# -- MessagePack, the little of it a blackboard dump needs ------------------------------------------


def _msgpack(value: Any, out: bytearray) -> None:
    """Append ``value`` (None, bool, int, float, str, list, dict with str keys) as MessagePack."""
    if value is None:
        out.append(0xC0)
    elif isinstance(value, bool):
        out.append(0xC3 if value else 0xC2)
    elif isinstance(value, int) and -(1 << 63) <= value < (1 << 64):
        if 0 <= value < 0x80 or -32 <= value < 0:
            out += struct.pack("b" if value < 0 else "B", value)
        elif value >= 0:
            out += b"\xcf" + struct.pack(">Q", value)
        else:
            out += b"\xd3" + struct.pack(">q", value)
    elif isinstance(value, float):
        out += b"\xcb" + struct.pack(">d", value)
    elif isinstance(value, str):
        data = value.encode("utf-8")
        if len(data) < 32:
            out.append(0xA0 | len(data))
        else:
            out += b"\xdb" + struct.pack(">I", len(data))
        out += data
    elif isinstance(value, list | tuple):
        out += b"\xdd" + struct.pack(">I", len(value))
        for item in value:
            _msgpack(item, out)
    elif isinstance(value, dict):
        out += b"\xdf" + struct.pack(">I", len(value))
        for key, item in value.items():
            _msgpack(str(key), out)
            _msgpack(item, out)
    else:
        _msgpack(str(value), out)


def msgpack(value: Any) -> bytes:
    """Encode ``value`` as MessagePack (what BT.CPP's BLACKBOARD reply is)."""
    out = bytearray()
    _msgpack(value, out)
    return bytes(out)


def _plain(value: Any, depth: int = 0) -> Any:
    """Turn a blackboard value into JSON-like data: numbers, text, lists of them; else its text."""
    if value is None or isinstance(value, bool | int | str):
        return value if not isinstance(value, str) else value[:BLACKBOARD_VALUE_CHARS]
    if isinstance(value, float):
        return value if math.isfinite(value) else str(value)
    if isinstance(value, list | tuple) and depth < 2 and len(value) <= 64:
        return [_plain(item, depth + 1) for item in value]
    return str(value)[:BLACKBOARD_VALUE_CHARS]


def _blackboard() -> dict[str, Any]:
    """Copy py_trees' blackboard (the tree's only one), keys without their leading ``/``."""
    storage = dict(py_trees.blackboard.Blackboard.storage)
    return {key.lstrip("/"): _plain(value) for key, value in sorted(storage.items())}


# -- the server ------------------------------------------------------------------------------------


class Groot2Server:
    """Serve an executive's tree to Groot2 (the protocol of BehaviorTree.CPP's ``Groot2Publisher``).

    ``Groot2Server(ex).start()`` binds the request socket on ``port`` and the PUB socket on
    ``port + 1`` and answers from a thread until :meth:`close`. Call :meth:`start` from the thread
    that ticks the executive or before it ticks (it takes the executive's lock, as the executive's
    own methods do, to read the tree once).

    Args:
        executive: The executive whose tree is served.
        port: The request port (Groot2's "port"); the PUB socket takes ``port + 1``. ``0`` picks a free
            pair (see :attr:`port`).
        host: The interface to bind: loopback by default; ``"*"`` or ``"0.0.0.0"`` for every
            interface (what BT.CPP does), so that Groot2 on another machine can connect.

    Raises:
        UsageError: The port is out of range.
    """

    def __init__(self, executive: Executive, port: int = DEFAULT_PORT, *, host: str = DEFAULT_HOST) -> None:
        if not (port == 0 or 1 <= port <= 65534):
            raise UsageError(f"Groot2 port must be within 1..65534 (or 0: any free one), got {port}")
        if not host:
            raise UsageError("Groot2 host must not be empty")
        self.host = host
        self._requested_port = port
        self._port = 0
        self._executive = executive
        self._lock = threading.Lock()  # the view, recording and blackboards, shared with the server thread
        self._refreshing = threading.Lock()  # one tree walk at a time (attach() may race an old tick)
        self._attached: list[Executive] = []
        self._view: TreeView | None = None
        # tick-thread state: the tree as last walked
        self._nodes: list[py_trees.behaviour.Behaviour] = []
        self._depths: list[int] = []
        self._codes: list[int] = []
        self._template = b""
        self._tree_id = b""
        self._xml = b""
        # recording (guarded by _lock)
        self._recording = False
        self._record_origin = 0.0
        self._transitions: deque[bytes] = deque(maxlen=MAX_TRANSITIONS)
        # blackboards (guarded by _lock)
        self._blackboard_asked = -math.inf
        self._blackboard: dict[str, Any] = {}
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._context: Any = None
        self._server: Any = None
        self._publisher: Any = None
        self._closed = False
        self.error: str | None = None
        """The last error met while reading the tree at a tick (the previous view is kept)."""

    # ------------------------------------------------------------------ public

    @property
    def port(self) -> int:
        """The request port bound (after :meth:`start`; the chosen one when asked for 0)."""
        return self._port

    @property
    def publisher_port(self) -> int:
        """The PUB port bound: :attr:`port` + 1."""
        return self._port + 1 if self._port else 0

    @property
    def endpoint(self) -> str:
        """The request endpoint, e.g. ``tcp://127.0.0.1:1667``."""
        return f"tcp://{self.host}:{self._port}"

    @property
    def running(self) -> bool:
        """Whether the server thread is answering."""
        return self._thread is not None and self._thread.is_alive()

    def view(self) -> TreeView:
        """The view being served (the tree at the end of the latest tick)."""
        with self._lock:
            assert self._view is not None, "start() the server first"
            return self._view

    def start(self) -> Groot2Server:
        """Bind both sockets, read the tree, start answering; return ``self``.

        Raises:
            Groot2Error: pyzmq is not installed, or a port is taken.
            UsageError: The server was started before.
        """
        if _ZMQ_MISSING is not None:
            raise Groot2Error("Groot2 monitoring needs pyzmq: pip install 'saytree[viz]'") from _ZMQ_MISSING
        if self._thread is not None or self._closed:
            raise UsageError("this Groot2 server was started already (make a new one)")
        self._bind()
        try:
            self.attach(self._executive)
        except BaseException:
            self._close_sockets()
            raise
        self._thread = threading.Thread(target=self._serve, name="saytree-groot2", daemon=True)
        self._thread.start()
        return self

    def attach(self, executive: Executive) -> None:
        """Serve another executive's tree from now on (e.g. one the REPL made for a new scene).

        The old executive's ticks are ignored from then on; the tree id changes.
        """
        with executive._lock:  # the executive's public methods take it: a tick is not under way
            self._executive = executive
            self._refresh(executive, executive.clock.now())
        if not any(known is executive for known in self._attached):
            self._attached.append(executive)
            executive.on_event(self._listener(executive))

    def close(self) -> None:
        """Stop answering and free both ports (idempotent)."""
        self._closed = True
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        self._close_sockets()

    def __enter__(self) -> Groot2Server:
        return self.start() if self._thread is None else self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ sockets

    def _bind(self) -> None:
        context = zmq.Context()
        server = context.socket(zmq.ROUTER)
        publisher = context.socket(zmq.PUB)
        for socket in (server, publisher):
            socket.setsockopt(zmq.LINGER, 0)
        server.setsockopt(zmq.MAXMSGSIZE, MAX_REQUEST_BYTES)
        try:
            port = self._bind_pair(server, publisher)
        except BaseException:
            server.close(linger=0)
            publisher.close(linger=0)
            context.term()
            raise
        self._context, self._server, self._publisher, self._port = context, server, publisher, port

    def _bind_pair(self, server: Any, publisher: Any) -> int:
        """Bind the request socket on a port and PUB on the next one; return the first port."""
        address = f"tcp://{self.host}"
        if self._requested_port:
            port = self._requested_port
            with _USED_PORTS_LOCK:
                if port in _USED_PORTS or port + 1 in _USED_PORTS or port - 1 in _USED_PORTS:
                    raise Groot2Error(f"another Groot2 server of this process uses port {port} or {port + 1}")
            for socket, number in ((server, port), (publisher, port + 1)):
                try:
                    socket.bind(f"{address}:{number}")
                except zmq.ZMQError as exc:
                    raise Groot2Error(f"cannot serve Groot2 on {address}:{number}: {exc}") from exc
        else:
            for _ in range(64):
                try:
                    port = server.bind_to_random_port(address, min_port=20000, max_port=60000)
                except zmq.ZMQError as exc:
                    raise Groot2Error(f"cannot serve Groot2 on {address}: {exc}") from exc
                try:
                    publisher.bind(f"{address}:{port + 1}")
                except zmq.ZMQError:
                    server.unbind(server.last_endpoint)
                    continue
                break
            else:
                raise Groot2Error(f"cannot find two free ports in a row on {address}")
        with _USED_PORTS_LOCK:
            _USED_PORTS.add(port)
        return port

    def _close_sockets(self) -> None:
        if self._context is None:
            return
        self._server.close(linger=0)
        self._publisher.close(linger=0)
        self._context.term()  # returns once both listening sockets are closed: the ports are free
        self._context = self._server = self._publisher = None
        with _USED_PORTS_LOCK:
            _USED_PORTS.discard(self._port)

    # ------------------------------------------------------------------ the ticking thread

    def _listener(self, executive: Executive) -> Any:
        def on_event(topic: str, message: dict[str, Any], sim_time: float) -> None:
            if topic != "/robot/base" or self._closed or executive is not self._executive:
                return
            try:
                self._refresh(executive, sim_time)
            except Exception as exc:  # a monitor must never stop the robot's ticks
                if self.error is None:
                    LOG.warning("Groot2: cannot read the tree: %s", exc)
                self.error = f"{type(exc).__name__}: {exc}"

        return on_event

    def _refresh(self, executive: Executive, sim_time: float) -> None:
        """Walk the tree as the tick left it and hand over a new view (on the ticking thread)."""
        with self._refreshing:
            self._walk(executive, sim_time)

    def _walk(self, executive: Executive, sim_time: float) -> None:
        root = executive.tree.root
        nodes, depths = _preorder(root)
        reshaped = depths != self._depths or any(a is not b for a, b in zip(nodes, self._nodes, strict=True))
        if reshaped:
            before = {id(node): code for node, code in zip(self._nodes, self._codes, strict=True)}
            previous = [before.get(id(node), int(NodeStatus.IDLE)) for node in nodes]
            self._xml = tree_xml(root)
            self._tree_id = uuid.uuid4().bytes
            self._template = b"".join(NODE_STATUS.pack(uid, 0) for uid in range(1, len(nodes) + 1))
        else:
            previous = self._codes
        codes = [status_code(node.status, old) for node, old in zip(nodes, previous, strict=True)]
        buffer = bytearray(self._template)
        buffer[2::3] = bytes(codes)
        self._nodes, self._depths, self._codes = nodes, depths, codes
        view = TreeView(self._tree_id, self._xml, bytes(buffer), executive.tick_count, sim_time)
        with self._lock:
            if self._recording:
                stamp = max(0, round((sim_time - self._record_origin) * 1e6)) & 0xFFFF_FFFF_FFFF
                for uid, (new, old) in enumerate(zip(codes, previous, strict=True), 1):
                    raw, was = _raw(new), _raw(old)
                    if raw != was or (reshaped and raw != NodeStatus.IDLE):
                        self._transitions.append(stamp.to_bytes(6, "little") + NODE_STATUS.pack(uid, raw))
            wanted = time.monotonic() - self._blackboard_asked < BLACKBOARD_INTEREST
        blackboard = _blackboard() if wanted else None
        with self._lock:
            self._view = view
            if blackboard is not None:
                self._blackboard = blackboard

    # ------------------------------------------------------------------ the server thread

    def _serve(self) -> None:
        poller = zmq.Poller()
        poller.register(self._server, zmq.POLLIN)
        while not self._stop.is_set():
            try:
                if not poller.poll(POLL_MS):
                    continue
                frames = self._server.recv_multipart(zmq.NOBLOCK)
            except zmq.Again:
                continue
            except zmq.ZMQError as exc:
                if self._stop.is_set():
                    break
                LOG.warning("Groot2: receive failed: %s", exc)
                continue
            # [peer id(s)…, b"", request frames…]: what REP would strip, kept to address the reply
            try:
                bottom = frames.index(b"", 1)
            except ValueError:
                continue  # no envelope (not a REQ peer): REP drops these too
            try:
                reply = self.answer(frames[bottom + 1 :])
            except Exception as exc:  # a request always gets its reply
                reply = _error(f"internal error: {type(exc).__name__}: {exc}")
            with contextlib.suppress(zmq.ZMQError):
                self._server.send_multipart(frames[: bottom + 1] + reply)

    def answer(self, frames: Sequence[bytes]) -> list[bytes]:
        """Answer one request (its multipart frames) with the reply's frames.

        This is the whole protocol; the server thread only moves frames in and out.
        """
        if not frames or len(frames[0]) != REQUEST_HEADER.size:
            size = len(frames[0]) if frames else 0
            return _error(f"wrong request header: {size} bytes, expected {REQUEST_HEADER.size}")
        protocol, kind, unique_id = REQUEST_HEADER.unpack(frames[0])
        if protocol != PROTOCOL_ID:
            return _error(f"protocol {protocol} not supported (this server speaks {PROTOCOL_ID})")
        try:
            request = RequestType(kind)
        except ValueError:
            return _error(f"request type {kind!r} ({chr(kind)!r}) not recognised")
        view = self.view()
        header = REPLY_HEADER.pack(PROTOCOL_ID, kind, unique_id, view.tree_id)
        body = frames[1] if len(frames) > 1 else None
        if request is RequestType.FULLTREE:
            return [header, view.xml]
        if request is RequestType.STATUS:
            return [header, view.statuses]
        if request is RequestType.BLACKBOARD:
            if body is None:
                return _error("blackboard: the request must have 2 parts (the names, ';'-separated)")
            return [header, self._blackboards(body)]
        if request is RequestType.HOOKS_DUMP:
            return [header, b"[]"]
        if request in (RequestType.REMOVE_ALL_HOOKS, RequestType.DISABLE_ALL_HOOKS):
            return [header]
        if request is RequestType.TOGGLE_RECORDING:
            if body is None:
                return _error("toggle_recording: the request must have 2 parts ('start' or 'stop')")
            return self._toggle_recording(header, body, view)
        if request is RequestType.GET_TRANSITIONS:
            with self._lock:
                transitions = b"".join(self._transitions)
                self._transitions.clear()
            return [header, transitions]
        return _error(
            f"{request.name.lower()}: not supported: saytree's Groot2 server monitors only "
            "(breakpoints and hooks would block or rewrite the control loop's ticks)"
        )

    def _blackboards(self, body: bytes) -> bytes:
        names = [name for name in body.decode("utf-8", "replace").split(";") if name]
        with self._lock:
            self._blackboard_asked = time.monotonic()
            dump = {name: dict(self._blackboard) for name in names if name == MAIN_TREE}
        return msgpack(dump)

    def _toggle_recording(self, header: bytes, body: bytes, view: TreeView) -> list[bytes]:
        command = body.decode("utf-8", "replace").strip()
        if command == "start":
            with self._lock:
                self._recording = True
                self._record_origin = view.sim_time
                self._transitions.clear()
            return [header, str(time.time_ns() // 1000).encode()]
        if command == "stop":
            with self._lock:
                self._recording = False
            return [header]
        return _error(f"toggle_recording: {command[:40]!r} is neither 'start' nor 'stop'")


def _raw(code: int) -> int:
    """The plain status of a STATUS byte: "idle from X" is IDLE."""
    return int(NodeStatus.IDLE) if code >= IDLE_FROM else code


def _error(message: str) -> list[bytes]:
    return [b"error", message.encode("utf-8")]


def describe(server: Groot2Server) -> str:
    """One line telling a user how Groot2 connects (for the command line)."""
    host = "localhost" if server.host in ("127.0.0.1", "localhost") else server.host
    return f"Groot2: monitor mode, connect to {host} port {server.port}"


__all__ = [
    "DEFAULT_PORT",
    "PROTOCOL_ID",
    "Groot2Error",
    "Groot2Server",
    "NodeStatus",
    "RequestType",
    "TreeView",
    "describe",
    "msgpack",
    "status_code",
    "tree_xml",
]
