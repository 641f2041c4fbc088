"""The runtime handles every behaviour needs, travelling together in one typed object."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from primitives.actions import EventTopic
from primitives.clock import Clock
from primitives.motion.profile import FULL, UNSCALED, LimitScale, MotionProfiles
from primitives.world import Scene

if TYPE_CHECKING:
    from primitives.motion import Kinematics
    from primitives.robot import RobotInterface
    from primitives.sensing import Sighting
    from robot_models import RobotModel


class Speaker(Protocol):
    """Says text out loud (or prints it); the duration is the behaviour's business."""

    def say(self, text: str, to: str | None = None) -> None:
        """Start saying ``text`` (non-blocking), addressed to person ``to`` if given."""
        ...


EventSink = Callable[[EventTopic, dict[str, Any]], None]
"""Receives ``(topic, message)`` for the recording and status streams (``/safety/event``...)."""


def _drop(topic: EventTopic, message: dict[str, Any]) -> None:
    """Discard an event (the default sink)."""


@dataclass
class MotionGate:
    """Shared, tick-to-tick motion permissions written by guards and read by motion leaves.

    Attributes:
        speed_scale: Fraction of the nominal speed motions may use, in (0, 1] (proximity guard).
        limit: Factors on every motion's limits that the person set for the running command
            ("slow down"); the lower of it and a leaf's own profile wins.
        holds: Why motion must brake and hold, by who asked (``pause``, ``proximity``).
        stop_requested: A STOP is in progress: the STOP branch preempts the task.
    """

    speed_scale: float = 1.0
    limit: LimitScale = FULL
    holds: dict[str, str] = field(default_factory=dict)
    stop_requested: bool = False

    @property
    def halted(self) -> bool:
        """Whether motion leaves must brake and hold."""
        return bool(self.holds)

    @property
    def reason(self) -> str:
        """Why motion is held, for status messages."""
        return "; ".join(self.holds.values())

    def hold(self, who: str, why: str) -> None:
        """Ask every motion leaf to brake and hold until :meth:`release` (``who`` names the asker)."""
        self.holds[who] = why

    def release(self, who: str) -> None:
        """Withdraw a hold; motion resumes (re-planned) when no hold is left."""
        self.holds.pop(who, None)


@dataclass
class TaskMemory:
    """What the running task has established, shared by its leaves and guards.

    Attributes:
        holding: Side -> object the task has verified in that hand (the holding guard's truth).
        found: Entity ids the last identify step found.
        sightings: The task's blackboard of what was seen: key (a :class:`Detect`'s and its
            step's :class:`Report`'s ``seen`` parameter, shown in the XML dump) -> look (the
            Detect's name) -> entity -> sighting. Per executive and cleared with each command
            (py_trees' own blackboard is one per process, shared by every executive in it).
        said: Everything spoken, in order (what tests and reports read back).
        failure: The latest failure message of a leaf or guard ("Reach red_cup: ..."), which
            is why a command failed when its tree does.
        camera: The head camera's floor pose and the clock time it was computed at (the
            sensing module's per-tick cache).
        reached: A person a hand was held out to (a hand-over), until the hand is back away from
            them: their distance counts from the base only, in this task and the ones after it,
            so an interrupted hand-over never leaves the robot halted at their side.
    """

    holding: dict[str, str] = field(default_factory=dict)
    found: list[str] = field(default_factory=list)
    sightings: dict[str, dict[str, dict[str, Sighting]]] = field(default_factory=dict)
    said: list[str] = field(default_factory=list)
    failure: str = ""
    camera: tuple[float, tuple[float, float, float]] | None = None
    reached: str = ""


@dataclass(frozen=True, kw_only=True)
class TaskContext:
    """Handles shared by the subtrees of one executive.

    Attributes:
        robot: The robot (a ``SimRobot`` by default).
        model: Its description (limits, frames, postures).
        kinematics: FK/IK on the model.
        scene: The live world (the simulator and the executive keep it current).
        clock: The executive's clock (simulated by default).
        dt: Control period [s].
        speaker: Where speech goes.
        events: Sink for recording/status events.
        gate: Motion permissions the guards set.
        memory: What the running task has established.
        profiles: The policy's table from speed classes and manners to motion limits.
    """

    robot: RobotInterface
    model: RobotModel
    kinematics: Kinematics
    scene: Scene
    clock: Clock
    dt: float  # [s]
    speaker: Speaker
    events: EventSink = _drop
    gate: MotionGate = field(default_factory=MotionGate)
    memory: TaskMemory = field(default_factory=TaskMemory)
    profiles: MotionProfiles = UNSCALED
