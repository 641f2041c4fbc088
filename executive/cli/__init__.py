"""The ``saytree`` command line: one module a subcommand, argparse only here.

Each module in :data:`SUBCOMMANDS` exposes ``register(subparsers)``, which adds its subparser and
sets ``func`` to a callable taking the parsed arguments and returning the exit code. Building the
parser imports nothing but these modules and argparse: the engines they drive (the executive,
missions, the REPL, replay, the network) are imported when a subcommand runs, so ``saytree
--help`` answers at once. Every :class:`SaytreeError` becomes one line on stderr and exit code 2;
nothing prints a traceback at a user.
"""

from __future__ import annotations

import argparse
import difflib
import importlib
import sys
from collections.abc import Callable
from typing import Any

from executive.errors import SaytreeError

# Subcommand modules, in the order their subcommands are listed in --help. A module that is not
# there (an optional part left out of a build) is skipped.
SUBCOMMANDS = (
    "executive.cli.parse",
    "executive.cli.demo",
    "executive.cli.repl",
    "executive.cli.run",
    "executive.cli.dump",
    "executive.cli.replay",
    "executive.cli.network",
    "executive.cli.listen",
    "executive.cli.enroll",
)


class Parser(argparse.ArgumentParser):
    """An argument parser that exits 2 with its own usage and a one-line message.

    An unknown option is named with the options it may have meant (``--scen``: did you mean
    ``--scene``?), under the usage of the subcommand it was given to.
    """

    def error(self, message: str) -> Any:
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)

    def unknown(self, extra: list[str]) -> Any:
        """Refuse arguments this parser does not take, suggesting the nearest options."""
        options = [o for action in self._actions for o in action.option_strings if o.startswith("--")]
        hints = []
        for word in extra:
            if word.startswith("-"):
                near = difflib.get_close_matches(word.split("=", 1)[0], options, n=1, cutoff=0.6)
                if near:
                    hints.append(f"{word}: did you mean {near[0]}?")
        self.error(f"unrecognized arguments: {' '.join(extra)}" + (f" ({'; '.join(hints)})" if hints else ""))


class _Version(argparse.Action):
    """``--version``: the installed package's version (read only when asked)."""

    def __init__(self, option_strings: list[str], dest: str, **kwargs: Any) -> None:
        super().__init__(option_strings, dest, nargs=0, help="print saytree's version and exit")

    def __call__(self, parser: argparse.ArgumentParser, *args: Any, **kwargs: Any) -> None:
        from importlib.metadata import PackageNotFoundError, version

        try:
            number = version("saytree")
        except PackageNotFoundError:
            number = "unknown (not installed: pip install -e .)"
        print(f"saytree {number}")
        parser.exit(0)


def build_parser() -> Parser:
    """Build the full argument parser with every subcommand registered."""
    parser = Parser(
        prog="saytree",
        description="Plain-English commands to behaviour trees for a humanoid robot.",
        epilog="Run 'saytree COMMAND --help' for a command's options; 'saytree demo' to see it work.",
    )
    parser.add_argument("--version", action=_Version)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    parser.set_defaults(_subcommands=sub.choices)
    for module_name in SUBCOMMANDS:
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
    args, extra = parser.parse_known_args(argv)
    if extra:  # said under the usage of the subcommand it was given to
        target = args._subcommands.get(args.command, parser)
        (target if isinstance(target, Parser) else parser).unknown(extra)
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
