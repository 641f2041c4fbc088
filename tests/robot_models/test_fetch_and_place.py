"""Each robot fetches the red cup and puts it back on the table, as in ``saytree demo``, or hands it over.

The commands run through the Executive on the built-in home, tick by tick on the simulated
clock (no wall-clock waits): the grasp and place trees, IK on each robot's tool frames, the
gripper attaching and releasing the cup, and the camera seeing it.
"""

from __future__ import annotations

import pytest

import robot_models
from executive.runtime import Executive

needs_example_robots = pytest.mark.skipif(
    not robot_models.example_robots_available(),
    reason='example-robot-data is not installed (pip install -e ".[robots]")',
)
FETCH_AND_PLACE = ("Go to the kitchen", "Pick up the red cup", "Place the cup on the table")  # the demo's
MAX_SIM_TIME = 90.0  # [s] simulated, per command: the demo's commands take 9 to 17 s


def _run_fetch_and_place(robot: str) -> tuple[Executive, list[tuple[str, str, str]]]:
    ex = Executive(scene="home", robot=robot)
    outcomes = []
    try:
        for text in FETCH_AND_PLACE:
            handle = ex.submit(text, source="test")
            for _ in range(int(MAX_SIM_TIME / ex.dt)):
                if handle.done:
                    break
                ex.tick()
            outcomes.append((text, handle.status, handle.message))
    finally:
        ex.close()
    return ex, outcomes


@pytest.mark.parametrize(
    "robot",
    [
        "humanoid",
        pytest.param("talos", marks=needs_example_robots),
        pytest.param("tiago", marks=needs_example_robots),
    ],
)
def test_fetch_and_place_ends_with_the_cup_on_the_table(robot: str) -> None:
    ex, outcomes = _run_fetch_and_place(robot)
    assert [status for _, status, _ in outcomes] == ["succeeded"] * 3, outcomes
    cup = ex.scene.obj("red_cup")
    table = ex.scene.place("kitchen_table")
    assert (cup.at, cup.relation, cup.held_by) == ("kitchen_table", "on", None)
    assert table.contains_point(cup.position[0], cup.position[1])
    assert cup.position[2] == pytest.approx((table.height or 0.0) + cup.size[2] / 2, abs=1e-6)
    for side in ("left", "right"):
        assert ex.robot.gripper(side).holding is None


@pytest.mark.parametrize(
    "robot",
    [
        "humanoid",
        pytest.param("talos", marks=needs_example_robots),
        pytest.param("tiago", marks=needs_example_robots),
    ],
)
def test_bring_me_hands_the_cup_to_the_operator(robot: str) -> None:
    # the handover posture holds the hand out far enough for the operator, who does not step in
    ex = Executive(scene="home", robot=robot)
    try:
        handle = ex.submit("Bring me the red cup", source="test")
        for _ in range(int(2 * MAX_SIM_TIME / ex.dt)):
            if handle.done:
                break
            ex.tick()
    finally:
        ex.close()
    assert handle.status == "succeeded", handle.message
    assert ex.scene.obj("red_cup").held_by == "operator"


@pytest.mark.parametrize(
    "robot",
    [
        "humanoid",
        pytest.param("talos", marks=needs_example_robots),
        pytest.param("tiago", marks=needs_example_robots),
    ],
)
def test_pick_up_the_blue_cup_close_to_the_counter_edge(robot: str) -> None:
    ex = Executive(scene="home", robot=robot)
    try:
        handle = ex.submit("Pick up the blue cup", source="test")
        for _ in range(int(MAX_SIM_TIME / ex.dt)):
            if handle.done:
                break
            ex.tick()
    finally:
        ex.close()
    assert handle.status == "succeeded", handle.message
    assert ex.scene.obj("blue_cup").held_by in ("left", "right")
