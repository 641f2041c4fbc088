"""Admission of network commands: a bounded inbox, rate limits per client, stops first.

Zenoh delivers command payloads on its own threads; :meth:`Inbox.receive` decides there, in a
few microseconds and without touching the executive, what becomes of each one:

* a **stop** (any text with a stop word: "stop", "halt", "emergency stop"...) goes to the stop
  lane, which the control loop empties before anything else and which wakes it at once; stops
  are never rate-limited;
* any other command is admitted to the inbox if its client is within its rate
  (:attr:`Limits.client_rate`), all clients together within theirs (:attr:`Limits.total_rate`)
  and the inbox is not full (:attr:`Limits.inbox`);
* everything else is refused: a :class:`~executive.network.protocol.Rejection` naming the
  problem, to be published as the command's final ``rejected`` status. Refusals are answered
  up to :attr:`Limits.answer_rate` per client and :attr:`Limits.total_answer_rate` in all;
  past that a flood is dropped unanswered (and counted), so that it cannot make the robot flood
  the network back.

Nothing here imports Zenoh or the executive, so admission is tested (and fuzzed) on its own,
on an injected clock.
"""

from __future__ import annotations

import re
import threading
import time
from collections import OrderedDict, deque
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from typing import Any

from executive.errors import UsageError
from executive.network.protocol import INBOX_LIMIT, Command, Keys, Rejection, decode_command


@dataclass(frozen=True, kw_only=True)
class Limits:
    """How much the network may ask of one robot.

    Attributes:
        inbox: Commands read but not yet handed to the executive; more are refused.
        stops: Stops waiting for the control loop; more are refused (the robot is stopping).
        client_rate: Commands one client may send, sustained [1/s].
        client_burst: Commands one client may send at once.
        total_rate: Commands all clients together may send, sustained [1/s].
        total_burst: Commands all clients together may send at once.
        answer_rate: Refusals answered per client, sustained [1/s]; past it, dropped unanswered.
        answer_burst: Refusals answered per client at once.
        total_answer_rate: Refusals answered in all, sustained [1/s].
        total_answer_burst: Refusals answered in all at once.
        clients: Clients remembered for rate limiting; the least recently heard is forgotten.
    """

    inbox: int = INBOX_LIMIT
    stops: int = 64
    client_rate: float = 10.0  # [1/s]
    client_burst: int = 20
    total_rate: float = 50.0  # [1/s]
    total_burst: int = 200
    answer_rate: float = 200.0  # [1/s]
    answer_burst: int = 1000
    total_answer_rate: float = 1000.0  # [1/s]
    total_answer_burst: int = 2000
    clients: int = 256

    def __post_init__(self) -> None:
        for name in ("inbox", "stops", "client_burst", "total_burst", "answer_burst", "clients"):
            if getattr(self, name) < 1:
                raise UsageError(f"{name} must be at least 1, got {getattr(self, name)}")
        for name in ("client_rate", "total_rate", "answer_rate", "total_answer_rate"):
            rate = getattr(self, name)
            if not 0.0 < rate < float("inf"):
                raise UsageError(f"{name} must be a rate > 0 per second, got {rate}")


class TokenBucket:
    """At most ``burst`` at once and ``rate`` per second on average.

    Args:
        rate: Tokens added per second [1/s].
        burst: Most tokens held.
        now: The time [s] at creation.
    """

    def __init__(self, rate: float, burst: int, now: float) -> None:
        self.rate = rate
        self.burst = float(burst)
        self.tokens = float(burst)
        self.stamp = now

    def take(self, now: float) -> bool:
        """Take one token if there is one."""
        self.tokens = min(self.burst, self.tokens + (now - self.stamp) * self.rate)
        self.stamp = now
        if self.tokens < 1.0:
            return False
        self.tokens -= 1.0
        return True


class Outcome(StrEnum):
    """What became of one payload."""

    QUEUED = "queued"  # in the inbox, for the next tick
    STOP = "stop"  # in the stop lane: wake the control loop
    REFUSED = "refused"  # publish the rejection
    DROPPED = "dropped"  # refused too, but past the answer rate: nothing is published


@dataclass(frozen=True, kw_only=True)
class Received:
    """The verdict on one payload: the command admitted, or the rejection to publish."""

    outcome: Outcome
    command: Command | None = None
    rejection: Rejection | None = None


_STOP_PHRASES: tuple[str, ...] | None = None
_WORD = re.compile(r"[a-z0-9']+|-")


def is_stop(text: str) -> bool:
    """Whether ``text`` holds a stop word of the parser's lexicon ("stop", "halt", "e-stop"...).

    The parser stops the robot on a stop word wherever it stands, so this only decides which
    lane a command takes; the parser has the last word on what it means.
    """
    global _STOP_PHRASES
    if _STOP_PHRASES is None:
        from executive.language.lexicon import VERBS

        _STOP_PHRASES = tuple(f" {phrase} " for phrase, verb in VERBS.items() if verb == "stop")
    words = f" {' '.join(_WORD.findall(text[:200].lower()))} "
    return any(phrase in words for phrase in _STOP_PHRASES)


