"""Motion leaves on a bare tree: DriveTo, DriveRelative, MovePosture, Reach, Brake, the motion gate."""

from __future__ import annotations

import math

import numpy as np
import pytest
from py_trees.common import Status

from primitives.behaviours import Brake, DriveRelative, DriveTo, MovePosture, OpenGripper, Reach
from primitives.world import Scene
from robot_models.errors import SaytreeError
from tests.layers.bench import Bench


def scene_with_robot_at(x: float, y: float, yaw: float) -> Scene:
    scene = Scene.builtin("home")
    scene.robot_pose = (x, y, yaw)
    return scene


def group_q(bench: Bench, group: str) -> np.ndarray:
    return np.asarray(bench.robot.joint_state().q[bench.ctx.model.indices(group)])


# -- DriveTo ------------------------------------------------------------------------------------


def test_drive_to_runs_while_the_base_moves_and_succeeds_at_the_place(bench: Bench) -> None:
    drive = DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen")
    assert bench.tick(drive) == Status.RUNNING
    assert drive.feedback_message.startswith("planned ")
    start = bench.robot.base_state().pose
    assert bench.tick(drive, 100) == Status.RUNNING
    assert bench.robot.base_state().pose != pytest.approx(start)  # turning towards the kitchen
    assert bench.tick(drive, 200) == Status.RUNNING
    assert bench.robot.base_state().v > 0.1  # under way
    status, _ = bench.run(drive)
    assert status == Status.SUCCESS
    base = bench.robot.base_state()
    assert base.pose == pytest.approx(bench.scene.place("kitchen").pose, abs=1e-3)
    assert (base.v, base.w) == pytest.approx((0.0, 0.0), abs=1e-6)
    assert bench.robot.violations == []


def test_drive_to_takes_the_time_it_planned(bench: Bench) -> None:
    drive = DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen")
    bench.tick(drive)
    planned = float(drive.feedback_message.split()[1])  # "planned 9.00 s, ≤ 0.60 m/s"
    _, ticks = bench.run(drive)
    assert (ticks + 1) * bench.dt == pytest.approx(planned, abs=3 * bench.dt)


def test_drive_to_nothing_fails_at_once_and_says_why(bench: Bench) -> None:
    drive = DriveTo("Drive to atlantis", ctx=bench.ctx, target="atlantis")
    assert bench.tick(drive) == Status.FAILURE
    assert "cannot drive to atlantis" in drive.feedback_message
    assert "nothing called 'atlantis'" in drive.feedback_message
    # Leaf.terminate keeps the latest failure for the executive's status message.
    assert bench.ctx.memory.failure == f"Drive to atlantis: {drive.feedback_message}"
    assert bench.robot.base_state().pose == pytest.approx(bench.scene.robot_pose)


def test_drive_to_a_misspelt_mode_is_an_error_naming_the_leaf(bench: Bench) -> None:
    with pytest.raises(ValueError, match="'Drive to kitchen': mode 'towards'"):
        DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen", mode="towards")  # type: ignore[arg-type]


def test_drive_to_a_person_stops_short_of_them_facing_them(bench: Bench) -> None:
    drive = DriveTo("Go to alice", ctx=bench.ctx, target="alice", standoff=1.0)
    status, _ = bench.run(drive)
    assert status == Status.SUCCESS
    base = bench.robot.base_state()
    ax, ay = bench.scene.person("alice").position
    assert math.hypot(ax - base.x, ay - base.y) == pytest.approx(1.0, abs=0.05)
    bearing = math.atan2(ay - base.y, ax - base.x) - base.yaw
    assert abs(math.atan2(math.sin(bearing), math.cos(bearing))) < math.radians(5)


def test_the_slow_profile_drives_slower_and_takes_longer() -> None:
    peaks: dict[str, float] = {}
    durations: dict[str, int] = {}
    for speed in ("normal", "slow"):
        bench = Bench()
        drive = DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen", speed=speed)
        seen: list[float] = []
        _, durations[speed] = bench.run(drive, each=lambda b=bench, s=seen: s.append(b.robot.base_state().v))
        peaks[speed] = max(seen)
    assert peaks["slow"] < peaks["normal"]
    assert durations["slow"] > durations["normal"]


# -- DriveRelative ------------------------------------------------------------------------------


