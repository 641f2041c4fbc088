"""A simulated fleet: robot ids, a small fleet that starts, answers, stops on STOP and shuts down."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from executive.errors import UsageError
from executive.network import FINAL, MISSING_MESSAGE
from executive.network.fleet_sim import MAX_ROBOTS, FleetOptions

TIMEOUT = 60.0  # [s] generous: nothing here is a timing assertion


@pytest.mark.parametrize(
    ("count", "ids"),
    [(1, ["sim-01"]), (3, ["sim-01", "sim-02", "sim-03"]), (120, ["sim-001", "sim-002"])],
)
def test_robot_ids_are_numbered_in_order(count: int, ids: list[str]) -> None:
    assert FleetOptions(count=count).robot_ids()[: len(ids)] == ids


@pytest.mark.parametrize("count", [0, -1, MAX_ROBOTS + 1])
def test_a_count_outside_the_range_is_a_usage_error(count: int) -> None:
    with pytest.raises(UsageError, match="--simulate"):
        FleetOptions(count=count).robot_ids()


def test_a_prefix_that_makes_a_bad_robot_id_is_refused() -> None:
    with pytest.raises(Exception, match="robot"):
        FleetOptions(count=2, prefix="a/b").robot_ids()


def test_two_simulated_robots_answer_take_a_command_each_and_stop() -> None:
    pytest.importorskip("zenoh", reason=MISSING_MESSAGE)
    from executive.network.client import RobotClient
    from executive.network.fleet_sim import SimulatedFleet
    from executive.network.testing import first_message

    with SimulatedFleet(FleetOptions(count=2, prefix="t")) as fleet:
        assert fleet.robot_ids == ["t-01", "t-02"]
        assert len(set(fleet.endpoints)) == 2
        with RobotClient(connect=fleet.endpoints) as client:
            for robot in fleet.robot_ids:
                assert client.wait_for(robot, timeout=TIMEOUT) is not None
            watches = {robot: client.send(robot, "go to the bedroom") for robot in fleet.robot_ids}
            for watch in watches.values():
                first_message(watch.statuses, lambda m: m["status"] == "executing", TIMEOUT)
            stops = {robot: client.send(robot, "stop") for robot in fleet.robot_ids}
            for robot, stop in stops.items():
                braked = first_message(
                    stop.statuses,
                    lambda m: m["message"].startswith("braking") or m["status"] in FINAL,
                    TIMEOUT,
                )
                assert braked["message"].startswith("braking"), robot
                assert (
                    first_message(watches[robot].statuses, lambda m: m["status"] in FINAL, TIMEOUT)["status"]
                    == "stopped"
                )
        assert sorted(fleet.alive()) == ["t-01", "t-02"]
    assert fleet.alive() == []


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="Linux: niceness is per thread")
def test_renice_sets_every_thread_of_a_process() -> None:
    from executive.network.fleet_sim import renice

    child = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import threading, time; threading.Thread(target=time.sleep, args=(30,)).start(); time.sleep(30)",
        ]
    )
    try:
        deadline = time.monotonic() + TIMEOUT
        tasks = Path(f"/proc/{child.pid}/task")
        while len(list(tasks.iterdir())) < 2 and time.monotonic() < deadline:
            time.sleep(0.01)
        renice(child.pid, 5)
        assert {os.getpriority(os.PRIO_PROCESS, int(t.name)) for t in tasks.iterdir()} == {5}
    finally:
        child.kill()
        child.wait()
