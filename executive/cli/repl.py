"""``saytree repl``: the interactive prompt (:mod:`executive.repl`)."""

from __future__ import annotations

import argparse
from pathlib import Path

from executive.cli.common import (
    add_adaptation,
    add_common,
    add_joint_rate,
    add_live,
    live_views,
)
from executive.defaults import REPL_TIMEOUT


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``saytree repl``."""
    p = sub.add_parser(
        "repl",
        help="interactive prompt: say commands, watch the robot carry them out",
        description=(
            "Type commands at a prompt while the robot executes them in the background. At a "
            "terminal: history, tab completion, a status toolbar; Ctrl-C stops the robot, Ctrl-D "
            "leaves. With piped input, each line's command is run to its end before the next line."
        ),
    )
    add_common(p)
    add_joint_rate(p)
    p.add_argument(
        "--history",
        metavar="FILE",
        type=Path,
        default=None,
        help="prompt history file (default: $XDG_STATE_HOME/saytree/history, ~/.local/state/saytree/history)",
    )
    p.add_argument(
        "--realtime",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="pace the simulation to the wall clock (default: on; --no-realtime runs as fast as it can)",
    )
    p.add_argument(
        "--rate-scale",
        type=float,
        default=1.0,
        metavar="X",
        help="with --realtime, run X times real time (default: 1)",
    )
    p.add_argument(
        "--timeout",
        type=float,
        default=REPL_TIMEOUT,
        metavar="SECONDS",
        help=f"piped input: longest wait for one command, in sim seconds (default: {REPL_TIMEOUT:g})",
    )
    add_live(p)
    add_adaptation(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``saytree repl`` with parsed arguments; returns the exit code."""
    from executive.repl import Repl, ReplOptions

    if args.adaptation is not None:  # a bad file is named now, not at the first :listen
        from executive.voice.adapt import Adaptation

        Adaptation.load(args.adaptation)

    options = ReplOptions(
        scene=args.scene,
        robot=args.robot,
        record=Path(args.record) if args.record else None,
        joint_rate=args.joint_rate,
        history=args.history,
        realtime=args.realtime,
        rate_scale=args.rate_scale,
        timeout=args.timeout,
        views=live_views(args),
        adaptation=args.adaptation,
        save_adaptation=args.save_adaptation,
    )
    return Repl(options).run()
