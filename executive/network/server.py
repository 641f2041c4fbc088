"""``saytree serve``: one robot's executive, ticked in real time, served on Zenoh.

The serve loop owns the :class:`~executive.runtime.Executive` and is the only thread that
touches it; it never waits on the network. Around it:

* Zenoh's threads deliver command payloads to :class:`~executive.network.inbox.Inbox`, which
  validates them, refuses what is malformed, over its client's rate or past the inbox's bound,
  and queues the rest: stops in a lane of their own, which wakes the loop.
* Status and tree queries are answered by threads of their own from the
  :class:`~executive.network.answers.Board` the loop leaves them (:mod:`~executive.network.answers`).
* Everything published goes through the :class:`~executive.network.outbox.Outbox`, whose thread
  does the puts.

Each period the loop hands the waiting stops to the executive, then the other commands (a few,
while at least half the period is left), ticks, publishes what changed, refreshes the board,
and sleeps until the next tick's deadline on the wall clock, waking early only to hand over a
stop. A stop that arrives while tick *k* runs is submitted right after it and braked on in tick
*k + 1*, however many other messages arrive with it; its ``received_tick`` is *k*.

Every command gets a final status on ``.../language/action_status`` with the client's id: the
executive's (succeeded, failed, stopped, rejected, clarify, unsupported), or the server's own
``rejected`` when the payload is malformed, its id is in use, or a limit refused it (see
:mod:`~executive.network.inbox` for the one exception: a flood past the answer rate is dropped
unanswered). When the server shuts down, commands still pending end ``stopped``.
"""

from __future__ import annotations

import contextlib
import faulthandler
import os
import signal
import sys
import threading
import time
import traceback
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TextIO

from py_trees.common import Status

from executive.display import render
from executive.errors import SaytreeError, UsageError
from executive.network.answers import (
    STATUS_LIMITS,
    TREE_LIMITS,
    Answerer,
    Board,
    TreeAnswers,
    answer_status,
)
from executive.network.inbox import Inbox, Limits, Outcome
from executive.network.outbox import Outbox
from executive.network.protocol import (
    DEFAULT_ENDPOINT,
    QUEUE_LIMIT,
    Command,
    Keys,
    check_robot_id,
    encode,
)
from executive.network.session import make_config, open_session, require_zenoh, zenoh_message
from executive.network.tls import SECURE_ENDPOINT, credentials, robot_settings
from executive.pacing import Pacer
from executive.runtime import STREAMED_TOPICS, CommandHandle, Executive
from executive.snapshot import snapshot
from primitives.actions import FINAL

_EVENT_KEYS = {
    "/tree/snapshot": "tree_snapshot",
    "/joint_states": "joint_states",
    "/robot/base": "base",
    "/world/objects": "world_objects",
    "/speech": "speech",
    "/safety/event": "safety_event",
}
"""Recording topic -> publisher of what the executive records that goes out as it is."""
_BEHIND_LIMIT = 10  # [periods] further behind than this, the loop stops catching up and resyncs
_REPORT_PERIOD = 5.0  # [s] of wall time between two reports of overruns or of dropped payloads
_STOPS_PER_TICK = 8  # stops handed over between two ticks (the first brakes the robot)
_COMMANDS_PER_TICK = 8  # other commands handed over between two ticks, at most
_HANDOVER_SHARE = 0.5  # of the period: other commands are handed over only while this much is left
_STATUS_RATE = 20.0  # [Hz] the status on the board is remade at least this often (and on change)
_CLOSE_TIMEOUT = 1.0  # [s] for the last statuses to go out at shutdown
_EXIT_DEADLINE = 10.0  # [s] after a signal, the process ends even if shutting down hangs


