"""Speed classes and manners are motion limits: measured on the simulated robot, not read from fields.

Every figure here is a peak speed or a height the simulator produced while the command ran; the
comparisons are between runs of the same scene, so they hold whatever the machine's load.
"""

from __future__ import annotations

from functools import cache

import pytest

from executive.errors import InputFileError
from executive.runtime import Executive
from executive.safety import SafetyPolicy
from executive.speech import QuietSpeaker
from executive.testing import MotionRun, TreeTest, measure_motion
from primitives.world import Scene


@cache
def run(*commands: str) -> MotionRun:
    return measure_motion(*commands)


def test_slowly_at_most_halves_the_peak_speed_of_a_drive() -> None:
    normal, slow = run("go to the kitchen"), run("go to the kitchen slowly")
    assert normal.statuses == slow.statuses == ("succeeded",)
    assert slow.base_speed <= 0.5 * normal.base_speed
    # Turns at corners are short: acceleration-limited at normal speed, so they slow less than half.
    assert slow.yaw_rate < normal.yaw_rate
    assert slow.duration > normal.duration


def test_quickly_is_not_slower_than_normal_and_stays_within_the_limits() -> None:
    normal, fast = run("go to the kitchen"), run("go to the kitchen quickly")
    limit = Executive(speaker=QuietSpeaker()).model.base_limits.max_linear_velocity
    assert fast.statuses == ("succeeded",)
    assert fast.base_speed > normal.base_speed
    assert fast.base_speed <= limit + 1e-9
    assert fast.duration < normal.duration


def test_slowly_at_most_halves_the_peak_joint_speed_of_a_grasp() -> None:
    normal, slow = run("pick up the red cup"), run("pick up the red cup slowly")
    assert normal.statuses == slow.statuses == ("succeeded",)
    assert slow.joint_speed <= 0.5 * normal.joint_speed
    assert slow.base_speed <= 0.5 * normal.base_speed


def test_the_fragile_vase_is_grasped_at_most_at_half_the_joint_speed_of_a_normal_grasp() -> None:
    normal, vase = run("pick up the red cup"), run("pick up the vase")
    assert vase.statuses == ("succeeded",)
    assert vase.joint_speed <= 0.5 * normal.joint_speed
    assert vase.joint_fraction <= 0.5 * normal.joint_fraction


def test_no_motion_ever_exceeds_the_limits_file() -> None:
    for commands in [("go to the kitchen quickly",), ("pick up the red cup quickly",)]:
        assert run(*commands).joint_fraction <= 1.0 + 1e-9


def test_carefully_lets_go_closer_to_the_surface() -> None:
    normal = run("pick up the red cup", "put it on the kitchen table")
    careful = run("pick up the red cup", "put it on the kitchen table carefully")
    assert normal.statuses == careful.statuses == ("succeeded", "succeeded")
    assert normal.release_height is not None and careful.release_height is not None
    assert careful.release_height < normal.release_height
    assert careful.release_height <= 0.01


def test_the_proximity_slow_down_and_the_speed_class_compose_the_lower_wins() -> None:
    scene = Scene.builtin("home")
    scene.person("bob").position = (3.2, 0.6)  # beside the drive to the kitchen
    t = TreeTest("go to the kitchen quickly", scene=scene)
    limit = t.ex.model.base_limits.max_linear_velocity
    slowed: list[float] = []
    while not t.handle.done:
        t.tick()
        if t.ex.ctx.gate.speed_scale < 1.0:
            slowed.append(abs(t.ex.robot.base_state().v))
    assert t.handle.status == "succeeded"
    # Near bob the proximity cap (0.4 of the limit) wins over "quickly" (1.0 of it).
    assert slowed and max(slowed[-20:]) <= 0.4 * limit + 1e-6


def test_the_dump_shows_the_limits_each_motion_node_runs_with() -> None:
    t = TreeTest("go to the kitchen slowly")
    t.tick()
    drive = next(n for n in t.ex.tree.root.iterate() if n.name == "Drive to kitchen")
    assert "speed" in drive.parameters() and drive.parameters()["speed"] == "slow"
    limit = t.ex.model.base_limits.max_linear_velocity * 0.3
    assert f"≤ {limit:.2f} m/s" in t.render()


def test_a_policy_file_can_change_what_slow_means(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "policy.yaml"
    path.write_text("extends: default\nmotion:\n  speeds:\n    slow: {velocity: 0.1}\n", encoding="utf-8")
    policy = SafetyPolicy.load(path)
    assert policy.motion.speeds["slow"].scale.velocity == 0.1
    assert policy.motion.speeds["normal"] == SafetyPolicy.default().motion.speeds["normal"]
    ex = Executive(policy=policy, speaker=QuietSpeaker())
    handle = ex.submit("go to the kitchen slowly")
    peak = 0.0
    while not handle.done:
        ex.tick()
        peak = max(peak, abs(ex.robot.base_state().v))
    assert peak <= 0.1 * ex.model.base_limits.max_linear_velocity + 1e-9


@pytest.mark.parametrize(
    ("motion", "field"),
    [
        ("speeds: {slow: {velocity: 1.5}}", "motion.speeds.slow.velocity"),
        ("speeds: {slow: {velocity: 0}}", "motion.speeds.slow.velocity"),
        ("speeds: {slow: {velocty: 0.5}}", "motion.speeds.slow.velocty"),
        ("speeds: {crawl: {velocity: 0.1}}", "motion.speeds.crawl"),
        ("manners: {careful: {release_height: 0.5}}", "motion.manners.careful"),
        ("speed: {}", "motion.speed"),
    ],
)
def test_bad_motion_tables_name_the_field(tmp_path, motion: str, field: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "policy.yaml"
    path.write_text(f"extends: default\nmotion: {{{motion}}}\n", encoding="utf-8")
    with pytest.raises(InputFileError) as info:
        SafetyPolicy.load(path)
    assert field in str(info.value)


def test_slow_down_mid_drive_caps_the_running_command_and_faster_lifts_the_cap_only() -> None:
    t = TreeTest("go to the bedroom")
    drive = t.handle
    limit = t.ex.model.base_limits.max_linear_velocity
    t.tick_until(lambda: abs(t.ex.robot.base_state().v) > 0.5 * limit, timeout=30.0)
    said = t.submit("slow down")
    assert said.status == "succeeded" and "slowing down" in said.message
    t.tick(300)  # jerk-limited down to the new cap, then cruising under it
    assert abs(t.ex.robot.base_state().v) <= 0.3 * limit + 1e-6
    t.submit("faster")
    peak = 0.0
    while not drive.done:
        t.tick()
        peak = max(peak, abs(t.ex.robot.base_state().v))
    assert drive.status == "succeeded"
    assert 0.3 * limit < peak <= 0.75 * limit + 1e-6  # back to its own (normal) speed, never past it
    assert t.submit("slow down").message.startswith("nothing is moving")
