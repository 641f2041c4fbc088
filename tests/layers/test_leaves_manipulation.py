"""Gripper leaves and the hand checks on a bare tree: Open/CloseGripper, CheckHolding, CheckReleased."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from primitives.behaviours import (
    CheckHolding,
    CheckReleased,
    CloseGripper,
    DriveTo,
    OpenGripper,
    Reach,
    WaitForPerson,
)
from tests.layers.bench import Bench


def hand_at_the_cup(bench: Bench) -> None:
    """Stand at the kitchen table with the left hand open round the red cup."""
    ctx = bench.ctx
    for leaf in (
        DriveTo("Approach red_cup", ctx=ctx, target="red_cup", mode="grasp", side="left"),
        OpenGripper("Open left gripper", ctx=ctx, side="left"),
        Reach("Pre-grasp red_cup", ctx=ctx, side="left", stage="pregrasp", item="red_cup"),
        Reach("Reach red_cup", ctx=ctx, side="left", stage="grasp", item="red_cup"),
    ):
        status, _ = bench.run(leaf)
        assert status == Status.SUCCESS, (leaf.name, leaf.feedback_message)


def holding_the_cup(bench: Bench) -> None:
    hand_at_the_cup(bench)
    assert bench.run(CloseGripper("Close left gripper", ctx=bench.ctx, side="left"))[0] == Status.SUCCESS
    assert bench.robot.gripper("left").holding == "red_cup"


@pytest.fixture
def held(bench: Bench) -> Bench:
    """A bench whose left hand holds the red cup over the kitchen table."""
    holding_the_cup(bench)
    return bench


def test_close_an_empty_gripper_runs_until_the_fingers_meet(bench: Bench) -> None:
    full = bench.robot.gripper("left").opening
    close = CloseGripper("Close left gripper", ctx=bench.ctx, side="left")
    assert bench.tick(close) == Status.RUNNING
    assert bench.robot.gripper("left").opening < full
    assert close.feedback_message.startswith("left gripper at ")
    status, _ = bench.run(close)
    assert status == Status.SUCCESS
    state = bench.robot.gripper("left")
    assert state.opening == 0.0 and state.closed and state.holding is None
    assert bench.robot.gripper("right").opening == full  # the other hand is not touched


def test_open_an_open_gripper_succeeds_at_once(bench: Bench) -> None:
    assert bench.tick(OpenGripper("Open left gripper", ctx=bench.ctx, side="left")) == Status.SUCCESS


def test_open_a_closed_gripper_runs_until_it_is_fully_open(bench: Bench) -> None:
    full = bench.robot.gripper("right").opening
    bench.run(CloseGripper("Close", ctx=bench.ctx, side="right"))
    opener = OpenGripper("Open", ctx=bench.ctx, side="right")
    assert bench.tick(opener) == Status.RUNNING
    assert bench.run(opener)[0] == Status.SUCCESS
    assert bench.robot.gripper("right").opening == pytest.approx(full)


def test_closing_round_the_cup_stops_on_it_and_holds_it(bench: Bench) -> None:
    hand_at_the_cup(bench)
    status, _ = bench.run(CloseGripper("Close left gripper", ctx=bench.ctx, side="left"))
    assert status == Status.SUCCESS
    state = bench.robot.gripper("left")
    assert state.holding == "red_cup"
    assert state.opening == pytest.approx(bench.scene.obj("red_cup").size[0], abs=0.01)  # on the cup
    assert bench.scene.obj("red_cup").held_by == "left"


def test_check_holding_succeeds_on_the_held_item_and_tells_the_holding_guard(held: Bench) -> None:
    check = CheckHolding("Holding red_cup?", ctx=held.ctx, side="left", item="red_cup")
    assert held.tick(check) == Status.SUCCESS
    assert check.feedback_message == "holding red_cup in the left hand"
    assert held.ctx.memory.holding == {"left": "red_cup"}


@pytest.mark.parametrize(
    ("side", "item", "holds"), [("right", "red_cup", "nothing"), ("left", "bottle", "red_cup")]
)
def test_check_holding_fails_on_anything_else(held: Bench, side: str, item: str, holds: str) -> None:
    check = CheckHolding(f"Holding {item}?", ctx=held.ctx, side=side, item=item)
    assert held.tick(check) == Status.FAILURE
    assert check.feedback_message == f"closed the {side} gripper but it holds {holds}, not {item}"
    assert held.ctx.memory.holding == {}
    assert held.ctx.memory.failure == f"Holding {item}?: {check.feedback_message}"


def test_check_holding_fails_when_the_hand_closed_beside_the_cup(bench: Bench) -> None:
    # Closing at the pre-grasp pose: the fingers meet in front of the cup.
    ctx = bench.ctx
    for leaf in (
        DriveTo("Approach red_cup", ctx=ctx, target="red_cup", mode="grasp", side="left"),
        Reach("Pre-grasp red_cup", ctx=ctx, side="left", stage="pregrasp", item="red_cup"),
        CloseGripper("Close left gripper", ctx=ctx, side="left"),
    ):
        assert bench.run(leaf)[0] == Status.SUCCESS
    assert bench.tick(CheckHolding("Holding?", ctx=ctx, side="left", item="red_cup")) == Status.FAILURE


def test_check_released_fails_while_the_item_is_still_in_the_hand(held: Bench) -> None:
    check = CheckReleased("Released?", ctx=held.ctx, side="left", item="red_cup", target="kitchen_table")
    assert held.tick(check) == Status.FAILURE
    assert check.feedback_message == "red_cup is still in the left hand"


def test_opening_lets_go_and_check_released_finds_it_on_the_table(held: Bench) -> None:
    held.run(CheckHolding("Holding?", ctx=held.ctx, side="left", item="red_cup"))
    assert held.ctx.memory.holding == {"left": "red_cup"}
    opener = OpenGripper("Release red_cup", ctx=held.ctx, side="left")
    held.tick(opener)
    assert held.ctx.memory.holding == {}  # let go on purpose: the holding guard no longer expects it
    assert held.run(opener)[0] == Status.SUCCESS
    assert held.scene.obj("red_cup").held_by is None
    held.wait(1.0)  # it lands
    check = CheckReleased("On the table?", ctx=held.ctx, side="left", item="red_cup", target="kitchen_table")
    assert held.tick(check) == Status.SUCCESS
    assert check.feedback_message == "red_cup released at kitchen_table"


def test_check_released_fails_when_the_item_is_not_where_intended(held: Bench) -> None:
    held.run(OpenGripper("Release red_cup", ctx=held.ctx, side="left"))
    held.wait(1.0)
    check = CheckReleased("On the counter?", ctx=held.ctx, side="left", item="red_cup", target="counter")
    assert held.tick(check) == Status.FAILURE
    assert check.feedback_message == "red_cup fell to kitchen_table instead of counter"


def test_wait_for_person_times_out_on_the_sim_clock(bench: Bench) -> None:
    wait = WaitForPerson("Wait for alice", ctx=bench.ctx, person="alice", side="left", timeout=2.0)
    assert bench.tick(wait) == Status.RUNNING
    assert wait.feedback_message.startswith("waiting for alice (")
    status, ticks = bench.run(wait)
    assert status == Status.FAILURE
    assert ticks + 1 == pytest.approx(2.0 / bench.dt, abs=1)
    assert wait.feedback_message == "alice did not come within 0.6 m in 2 s"


def test_wait_for_person_succeeds_when_they_come_to_the_hand(bench: Bench) -> None:
    wait = WaitForPerson("Wait for alice", ctx=bench.ctx, person="alice", side="left")
    assert bench.tick(wait, 10) == Status.RUNNING
    tcp = bench.robot.tcp_world("left").translation
    bench.scene.person("alice").position = (float(tcp[0]) + 0.3, float(tcp[1]))
    assert bench.tick(wait) == Status.SUCCESS