@dataclass(frozen=True, kw_only=True)
class ServeOptions:
    """How to run one robot's server.

    Attributes:
        robot_id: The robot's name on the network (``saytree/<robot_id>/...``).
        scene: Built-in scene name or scene file.
        robot: Robot model name.
        listen: Endpoints to listen on; empty with no ``connect`` and no config file means
            ``tcp/127.0.0.1:7447`` (``tls/127.0.0.1:7447`` with ``secure``).
        connect: Endpoints to connect to (a router, another peer).
        zenoh_config: A Zenoh JSON5 configuration file to start from.
        secure: A directory of certificates: mutual TLS and access control
            (:mod:`executive.network.tls`); not with ``zenoh_config``.
        record: An MCAP file to record to.
        joint_rate: The recording keeps joint states, base state and ``/tf`` at most this often
            [Hz of sim time]; ``None``: every tick.
        tick_rate: Executive ticks per second [Hz], paced to the wall clock.
        state_rate: ``joint_states`` and ``robot/base`` messages per second [Hz]; 0 turns them off.
        snapshot_rate: Most ``tree/snapshot`` messages per second [Hz]; 0 turns them off.
        queue_limit: Commands that may wait in the executive's queue; more are refused.
        limits: What the network may ask: inbox bound, rates per client.
    """

    robot_id: str
    scene: str = "home"
    robot: str = "humanoid"
    listen: tuple[str, ...] = ()
    connect: tuple[str, ...] = ()
    zenoh_config: str | None = None
    secure: str | None = None
    record: str | None = None
    joint_rate: float | None = None  # [Hz]
    tick_rate: float = 100.0  # [Hz]
    state_rate: float = 10.0  # [Hz]
    snapshot_rate: float = 10.0  # [Hz]
    queue_limit: int = QUEUE_LIMIT
    limits: Limits = field(default_factory=Limits)

    def endpoints(self) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """Return the (listen, connect) endpoints, with the loopback default filled in."""
        if not self.listen and not self.connect and self.zenoh_config is None:
            return (SECURE_ENDPOINT if self.secure is not None else DEFAULT_ENDPOINT,), ()
        return self.listen, self.connect


class _LogSpeaker:
    """The executive's speaker: log what is said (the ``/speech`` event goes out on the network)."""

    def __init__(self, server: RobotServer) -> None:
        self.server = server

    def say(self, text: str, to: str | None = None) -> None:
        """Write ``robot → to: text`` to the server's log."""
        self.server.log(f"robot{' → ' + to if to else ''}: {text}")


class _Throttle:
    """Messages sent on change, at most one every ``every`` ticks; the latest always goes out.

    Args:
        every: [ticks]; 0 drops every message.
    """

    def __init__(self, every: int) -> None:
        self.every = every
        self.pending: dict[str, Any] | None = None
        self.last_tick = -(10**9)

    def offer(self, message: dict[str, Any], tick: int) -> dict[str, Any] | None:
        """Take a new message; return it if it may go out now."""
        if not self.every:
            return None
        self.pending = message
        return self.flush(tick)

    def flush(self, tick: int) -> dict[str, Any] | None:
        """Return the message held back, once its turn has come."""
        if self.pending is None or tick - self.last_tick < self.every:
            return None
        message, self.pending = self.pending, None
        self.last_tick = tick
        return message


class _Log:
    """Log lines, written by a thread of their own.

    A terminal scrolled back or a full pipe must not stop the robot: the newest 1,000 lines
    wait, older ones are dropped.
    """

    def __init__(self, out: TextIO) -> None:
        self.out: TextIO | None = out
        self._lines: deque[str] = deque(maxlen=1000)
        self._ready = threading.Condition()
        self._closing = False
        self._thread = threading.Thread(target=self._run, name="saytree-log", daemon=True)
        self._thread.start()

    def write(self, line: str) -> None:
        with self._ready:
            self._lines.append(line)
            self._ready.notify()

    def _run(self) -> None:
        while True:
            with self._ready:
                while not self._lines and not self._closing:
                    self._ready.wait()
                if not self._lines:
                    return
                line = self._lines.popleft()
            out = self.out
            if out is None:
                continue
            try:
                print(line, file=out, flush=True)
            except (OSError, ValueError):
                self.out = None

    def close(self, timeout: float) -> None:
        with self._ready:
            self._closing = True
            self._ready.notify()
        self._thread.join(timeout)


