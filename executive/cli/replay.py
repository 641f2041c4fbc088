"""``saytree replay`` and ``saytree recover``: read recordings, mend them (:mod:`executive.replay`)."""

from __future__ import annotations

import argparse
from pathlib import Path

from executive.defaults import REPLAY_FORMATS

_EXIT_CODES = (
    "exit status: 0 read cleanly (a killed writer's missing tail included), 1 damaged chunks "
    "skipped (the rest was still read), 2 not a readable recording or a bad argument"
)


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add the ``replay`` and ``recover`` subcommands."""
    parser = subparsers.add_parser(
        "replay",
        help="print a recording's timeline, or its tree at a sim time",
        description=(
            "Print the commands, action statuses, safety events and speech of a recording with "
            "their sim times; with --at, also draw the behaviour tree as it was at that time."
        ),
        epilog=_EXIT_CODES,
    )
    parser.add_argument("file", metavar="FILE.mcap", help="a recording (saytree ... --record FILE.mcap)")
    parser.add_argument("--at", type=float, metavar="T", help="draw the tree as it was at sim time T [s]")
    parser.add_argument(
        "--format",
        choices=REPLAY_FORMATS,
        default="unicode",
        help="tree drawing, or json for JSON lines throughout (default: unicode)",
    )
    parser.add_argument(
        "--plot", metavar="PNG", help="also draw the run as a top-down floor plan (needs matplotlib: .[viz])"
    )
    parser.set_defaults(func=_replay)

    parser = subparsers.add_parser(
        "recover",
        help="write an indexed copy of a killed or damaged recording",
        description=(
            "Copy every message that can be read (schemas, channels, each intact chunk) into a "
            "new recording with a summary and footer, which stock MCAP readers and Foxglove read "
            "as an indexed file. Damaged chunks are skipped. The input is never changed."
        ),
        epilog=_EXIT_CODES,
    )
    parser.add_argument("file", metavar="FILE.mcap", help="the recording to recover")
    parser.add_argument(
        "-o",
        "--output",
        metavar="OUT.mcap",
        help="the copy to write (default: FILE.recovered.mcap next to FILE)",
    )
    parser.add_argument("--force", action="store_true", help="replace OUT.mcap if it exists")
    parser.set_defaults(func=_recover)


def _replay(args: argparse.Namespace) -> int:
    from executive.replay import replay

    return replay(
        Path(args.file), at=args.at, format=args.format, plot=Path(args.plot) if args.plot else None
    )


def _recover(args: argparse.Namespace) -> int:
    from executive.replay import recover_file

    return recover_file(
        Path(args.file), Path(args.output) if args.output is not None else None, force=args.force
    )
