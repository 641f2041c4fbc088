"""Subtree factories from hand-built steps: the shape and names they build, then ticked on the home scene.

No English is parsed: each test writes the :class:`~primitives.actions.Step` the parser would
make, hands it to ``trees.<action>.make_subtree`` with a fresh build context, looks at the tree,
then ticks it on a bare tree until it ends.
"""

from __future__ import annotations

import math

import py_trees
import pytest
from py_trees.common import Status

from primitives.actions import Condition, Step
from primitives.behaviours import (
    Brake,
    CheckHolding,
    CheckReleased,
    CloseGripper,
    Detect,
    DriveRelative,
    DriveTo,
    EscortCheck,
    FollowPerson,
    LookAt,
    MovePosture,
    NearbyPerson,
    OpenGripper,
    Reach,
    Report,
    Say,
    WaitForPerson,
)
from primitives.behaviours.conditions import Wait
from primitives.errors import SceneError
from primitives.sensing import camera_pose
from primitives.world import Scene
from tests.layers.bench import Bench
from trees import follow, grasp, identify, move, place, repeat, speak, wait
from trees.time import ForDuration, bound

GRASP_RED_CUP = [
    ("Approach red_cup", DriveTo),
    ("Look at red_cup", LookAt),
    ("See red_cup", Detect),
    ("Open left gripper", OpenGripper),
    ("Pre-grasp red_cup", Reach),
    ("Reach red_cup", Reach),
    ("Close left gripper", CloseGripper),
    ("Holding red_cup?", CheckHolding),
    ("Lift red_cup", Reach),
    ("Carry red_cup", MovePosture),
]


def shape(node: py_trees.behaviour.Behaviour) -> list[tuple[str, type]]:
    return [(child.name, type(child)) for child in node.children]


def names(node: py_trees.behaviour.Behaviour) -> list[str]:
    return [child.name for child in node.children]


# -- grasp --------------------------------------------------------------------------------------


def test_grasp_builds_its_ten_steps_in_order_and_picks_up_the_cup(bench: Bench) -> None:
    build = bench.build()
    tree = grasp.make_subtree(Step(action="grasp", object="red_cup"), build)
    assert isinstance(tree, py_trees.composites.Sequence) and tree.memory
    assert tree.name == "Grasp red_cup"
    assert shape(tree) == GRASP_RED_CUP
    assert build.holding == {"left": "red_cup"} and build.last_object == "red_cup"  # for later steps
    status, _ = bench.run(tree)
    assert status == Status.SUCCESS
    assert bench.scene.obj("red_cup").held_by == "left"
    assert bench.ctx.memory.holding == {"left": "red_cup"}
    assert bench.robot.violations == []


def test_grasp_of_what_the_hand_will_hold_is_only_a_check(bench: Bench) -> None:
    build = bench.build()
    build.holding["right"] = "red_cup"  # an earlier step of the command picks it up
    tree = grasp.make_subtree(Step(action="grasp", object="red_cup"), build)
    assert isinstance(tree, CheckHolding)
    assert (tree.name, tree.side, tree.item) == ("Already holding red_cup", "right", "red_cup")


@pytest.mark.parametrize(
    ("object_", "problem"),
    [(None, "grasp needs an object"), ("unicorn", "no object 'unicorn'"), ("bottle", "both hands are full")],
)
def test_grasp_refuses_what_it_cannot_build(bench: Bench, object_: str | None, problem: str) -> None:
    build = bench.build()
    build.holding.update(left="apple", right="blue_cup")
    with pytest.raises(SceneError, match=problem):
        grasp.make_subtree(Step(action="grasp", object=object_), build)


# -- place --------------------------------------------------------------------------------------


def test_place_fetches_the_object_first_then_puts_it_on_the_surface(bench: Bench) -> None:
    build = bench.build()
    tree = place.make_subtree(Step(action="place", object="red_cup", target="counter"), build)
    assert tree.name == "Place red_cup on counter"
    assert names(tree) == [
        "Grasp red_cup",
        "Approach counter",
        "Look at counter",
        "Above counter",
        "Lower red_cup",
        "Release red_cup",
        "red_cup on counter?",
        "Retreat from red_cup",
        "Arm home (left)",
        "Step back",
    ]
    assert shape(tree.children[0]) == GRASP_RED_CUP
    assert build.holding == {}  # put down by the end of the step
    status, _ = bench.run(tree, timeout=120)
    assert status == Status.SUCCESS
    cup = bench.scene.obj("red_cup")
    assert (cup.at, cup.held_by) == ("counter", None)
    assert bench.scene.place("counter").contains_point(cup.position[0], cup.position[1])
    assert bench.robot.gripper("left").holding is None
    assert bench.robot.violations == []