class RobotServer:
    """Runs a robot's executive in real time and serves it on Zenoh.

    Args:
        options: What to run and where.
        out: Where the log goes (status changes, speech); ``None`` is quiet.
        err: Where warnings go (overruns, internal errors).

    Raises:
        SaytreeError: A bad option, scene or robot; ``NetworkError`` when Zenoh is missing, an
            endpoint is malformed, a port is taken or a certificate is missing.
    """

    def __init__(
        self, options: ServeOptions, *, out: TextIO | None = None, err: TextIO | None = None
    ) -> None:
        check_robot_id(options.robot_id)
        _check_rate("--state-rate", options.state_rate)
        _check_rate("--snapshot-rate", options.snapshot_rate)
        if options.queue_limit < 1:
            raise UsageError(f"--queue-limit must be at least 1, got {options.queue_limit}")
        self.zenoh = require_zenoh()
        self.options = options
        self.keys = Keys(options.robot_id)
        self._log = _Log(out) if out is not None else None
        self.err = err if err is not None else sys.stderr
        listen, connect = options.endpoints()
        self.listen, self.connect = listen, connect
        settings = (
            robot_settings(credentials(options.secure, "robot"), options.robot_id)
            if options.secure is not None
            else None
        )
        config = make_config(
            listen=listen, connect=connect, config_file=options.zenoh_config, settings=settings
        )
        self.ex = Executive(
            scene=options.scene,
            robot=options.robot,
            tick_rate=options.tick_rate,
            record=options.record,
            joint_rate=options.joint_rate,
            speaker=_LogSpeaker(self),
            queue_limit=options.queue_limit,
        )
        self.ex.on_status(self._on_status)
        self.ex.on_event(self._on_event, wants=self._wants)
        self.overruns = 0
        self.worst_overrun = 0.0  # [s]
        self._shutdown = threading.Event()
        self._wake = threading.Event()
        # A command's received_tick is the tick running when it came, or the last one if none
        # runs: the tick after it is the first that can act on it.
        self._tick_begun = self.ex.tick_count
        self.inbox = Inbox(options.robot_id, options.limits, tick=lambda: self._tick_begun)
        self._client_of: dict[str, tuple[str | None, str, int | None]] = {}  # handle -> client, id, tick
        self._active: dict[tuple[str | None, str], CommandHandle] = {}  # (client, id) -> handle
        self._described: dict[str, dict[str, Any]] = {}  # handle -> its entry in the status
        self._submitting: Command | None = None
        self._deferred: list[tuple[CommandHandle, str, str]] = []
        self._awaiting_brake: list[CommandHandle] = []
        self._batch: list[tuple[str, dict[str, Any]]] = []  # published once the board is up to date
        self._status_dirty = True
        self._status_every = _every(options.tick_rate, _STATUS_RATE)
        self._state_every = _every(options.tick_rate, options.state_rate)
        self._throttled = {
            "tree_snapshot": _Throttle(_every(options.tick_rate, options.snapshot_rate)),
            "world_objects": _Throttle(self._state_every),
        }
        self._xml: tuple[tuple[Any, ...], str] | None = None  # (tree shape, its XML)
        self._last_overrun_report = -_REPORT_PERIOD
        self._last_drop_report = time.monotonic()
        self._drops_reported = 0
        self._closed = False
        self._publishers: dict[str, Any] = {}
        self._answerers: list[Answerer] = []
        self.outbox = Outbox(self._put, warn=self.warn, name=f"saytree-{options.robot_id}-outbox")
        self.board = Board(encode(self.status()), snapshot(self.ex.tree.root, 0))
        try:
            self.session = open_session(config)
        except SaytreeError:
            self.outbox.close(0.0)
            self.ex.close()
            if self._log is not None:
                self._log.close(0.0)
            raise
        self._declare()

    # ------------------------------------------------------------------ Zenoh entities

    def _declare(self) -> None:
        z = self.zenoh
        s = self.session
        keys = self.keys
        control = {
            "congestion_control": z.CongestionControl.BLOCK,
            "priority": z.Priority.INTERACTIVE_HIGH,
            "express": True,
        }
        telemetry = {"congestion_control": z.CongestionControl.DROP, "priority": z.Priority.DATA}
        json_encoding = z.Encoding.APPLICATION_JSON
        self._publishers = {
            "action_status": s.declare_publisher(keys.action_status, encoding=json_encoding, **control),
            "parse": s.declare_publisher(keys.parse, encoding=json_encoding, **control),
            "speech": s.declare_publisher(keys.speech, encoding=json_encoding, **control),
            "safety_event": s.declare_publisher(keys.safety_event, encoding=json_encoding, **control),
            "tree_snapshot": s.declare_publisher(keys.tree_snapshot, encoding=json_encoding, **telemetry),
            "joint_states": s.declare_publisher(keys.joint_states, encoding=json_encoding, **telemetry),
            "base": s.declare_publisher(keys.base, encoding=json_encoding, **telemetry),
            "world_objects": s.declare_publisher(keys.world_objects, encoding=json_encoding, **telemetry),
        }
        # Inputs last, and the liveliness token after them: a client that sees the robot alive
        # (or gets an answer to a query) can send at once.
        self._subscriber = s.declare_subscriber(keys.commands, self._on_command_sample)
        self._answerers = [
            Answerer(z, s, keys.status, answer_status(self.board), limits=STATUS_LIMITS, warn=self.warn),
            Answerer(z, s, keys.tree, TreeAnswers(self.board), limits=TREE_LIMITS, warn=self.warn),
        ]
        self._token = s.liveliness().declare_token(keys.alive)

    def _put(self, name: str, payload: bytes) -> None:
        """Put one encoded message (the outbox's thread; may wait on a congested link)."""
        publisher = self._publishers.get(name)
        if publisher is None:
            return  # not on the network yet, or not any more
        try:
            publisher.put(payload)
        except self.zenoh.ZError as exc:
            self.warn(f"cannot publish on {name}: {zenoh_message(exc)}")

    def publish(self, name: str, message: dict[str, Any]) -> None:
        """Publish one message on one of the robot's key expressions (``action_status``...).

        Any thread; never blocks on the network and never raises.
        """
        self.outbox.post(name, message)

    def log(self, line: str) -> None:
        """Write one log line (when logging; a closed log stops logging, not the robot)."""
        if self._log is not None:
            self._log.write(f"[{self.ex.clock.now():8.2f} s] {line}")

    def warn(self, line: str) -> None:
        """Write one warning line."""
        with contextlib.suppress(OSError, ValueError):
            print(f"saytree serve {self.options.robot_id}: {line}", file=self.err, flush=True)

    # ------------------------------------------------------------------ Zenoh threads

    def _on_command_sample(self, sample: Any) -> None:
        """Admit or refuse one command payload (runs on a Zenoh thread; never raises)."""
        try:
            received = self.inbox.receive(sample.payload.to_bytes(), str(sample.key_expr))
            if received.outcome == Outcome.STOP:
                self._wake.set()
            elif received.outcome == Outcome.REFUSED and received.rejection is not None:
                rejection = received.rejection
                self.publish(
                    "action_status",
                    self._status_message(rejection.client, rejection.id, None, "rejected", rejection.message),
                )
                self.log(f"{rejection.id or '(no id)'} rejected: {rejection.message}")
        except Exception:  # never let one payload take the subscriber down
            self.warn("a command payload broke the receiver:\n" + traceback.format_exc().rstrip())

    # ------------------------------------------------------------------ the loop

    def shutdown(self) -> None:
        """Ask the loop to stop after the current tick (any thread, signal handlers too)."""
        self._shutdown.set()
        self._wake.set()

    def run(self, *, ticks: int | None = None) -> None:
        """Tick in real time until :meth:`shutdown` (or ``ticks`` ticks), then close.

        Raises:
            Exception: Whatever the executive raised; pending commands end ``failed`` first.
        """
        period = self.ex.dt
        pacer = Pacer(self.ex.clock, max_lag=_BEHIND_LIMIT * period)
        count = 0
        try:
            while not self._shutdown.is_set() and (ticks is None or count < ticks):
                self._hand_over(pacer.due() + period * (1.0 - _HANDOVER_SHARE))
                self._tick_begun = self.ex.tick_count + 1  # the tick's number once it ends
                self._hand_over_stops()  # one that came while the other commands were handed over
                self.ex.tick()
                count += 1
                self._after_tick()
                resyncs = pacer.resyncs
                late = pacer.wait(self._wait_for_work, stop=self._shutdown.is_set)
                if late > 0:
                    self._overrun(late, period, resynced=pacer.resyncs > resyncs)
        except Exception as exc:
            self.warn("internal error, shutting down:\n" + traceback.format_exc().rstrip())
            self._finish_all("failed", f"the robot's server failed: {exc}")
            raise
        finally:
            self.close()

    def _wait_for_work(self, seconds: float) -> None:
        """Between ticks: hand over a stop as soon as one arrives, and send what is due."""
        if self._wake.wait(seconds):
            self._wake.clear()
            self._hand_over_stops()
            self._flush()

    def _overrun(self, late: float, period: float, *, resynced: bool) -> None:
        """Count a tick that ended after its deadline, and say so now and then."""
        self.overruns += 1
        self.worst_overrun = max(self.worst_overrun, late)
        now = time.monotonic()
        if now - self._last_overrun_report >= _REPORT_PERIOD:
            self._last_overrun_report = now
            self.warn(
                f"overrun: tick {self.ex.tick_count} ended {late * 1e3:.1f} ms after its deadline "
                f"(period {period * 1e3:.1f} ms; {self.overruns} overruns so far)"
                + ("; resynchronising to the wall clock" if resynced else "")
            )

    def _hand_over_stops(self) -> None:
        for command in self.inbox.take_stops(_STOPS_PER_TICK):
            self._submit(command)

    def _hand_over(self, until: float) -> None:
        """Hand the executive the waiting stops, then other commands while time is left."""
        self._hand_over_stops()
        for handed in range(_COMMANDS_PER_TICK):
            if handed and time.monotonic() >= until:
                break
            command = self.inbox.take_command()
            if command is None:
                break
            self._submit(command)

    def _submit(self, command: Command) -> None:
        ex = self.ex
        key = (command.client, command.id)
        if key in self._active:
            self._batch.append(
                (
                    "action_status",
                    self._status_message(
                        command.client,
                        command.id,
                        None,
                        "rejected",
                        f"id {command.id!r} is already in use by a command of this client that has not ended",
                    ),
                )
            )
            return
        self._submitting = command
        self._deferred = []
        self.log(f"{command.id} < {command.text[:80]!r} ({command.source})")
        try:
            handle = ex.submit(command.text, source=f"network:{command.source}")
        except Exception as exc:  # a parser bug must not stop the robot's server
            self.warn(f"command {command.id!r} broke the parser:\n" + traceback.format_exc().rstrip())
            self._batch.append(
                (
                    "action_status",
                    self._status_message(
                        command.client, command.id, None, "rejected", f"internal error while parsing: {exc}"
                    ),
                )
            )
            return
        finally:
            self._submitting = None
        self._client_of[handle.id] = (command.client, command.id, command.received_tick)
        if not handle.done:
            self._active[key] = handle
        if handle.parse is not None:
            self._batch.append(
                (
                    "parse",
                    {
                        "id": command.id,
                        "client": command.client,
                        "handle": handle.id,
                        **handle.parse.to_dict(),
                    },
                )
            )
        deferred, self._deferred = self._deferred, []
        for h, status, message in deferred:
            self._on_status(h, status, message)
        if not handle.done and handle.status == "executing" and handle is not ex.current:
            self._awaiting_brake.append(handle)  # a stop or cancel: report the braking tick
        if handle.done:
            self._client_of.pop(handle.id, None)

    def _on_status(self, handle: CommandHandle, status: str, message: str) -> None:
        """Publish a status change with the client's id (the executive's callback)."""
        owner = self._client_of.get(handle.id)
        if owner is None:
            if self._submitting is not None:
                self._deferred.append((handle, status, message))  # published after the parse
                return
            owner = (None, handle.id, None)
        client, command_id, received_tick = owner
        self._described.pop(handle.id, None)
        self._batch.append(
            (
                "action_status",
                self._status_message(client, command_id, handle, status, message, received_tick),
            )
        )
        self._status_dirty = True
        self.log(f"{command_id} ({handle.id}) {status}: {message}")
        if status in FINAL:
            self._client_of.pop(handle.id, None)
            self._active.pop((client, command_id), None)

    def _status_message(
        self,
        client: str | None,
        command_id: str | None,
        handle: CommandHandle | None,
        status: str,
        message: str,
        received_tick: int | None = None,
    ) -> dict[str, Any]:
        step = handle.step if handle is not None and status not in FINAL else None
        step_text = None
        if handle is not None and step is not None and step < len(handle.steps):
            step_text = handle.steps[step].describe()
        return {
            "id": command_id,
            "client": client,
            "status": status,
            "message": message,
            "step": step,
            "step_text": step_text,
            "handle": handle.id if handle is not None else None,
            "tick": self.ex.tick_count,
            "received_tick": received_tick,
            "time": self.ex.clock.now(),
            "robot": self.options.robot_id,
        }

    def _after_tick(self) -> None:
        ex = self.ex
        if self._awaiting_brake and ex.root.stop_branch.status in (Status.RUNNING, Status.SUCCESS):
            for handle in self._awaiting_brake:
                if not handle.done:
                    self._on_status(
                        handle, "executing", f"braking: the STOP branch took over in tick {ex.tick_count}"
                    )
            self._awaiting_brake.clear()
        for name, throttle in self._throttled.items():
            message = throttle.flush(ex.tick_count)
            if message is not None:
                self._batch.append((name, message))
        if self.board.xml_wanted:
            self._render_xml()
        self._flush()
        self._report_drops()

    def _flush(self) -> None:
        """Refresh the board if anything changed, then publish what the loop produced.

        In this order, a client that learns something from a status finds it in the status
        query too.
        """
        if self._status_dirty or self.ex.tick_count % self._status_every == 0:
            self._status_dirty = False
            self.board.status = encode(self.status())
        if self._batch:
            batch, self._batch = self._batch, []
            self.outbox.post_all(batch)

    def _render_xml(self) -> None:
        """Render the live tree as BT.CPP XML for a query (only when its shape changed)."""
        shape = tuple((n["id"], n["name"], n["type"]) for n in self.board.tree["nodes"])
        if self._xml is None or self._xml[0] != shape:
            try:
                xml = render(self.ex.tree.root, "xml")
            except SaytreeError as exc:
                self.board.set_xml(exc)
                return
            self._xml = (shape, xml if isinstance(xml, str) else xml.decode("utf-8"))
        self.board.set_xml(self._xml[1])

    def _report_drops(self) -> None:
        now = time.monotonic()
        if now - self._last_drop_report < _REPORT_PERIOD:
            return
        self._last_drop_report = now
        dropped = self.inbox.counts[Outcome.DROPPED.value] + self.outbox.dropped
        if dropped > self._drops_reported:
            self.warn(
                f"{dropped - self._drops_reported} messages dropped unanswered in the last "
                f"{_REPORT_PERIOD:g} s (a flood past the rate limits, or a network that does not keep up)"
            )
            self._drops_reported = dropped

    def _wants(self, topic: str, sim_time: float) -> bool:
        """Whether this tick's streamed message on ``topic`` would go out (``--state-rate``)."""
        return topic not in STREAMED_TOPICS or self._state_due()

    def _state_due(self) -> bool:
        return bool(self._state_every) and self.ex.tick_count % self._state_every == 0

    def _on_event(self, topic: str, message: dict[str, Any], sim_time: float) -> None:
        """Forward what the executive records (on the ticking thread), decimated where it streams.

        Statuses and parses are published by :meth:`_on_status` and :meth:`_submit` instead,
        with the clients' ids.
        """
        name = _EVENT_KEYS.get(topic)
        if name is None:
            return
        if name == "tree_snapshot":
            self.board.set_tree(message)
        tick = self.ex.tick_count
        out: dict[str, Any] | None = message
        if name in self._throttled:
            out = self._throttled[name].offer(message, tick)
        elif topic in STREAMED_TOPICS and not self._state_due():  # made for another listener's tick
            out = None
        if out is not None:
            self._batch.append((name, out))

    # ------------------------------------------------------------------ status

    def status(self) -> dict[str, Any]:
        """The answer to ``saytree/<id>/status``: state, running command, queue, timing, network."""
        ex = self.ex
        current = ex.current
        base = ex.robot.base_state()
        return {
            "robot": self.options.robot_id,
            "state": self.state(),
            "running": self._describe(current) if current is not None else None,
            "queue": [self._describe(handle) for handle in ex.queue],
            "queue_limit": self.options.queue_limit,
            "tick": ex.tick_count,
            "time": ex.clock.now(),
            "tick_rate": ex.tick_rate,
            "overruns": self.overruns,
            "worst_overrun_ms": round(self.worst_overrun * 1e3, 3),
            "scene": ex.scene.name,
            "model": self.options.robot,
            "base": {"x": base.x, "y": base.y, "yaw": base.yaw, "v": base.v, "w": base.w},
            "network": self.network_stats(),
        }

    def network_stats(self) -> dict[str, Any]:
        """What the network asked of the robot: payloads by outcome, waiting lines, drops."""
        return {
            "commands": self.inbox.stats(),
            "outbox": {
                "waiting": self.outbox.waiting,
                "sent": self.outbox.sent,
                "dropped": self.outbox.dropped,
            },
            "queries": {
                answerer.key.rsplit("/", 1)[-1]: {"answered": answerer.answered, "refused": answerer.refused}
                for answerer in self._answerers
            },
        }

    def state(self) -> str:
        """``idle``, ``executing``, ``paused``, ``stopping``, ``queued`` or ``settling``."""
        ex = self.ex
        if ex.ctx.gate.stop_requested:
            return "stopping"
        if ex.current is not None:
            return "paused" if ex.current.status == "paused" else "executing"
        if ex.queue:
            return "queued"
        return "idle" if ex.idle else "settling"

    def _describe(self, handle: CommandHandle) -> dict[str, Any]:
        """A command as the status shows it (kept until its status changes: the queue is long)."""
        described = self._described.get(handle.id)
        if described is not None:
            return described
        step = handle.step
        client, command_id, _ = self._client_of.get(handle.id, (None, handle.id, None))
        described = self._described[handle.id] = {
            "id": command_id,
            "client": client,
            "handle": handle.id,
            "text": handle.text,
            "status": handle.status,
            "message": handle.message,
            "step": step,
            "step_text": handle.steps[step].describe()
            if step is not None and step < len(handle.steps)
            else None,
        }
        return described

    # ------------------------------------------------------------------ shutdown

    def _finish_all(self, status: str, message: str) -> None:
        """End every pending command (and refuse every unread one) with a final status."""
        for command in self.inbox.close():
            self._batch.append(
                (
                    "action_status",
                    self._status_message(
                        command.client, command.id, None, "rejected", "the robot's server is shutting down"
                    ),
                )
            )
        for (client, command_id), handle in list(self._active.items()):
            self._batch.append(
                ("action_status", self._status_message(client, command_id, handle, status, message))
            )
            self.log(f"{command_id} ({handle.id}) {status}: {message}")
        self._active.clear()
        batch, self._batch = self._batch, []
        self.outbox.post_all(batch)

    def close(self) -> None:
        """Stop serving: end pending commands, leave the network, close the recording (idempotent).

        Takes about :data:`_CLOSE_TIMEOUT` at most when the network does not take the last statuses.
        """
        if self._closed:
            return
        self._closed = True
        z = self.zenoh
        _undeclare(z, self._subscriber)
        self.board.close()
        for answerer in self._answerers:
            answerer.close()
        self._finish_all("stopped", "the robot's server shut down")
        _undeclare(z, self._token)
        left = self.outbox.close(_CLOSE_TIMEOUT)
        if left:
            self.warn(f"{left} statuses could not be sent before shutting down")
        publishers, self._publishers = self._publishers, {}
        for publisher in publishers.values():
            _undeclare(z, publisher)
        try:
            self.session.close()
        except z.ZError as exc:
            self.warn(f"closing the Zenoh session: {zenoh_message(exc)}")
        self.ex.close()
        if self._log is not None:
            self._log.close(_CLOSE_TIMEOUT)