def test_drive_relative_forward_moves_the_base_along_its_heading(bench: Bench) -> None:
    x0, y0, yaw0 = bench.robot.base_state().pose
    drive = DriveRelative("Drive forward 1 m", ctx=bench.ctx, direction="forward", distance=1.0)
    assert bench.tick(drive) == Status.RUNNING
    status, _ = bench.run(drive)
    assert status == Status.SUCCESS
    assert bench.robot.base_state().pose == pytest.approx((x0 + 1.0, y0, yaw0), abs=1e-3)


def test_drive_relative_turn_turns_in_place(bench: Bench) -> None:
    x0, y0, yaw0 = bench.robot.base_state().pose
    turn = DriveRelative("Turn left", ctx=bench.ctx, turn=90.0)
    status, _ = bench.run(turn)
    assert status == Status.SUCCESS
    assert bench.robot.base_state().pose == pytest.approx((x0, y0, yaw0 + math.pi / 2), abs=1e-3)


def test_drive_relative_backward_reverses_without_turning_round(bench: Bench) -> None:
    yaw0 = bench.robot.base_state().yaw
    speeds: list[float] = []
    drive = DriveRelative("Back up", ctx=bench.ctx, direction="backward", distance=0.3)
    status, _ = bench.run(drive, each=lambda: speeds.append(bench.robot.base_state().v))
    assert status == Status.SUCCESS
    assert min(speeds) < -0.05 and max(speeds) <= 1e-9
    assert bench.robot.base_state().yaw == pytest.approx(yaw0, abs=1e-6)


def test_drive_relative_is_cut_short_by_what_is_in_the_way_and_says_so(bench: Bench) -> None:
    drive = DriveRelative("Drive forward 7 m", ctx=bench.ctx, direction="forward", distance=7.0)
    assert bench.tick(drive) == Status.RUNNING
    assert "the sink is in the way" in drive.feedback_message
    assert "only " in drive.feedback_message
    clips = [e for e in bench.topic("/safety/event") if e["verdict"] == "clip"]
    assert len(clips) == 1 and "sink" in str(clips[0]["message"])
    status, _ = bench.run(drive)
    assert status == Status.SUCCESS
    assert bench.robot.base_state().x < bench.scene.place("sink").position[0] - 0.3  # type: ignore[index]


def test_drive_relative_with_no_room_to_move_is_refused_without_moving() -> None:
    bench = Bench(scene_with_robot_at(2.5, 0.32, -math.pi / 2))  # at the house's edge, facing out
    drive = DriveRelative("Drive forward 1 m", ctx=bench.ctx, direction="forward", distance=1.0)
    assert bench.tick(drive) == Status.FAILURE
    assert "can't move forward from here" in drive.feedback_message
    assert bench.robot.base_state().pose == pytest.approx((2.5, 0.32, -math.pi / 2))


# -- MovePosture --------------------------------------------------------------------------------


def test_move_posture_moves_only_its_group_to_the_posture(bench: Bench) -> None:
    model = bench.ctx.model
    right_before = group_q(bench, "right_arm").copy()
    head_before = group_q(bench, "head").copy()
    carry = MovePosture("Carry", ctx=bench.ctx, posture="carry", group="left_arm")
    assert bench.tick(carry) == Status.RUNNING
    assert bench.tick(carry, 10) == Status.RUNNING
    assert np.abs(bench.robot.joint_state().v).max() > 0.0
    status, _ = bench.run(carry)
    assert status == Status.SUCCESS
    goal = model.posture("carry")[model.indices("left_arm")]
    assert group_q(bench, "left_arm") == pytest.approx(goal, abs=1e-4)
    assert group_q(bench, "right_arm") == pytest.approx(right_before)
    assert group_q(bench, "head") == pytest.approx(head_before)
    assert np.abs(bench.robot.joint_state().v).max() < 1e-6
    assert bench.robot.violations == []


@pytest.mark.parametrize(("posture", "group"), [("nope", "left_arm"), ("home", "tail")])
def test_move_posture_with_an_unknown_name_fails_before_it_moves(
    bench: Bench, posture: str, group: str
) -> None:
    # The name is checked when the leaf is built or set up (as BehaviourTree.setup() does).
    with pytest.raises(SaytreeError, match=posture if posture == "nope" else group):
        leaf = MovePosture("Bad", ctx=bench.ctx, posture=posture, group=group)
        leaf.setup_with_descendants()


# -- Reach --------------------------------------------------------------------------------------


def test_reach_for_something_out_of_reach_fails_with_a_feedback_message(bench: Bench) -> None:
    before = bench.robot.joint_state().q.copy()
    reach = Reach("Reach red_cup", ctx=bench.ctx, side="left", stage="grasp", item="red_cup")
    assert bench.tick(reach) == Status.FAILURE  # 4 m away, in the kitchen
    assert reach.feedback_message.startswith("cannot reach red_cup (grasp) with the left arm")
    assert "no IK solution" in reach.feedback_message
    assert bench.robot.joint_state().q == pytest.approx(before)


