"""Fleet benchmark: N simulated robots, each ``saytree serve`` in its own process, then STOP to all.

Starts a :class:`~executive.network.fleet_sim.SimulatedFleet` (default 20 robots at 100 Hz on
this machine), gives each robot a command that keeps it moving (driving to a room, following a
person, turning), and for ``--seconds`` of wall time counts each robot's overrun ticks (ticks
that ended after their deadline, as its status reports them) against the ticks it ran, and the
CPU the fleet's processes used (``--nice -10`` runs the robots ahead of the machine's other
work, as a robot's control loop would be; ``--hogs K`` keeps K more processes busy on the CPU
all the while, so that a figure under load can be measured again at the same load). Then it publishes ``stop`` to every robot, back to back, and
for each one reads the status naming the tick whose STOP branch took over: ticks from the tick
the stop arrived in (1 = the very next tick) and wall time from the publish to that status.

Prints one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

from executive.network import FINAL
from executive.network.client import RobotClient, new_command_id
from executive.network.fleet_sim import FleetOptions, SimulatedFleet, cpu_seconds

COMMANDS = ("go to the bedroom", "follow alice", "go to the kitchen", "turn left a bit")
"""What the robots do during the measurement, in turn (each keeps a robot busy for a while)."""


def _load() -> list[float]:
    return [float(x) for x in Path("/proc/loadavg").read_text(encoding="utf-8").split()[:3]]


def _ms(values: list[float]) -> dict[str, float]:
    return {
        "median": round(statistics.median(values) * 1e3, 2),
        "p99": round(float(np.percentile(values, 99)) * 1e3, 2),
        "max": round(max(values) * 1e3, 2),
    }


def _statuses(client: RobotClient, robots: list[str]) -> dict[str, dict[str, Any]]:
    """Every robot's status (asked again for those that did not answer the first time)."""
    found = client.statuses(timeout=3.0)
    for robot in robots:
        if robot not in found:
            status = client.status(robot, timeout=5.0)
            if status is not None:
                found[robot] = status
    return found


def _hogs(count: int) -> list[subprocess.Popen[bytes]]:
    """Processes that keep a core busy each (at the default priority), until killed."""
    return [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(count)]


def run(count: int, seconds: float, settle: float, nice: int = 0, hogs: int = 0) -> dict[str, Any]:
    load_before = _load()
    started = time.monotonic()
    busy_loops = _hogs(hogs)
    try:
        return _run(count, seconds, settle, nice, hogs, load_before, started)
    finally:
        for hog in busy_loops:
            hog.kill()
            hog.wait()