def _undeclare(zenoh: Any, entity: Any) -> None:
    with contextlib.suppress(zenoh.ZError):  # already gone with its session
        entity.undeclare()


def _check_rate(option: str, rate: float) -> None:
    if not (rate >= 0.0 and rate < float("inf")):
        raise UsageError(f"{option} must be a rate ≥ 0 Hz, got {rate}")


def _every(tick_rate: float, rate: float) -> int:
    """Ticks between two messages at ``rate`` [Hz] (0: never)."""
    if rate <= 0:
        return 0
    return max(1, round(tick_rate / rate))


def serve(
    options: ServeOptions, *, out: TextIO | None = None, ready: Callable[[RobotServer], None] | None = None
) -> int:
    """Run a robot's server until interrupted (SIGINT/SIGTERM); return the exit code.

    The first signal shuts the server down cleanly (pending commands end ``stopped``) within
    about a second; should that hang, the process ends :data:`_EXIT_DEADLINE` seconds later
    regardless. A second signal ends it at once.
    """
    server = RobotServer(options, out=out)
    if ready is not None:
        try:
            ready(server)  # e.g. start live views: a usage error there is the user's, said as such
        except BaseException:
            server.close()
            raise
    previous: dict[signal.Signals, Any] = {}

    def on_signal(signum: int, _frame: Any) -> None:
        if server._shutdown.is_set():
            os._exit(128 + signum)
        faulthandler.dump_traceback_later(_EXIT_DEADLINE, exit=True)
        server.shutdown()

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            previous[sig] = signal.signal(sig, on_signal)
    try:
        server.run()
    except Exception:
        return 1
    finally:
        faulthandler.cancel_dump_traceback_later()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return 0