class Inbox:
    """Commands received from the network and not yet handed to the executive (thread-safe).

    Args:
        robot_id: The robot (commands are taken on its exact commands key only).
        limits: The bounds and rates.
        clock: Wall time [s]; injected by tests.
        tick: The executive's tick count now (stamped on each command as it arrives).
    """

    def __init__(
        self,
        robot_id: str,
        limits: Limits | None = None,
        *,
        clock: Callable[[], float] = time.monotonic,
        tick: Callable[[], int] = lambda: 0,
    ) -> None:
        self.keys = Keys(robot_id)
        self.limits = limits if limits is not None else Limits()
        self.clock = clock
        self.tick = tick
        self._lock = threading.Lock()
        self._commands: deque[Command] = deque()
        self._stops: deque[Command] = deque()
        now = clock()
        self._total = TokenBucket(self.limits.total_rate, self.limits.total_burst, now)
        self._total_answers = TokenBucket(self.limits.total_answer_rate, self.limits.total_answer_burst, now)
        self._clients: OrderedDict[str | None, tuple[TokenBucket, TokenBucket]] = OrderedDict()
        self._serial = 0
        self.counts = {outcome.value: 0 for outcome in Outcome}
        self.peak_commands = 0
        self.peak_stops = 0
        self.closed = False

    # ------------------------------------------------------------------ Zenoh threads

    def receive(self, payload: bytes, key_expr: str) -> Received:
        """Decide what becomes of one payload put on ``key_expr`` (never raises)."""
        with self._lock:
            self._serial += 1
            default_id = f"{self.keys.robot_id}-{self._serial}"
        received = decode_command(payload, default_id=default_id, received_at=self.clock())
        with self._lock:
            verdict = self._admit(received, key_expr)
            self.counts[verdict.outcome.value] += 1
        return verdict

    def _admit(self, received: Command | Rejection, key_expr: str) -> Received:
        if key_expr != self.keys.commands:
            client, command_id = received.client, received.id
            return self._refuse(
                client,
                command_id,
                f"commands are taken on {self.keys.commands} exactly, not on {key_expr}",
            )
        if isinstance(received, Rejection):
            return self._refuse(received.client, received.id, received.message)
        command = Command(
            id=received.id,
            text=received.text,
            source=received.source,
            client=received.client,
            received_at=received.received_at,
            received_tick=self.tick(),
        )
        if self.closed:
            return self._refuse(command.client, command.id, "the robot's server is shutting down")
        if is_stop(command.text):
            if len(self._stops) >= self.limits.stops:
                return self._refuse(
                    command.client,
                    command.id,
                    f"{len(self._stops)} stops are waiting already (limit {self.limits.stops}): "
                    "the robot is stopping",
                )
            self._stops.append(command)
            self.peak_stops = max(self.peak_stops, len(self._stops))
            return Received(outcome=Outcome.STOP, command=command)
        now = command.received_at
        rate, _ = self._buckets(command.client, now)
        if not rate.take(now):
            return self._refuse(
                command.client,
                command.id,
                f"rate limit: at most {self.limits.client_rate:g} commands a second from one client "
                f"({self.limits.client_burst} at once); try again later (stop is never limited)",
            )
        if not self._total.take(now):
            return self._refuse(
                command.client,
                command.id,
                f"server busy: at most {self.limits.total_rate:g} commands a second from all clients; "
                "try again later (stop is never limited)",
            )
        if len(self._commands) >= self.limits.inbox:
            return self._refuse(
                command.client,
                command.id,
                f"server busy: {len(self._commands)} commands are waiting to be read "
                f"(limit {self.limits.inbox}); try again later",
            )
        self._commands.append(command)
        self.peak_commands = max(self.peak_commands, len(self._commands))
        return Received(outcome=Outcome.QUEUED, command=command)

    def _buckets(self, client: str | None, now: float) -> tuple[TokenBucket, TokenBucket]:
        """The client's (command, answer) buckets; the least recently heard client is forgotten."""
        buckets = self._clients.get(client)
        if buckets is None:
            limits = self.limits
            buckets = (
                TokenBucket(limits.client_rate, limits.client_burst, now),
                TokenBucket(limits.answer_rate, limits.answer_burst, now),
            )
            self._clients[client] = buckets
            if len(self._clients) > limits.clients:
                self._clients.popitem(last=False)
        else:
            self._clients.move_to_end(client)
        return buckets

    def _refuse(self, client: str | None, command_id: str | None, message: str) -> Received:
        now = self.clock()
        _, answers = self._buckets(client, now)
        rejection = Rejection(id=command_id, client=client, message=message)
        if answers.take(now) and self._total_answers.take(now):
            return Received(outcome=Outcome.REFUSED, rejection=rejection)
        return Received(outcome=Outcome.DROPPED, rejection=rejection)

    # ------------------------------------------------------------------ the control loop

    def take_stops(self, count: int) -> list[Command]:
        """Return up to ``count`` waiting stops, oldest first."""
        with self._lock:
            return [self._stops.popleft() for _ in range(min(count, len(self._stops)))]

    def take_command(self) -> Command | None:
        """Return the oldest waiting command that is not a stop (``None``: none)."""
        with self._lock:
            return self._commands.popleft() if self._commands else None

    @property
    def stops_waiting(self) -> int:
        """Stops not yet taken."""
        return len(self._stops)

    def close(self) -> list[Command]:
        """Refuse everything from now on; return every command still waiting, stops first."""
        with self._lock:
            self.closed = True
            waiting = [*self._stops, *self._commands]
            self._stops.clear()
            self._commands.clear()
            return waiting

    def stats(self) -> dict[str, Any]:
        """Counts since the start and the waiting lines, for the status query."""
        with self._lock:
            return {
                **self.counts,
                "waiting": len(self._commands),
                "waiting_stops": len(self._stops),
                "peak_waiting": self.peak_commands,
                "peak_waiting_stops": self.peak_stops,
                "inbox_limit": self.limits.inbox,
                "stop_limit": self.limits.stops,
            }
