"""Helpers for tick-level tests of your own trees and commands.

::

    from executive.testing import TreeTest

    t = TreeTest("go to the kitchen")          # home scene, simulated robot and clock
    t.tick()
    assert t.status("Drive to kitchen") == "RUNNING"
    t.stop()                                    # as if "stop" was said
    t.tick()
    assert t.status("Drive to kitchen") == "INVALID"
    assert t.status("Brake to rest") == "RUNNING"
    t.tick_until(lambda: t.handle.done)
    assert t.handle.status == "stopped"

Statuses are compared as the strings py_trees prints (``RUNNING``, ``SUCCESS``, ``FAILURE``,
``INVALID``). Everything runs on the simulated clock: a minute of robot time takes well under
a second of test time.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import py_trees

from executive.runtime import CommandHandle, Executive
from executive.snapshot import snapshot
from executive.speech import QuietSpeaker
from primitives.actions import Step
from primitives.world import Scene


class _TransitionVisitor(py_trees.visitors.VisitorBase):
    """Notes each node's status change as it is ticked (so nothing is missed between ticks)."""

    def __init__(self, test: TreeTest) -> None:
        super().__init__(full=True)
        self.test = test

    def run(self, behaviour: py_trees.behaviour.Behaviour) -> None:
        status = str(behaviour.status.name)
        key = f"{behaviour.id}"
        if self.test._last.get(key) != status:
            self.test._last[key] = status
            self.test.transitions.append((self.test.ex.tick_count, behaviour.name, status))


_PER_TICK = frozenset({"/joint_states", "/robot/base", "/tree/snapshot", "/world/objects"})


class TreeTest:
    """An executive set up for a test: submit, tick, look at node statuses by name.

    Args:
        command: A command to submit at once (optional).
        scene: Scene, built-in name or file (default ``home``).
        robot: Robot model name.
        tick_rate: [Hz].
        vision: Detections to set before the command is parsed.
        record: Optional MCAP file.
    """

    def __init__(
        self,
        command: str | None = None,
        *,
        scene: Scene | str | Path | None = None,
        robot: str = "humanoid",
        tick_rate: float = 100.0,
        vision: list[dict[str, Any]] | None = None,
        record: str | Path | None = None,
    ) -> None:
        self.speaker = QuietSpeaker()
        self.ex = Executive(
            scene=scene, robot=robot, tick_rate=tick_rate, speaker=self.speaker, record=record
        )
        if vision is not None:
            self.ex.set_vision(vision)
        self.handles: list[CommandHandle] = []
        self.transitions: list[tuple[int, str, str]] = []
        """Every status change of a ticked node: (tick, node name, new status), in order."""
        self._last: dict[str, str] = {}
        self.ex.tree.visitors.append(_TransitionVisitor(self))
        self._events: list[tuple[str, dict[str, Any]]] = []
        self.ex.on_event(self._keep_event)
        if command is not None:
            self.submit(command)

    @property
    def handle(self) -> CommandHandle:
        """The latest submitted command."""
        return self.handles[-1]

    @property
    def tree(self) -> py_trees.trees.BehaviourTree:
        """The executive's tree."""
        return self.ex.tree

    def submit(self, command: str) -> CommandHandle:
        """Submit a command, as if it was said."""
        handle = self.ex.submit(command, source="test")
        self.handles.append(handle)
        return handle

    def submit_steps(self, steps: Sequence[Step], *, text: str = "") -> CommandHandle:
        """Submit steps built in code (your own, without English), checked by the safety policy."""
        handle = self.ex.submit_steps(steps, text=text, source="test")
        self.handles.append(handle)
        return handle

    def events(self, topic: str) -> list[dict[str, Any]]:
        """Every message published on ``topic`` since this test began (``/speech``, ``/safety/event`` …)."""
        return [message for name, message in self._events if name == topic]

    def _keep_event(self, topic: str, message: dict[str, Any], _time: float) -> None:
        if topic not in _PER_TICK:  # the robot's state every tick is the robot's to read, not a list's
            self._events.append((topic, message))

    def stop(self) -> CommandHandle:
        """Say "stop"."""
        return self.submit("stop")

    def tick(self, n: int = 1) -> TreeTest:
        """Tick ``n`` times."""
        for _ in range(n):
            self.ex.tick()
        return self

    def tick_until(self, predicate: Callable[[], bool], timeout: float = 120.0) -> int:
        """Tick until ``predicate()`` holds; return the ticks it took.

        Raises:
            AssertionError: ``timeout`` sim seconds passed first (with the tree in the message).
        """
        limit = round(timeout * self.ex.tick_rate)
        for n in range(limit + 1):
            if predicate():
                return n
            self.ex.tick()
        raise AssertionError(f"not reached within {timeout} s of sim time; tree:\n{self.render()}")

    def run(self, timeout: float = 120.0) -> CommandHandle:
        """Tick until the latest command is final; return its handle."""
        self.tick_until(lambda: self.handle.done, timeout)
        return self.handle

    def node(self, name: str) -> py_trees.behaviour.Behaviour:
        """The node called ``name`` in the live tree.

        Raises:
            KeyError: No node has that name (the message lists the names there are).
        """
        for node in self.ex.tree.root.iterate():
            if node.name == name:
                return node
        names = ", ".join(n.name for n in self.ex.tree.root.iterate())
        raise KeyError(f"no node {name!r} in the tree (nodes: {names})")

    def status(self, name: str) -> str:
        """The status of the node called ``name``, as a string (``RUNNING``...)."""
        return str(self.node(name).status.name)

    def statuses(self) -> dict[str, str]:
        """Every node's status by name."""
        return {node.name: str(node.status.name) for node in self.ex.tree.root.iterate()}

    def snapshot(self) -> dict[str, Any]:
        """The tree now, as a ``/tree/snapshot`` message: every node's id, name, type, status."""
        return snapshot(self.ex.tree.root, self.ex.tick_count)

    def render(self) -> str:
        """The tree with statuses, as py_trees' unicode display draws it."""
        return str(py_trees.display.unicode_tree(self.ex.tree.root, show_status=True))

    def close(self) -> None:
        """Close the executive (flushes a recording)."""
        self.ex.close()

    def __enter__(self) -> TreeTest:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass(frozen=True)
