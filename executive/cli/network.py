"""``saytree serve``, ``send``, ``fleet`` and ``certs``: the network's command line (:mod:`executive.network`)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from executive.cli.common import add_common, add_joint_rate, add_live, live_views
from executive.errors import UsageError
from executive.network.protocol import DEFAULT_ENDPOINT, FINAL, QUEUE_LIMIT, check_robot_id
from executive.network.session import MISSING_MESSAGE, ZenohMissingError, require_zenoh

ANSWER_TIMEOUT = 10.0  # [s] how long send waits for a robot to answer when not told
_ZENOH_CONFIG_HELP = "a Zenoh JSON5 configuration file (TLS, access control, scouting...): used as is"
_SECURE_HELP = (
    "mutual TLS and access control with the certificates in DIR (ca.pem and {role}.pem/.key; "
    "make them with saytree certs DIR); default endpoint tls/127.0.0.1:7447"
)


def _add_zenoh_config(p: argparse.ArgumentParser, role: str) -> None:
    """``--zenoh-config FILE`` or ``--secure DIR``."""
    how = p.add_mutually_exclusive_group()
    how.add_argument("--zenoh-config", metavar="FILE", default=None, help=_ZENOH_CONFIG_HELP)
    how.add_argument("--secure", metavar="DIR", default=None, help=_SECURE_HELP.format(role=role))


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``saytree serve``, ``saytree send``, ``saytree fleet`` and ``saytree certs``."""
    p = sub.add_parser(
        "serve",
        help="run a robot's executive in real time on the network (Zenoh)",
        description=(
            "Run the executive headless in real time and serve it on Zenoh key expressions "
            "saytree/ID/...: commands in, statuses, parses, tree snapshots, joint states, base, "
            "speech and safety events out; status and tree queries; a liveliness token. "
            f"Listens on {DEFAULT_ENDPOINT} (loopback only) unless told otherwise."
        ),
    )
    add_common(p)
    add_joint_rate(p)
    p.add_argument("--robot-id", required=True, metavar="ID", help="the robot's name on the network")
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--listen",
        action="append",
        metavar="ENDPOINT",
        help=f"listen here (repeatable; default {DEFAULT_ENDPOINT})",
    )
    where.add_argument(
        "--connect",
        action="append",
        metavar="ENDPOINT",
        help="connect to a router or peer instead (repeatable)",
    )
    _add_zenoh_config(p, "robot")
    p.add_argument(
        "--tick-rate", type=float, default=100.0, metavar="HZ", help="ticks per second (default 100)"
    )
    p.add_argument(
        "--state-rate",
        type=float,
        default=10.0,
        metavar="HZ",
        help="joint_states and robot/base messages per second (default 10; 0: none)",
    )
    p.add_argument(
        "--snapshot-rate",
        type=float,
        default=10.0,
        metavar="HZ",
        help="most tree snapshots per second, sent when a status changed (default 10; 0: none)",
    )
    p.add_argument(
        "--queue-limit",
        type=int,
        default=QUEUE_LIMIT,
        metavar="N",
        help=f"commands that may wait; more are refused (default {QUEUE_LIMIT})",
    )
    p.add_argument("--quiet", action="store_true", help="log nothing but the ready line and warnings")
    add_live(p)
    p.set_defaults(func=_serve)

    p = sub.add_parser(
        "send",
        help="send a command to a robot over the network",
        description=(
            "Publish a command to a robot and print its statuses: until the robot acknowledges it, "
            "or with --wait until it ends. Exit code 0 when accepted (with --wait: succeeded, or a "
            "stop that brought the robot to rest), 1 otherwise, 2 for bad arguments or when no "
            "robot answers within the timeout."
        ),
    )
    p.add_argument("text", nargs="+", metavar="TEXT", help="the command")
    p.add_argument("--robot", metavar="ID", default=None, help="the robot (default: the only one alive)")
    p.add_argument(
        "--connect",
        action="append",
        metavar="ENDPOINT",
        help=f"where the robot is (repeatable; default {DEFAULT_ENDPOINT})",
    )
    _add_zenoh_config(p, "console")
    p.add_argument("--wait", action="store_true", help="follow the command until it ends")
    p.add_argument(
        "--timeout",
        type=float,
        default=None,
        metavar="S",
        help=f"seconds to wait for the robot to answer (default {ANSWER_TIMEOUT:g}); with --wait, "
        "for the command to end (default: no limit)",
    )
    p.add_argument("--id", default=None, help="the command id (default: a unique one)")
    p.add_argument("--json", action="store_true", help="print the status messages as JSON lines")
    p.set_defaults(func=_send)

    p = sub.add_parser(
        "fleet",
        help="list the robots alive on the network",
        description="List the robots alive on the network (their liveliness tokens) with their state.",
    )
    p.add_argument(
        "--connect",
        action="append",
        metavar="ENDPOINT",
        help=f"where to look (repeatable; default {DEFAULT_ENDPOINT})",
    )
    _add_zenoh_config(p, "console")
    p.add_argument(
        "--timeout", type=float, default=2.0, metavar="S", help="seconds to wait for answers (default 2)"
    )
    p.add_argument("--json", action="store_true", help="print one JSON list")
    p.add_argument("--watch", action="store_true", help="then print robots coming and going until Ctrl-C")
    p.add_argument(
        "--simulate",
        type=int,
        default=None,
        metavar="N",
        help="instead, run N simulated robots here (SIM-01...), each saytree serve in its own process "
        "on a loopback port of its own, until Ctrl-C (executive.network.fleet_sim)",
    )
    p.add_argument(
        "--prefix", default="sim", help="with --simulate: robot ids are PREFIX-01... (default sim)"
    )
    p.add_argument(
        "--nice",
        type=int,
        default=0,
        help="with --simulate: the robots' niceness (default 0; below 0, ahead of the machine's other work)",
    )
    p.set_defaults(func=_fleet)

    p = sub.add_parser(
        "certs",
        help="make TLS certificates for serve/send/fleet --secure",
        description=(
            "Make a certificate authority (ca.pem, ca.key), a robot certificate (robot.pem, "
            "robot.key) and console certificates (console.pem, console.key) in DIR, with the "
            "openssl command. Copy ca.pem and robot.* to the robot, ca.pem and console.* to each "
            "console; keep ca.key apart. Existing files are never overwritten."
        ),
    )
    p.add_argument("directory", metavar="DIR", help="where to write them (created)")
    p.add_argument(
        "--host",
        action="append",
        metavar="NAME",
        help="a name or address consoles reach the robot by (repeatable; default localhost and 127.0.0.1)",
    )
    p.add_argument(
        "--console",
        action="append",
        metavar="NAME",
        help="a console's name; the first is console.pem, others NAME.pem (repeatable; default console)",
    )
    p.add_argument("--days", type=int, default=365, help="how long they are valid (default 365)")
    p.set_defaults(func=_certs)


