"""Guards and time decorators on stub children: pass-through when clear, fail or halt when tripped."""

from __future__ import annotations

from collections.abc import Callable

import py_trees
import pytest
from py_trees.common import Status

from primitives.behaviours import DriveRelative, DriveTo
from primitives.world import Scene
from tests.layers.bench import Bench
from trees.guards import Guard, HoldingGuard, LimitsGuard, ProximityGuard, SimTimeout, StopGuard
from trees.time import ForDuration, GiveUpAfter, Until

KITCHEN = (5.0, 2.0, 0.0)  # the kitchen's standing pose: nobody within the slow radius


def bench_at(x: float, y: float, yaw: float) -> Bench:
    scene = Scene.builtin("home")
    scene.robot_pose = (x, y, yaw)
    return Bench(scene)


@pytest.fixture
def kitchen() -> Bench:
    return bench_at(*KITCHEN)


def stub(*statuses: Status, then: Status = Status.RUNNING) -> py_trees.behaviours.StatusQueue:
    """A child that returns ``statuses`` in turn, then ``then``."""
    return py_trees.behaviours.StatusQueue(name="Stub", queue=list(statuses), eventually=then)


def push_base(bench: Bench, x: float, y: float) -> None:
    """A fault no plan foresees (a wheel slips): the simulated base is moved by force."""
    robot = bench.robot
    robot._base = robot._base.__class__(x, y, robot.base_state().yaw)


def safety(bench: Bench) -> list[tuple[str, str]]:
    return [(str(e["guard"]), str(e["verdict"])) for e in bench.topic("/safety/event")]


GUARDS: dict[str, Callable[[py_trees.behaviour.Behaviour, Bench], Guard]] = {
    "proximity": lambda child, b: ProximityGuard("Human proximity", child=child, ctx=b.ctx),
    "limits": lambda child, b: LimitsGuard("Limits and workspace", child=child, ctx=b.ctx),
    "holding": lambda child, b: HoldingGuard("Holding", child=child, ctx=b.ctx),
    "timeout": lambda child, b: SimTimeout("Timeout", child=child, ctx=b.ctx, duration=5.0),
}


# -- every guard: the child's status passes through while the check is clear --------------------


@pytest.mark.parametrize("kind", list(GUARDS))
def test_a_clear_guard_passes_the_childs_statuses_through_in_order(kitchen: Bench, kind: str) -> None:
    child = stub(Status.RUNNING, Status.RUNNING, Status.SUCCESS)
    guard = GUARDS[kind](child, kitchen)
    assert [kitchen.tick(guard) for _ in range(3)] == [Status.RUNNING, Status.RUNNING, Status.SUCCESS]
    assert child.status == Status.SUCCESS
    assert kitchen.ctx.memory.failure == ""
    assert all(verdict != "fail" for _, verdict in safety(kitchen))


@pytest.mark.parametrize("kind", list(GUARDS))
def test_a_clear_guard_passes_a_failure_through_without_making_it_its_own(kitchen: Bench, kind: str) -> None:
    guard = GUARDS[kind](stub(Status.FAILURE), kitchen)
    assert kitchen.tick(guard) == Status.FAILURE
    assert guard.feedback_message == ""
    assert all(verdict != "fail" for _, verdict in safety(kitchen))


# -- the human-proximity guard ------------------------------------------------------------------


def test_proximity_slows_the_gate_for_someone_within_the_slow_radius(kitchen: Bench) -> None:
    kitchen.scene.person("bob").position = (5.0, 3.0)  # 0.7 m from the footprint
    guard = ProximityGuard("Human proximity", child=stub(), ctx=kitchen.ctx)
    assert kitchen.tick(guard) == Status.RUNNING
    assert kitchen.ctx.gate.speed_scale == pytest.approx(0.4)
    assert not kitchen.ctx.gate.halted
    assert safety(kitchen) == [("Human proximity", "slow")]


def test_proximity_halts_the_motion_then_resumes_when_the_person_steps_away(kitchen: Bench) -> None:
    bob = kitchen.scene.person("bob")
    turn = DriveRelative("Turn round", ctx=kitchen.ctx, turn=180.0)
    guard = ProximityGuard("Human proximity", child=turn, ctx=kitchen.ctx)
    kitchen.tick(guard, 100)
    assert abs(kitchen.robot.base_state().w) > 0.1  # turning
    bob.position = (5.0, 2.6)  # 0.3 m from the footprint: within the halt radius
    kitchen.tick(guard, 200)
    assert guard.status == Status.RUNNING and turn.status == Status.RUNNING  # halted, not failed
    assert kitchen.ctx.gate.holds["proximity"] == "bob is 0.30 m away"
    assert turn.feedback_message == "holding: bob is 0.30 m away"
    assert kitchen.robot.base_state().w == 0.0
    bob.position = (5.0, 2.85)  # beyond the halt radius, within the resume radius: still halted
    kitchen.tick(guard, 10)
    assert kitchen.ctx.gate.halted
    bob.position = (5.0, 3.6)
    status, _ = kitchen.run(guard)
    assert status == Status.SUCCESS
    assert kitchen.robot.base_state().yaw == pytest.approx(KITCHEN[2] + 3.14159, abs=1e-3)
    assert [v for _, v in safety(kitchen)] == ["halt", "ok"]
    assert kitchen.robot.violations == []


