"""Choices and defaults the command line shows and the engines use, without importing the engines.

``saytree --help`` reads these; the display, replay and REPL modules use the same names, so an
option's help and its behaviour cannot drift apart.
"""

from __future__ import annotations

DRAWING_FORMATS = ("ascii", "unicode", "dot", "svg", "png", "xml", "json")
"""What a tree can be drawn as (``saytree dump --format``, ``:tree``, the network's tree query)."""
REPLAY_FORMATS = ("unicode", "ascii", "json")
"""``saytree replay --format``: a tree drawing, or JSON lines throughout."""
EXIT_DAMAGED = 1
"""``replay``/``recover`` exit code: damaged chunks were skipped; the rest was printed or copied."""
REPL_TIMEOUT = 120.0
"""[sim s] piped input to the REPL: the longest wait for one command before the next line."""
GROOT2_PORT = 1667
"""``--groot2``: BehaviorTree.CPP's Groot2Publisher default request port (PUB on the next one)."""
FOXGLOVE_HOST = "127.0.0.1"
FOXGLOVE_PORT = 8765
FOXGLOVE_ADDRESS = f"{FOXGLOVE_HOST}:{FOXGLOVE_PORT}"
"""``--foxglove``: the Foxglove WebSocket default, loopback only."""
