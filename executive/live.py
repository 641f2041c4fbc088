"""Live views of a running executive: Groot2's monitor and Foxglove's WebSocket.

``saytree demo|repl|run|serve --groot2 [PORT] --foxglove [HOST:PORT]`` start them next to the
executive (:mod:`executive.cli.common` reads the options). Both read it through its listener,
after each tick, and never tick it. A view whose optional package is missing (``pip install -e
".[viz]"``) is an error that says so.
"""

from __future__ import annotations

import importlib
import sys
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, TextIO

if TYPE_CHECKING:
    from executive.runtime import Executive


@dataclass
class LiveViews:
    """The views a command line asked for, started on an executive and closed with it.

    Attributes:
        groot2: Groot2 request port, or ``None``.
        foxglove: Foxglove WebSocket ``HOST:PORT``, or ``None``.
        out: Where to say what is listening.
    """

    groot2: int | None = None
    foxglove: str | None = None
    out: TextIO = sys.stderr
    servers: list[Any] = field(default_factory=list)

    @property
    def wanted(self) -> bool:
        return self.groot2 is not None or self.foxglove is not None

    def attach(self, ex: Executive) -> None:
        """Start the views on an executive (before it ticks), or move them to a new one."""
        if self.servers:
            for server in self.servers:
                move = getattr(server, "attach", None)
                if move is not None:
                    move(ex)
            return
        if self.groot2 is not None:
            groot2 = importlib.import_module("executive.groot2")
            server = groot2.Groot2Server(ex, port=self.groot2).start()
            self.servers.append(server)
            print(groot2.describe(server), file=self.out)
        if self.foxglove is not None:
            live = importlib.import_module("executive.foxglove_live")
            host, port = live.parse_address(self.foxglove)
            server = live.FoxgloveLive(ex, host=host, port=port).start()
            self.servers.append(server)
            print(live.describe(server), file=self.out)

    def close(self) -> None:
        """Stop every view (idempotent)."""
        while self.servers:
            self.servers.pop().close()