def _run(
    count: int, seconds: float, settle: float, nice: int, hogs: int, load_before: list[float], started: float
) -> dict[str, Any]:
    with SimulatedFleet(FleetOptions(count=count, nice=nice)) as fleet:
        startup = time.monotonic() - started
        robots = fleet.robot_ids
        with RobotClient(connect=fleet.endpoints) as client:
            streams = {robot: client.subscribe(robot, "action_status") for robot in robots}
            for robot in robots:
                if client.wait_for(robot, timeout=60.0) is None:
                    raise RuntimeError(f"{robot} does not answer")
            busy: dict[str, str] = {}
            for k, robot in enumerate(robots):
                busy[robot] = client.publish_command(
                    robot, COMMANDS[k % len(COMMANDS)], command_id=new_command_id("fleet")
                )
            time.sleep(settle)  # commands started, first ticks' caches warm
            before = _statuses(client, robots)
            cpu0, wall0 = cpu_seconds(fleet.pids), time.monotonic()
            time.sleep(seconds)
            cpu1, wall1 = cpu_seconds(fleet.pids), time.monotonic()
            after = _statuses(client, robots)
            per_robot = []
            for robot in robots:
                if robot in before and robot in after:
                    ticks = after[robot]["tick"] - before[robot]["tick"]
                    overruns = after[robot]["overruns"] - before[robot]["overruns"]
                    per_robot.append(
                        (robot, ticks, overruns, after[robot]["worst_overrun_ms"], after[robot]["state"])
                    )
            states = Counter(state for *_, state in per_robot)

            for stream in streams.values():
                stream.drain()
            stops = {}
            sent_at = {}
            for robot in robots:
                stops[robot] = new_command_id("fleet-stop")
                sent_at[robot] = time.monotonic()
                client.publish_command(robot, "stop", command_id=stops[robot])
            ticks_to_brake: dict[str, int] = {}
            wall_to_brake: dict[str, float] = {}
            deadline = time.monotonic() + 30.0
            while len(ticks_to_brake) < len(robots) and time.monotonic() < deadline:
                for robot, stream in streams.items():
                    if robot in ticks_to_brake:
                        continue
                    for message in stream.drain():
                        if message.get("id") != stops[robot]:
                            continue
                        text = message.get("message", "")
                        if text.startswith("braking") or message.get("status") in FINAL:
                            ticks_to_brake[robot] = int(message["tick"]) - int(message["received_tick"])
                            wall_to_brake[robot] = time.monotonic() - sent_at[robot]
                            break
                time.sleep(0.001)
            robots_alive = len(fleet.alive())
    total_ticks = sum(t for _, t, _, _, _ in per_robot)
    total_overruns = sum(o for _, _, o, _, _ in per_robot)
    worst = max(per_robot, key=lambda r: r[2] / max(1, r[1])) if per_robot else None
    return {
        "benchmark": "fleet",
        "robots": count,
        "nice": nice,
        "hogs": hogs,
        "tick_rate_hz": 100,
        "processes": "one saytree serve per robot, Zenoh tcp loopback",
        "startup_s": round(startup, 1),
        "measured_s": round(wall1 - wall0, 1),
        "states_while_measured": dict(states),
        "ticks": total_ticks,
        "ticks_per_robot_per_s": round(total_ticks / max(1, len(per_robot)) / (wall1 - wall0), 1),
        "overrun_ticks": total_overruns,
        "overrun_fraction": round(total_overruns / max(1, total_ticks), 5),
        "worst_robot": {
            "robot": worst[0],
            "ticks": worst[1],
            "overruns": worst[2],
            "worst_overrun_ms_since_start": worst[3],
        }
        if worst
        else None,
        "fleet_cpu_cores": round((cpu1 - cpu0) / (wall1 - wall0), 2),
        "stop": {
            "robots_braked": len(ticks_to_brake),
            "ticks_to_brake": dict(sorted(Counter(ticks_to_brake.values()).items())),
            "wall_ms": _ms(list(wall_to_brake.values())) if wall_to_brake else None,
        },
        "robots_alive_at_end": robots_alive,
        "load_before": load_before,
        "load_after": _load(),
        "cores": os.cpu_count(),
        "targets": {"robots": 20, "overrun_fraction": 0.01, "ticks_to_brake": 1},
        "notes": (
            "ticks_to_brake: braking tick minus the tick in which the stop arrived, by count of "
            "robots (1 = the next tick); wall_ms: publish of the stop -> the status of the braking tick"
        ),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=20, help="robots in the fleet (default 20)")
    parser.add_argument("--seconds", type=float, default=30.0, help="measurement window [s] (default 30)")
    parser.add_argument("--settle", type=float, default=5.0, help="wait before measuring [s] (default 5)")
    parser.add_argument(
        "--nice", type=int, default=0, help="the robots' niceness (default 0; -10: ahead of other work)"
    )
    parser.add_argument(
        "--hogs", type=int, default=0, help="busy processes beside the fleet while it is measured (default 0)"
    )
    args = parser.parse_args()
    print(json.dumps(run(args.robots, args.seconds, args.settle, args.nice, args.hogs), indent=2))


if __name__ == "__main__":
    main()