class MotionRun:
    """What the robot did while commands ran: the effect of speeds and manners, measured.

    Attributes:
        statuses: Each command's final status, in order.
        duration: Sim time from the first command to the end of the last [s].
        base_speed: Peak forward speed of the base [m/s].
        yaw_rate: Peak yaw rate of the base [rad/s].
        joint_speed: Peak speed of any joint [rad/s or m/s].
        joint_fraction: Peak of each joint's speed over its velocity limit.
        release_height: Gap between an object's bottom and the surface it was let go over [m],
            for the first object let go over a surface (``None`` when none was).
    """

    statuses: tuple[str, ...]
    duration: float
    base_speed: float
    yaw_rate: float
    joint_speed: float
    joint_fraction: float
    release_height: float | None


def measure_motion(*commands: str, scene: Scene | str | None = None, timeout: float = 300.0) -> MotionRun:
    """Run commands one after another and measure the robot's peak speeds tick by tick.

    Args:
        commands: What to say, each run to its end before the next.
        scene: The scene (default ``home``).
        timeout: Sim seconds all of them may take.
    """
    ex = Executive(scene=scene, speaker=QuietSpeaker())
    limits = ex.model.limits.max_velocity
    base = yaw = joint = fraction = 0.0
    release: float | None = None
    handles: list[CommandHandle] = []
    start = ex.clock.now()
    for command in commands:
        handle = ex.submit(command)
        handles.append(handle)
        held = {o.id: o.held_by for o in ex.scene.objects.values()}
        while not handle.done and ex.clock.now() - start < timeout:
            ex.tick()
            b, j = ex.robot.base_state(), ex.robot.joint_state()
            base, yaw = max(base, abs(b.v)), max(yaw, abs(b.w))
            joint = max(joint, float(np.max(np.abs(j.v))))
            fraction = max(fraction, float(np.max(np.abs(j.v) / limits)))
            for obj in ex.scene.objects.values():
                if release is None and held.get(obj.id) in ("left", "right") and obj.held_by is None:
                    support = ex.scene.places.get(obj.at or "")
                    if support is not None and support.height is not None:
                        release = obj.position[2] - obj.size[2] / 2 - support.height
                held[obj.id] = obj.held_by
    ex.close()
    return MotionRun(
        statuses=tuple(h.status for h in handles),
        duration=ex.clock.now() - start,
        base_speed=base,
        yaw_rate=yaw,
        joint_speed=joint,
        joint_fraction=fraction,
        release_height=release,
    )