def _zenoh_or_exit() -> bool:
    try:
        require_zenoh()
    except ZenohMissingError:
        print(MISSING_MESSAGE, file=sys.stderr)
        return False
    return True


def _serve(args: argparse.Namespace) -> int:
    if not _zenoh_or_exit():
        return 2
    from executive.network.server import RobotServer, ServeOptions, serve

    options = ServeOptions(
        robot_id=check_robot_id(args.robot_id),
        scene=args.scene,
        robot=args.robot,
        listen=tuple(args.listen or ()),
        connect=tuple(args.connect or ()),
        zenoh_config=args.zenoh_config,
        secure=args.secure,
        record=args.record,
        joint_rate=args.joint_rate,
        tick_rate=args.tick_rate,
        state_rate=args.state_rate,
        snapshot_rate=args.snapshot_rate,
        queue_limit=args.queue_limit,
    )

    def ready(server: RobotServer) -> None:
        where = [f"listening on {e}" for e in server.listen] + [f"connecting to {e}" for e in server.connect]
        secure = f"; mutual TLS with the certificates in {options.secure}" if options.secure else ""
        print(
            f"ready: robot {options.robot_id} ({options.robot}, scene {server.ex.scene.name}), "
            f"{', '.join(where) or 'endpoints from ' + str(options.zenoh_config)}; "
            f"key expressions {server.keys.root}/**{secure}",
            flush=True,
        )
        views.attach(server.ex)

    views = live_views(args)
    try:
        return serve(options, out=None if args.quiet else sys.stdout, ready=ready)
    finally:
        views.close()


def _print_status(message: dict[str, Any], as_json: bool) -> None:
    if as_json:
        print(json.dumps(message, ensure_ascii=False), flush=True)
        return
    step = f" [step {message['step'] + 1}]" if isinstance(message.get("step"), int) else ""
    print(
        f"{message.get('robot', '?')} {message['id']} {message['status']}{step}: {message['message']}",
        flush=True,
    )