def test_proximity_fails_as_blocked_when_someone_stays_too_close(kitchen: Bench) -> None:
    kitchen.scene.person("bob").position = (5.0, 2.6)
    child = stub()
    guard = ProximityGuard("Human proximity", child=child, ctx=kitchen.ctx, block_timeout=1.0)
    status, ticks = kitchen.run(guard, timeout=5.0)
    assert status == Status.FAILURE
    assert ticks == pytest.approx(1.0 / kitchen.dt + 1, abs=1)
    assert guard.feedback_message == "blocked: bob stayed within 0.60 m for 1 s"
    assert kitchen.ctx.memory.failure == f"Human proximity: {guard.feedback_message}"
    assert child.status == Status.INVALID
    assert ("Human proximity", "fail") in safety(kitchen)


def test_proximity_lifts_its_hold_and_slow_down_when_it_ends(kitchen: Bench) -> None:
    kitchen.scene.person("bob").position = (5.0, 2.6)
    guard = ProximityGuard("Human proximity", child=stub(), ctx=kitchen.ctx)
    kitchen.tick(guard)
    assert kitchen.ctx.gate.halted
    guard.stop(Status.INVALID)  # the task ended (or was preempted)
    assert not kitchen.ctx.gate.halted and kitchen.ctx.gate.speed_scale == 1.0
    assert safety(kitchen)[-1] == ("Human proximity", "inactive")


# -- the limits guard ---------------------------------------------------------------------------


def test_limits_fails_a_joint_outside_its_limits_without_ticking_the_child(kitchen: Bench) -> None:
    child = stub()
    guard = LimitsGuard("Limits and workspace", child=child, ctx=kitchen.ctx)
    assert kitchen.tick(guard) == Status.RUNNING
    model = kitchen.ctx.model
    i = model.joint_names.index("head_1_joint")
    kitchen.robot._joints.q[i] = model.limits.upper[i] + 0.05  # a fault: the joint is forced out
    assert kitchen.tick(guard) == Status.FAILURE
    assert guard.feedback_message.startswith("joint head_1_joint at ")
    assert "is outside [" in guard.feedback_message
    assert child.status == Status.INVALID
    assert kitchen.ctx.memory.failure.startswith("Limits and workspace: joint head_1_joint")


@pytest.mark.parametrize(
    ("start", "pushed_to", "message"),
    [
        ((1.8, 1.0, 0.0), (1.8, -0.5), "the base at (1.80, -0.50) has left the floor plan"),
        ((7.0, 3.5, 1.5708), (7.0, 4.5), "the base entered restricted server_room"),
    ],
)
def test_limits_fails_when_the_base_leaves_the_allowed_floor(
    start: tuple[float, float, float], pushed_to: tuple[float, float], message: str
) -> None:
    bench = bench_at(*start)
    guard = LimitsGuard("Limits and workspace", child=stub(), ctx=bench.ctx)
    assert bench.tick(guard) == Status.RUNNING
    push_base(bench, *pushed_to)
    assert bench.tick(guard) == Status.FAILURE
    assert guard.feedback_message == message


def test_limits_lets_a_task_that_starts_in_a_restricted_room_drive_out() -> None:
    bench = bench_at(7.0, 6.0, 3.1416)  # in the server room
    drive = DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen")
    guard = LimitsGuard("Limits and workspace", child=drive, ctx=bench.ctx)
    status, _ = bench.run(guard)
    assert status == Status.SUCCESS, guard.feedback_message
    assert [v for _, v in safety(bench)][:1] == ["leaving"]
    assert safety(bench)[-1] == ("Limits and workspace", "ok")


# -- the holding guard --------------------------------------------------------------------------


def test_holding_fails_when_a_verified_object_is_no_longer_in_the_hand(kitchen: Bench) -> None:
    kitchen.ctx.memory.holding["left"] = "red_cup"  # verified earlier; the hand is empty now
    child = stub()
    guard = HoldingGuard("Holding", child=child, ctx=kitchen.ctx)
    assert kitchen.tick(guard) == Status.FAILURE
    assert guard.feedback_message == "lost red_cup from the left hand"
    assert kitchen.ctx.memory.holding == {}
    assert child.status == Status.INVALID


# -- the STOP guard -----------------------------------------------------------------------------


