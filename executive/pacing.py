"""Running the simulation at the robot's pace: one real-time loop for every surface that has one.

A :class:`Pacer` ties the executive's sim clock to the wall clock: after each tick, :meth:`wait`
waits until the wall clock reaches the sim time just ticked (scaled by ``rate_scale``), doing the
caller's work meanwhile, and says how late the tick ended. A tick that ends late is counted; a
loop that falls more than ``max_lag`` behind (a slow tick, a busy machine, a debugger) stops
catching up and starts afresh from now, rather than running flat out to make the time up. The
REPL's ticker, ``run --realtime``, ``demo --realtime`` and ``serve`` all pace with it.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from primitives.clock import Clock

MAX_LAG = 0.25  # [wall s] behind by more than this, the loop starts afresh instead of catching up


class Pacer:
    """Keep a sim clock in step with the wall clock.

    Args:
        clock: The executive's (sim) clock.
        rate_scale: Sim seconds per wall second (1: real time).
        max_lag: How far behind [wall s] the loop may fall before it starts afresh.

    Attributes:
        overruns: Ticks that ended after the wall clock had passed them.
        resyncs: Times the loop fell more than ``max_lag`` behind and started afresh.
        worst: The latest a tick ended [wall s].
    """

    def __init__(self, clock: Clock, *, rate_scale: float = 1.0, max_lag: float = MAX_LAG) -> None:
        if not rate_scale > 0.0:
            raise ValueError(f"rate_scale must be > 0, got {rate_scale}")
        self.clock = clock
        self.rate_scale = rate_scale
        self.max_lag = max_lag
        self.overruns = 0
        self.resyncs = 0
        self.worst = 0.0
        self._wall = 0.0
        self._sim = 0.0
        self.restart()

    def restart(self) -> None:
        """Start afresh from now (after a pause, a new executive, or falling behind)."""
        self._wall = time.monotonic()
        self._sim = self.clock.now()

    def due(self) -> float:
        """When the clock's present is due on the wall clock [``time.monotonic()`` s]."""
        return self._wall + (self.clock.now() - self._sim) / self.rate_scale

    def wait(
        self, block: Callable[[float], object] = time.sleep, *, stop: Callable[[], bool] = lambda: False
    ) -> float:
        """Wait until the present is due, calling ``block(seconds)`` to wait (it may return early).

        ``block`` is where the caller does its work while it waits: run a queued call, hand a
        stop to the executive. It is called again until the present is due or ``stop()``.

        Returns:
            How late the present was when the wait began [wall s]; 0 when on time.
        """
        late = time.monotonic() - self.due()
        if late > 0.0:
            self.overruns += 1
            self.worst = max(self.worst, late)
            if late > self.max_lag:
                self.resyncs += 1
                self.restart()
            return late
        while not stop():
            remaining = self.due() - time.monotonic()
            if remaining <= 0.0:
                break
            block(remaining)
        return 0.0