def test_place_what_is_held_skips_the_fetch(bench: Bench) -> None:
    build = bench.build()
    pick = grasp.make_subtree(Step(action="grasp", object="red_cup"), build)
    put = place.make_subtree(Step(action="place", target="kitchen_table"), build)  # "put it down"
    assert put.name == "Place red_cup on kitchen_table"
    assert "Grasp red_cup" not in names(put)
    for tree in (pick, put):
        assert bench.run(tree, timeout=120)[0] == Status.SUCCESS
    assert bench.scene.obj("red_cup").at == "kitchen_table"


def test_place_to_a_person_hands_it_over(bench: Bench) -> None:
    build = bench.build()
    tree = place.make_subtree(Step(action="place", object="red_cup", target="operator"), build)
    assert shape(tree)[1:] == [
        ("Go to operator", DriveTo),
        ("Look at operator", LookAt),
        ("Hold out red_cup", MovePosture),
        ("Wait for operator", WaitForPerson),
        ("Let go of red_cup", OpenGripper),
        ("operator has red_cup?", CheckReleased),
        ("Arm home (left)", MovePosture),
    ]
    assert build.exempt == "operator"  # the proximity guard lets them near the hand
    status, _ = bench.run(tree, timeout=120)
    assert status == Status.SUCCESS
    assert bench.scene.obj("red_cup").held_by == "operator"


def test_place_with_nothing_in_hand_and_no_object_is_refused(bench: Bench) -> None:
    with pytest.raises(SceneError, match="holds nothing to put down"):
        place.make_subtree(Step(action="place", target="counter"), bench.build())


# -- move ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("step", "name", "kind", "detail"),
    [
        (Step(action="move", target="kitchen"), "Drive to kitchen", DriveTo, {"mode": "at"}),
        (Step(action="move", target="alice"), "Drive to alice", DriveTo, {"mode": "near", "standoff": 1.0}),
        (
            Step(action="move", direction="forward", distance=1.5),
            "Drive forward 1.5 m",
            DriveRelative,
            {"direction": "forward", "distance": 1.5},
        ),
        (
            Step(action="move", turn=90.0),
            "Drive turn +90 deg",
            DriveRelative,
            {"turn": 90.0, "distance": 0.0},
        ),
    ],
)
def test_move_is_one_drive_leaf(
    bench: Bench, step: Step, name: str, kind: type, detail: dict[str, object]
) -> None:
    tree = move.make_subtree(step, bench.build())
    assert (tree.name, type(tree)) == (name, kind)
    assert {key: getattr(tree, key) for key in detail} == detail


def test_move_turn_turns_the_base_in_place(bench: Bench) -> None:
    x, y, yaw = bench.robot.base_state().pose
    tree = move.make_subtree(Step(action="move", turn=-45.0), bench.build())
    assert bench.run(tree)[0] == Status.SUCCESS
    assert bench.robot.base_state().pose == pytest.approx((x, y, yaw - math.pi / 4), abs=1e-3)


def test_move_with_an_escort_asks_guides_and_says_we_arrived(bench: Bench) -> None:
    build = bench.build()
    tree = move.make_subtree(Step(action="move", target="kitchen", escort="alice"), build)
    assert shape(tree) == [
        ("Ask alice to follow", Say),
        ("Guide alice", py_trees.composites.Parallel),
        ("Tell alice we arrived", Say),
    ]
    assert shape(tree.children[1]) == [("Drive to kitchen", DriveTo), ("alice keeps up", EscortCheck)]
    assert build.exempt == "alice"
    status, _ = bench.run(tree, timeout=120)
    assert status == Status.SUCCESS
    assert bench.speaker.said == [("Please follow me, Alice.", "alice"), ("We are here, Alice.", "alice")]
    assert bench.scene.room_at(*bench.scene.person("alice").position) == "kitchen"  # she came along


# -- speak --------------------------------------------------------------------------------------


def test_speak_to_nobody_in_particular_is_one_say_leaf(bench: Bench) -> None:
    tree = speak.make_subtree(Step(action="speak", text="hello"), bench.build())
    assert (tree.name, type(tree)) == ("Say 'hello'", Say)
    assert bench.run(tree)[0] == Status.SUCCESS
    assert bench.topic("/speech") == [{"text": "hello", "to": None}]


