"""Messages on their way out, put on Zenoh by a thread of their own.

A put may wait when a link is congested (statuses are sent with Zenoh's ``BLOCK`` congestion
control, so that none is lost to a slow subscriber); the control loop and Zenoh's receiving
threads must never wait with it. They :meth:`Outbox.post` a message and go on; one sender thread
encodes it and puts it. Both lines are bounded: telemetry (tree snapshots, joint states, base,
world objects) keeps only the newest :attr:`Outbox.telemetry_limit` messages, since an old
joint state is worth nothing; control messages (statuses, parses, speech, safety events) keep up
to :attr:`Outbox.limit`, and past it the newest are dropped and counted (a network stuck that
long has lost the console anyway).
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable, Iterable
from typing import Any

from executive.network.protocol import encode

TELEMETRY = frozenset({"tree_snapshot", "joint_states", "base", "world_objects"})
"""Publishers whose messages may be dropped, oldest first, when the network falls behind."""


class Outbox:
    """A bounded queue of messages and the thread that puts them.

    Args:
        send: Put one encoded message on the named publisher (may block; must not raise).
        warn: Report a problem (a message that cannot be encoded).
        limit: Control messages that may wait.
        telemetry_limit: Telemetry messages that may wait.
        name: The sender thread's name.
    """

    def __init__(
        self,
        send: Callable[[str, bytes], None],
        *,
        warn: Callable[[str], None],
        limit: int = 10_000,
        telemetry_limit: int = 64,
        name: str = "saytree-outbox",
    ) -> None:
        self.send = send
        self.warn = warn
        self.limit = limit
        self.telemetry_limit = telemetry_limit
        self.dropped = 0
        self.sent = 0
        self._control: deque[tuple[str, dict[str, Any]]] = deque()
        self._telemetry: deque[tuple[str, dict[str, Any]]] = deque(maxlen=telemetry_limit)
        self._ready = threading.Condition()
        self._closing = False
        self._busy = False
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    def post(self, name: str, message: dict[str, Any]) -> None:
        """Queue one message for the named publisher (any thread; never blocks on the network)."""
        self.post_all(((name, message),))

    def post_all(self, messages: Iterable[tuple[str, dict[str, Any]]]) -> None:
        """Queue messages in order (any thread; never blocks on the network)."""
        with self._ready:
            if self._closing:
                return
            for name, message in messages:
                if name in TELEMETRY:
                    if len(self._telemetry) == self.telemetry_limit:
                        self.dropped += 1
                    self._telemetry.append((name, message))
                elif len(self._control) < self.limit:
                    self._control.append((name, message))
                else:
                    self.dropped += 1
            self._ready.notify()

    @property
    def waiting(self) -> int:
        """Messages not yet put."""
        return len(self._control) + len(self._telemetry)

    def _run(self) -> None:
        while True:
            with self._ready:
                self._busy = False
                self._ready.notify_all()  # for close(), waiting for the line to empty
                while not self._control and not self._telemetry and not self._closing:
                    self._ready.wait()
                if self._control:
                    name, message = self._control.popleft()
                elif self._telemetry:
                    name, message = self._telemetry.popleft()
                else:
                    return  # closing, and nothing left
                self._busy = True
            try:
                payload = encode(message)
            except (TypeError, ValueError) as exc:
                self.warn(f"cannot encode a {name} message: {exc}")
                continue
            self.send(name, payload)
            self.sent += 1

    def close(self, timeout: float) -> int:
        """Put what waits for up to ``timeout`` [s], then stop; return the messages left unsent.

        Control messages go first; telemetry left when time runs out is dropped.
        """
        deadline = time.monotonic() + timeout
        with self._ready:
            self._telemetry.clear()
            self._closing = True
            self._ready.notify_all()
            while (self._control or self._busy) and time.monotonic() < deadline:
                self._ready.wait(max(0.0, deadline - time.monotonic()))
            left = len(self._control)
            self._control.clear()
            self._ready.notify_all()
        self._thread.join(max(0.0, deadline - time.monotonic()))
        return left