def test_reach_a_misspelt_stage_is_an_error(bench: Bench) -> None:
    with pytest.raises(ValueError, match="stage 'grab'"):
        Reach("Reach", ctx=bench.ctx, side="left", stage="grab", item="red_cup")  # type: ignore[arg-type]


def test_reach_stages_bring_the_hand_to_the_cup(bench: Bench) -> None:
    ctx = bench.ctx
    for leaf in (
        DriveTo("Approach red_cup", ctx=ctx, target="red_cup", mode="grasp", side="left"),
        OpenGripper("Open", ctx=ctx, side="left"),
    ):
        assert bench.run(leaf)[0] == Status.SUCCESS
    cup = np.array(bench.scene.obj("red_cup").position)
    pregrasp = Reach("Pre-grasp", ctx=ctx, side="left", stage="pregrasp", item="red_cup")
    assert bench.tick(pregrasp) == Status.RUNNING
    assert bench.run(pregrasp)[0] == Status.SUCCESS
    gap = float(np.linalg.norm(bench.robot.tcp_world("left").translation - cup))
    assert gap == pytest.approx(0.10, abs=0.02)  # APPROACH_DISTANCE back along the approach
    grasp = Reach("Reach", ctx=ctx, side="left", stage="grasp", item="red_cup")
    assert bench.run(grasp)[0] == Status.SUCCESS
    assert float(np.linalg.norm(bench.robot.tcp_world("left").translation - cup)) < 0.02
    assert bench.robot.violations == []


# -- Brake --------------------------------------------------------------------------------------


def test_brake_brings_a_moving_base_to_rest_within_its_planned_time(bench: Bench) -> None:
    drive = DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen")
    bench.tick(drive, 200)
    assert bench.robot.base_state().v > 0.3
    drive.stop(Status.INVALID)  # as the root's STOP branch preempts the task
    brake = Brake("Brake to rest", ctx=bench.ctx)
    assert bench.tick(brake) == Status.RUNNING
    assert brake.stop_duration > 0.1
    status, ticks = bench.run(brake)
    assert status == Status.SUCCESS and brake.feedback_message == "at rest"
    assert (ticks + 1) * bench.dt <= brake.stop_duration + 2 * bench.dt
    base = bench.robot.base_state()
    assert (base.v, base.w) == (0.0, 0.0)
    assert not bench.robot.joint_state().v.any()
    assert bench.robot.violations == []  # jerk-limited, not a jump to zero


def test_brake_at_rest_succeeds_at_once_and_holding_keeps_running(bench: Bench) -> None:
    assert bench.tick(Brake("Brake", ctx=bench.ctx)) == Status.SUCCESS
    hold = Brake("Hold still", ctx=bench.ctx, hold=True)
    assert bench.tick(hold, 20) == Status.RUNNING
    assert hold.feedback_message == "at rest"


# -- the motion gate ----------------------------------------------------------------------------


def test_a_hold_on_the_gate_brakes_the_leaf_and_a_release_resumes_it(bench: Bench) -> None:
    drive = DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen")
    bench.tick(drive, 200)
    bench.ctx.gate.hold("test", "someone asked")
    bench.tick(drive, 300)
    assert drive.status == Status.RUNNING
    assert drive.feedback_message == "holding: someone asked"
    held_at = bench.robot.base_state()
    assert (held_at.v, held_at.w) == (0.0, 0.0)
    bench.ctx.gate.release("test")
    status, _ = bench.run(drive)
    assert status == Status.SUCCESS
    assert bench.robot.base_state().pose == pytest.approx(bench.scene.place("kitchen").pose, abs=1e-3)
    assert bench.robot.violations == []


def test_the_gate_speed_scale_caps_the_drive(bench: Bench) -> None:
    bench.ctx.gate.speed_scale = 0.4
    drive = DriveTo("Drive to kitchen", ctx=bench.ctx, target="kitchen")
    speeds: list[float] = []
    status, _ = bench.run(drive, each=lambda: speeds.append(abs(bench.robot.base_state().v)))
    assert status == Status.SUCCESS
    cap = 0.4 * bench.ctx.model.base_limits.max_linear_velocity
    assert max(speeds) <= cap + 1e-6
    assert max(speeds) > 0.9 * cap
