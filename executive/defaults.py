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
