"""Steps built in code run like spoken ones: the policy checks them, the tree ticks them."""

from __future__ import annotations

from executive.testing import TreeTest
from primitives.actions import Step


def test_steps_from_code_run_and_are_recorded_like_a_parse() -> None:
    with TreeTest() as t:
        handle = t.submit_steps([Step(action="move", target="kitchen"), Step(action="speak", text="here")])
        assert handle.text == "move target=kitchen; speak 'here'"
        t.tick()
        assert t.status("Drive to kitchen") == "RUNNING"
        assert t.run().status == "succeeded"
        base = t.ex.robot.base_state()
        assert t.ex.scene.room_at(base.x, base.y) == "kitchen"
        assert [m["text"] for m in t.events("/speech")] == ["here"]
        assert t.events("/language/parse")[-1]["steps"][0] == {"action": "move", "target": "kitchen"}


def test_steps_from_code_are_checked_by_the_safety_policy() -> None:
    with TreeTest() as t:
        handle = t.submit_steps([Step(action="grasp", object="knife")])
        assert handle.status == "rejected" and "no-grasp-sharp" in handle.message
        t.tick(20)
        assert t.ex.robot.base_state().vx == 0.0  # nothing moved


def test_a_stop_step_stops() -> None:
    with TreeTest("go to the kitchen") as t:
        t.tick(50)
        stop = t.submit_steps([Step(action="stop")])
        t.run()
        assert stop.status == "stopped" and t.handles[0].status == "stopped"