def test_speak_to_a_person_faces_them_first(bench: Bench) -> None:
    tree = speak.make_subtree(Step(action="speak", text="hi alice", to="alice"), bench.build())
    assert tree.name == "Speak to alice"
    assert shape(tree) == [("Face alice", LookAt), ("Say 'hi alice'", Say)]
    assert bench.run(tree)[0] == Status.SUCCESS
    x, y, yaw = camera_pose(bench.ctx)
    ax, ay = bench.scene.person("alice").position
    off = math.atan2(ay - y, ax - x) - yaw
    assert abs(math.atan2(math.sin(off), math.cos(off))) < math.radians(3)
    assert bench.speaker.said == [("hi alice", "alice")]


# -- identify -----------------------------------------------------------------------------------


def test_identify_searches_here_then_the_other_rooms_nearest_first_and_reports(bench: Bench) -> None:
    tree = identify.make_subtree(Step(action="identify", object="red_cup", report=True), bench.build())
    assert shape(tree) == [
        ("Searched for red_cup", py_trees.decorators.FailureIsSuccess),
        ("Report red_cup", Report),
    ]
    search = tree.children[0].decorated
    assert isinstance(search, py_trees.composites.Selector) and search.memory
    assert names(search)[0] == "Detect red_cup (in view)"
    assert [n for n in names(search) if n.startswith("Search the ")] == [
        "Search the kitchen",
        "Search the bedroom",
        "Search the bathroom",
    ]  # the restricted server room is never searched
    status, _ = bench.run(tree, timeout=300)
    assert status == Status.SUCCESS
    assert bench.speaker.said == [("The red cup is on the table in the kitchen.", None)]
    assert bench.ctx.memory.found == ["red_cup"]
    assert bench.scene.room_at(*bench.robot.base_state().pose[:2]) == "kitchen"


def test_identify_a_count_in_an_area_goes_there_and_looks_everywhere(bench: Bench) -> None:
    tree = identify.make_subtree(
        Step(action="identify", type="cup", area="kitchen", count=True), bench.build()
    )
    assert names(tree) == ["Go to kitchen", "Searched for cup", "Report cup"]
    count = tree.children[1].decorated
    assert count.name == "Count cup"
    detects = [n for n in count.children if isinstance(n, Detect)]
    assert len(detects) == 8 and all(d.accumulate for d in detects)  # 3 head pans, 5 base turns
    status, _ = bench.run(tree, timeout=120)
    assert status == Status.SUCCESS
    assert bench.speaker.said == [
        ("I see 2 cups in the kitchen: the red cup on the table; the blue cup on the counter.", None)
    ]


# -- follow -------------------------------------------------------------------------------------


def test_follow_joins_then_follows_to_the_place_and_ends_there() -> None:
    scene = Scene.builtin("home")
    alice = scene.person("alice")
    alice.path = [(3.5, 3.6), (3.5, 1.5), (6.0, 1.2)]  # down the living room into the kitchen
    alice.speed = 0.5
    bench = Bench(scene)
    build = bench.build()
    tree = follow.make_subtree(Step(action="follow", person="alice", target="kitchen"), build)
    assert shape(tree) == [("Find alice", py_trees.composites.Selector), ("Follow alice", FollowPerson)]
    assert shape(tree.children[0]) == [("alice nearby?", NearbyPerson), ("Join alice", DriveTo)]
    assert build.exempt == "alice"
    status, _ = bench.run(tree, timeout=60)
    assert status == Status.SUCCESS
    assert tree.children[0].children[1].status == Status.INVALID  # nearby: never had to join her
    assert bench.scene.room_at(*bench.robot.base_state().pose[:2]) == "kitchen"
    assert bench.run(Brake("Brake", ctx=bench.ctx))[0] == Status.SUCCESS  # it ends on the move
    assert bench.robot.violations == []


def test_follow_someone_who_is_not_a_person_is_refused(bench: Bench) -> None:
    with pytest.raises(SceneError, match="follow needs a person"):
        follow.make_subtree(Step(action="follow", person="kettle"), bench.build())


# -- wait ---------------------------------------------------------------------------------------


def test_wait_holds_still_for_its_duration(bench: Bench) -> None:
    tree = wait.make_subtree(Step(action="wait", duration=2.0), bench.build())
    assert (tree.name, type(tree)) == ("Wait 2 s", Wait)
    pose = bench.robot.base_state().pose
    status, ticks = bench.run(tree)
    assert status == Status.SUCCESS
    assert ticks == pytest.approx(2.0 / bench.dt + 1, abs=1)
    assert bench.robot.base_state().pose == pose


