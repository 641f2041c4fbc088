"""Live views of a running executive: Groot2's monitor and Foxglove's WebSocket, from the CLI.

``saytree demo|repl|run --groot2 [PORT] --foxglove [HOST:PORT]`` start them next to the
executive; both read it through its listener, after each tick, and never tick it. A view whose
optional package is missing (``pip install -e ".[viz]"``) is an error that says so.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, TextIO

if TYPE_CHECKING:
    from executive.runtime import Executive

GROOT2_PORT = 1667  # BehaviorTree.CPP's Groot2Publisher default (PUB on the next port)
FOXGLOVE_ADDRESS = "127.0.0.1:8765"  # the Foxglove WebSocket default, loopback


def add_live(parser: argparse.ArgumentParser) -> None:
    """Add ``--groot2 [PORT]`` and ``--foxglove [HOST:PORT]`` to a subcommand that runs an executive."""
    parser.add_argument(
        "--groot2", nargs="?", type=int, const=GROOT2_PORT, default=None, metavar="PORT",
        help=f"serve the tree to Groot2's monitor on PORT and PORT+1 (default {GROOT2_PORT}; needs .[viz])",
    )  # fmt: skip
    parser.add_argument(
        "--foxglove", nargs="?", const=FOXGLOVE_ADDRESS, default=None, metavar="HOST:PORT",
        help=f"publish the robot, its world and its tree live to Foxglove (default {FOXGLOVE_ADDRESS}; needs .[viz])",
    )  # fmt: skip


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

    @classmethod
    def from_args(cls, args: argparse.Namespace) -> LiveViews:
        return cls(groot2=getattr(args, "groot2", None), foxglove=getattr(args, "foxglove", None))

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
