"""``saytree demo``: the lesson's demonstration, run for real (:mod:`executive.demo`)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from executive.cli.common import add_common, add_joint_rate, add_live, live_views

_DESCRIPTION = (
    "The lesson's demonstration, run for real on the built-in home: five commands and one unsafe "
    "one, each parsed, checked by the safety policy, compiled to a tree and executed on the "
    "simulated robot; then a table of what happened, a recording and a dump of the tree as it was "
    "when the robot put the cup down. Exit code 0 when every command ended as it should, 1 when one "
    "did not."
)


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``saytree demo``."""
    p = sub.add_parser("demo", help="run the demonstration on the home scene", description=_DESCRIPTION)
    add_common(p)
    p.add_argument(
        "--out", default="saytree-out", help="folder for the recording and tree dumps (default: saytree-out)"
    )
    p.add_argument("--realtime", action="store_true", help="pace the simulation to the wall clock")
    add_joint_rate(p)
    p.add_argument("--speak", action="store_true", help="say the robot's lines out loud with espeak-ng")
    p.add_argument(
        "--voice",
        action="store_true",
        help="speak the commands: espeak-ng renders them, the recogniser hears them (needs .[voice])",
    )
    add_live(p)
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from executive.demo import run_demo

    views = live_views(args)
    try:
        return run_demo(
            scene=args.scene,
            robot=args.robot,
            out_dir=Path(args.out),
            record=Path(args.record) if args.record else None,
            realtime=args.realtime or views.wanted,  # watched live, the demo runs at the robot's pace
            stream=sys.stdout,
            speak=args.speak,
            views=views,
            voice=args.voice,
            joint_rate=args.joint_rate,
        )
    finally:
        views.close()
