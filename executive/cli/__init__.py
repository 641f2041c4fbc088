"""The ``saytree`` command line: one subcommand a surface, each registered by its own module.

A surface module exposes ``register(subparsers)``, which adds its subparser and sets ``func`` to a
callable taking the parsed arguments and returning the exit code. Every :class:`SaytreeError`
becomes one line on stderr and exit code 2; nothing prints a traceback at a user.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Callable
from typing import Any

from executive.errors import SaytreeError

# Surface modules, in the order their subcommands are listed in --help. A module that is not
# there yet (or whose optional extra is missing) is skipped when it has nothing to register.
SURFACES = (
    "executive.parse_cli",
    "executive.demo",
    "executive.repl",
    "executive.missions",
    "executive.dump_cli",
    "executive.replay",
    "executive.network",
)


def add_common(parser: argparse.ArgumentParser, *, record: bool = True) -> None:
    """Add the options every executing subcommand takes: --scene, --robot, --record."""
    parser.add_argument("--scene", default="home", help="built-in scene name or scene file (default: home)")
    parser.add_argument("--robot", default="humanoid", help="robot model (default: humanoid)")
    if record:
        parser.add_argument("--record", metavar="FILE.mcap", default=None, help="record an MCAP file")


class _Parser(argparse.ArgumentParser):
    """An argument parser that exits 2 with a one-line message (argparse's own convention)."""

    def error(self, message: str) -> Any:
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def build_parser() -> argparse.ArgumentParser:
    """Build the full argument parser with every available surface registered."""
    parser = _Parser(
        prog="saytree", description="Plain-English commands to behaviour trees for a humanoid robot."
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for module_name in SURFACES:
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            if exc.name == module_name:
                continue
            raise
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line and return its exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] | None = getattr(args, "func", None)
    if func is None:
        parser.print_help(sys.stderr)
        return 2
    try:
        return func(args)
    except SaytreeError as exc:
        print(f"saytree {args.command}: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"saytree {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    raise SystemExit(main())
