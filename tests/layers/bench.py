"""A bench for layer tests: one leaf, guard or subtree on a bare py_trees tree, on the sim robot.

The executive supplies the runtime handles (its ``ctx``, simulated robot and clock) but its own
tree is never ticked: a test ticks the node it built, then steps the robot and advances the clock
one control period, as :meth:`executive.runtime.Executive.tick` does after ticking its root.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import py_trees
from py_trees.common import Status

from executive.runtime import Executive
from executive.speech import QuietSpeaker
from primitives.clock import SimClock
from primitives.robot import SimRobot
from primitives.world import Scene
from trees.build import BuildContext


class Bench:
    """Runtime handles of an executive, for ticking nodes that are not in its tree.

    Args:
        scene: A scene (default: a fresh built-in ``home``).
    """

    def __init__(self, scene: Scene | str | None = None) -> None:
        self.speaker = QuietSpeaker()
        self.ex = Executive(scene=scene, speaker=self.speaker)
        self.ctx = self.ex.ctx
        self.scene = self.ex.scene
        assert isinstance(self.ex.robot, SimRobot) and isinstance(self.ex.clock, SimClock)
        self.robot: SimRobot = self.ex.robot
        self.clock: SimClock = self.ex.clock
        self.dt = self.ex.dt
        self.events: list[tuple[str, dict[str, Any], float]] = []
        self.ex.on_event(lambda topic, message, now: self.events.append((topic, message, now)))
        self._set_up: set[object] = set()

    def setup(self, node: py_trees.behaviour.Behaviour) -> py_trees.behaviour.Behaviour:
        """Set up a node and its descendants once, as ``BehaviourTree.setup()`` would; return it."""
        if node.id not in self._set_up:
            node.setup_with_descendants()
            self._set_up.add(node.id)
        return node

    def build(self) -> BuildContext:
        """A subtree factory's build context, from the live world (as the compiler starts one)."""
        return BuildContext.for_scene(self.ctx)

    def step(self) -> None:
        """One control period of the world: the robot moves, then the clock advances."""
        self.robot.step(self.dt)
        self.clock.advance(self.dt)

    def tick(self, node: py_trees.behaviour.Behaviour, n: int = 1) -> Status:
        """Tick ``node`` ``n`` times (each followed by a control period); return its status."""
        self.setup(node)
        for _ in range(n):
            node.tick_once()
            self.step()
        return node.status

    def run(
        self,
        node: py_trees.behaviour.Behaviour,
        timeout: float = 60.0,
        *,
        each: Callable[[], None] | None = None,
    ) -> tuple[Status, int]:
        """Tick ``node`` until it is no longer RUNNING; return its final status and the ticks taken.

        ``each`` is called after every tick (before the world steps).

        Raises:
            AssertionError: Still RUNNING after ``timeout`` seconds of sim time.
        """
        self.setup(node)
        for n in range(1, round(timeout / self.dt) + 1):
            node.tick_once()
            if each is not None:
                each()
            self.step()
            if node.status != Status.RUNNING:
                return node.status, n
        raise AssertionError(
            f"{node.name} still RUNNING after {timeout} s of sim time:\n"
            + py_trees.display.unicode_tree(node, show_status=True)
        )

    def wait(self, seconds: float) -> None:
        """Let the world run without any node ticking (nothing is commanded)."""
        for _ in range(round(seconds / self.dt)):
            self.step()

    def speed(self) -> float:
        """The fastest axis of the robot now: base linear/angular speed or any joint [m/s, rad/s]."""
        base = self.robot.base_state()
        v = self.robot.joint_state().v
        return max(abs(base.v), abs(base.w), float(np.abs(v).max()) if v.size else 0.0)

    def topic(self, name: str) -> list[dict[str, Any]]:
        """Every message published on ``name`` so far."""
        return [message for topic, message, _ in self.events if topic == name]

    def close(self) -> None:
        """Close the executive."""
        self.ex.close()