def _send(args: argparse.Namespace) -> int:
    if not _zenoh_or_exit():
        return 2
    from executive.network.client import LINK_TIMEOUT, RobotClient

    text = " ".join(args.text).strip()
    if not text:
        raise UsageError("the command is empty")
    if args.timeout is not None and not args.timeout > 0:
        raise UsageError(f"--timeout must be > 0 s, got {args.timeout}")
    if args.robot is not None:
        check_robot_id(args.robot)
    answer_timeout = args.timeout if args.timeout is not None else ANSWER_TIMEOUT
    start = time.monotonic()
    deadline = start + args.timeout if args.timeout is not None else None
    link_timeout = min(answer_timeout, LINK_TIMEOUT)
    with RobotClient(
        connect=args.connect or (),
        zenoh_config=args.zenoh_config,
        secure=args.secure,
        link_timeout=link_timeout,
    ) as client:
        where = ", ".join(client.connect) or f"the endpoints of {args.zenoh_config}"
        robot = args.robot
        if robot is None:
            robots = _poll(lambda: client.robots(timeout=min(1.0, answer_timeout)), answer_timeout)
            if not robots:
                print(
                    f"saytree send: no robot alive at {where} (waited {answer_timeout:g} s)", file=sys.stderr
                )
                return 2
            if len(robots) > 1:
                print(
                    f"saytree send: several robots alive ({', '.join(robots)}): choose one with --robot",
                    file=sys.stderr,
                )
                return 2
            robot = robots[0]
        if client.wait_for(robot, timeout=max(0.1, answer_timeout - (time.monotonic() - start))) is None:
            print(
                f"saytree send: robot {robot!r} is not answering at {where} (waited {answer_timeout:g} s)",
                file=sys.stderr,
            )
            return 2
        watch = client.send(robot, text, command_id=args.id)
        try:
            left = max(0.1, answer_timeout - (time.monotonic() - start))
            message = watch.next(timeout=left)
            if message is None:
                print(
                    f"saytree send: robot {robot!r} did not acknowledge the command within {answer_timeout:g} s",
                    file=sys.stderr,
                )
                return 2
            _print_status(message, args.json)
            while args.wait and message["status"] not in FINAL:
                left_wait = None if deadline is None else deadline - time.monotonic()
                nxt = watch.next(timeout=None if left_wait is None else max(0.0, left_wait))
                if nxt is None:
                    print(
                        f"saytree send: {watch.id} still {message['status']} after {args.timeout:g} s",
                        file=sys.stderr,
                    )
                    return 1
                message = nxt
                _print_status(message, args.json)
            status = message["status"]
            if status not in FINAL:
                return 0  # acknowledged: queued or executing
            if status == "succeeded" or (status == "stopped" and watch.is_stop):
                return 0
            return 1
        finally:
            watch.close()


def _poll(find: Any, timeout: float) -> list[str]:
    """Call ``find()`` until it returns something or ``timeout`` [s] passes."""
    deadline = time.monotonic() + timeout
    while True:
        found: list[str] = find()
        if found or time.monotonic() >= deadline:
            return found
        time.sleep(0.1)


def _fleet(args: argparse.Namespace) -> int:
    if not _zenoh_or_exit():
        return 2
    if args.simulate is not None:
        from executive.network.fleet_sim import FleetOptions, run

        return run(FleetOptions(count=args.simulate, prefix=args.prefix, nice=args.nice))
    from executive.network.client import LINK_TIMEOUT, RobotClient

    if not args.timeout > 0:
        raise UsageError(f"--timeout must be > 0 s, got {args.timeout}")
    link_timeout = min(args.timeout, LINK_TIMEOUT)
    with RobotClient(
        connect=args.connect or (),
        zenoh_config=args.zenoh_config,
        secure=args.secure,
        link_timeout=link_timeout,
    ) as client:
        robots = client.robots(timeout=args.timeout)
        statuses = client.statuses(timeout=args.timeout) if robots else {}
        rows = [_fleet_row(robot, statuses.get(robot)) for robot in robots]
        if args.json:
            print(json.dumps(rows, ensure_ascii=False), flush=True)
        elif not rows:
            print("no robots alive", flush=True)
        else:
            table = [("ROBOT", "STATE", "QUEUED", "RUNNING")] + [
                (r["robot"], r["state"], str(r["queued"]), r["running"] or "-") for r in rows
            ]
            widths = [max(len(row[c]) for row in table) for c in range(3)]
            for row in table:
                print(
                    "  ".join(cell.ljust(widths[c]) for c, cell in enumerate(row[:3])) + "  " + row[3],
                    flush=True,
                )
        if args.watch:
            print("watching (Ctrl-C to stop)...", file=sys.stderr, flush=True)
            client.watch_robots(
                lambda robot, alive: print(
                    f"{'+' if alive else '-'} {robot} {'alive' if alive else 'gone'}", flush=True
                )
            )
            while True:
                time.sleep(3600)
    return 0


def _fleet_row(robot: str, status: dict[str, Any] | None) -> dict[str, Any]:
    if status is None:
        return {"robot": robot, "state": "not answering", "queued": 0, "running": None, "status": None}
    running = status.get("running")
    return {
        "robot": robot,
        "state": status.get("state", "?"),
        "queued": len(status.get("queue") or []),
        "running": f"{running['id']}: {running['text']}" if running else None,
        "status": status,
    }


def _certs(args: argparse.Namespace) -> int:
    from executive.network.tls import make_certificates

    written = make_certificates(
        args.directory,
        hosts=args.host or ("localhost", "127.0.0.1"),
        consoles=args.console or ("console",),
        days=args.days,
    )
    for path in written:
        print(path, flush=True)
    return 0
