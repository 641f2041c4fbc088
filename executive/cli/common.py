"""Options several subcommands share: the scene and robot, a recording and its rate, the live views."""

from __future__ import annotations

import argparse
import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from executive.live import LiveViews

from executive.defaults import FOXGLOVE_ADDRESS, GROOT2_PORT


def add_common(parser: argparse.ArgumentParser, *, record: bool = True) -> None:
    """Add the options every executing subcommand takes: --scene, --robot, --record."""
    parser.add_argument(
        "--scene", default="home", help="built-in scene (home, office, flat) or a scene file (default: home)"
    )
    parser.add_argument(
        "--robot", default="humanoid", help="robot model: humanoid, talos, tiago (default: humanoid)"
    )
    if record:
        parser.add_argument("--record", metavar="FILE.mcap", default=None, help="record an MCAP file")


def audio_device(text: str) -> int | str:
    """``--device``'s value: a sound card's number, or its name (a part of it will do)."""
    return int(text) if text.isdigit() else text


def add_adaptation(parser: argparse.ArgumentParser) -> None:
    """Add ``--adaptation FILE`` (decode with a speaker's adaptation) and ``--save-adaptation FILE``."""
    parser.add_argument(
        "--adaptation",
        metavar="FILE.json",
        default=None,
        help="decode speech with the recogniser adapted to a speaker (saved by 'saytree enroll')",
    )
    parser.add_argument(
        "--save-adaptation",
        metavar="FILE.json",
        default=None,
        help="when leaving, save what was learnt of the speaker's voice (use it next time with --adaptation FILE)",
    )


def add_joint_rate(parser: argparse.ArgumentParser) -> None:
    """Add ``--joint-rate HZ``, the recording's decimation, to a subcommand that records.

    The rate reaches ``Executive(joint_rate=...)``, so a recording started later (the REPL's
    ``:record``) keeps it too.
    """
    parser.add_argument(
        "--joint-rate",
        type=_joint_rate,
        default=None,
        metavar="HZ",
        help="record joint states, base state and /tf at most HZ times per sim second (default: every tick)",
    )


def _joint_rate(text: str) -> float:
    """``--joint-rate``'s value: a positive, finite number of Hz (argparse names the option)."""
    try:
        rate = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of Hz, got {text!r}") from None
    if not (rate > 0.0 and math.isfinite(rate)):
        raise argparse.ArgumentTypeError(f"must be > 0 Hz, got {text}")
    return rate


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


def live_views(args: argparse.Namespace) -> LiveViews:
    """The live views ``--groot2`` / ``--foxglove`` asked for (none when the options are absent)."""
    from executive.live import LiveViews

    return LiveViews(groot2=getattr(args, "groot2", None), foxglove=getattr(args, "foxglove", None))