def test_stop_guard_runs_its_child_only_while_a_stop_is_requested(kitchen: Bench) -> None:
    child = stub()
    guard = StopGuard("STOP requested?", child=child, ctx=kitchen.ctx)
    assert kitchen.tick(guard) == Status.FAILURE
    assert guard.feedback_message == "no stop requested"
    assert child.status == Status.INVALID
    assert safety(kitchen) == [] and kitchen.ctx.memory.failure == ""  # not a fault
    kitchen.ctx.gate.stop_requested = True
    assert kitchen.tick(guard) == Status.RUNNING and child.status == Status.RUNNING


# -- time on the simulated clock ----------------------------------------------------------------


def test_sim_timeout_restarts_its_timer_when_ticked_again(kitchen: Bench) -> None:
    guard = SimTimeout("Timeout", child=stub(), ctx=kitchen.ctx, duration=0.5)
    first = kitchen.run(guard)
    assert first[0] == Status.FAILURE and guard.feedback_message == "timed out after 0.5 s"
    second = kitchen.run(guard)
    assert second == first  # the same 0.5 s again, from this tick


def test_sim_timeout_of_zero_never_times_out(kitchen: Bench) -> None:
    guard = SimTimeout("Timeout", child=stub(), ctx=kitchen.ctx, duration=0.0)
    assert kitchen.tick(guard, 2000) == Status.RUNNING  # 20 s


def test_for_duration_ends_a_running_child_succeeded_on_time(kitchen: Bench) -> None:
    child = stub()
    timer = ForDuration("For 1 s", child=child, ctx=kitchen.ctx, duration=1.0)
    start = kitchen.clock.now()
    status, _ = kitchen.run(timer)
    assert status == Status.SUCCESS
    assert kitchen.clock.now() - start == pytest.approx(1.0 + kitchen.dt, abs=1e-9)
    assert timer.feedback_message == "1 s are up"
    assert child.status == Status.INVALID


def test_for_duration_ends_early_when_its_child_does(kitchen: Bench) -> None:
    timer = ForDuration(
        "For 10 s", child=stub(Status.RUNNING, Status.SUCCESS), ctx=kitchen.ctx, duration=10.0
    )
    assert kitchen.run(timer) == (Status.SUCCESS, 2)


def test_for_duration_does_not_count_paused_time(kitchen: Bench) -> None:
    timer = ForDuration("For 1 s", child=stub(), ctx=kitchen.ctx, duration=1.0)
    kitchen.tick(timer, 50)
    kitchen.ctx.gate.hold("pause", "paused")
    kitchen.tick(timer, 300)
    assert timer.status == Status.RUNNING
    kitchen.ctx.gate.release("pause")
    status, ticks = kitchen.run(timer)
    assert status == Status.SUCCESS
    assert ticks == pytest.approx(51, abs=2)  # the other half second


def test_for_duration_with_settle_brakes_to_rest_before_it_succeeds(kitchen: Bench) -> None:
    drive = DriveRelative("Back up", ctx=kitchen.ctx, direction="backward", distance=1.0)
    timer = ForDuration("For 1.5 s", child=drive, ctx=kitchen.ctx, duration=1.5, settle=True)
    kitchen.tick(timer, 160)  # 1.5 s are up at the 151st tick
    assert abs(kitchen.robot.base_state().v) > 0.05  # cut off while moving
    assert timer.status == Status.RUNNING and drive.status == Status.INVALID  # settling
    status, _ = kitchen.run(timer)
    assert status == Status.SUCCESS
    assert kitchen.robot.base_state().v == 0.0
    assert kitchen.robot.violations == []


def test_give_up_after_fails_and_says_what_did_not_happen(kitchen: Bench) -> None:
    child = stub()
    give_up = GiveUpAfter(
        "Give up after 2 s", child=child, ctx=kitchen.ctx, duration=2.0, reason="alice did not arrive"
    )
    status, ticks = kitchen.run(give_up)
    assert status == Status.FAILURE
    assert ticks == pytest.approx(2.0 / kitchen.dt + 1, abs=1)
    assert give_up.feedback_message == "gave up after 2 s: alice did not arrive"
    assert kitchen.ctx.memory.failure == give_up.feedback_message
    assert child.status == Status.INVALID


def test_until_ends_the_child_succeeded_when_the_condition_holds(kitchen: Bench) -> None:
    child = stub()
    until = Until("Until alice arrives", child=child, ctx=kitchen.ctx, event="arrive", person="alice")
    assert kitchen.tick(until, 20) == Status.RUNNING
    assert until.feedback_message.startswith("until alice arrives: ")
    kitchen.scene.person("alice").position = (5.8, 2.0)  # 0.8 m from the base
    assert kitchen.tick(until) == Status.SUCCESS
    assert until.feedback_message.startswith("alice arrives: ")
    assert child.status == Status.INVALID
