"""``saytree run MISSION.yaml``: run a mission script headless (:mod:`executive.missions`)."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from executive.cli.common import add_joint_rate, add_live, live_views

if TYPE_CHECKING:
    from executive.live import LiveViews


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``saytree run``."""
    p = sub.add_parser("run", help="run a mission file", description="Run a mission script headless.")
    p.add_argument("mission", metavar="MISSION.yaml")
    p.add_argument("--scene", default=None, help="override the mission's scene")
    p.add_argument("--robot", default=None, help="override the mission's robot")
    p.add_argument("--record", metavar="FILE.mcap", default=None, help="record an MCAP file")
    add_joint_rate(p)
    p.add_argument("--realtime", action="store_true", help="pace the simulation to the wall clock")
    p.add_argument("--dump-dir", default=None, help="write tree snapshots into this folder")
    p.add_argument(
        "--dump-every", type=int, default=0, metavar="N", help="snapshot every N ticks (with --dump-dir)"
    )
    p.add_argument("--dump-format", default="unicode", help="snapshot format (default: unicode)")
    p.add_argument("--quiet", action="store_true", help="print only the summary")
    p.add_argument("--speak", action="store_true", help="say the robot's lines out loud with espeak-ng")
    add_live(p)
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    views = live_views(args)
    try:
        return _run_mission(args, views)
    finally:
        views.close()


def _run_mission(args: argparse.Namespace, views: LiveViews) -> int:
    from executive.errors import InputFileError
    from executive.missions import MissionRunner, format_report, load_mission

    if args.dump_every < 0:
        raise InputFileError("--dump-every", "", "must be ≥ 0")
    mission = load_mission(args.mission, scene=args.scene, robot=args.robot)
    dump_every = args.dump_every or (100 if args.dump_dir else 0)
    runner = MissionRunner(
        mission,
        record=args.record,
        joint_rate=args.joint_rate,
        realtime=args.realtime or views.wanted,
        views=views,
        dump_dir=args.dump_dir,
        dump_every=dump_every,
        dump_format=args.dump_format,
        verbose=not args.quiet,
        speak=args.speak,
    )
    report = runner.run()
    print(format_report(report))
    if args.record:
        print(f"recording: {args.record}")
    if args.dump_dir:
        print(f"{runner.dumps_written} tree snapshots in {args.dump_dir}")
    return 0 if report.passed else 1
