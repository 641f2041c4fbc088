"""Queueing, replacing ("instead"), cancel, pause/resume: halting always completes first."""

from __future__ import annotations

import numpy as np

from executive.testing import TreeTest


def moving(t: TreeTest) -> bool:
    base = t.ex.robot.base_state()
    return abs(base.v) > 1e-6 or abs(base.w) > 1e-6 or bool(np.any(np.abs(t.ex.robot.joint_state().v) > 1e-6))


def test_second_command_waits_for_the_first() -> None:
    t = TreeTest("go to the kitchen")
    second = t.submit("go to the living room")
    t.tick(10)
    assert second.status == "queued"
    first = t.handles[0]
    t.tick_until(lambda: first.done)
    assert first.status == "succeeded"
    t.tick_until(lambda: second.done)
    assert second.status == "succeeded"


def test_instead_replaces_the_running_command_after_braking() -> None:
    t = TreeTest("go to the kitchen")
    first = t.handle
    t.tick(100)
    assert moving(t)
    at_start: list[bool] = []
    t.ex.on_status(
        lambda h, status, msg: (
            at_start.append(moving(t))
            if h.id == "cmd-2" and status == "executing" and msg.startswith("executing step 1/")
            else None
        )
    )
    second = t.submit("instead go to the bedroom")
    assert second.parse is not None and second.parse.replace
    t.tick_until(lambda: first.done)
    assert first.status == "stopped"
    t.tick_until(lambda: second.done)
    assert second.status == "succeeded"
    # The replacement started only once the brake had brought the robot to rest.
    assert at_start == [False]
    assert t.ex.scene.room_at(*t.ex.robot.base_state().pose[:2]) == "bedroom"


def test_pause_holds_and_resume_finishes() -> None:
    t = TreeTest("go to the kitchen")
    move = t.handle
    t.tick(120)
    pause = t.submit("pause")
    assert pause.status == "succeeded"
    assert move.status == "paused"
    t.tick(300)
    assert not moving(t)
    assert t.status("Drive to kitchen") == "RUNNING"  # the task keeps its place
    resume = t.submit("resume")
    assert resume.status == "succeeded"
    assert move.status == "executing"
    t.tick_until(lambda: move.done)
    assert move.status == "succeeded"
    x, y, _ = t.ex.robot.base_state().pose
    assert t.ex.scene.room_at(x, y) == "kitchen"


def test_cancel_ends_the_current_command_but_keeps_the_queue() -> None:
    t = TreeTest("go to the kitchen")
    first = t.handle
    queued = t.submit("say hello")
    t.tick(80)
    cancel = t.submit("cancel")
    t.tick_until(lambda: first.done)
    assert first.status == "stopped"
    t.tick_until(lambda: queued.done)
    assert queued.status == "succeeded"
    assert cancel.status == "succeeded"


def test_queue_limit_refuses_tasks_but_never_a_stop() -> None:
    from executive.runtime import Executive
    from executive.speech import QuietSpeaker

    ex = Executive(speaker=QuietSpeaker(), queue_limit=2)
    handles = [ex.submit("go to the kitchen")]
    ex.tick()  # the first one runs: it does not wait any more
    handles += [ex.submit("go to the bedroom") for _ in range(3)]
    assert [h.status for h in handles] == ["executing", "queued", "queued", "rejected"]
    assert "queue full" in handles[-1].message
    stop = ex.submit("stop")
    assert stop.status == "executing"
    ex.run_until_idle(timeout=10)
    assert stop.status == "stopped"
    assert all(h.done for h in handles)


def test_a_long_running_executive_forgets_old_ended_commands_but_never_running_ones() -> None:
    from executive.runtime import HANDLE_HISTORY, Executive
    from executive.speech import QuietSpeaker

    ex = Executive(speaker=QuietSpeaker())
    drive = ex.submit("go to the bedroom")
    ex.tick()
    for _ in range(2 * HANDLE_HISTORY + 10):
        ex.submit("zorble the flimp")  # not understood: ended at once
    assert len(ex.handles) <= 2 * HANDLE_HISTORY
    assert drive in ex.handles and not drive.done
    assert ex.handles[-1].text == "zorble the flimp"
