"""A simulated fleet: ``N`` robots, each ``saytree serve`` in a process of its own, on one machine.

Every robot is a whole server (executive, simulator, Zenoh session) ticking at its own rate in
real time, named ``<prefix>-01`` … ``<prefix>-NN`` and listening on a loopback port of its own;
a console reaches them all by connecting to every endpoint (``saytree fleet --connect E1
--connect E2 …``, or :attr:`SimulatedFleet.endpoints` in a :class:`RobotClient`).

``saytree fleet --simulate N`` starts one and keeps it until Ctrl-C; ``benchmarks/bench_fleet.py``
measures one (overrun ticks under load, a STOP sent to every robot).
"""

from __future__ import annotations

import os
import signal
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Self, TextIO

from executive.errors import SaytreeError, UsageError
from executive.network.protocol import check_robot_id
from executive.network.testing import ServeProcess, free_ports

MAX_ROBOTS = 200  # more processes than this on one machine is a mistake, not a fleet
READY_TIMEOUT = 300.0  # [s] for the last robot of a large fleet to start on a small machine


@dataclass(frozen=True, kw_only=True)
class FleetOptions:
    """What to simulate.

    Attributes:
        count: How many robots.
        prefix: Robot ids are ``<prefix>-01`` …
        scene: Built-in scene name or scene file, the same for every robot.
        tick_rate: Each robot's ticks per second [Hz].
        serve_args: More ``saytree serve`` arguments, for every robot.
        nice: The robots' scheduling niceness, -20..19 (below 0 needs the privilege to raise
            priority): on a machine busy with other work, a negative one keeps their ticks on
            time (the kernel lets them run first when they wake), as a real robot's control loop
            gets a priority of its own.
    """

    count: int
    prefix: str = "sim"
    scene: str = "home"
    tick_rate: float = 100.0  # [Hz]
    serve_args: tuple[str, ...] = ()
    nice: int = 0

    def robot_ids(self) -> list[str]:
        """The robots' ids, in order.

        Raises:
            UsageError: A count outside 1..MAX_ROBOTS or a prefix that makes a bad id.
        """
        if not 1 <= self.count <= MAX_ROBOTS:
            raise UsageError(f"--simulate takes 1..{MAX_ROBOTS} robots, got {self.count}")
        width = max(2, len(str(self.count)))
        return [check_robot_id(f"{self.prefix}-{k:0{width}d}") for k in range(1, self.count + 1)]


class SimulatedFleet:
    """Start the robots of a simulated fleet (all at once), stop them all on exit.

    Args:
        options: What to simulate.

    Raises:
        SaytreeError: A robot did not start (its log is in the message); the others are stopped.
    """

    def __init__(self, options: FleetOptions) -> None:
        self.options = options
        self.robot_ids = options.robot_ids()
        ports = free_ports(options.count)
        args = (
            "--quiet",
            "--scene",
            options.scene,
            "--tick-rate",
            f"{options.tick_rate:g}",
            *options.serve_args,
        )
        self.robots = [
            ServeProcess(robot_id, port=port, args=args, ready_timeout=READY_TIMEOUT)
            for robot_id, port in zip(self.robot_ids, ports, strict=True)
        ]

    @property
    def endpoints(self) -> list[str]:
        """Where the robots listen, in the order of :attr:`robot_ids`."""
        return [robot.endpoint for robot in self.robots]

    @property
    def pids(self) -> list[int]:
        """The robots' process ids (of those running)."""
        return [r.process.pid for r in self.robots if r.process is not None and r.process.poll() is None]

    def start(self) -> Self:
        """Launch every robot, then wait until each is ready."""
        try:
            for robot in self.robots:
                robot.launch()
            for robot in self.robots:
                robot.wait_ready()
            if self.options.nice:
                for pid in self.pids:
                    renice(pid, self.options.nice)
        except BaseException:
            self.close()
            raise
        return self

    def alive(self) -> list[str]:
        """The robots whose process still runs."""
        return [r.robot_id for r in self.robots if r.process is not None and r.process.poll() is None]

    def close(self) -> None:
        """Ask every robot to shut down (SIGTERM, all at once), then wait for each (idempotent)."""
        for robot in self.robots:
            if robot.process is not None and robot.process.poll() is None:
                robot.process.send_signal(signal.SIGTERM)
        for robot in self.robots:
            robot.close()

    def __enter__(self) -> Self:
        return self.start()

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()


def renice(pid: int, nice: int) -> None:
    """Set the niceness of every thread of a process (Linux keeps one per thread).

    Raises:
        UsageError: Not allowed (raising priority needs the privilege to), or no such process.
    """
    tasks = Path(f"/proc/{pid}/task")
    threads = [int(t.name) for t in tasks.iterdir()] if tasks.is_dir() else [pid]
    for tid in threads:
        try:
            os.setpriority(os.PRIO_PROCESS, tid, nice)
        except ProcessLookupError:
            continue  # a thread that ended meanwhile
        except PermissionError as exc:
            raise UsageError(f"cannot set the robots' niceness to {nice}: {exc.strerror}") from None


def cpu_seconds(pids: Sequence[int]) -> float:
    """User + system CPU time the processes have used so far [s] (Linux ``/proc``; 0 elsewhere)."""
    ticks = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
    total = 0
    for pid in pids:
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += int(fields[11]) + int(fields[12])  # utime, stime
    return total / ticks


def run(options: FleetOptions, *, out: TextIO | None = None) -> int:
    """Start a simulated fleet, say where its robots are, keep it until SIGINT/SIGTERM; exit code."""
    out = out if out is not None else sys.stdout
    stop = False

    def on_signal(_signum: int, _frame: object) -> None:
        nonlocal stop
        stop = True

    previous = {sig: signal.signal(sig, on_signal) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        started = time.monotonic()
        print(f"starting {options.count} simulated robots...", file=out, flush=True)
        with SimulatedFleet(options) as fleet:
            for robot_id, endpoint in zip(fleet.robot_ids, fleet.endpoints, strict=True):
                print(f"{robot_id}  {endpoint}", file=out, flush=True)
            connect = " ".join(f"--connect {e}" for e in fleet.endpoints)
            print(
                f"ready: {options.count} robots in {time.monotonic() - started:.1f} s, "
                f"{options.tick_rate:g} Hz each; see them with: saytree fleet {connect}",
                file=out,
                flush=True,
            )
            while not stop:
                time.sleep(0.2)
                gone = set(fleet.robot_ids) - set(fleet.alive())
                if gone:
                    raise SaytreeError(f"simulated robots exited: {', '.join(sorted(gone))}")
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return 0


__all__ = ["MAX_ROBOTS", "FleetOptions", "SimulatedFleet", "cpu_seconds", "renice", "run"]