@pytest.mark.parametrize(
    ("duration", "problem"), [(None, "wait needs a duration or something"), (0.0, "lasts more than 0 s")]
)
def test_wait_without_an_end_is_refused(bench: Bench, duration: float | None, problem: str) -> None:
    with pytest.raises(SceneError, match=problem):
        wait.make_subtree(Step(action="wait", duration=duration), bench.build())


def test_a_wait_until_is_the_open_wait_under_its_until(bench: Bench) -> None:
    step = Step(action="wait", until=Condition(event="arrive", person="alice"))
    build = bench.build()
    tree = bound(step, wait.make_subtree(step, build), build, settle=False)
    assert tree.name == "Until alice arrives"
    assert tree.decorated.name == "Wait here"
    assert bench.tick(tree, 100) == Status.RUNNING
    bench.scene.person("alice").position = (2.5, 1.0)
    assert bench.tick(tree) == Status.SUCCESS


# -- repeat -------------------------------------------------------------------------------------


def test_repeat_runs_its_step_the_number_of_times(bench: Bench) -> None:
    build = bench.build()
    step = Step(action="repeat", times=3, steps=(Step(action="speak", text="hi"),))
    tree = repeat.make_subtree(step, build, lambda s: speak.make_subtree(s, build))
    assert isinstance(tree, py_trees.decorators.Repeat) and tree.name == "Repeat 3 times"
    assert (tree.decorated.name, type(tree.decorated)) == ("Say 'hi'", Say)
    assert bench.run(tree)[0] == Status.SUCCESS
    assert [text for text, _ in bench.speaker.said] == ["hi", "hi", "hi"]


def test_repeat_of_several_steps_runs_them_in_order_each_time(bench: Bench) -> None:
    build = bench.build()
    steps = (Step(action="speak", text="tick"), Step(action="speak", text="tock"))
    tree = repeat.make_subtree(
        Step(action="repeat", times=2, steps=steps), build, lambda s: speak.make_subtree(s, build)
    )
    assert tree.name == "Repeat twice"
    assert tree.decorated.name == "Each time"
    assert names(tree.decorated) == ["Say 'tick'", "Say 'tock'"]
    assert bench.run(tree)[0] == Status.SUCCESS
    assert [text for text, _ in bench.speaker.said] == ["tick", "tock", "tick", "tock"]


def test_repeat_until_takes_a_failed_round_as_one_more_try(bench: Bench) -> None:
    build = bench.build()
    step = Step(
        action="repeat",
        until=Condition(event="see", object="red_cup"),
        steps=(Step(action="speak", text="again"),),
    )
    tree = repeat.make_subtree(step, build, lambda s: speak.make_subtree(s, build))
    assert tree.name == "Repeat until I see red_cup"
    assert (tree.decorated.name, type(tree.decorated)) == ("Try again", py_trees.decorators.FailureIsSuccess)


@pytest.mark.parametrize(
    ("changes", "problem"),
    [
        ({"times": 0}, "runs at least once"),
        ({"times": None}, "a number of times"),
        ({"steps": ()}, "needs steps"),
    ],
)
def test_repeat_refuses_what_cannot_end_or_has_nothing_to_do(
    bench: Bench, changes: dict[str, object], problem: str
) -> None:
    build = bench.build()
    step = Step(action="repeat", times=2, steps=(Step(action="speak", text="hi"),)).with_(**changes)
    with pytest.raises(SceneError, match=problem):
        repeat.make_subtree(step, build, lambda s: speak.make_subtree(s, build))


# -- a step's own bounds ------------------------------------------------------------------------


def test_a_move_with_a_duration_is_cut_off_after_it(bench: Bench) -> None:
    step = Step(action="move", target="kitchen", duration=3.0)
    build = bench.build()
    tree = bound(step, move.make_subtree(step, build), build, settle=True)
    assert (tree.name, type(tree)) == ("For 3 s", ForDuration)
    assert tree.decorated.name == "Drive to kitchen"
    status, ticks = bench.run(tree)
    assert status == Status.SUCCESS
    assert ticks * bench.dt > 3.0  # then settled to rest
    assert bench.robot.base_state().v == 0.0
    assert bench.scene.room_at(*bench.robot.base_state().pose[:2]) == "living_room"  # not there yet
