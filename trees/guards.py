"""Guard decorators: checked on every tick, before the guarded subtree is ticked.

Like py_trees' ``EternalGuard``, a guard evaluates its check first and only then ticks its
child; a failed check invalidates the child (``terminate()`` cancels its motion) and the guard
returns FAILURE with the reason as its feedback message. Checks that only shape motion (the
human-proximity guard) write the task context's :class:`~primitives.context.MotionGate`, so
that the motion leaves ticked right after already obey the new verdict in the same tick.

Every change of verdict is published as a ``/safety/event`` ``{guard, verdict, message}``.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterator
from typing import Any, ClassVar

import py_trees
from py_trees.common import Status
from py_trees.ports import PortInformation, PortsMixin

from primitives.actions import GuardVerdict
from primitives.context import TaskContext
from primitives.geometry import nearest_person_distance
from primitives.motion.planner import floor_plan
from primitives.world import Place

BASE_RADIUS = 0.3  # [m] footprint radius of the mobile base, for distances to people
ARM_REACH = 1.1  # [m] farthest a tool gets from the base centre (arm and torso fully out)
DEPTH_TOLERANCE = 0.005  # [m] a base leaving forbidden floor may wobble this much deeper (a turn)


class Guard(PortsMixin, py_trees.decorators.Decorator, register=False):
    """Base of saytree's guards: ``check()`` before every tick of the child.

    Subclasses return ``None`` from :meth:`check` to let the child run, or a message to fail it.
    """

    INPUT_PORTS: dict[str, PortInformation] = {}  # noqa: RUF012 - py_trees' declaration style
    OUTPUT_PORTS: dict[str, PortInformation] = {}  # noqa: RUF012
    PARAMETERS: ClassVar[tuple[str, ...]] = ()
    TASK_GUARD: ClassVar[bool] = True
    """A failed check is the task's failure: published as a safety event and kept as its reason."""

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name=name, child=child, behaviour_class_name=behaviour_class_name)
        self.ctx = ctx
        self._verdict = "ok"

    def parameters(self) -> dict[str, Any]:
        """Return the constructor parameters (what a dump writes and the XML parser passes back)."""
        return {key: getattr(self, key) for key in self.PARAMETERS}

    def check(self) -> str | None:
        """Return ``None`` to let the child run, or why it must not."""
        raise NotImplementedError

    def publish(self, verdict: GuardVerdict, message: str) -> None:
        """Publish a verdict change as a safety event (repeats are not republished)."""
        if verdict == self._verdict:
            return
        self._verdict = verdict
        self.ctx.events("/safety/event", {"guard": self.name, "verdict": verdict, "message": message})

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        """Check, then tick the child (EternalGuard's order: the check comes first).

        A failed check fails the guard without ticking the child (invalidated: its
        ``terminate()`` cancels its motion). Otherwise the child ticks and the guard takes its
        status, as :class:`py_trees.decorators.Decorator` does through :meth:`update`; handing
        over to ``Decorator.tick()`` itself would cost a fifth of the tree's tick (it validates
        each status against a list it makes of the enum, and adds a generator to every yield
        from below, four guards deep).
        """
        if self.status != Status.RUNNING:
            self.initialise()
        problem = self.check()
        if problem is not None:
            if self.TASK_GUARD:
                self.publish("fail", problem)
                self.ctx.memory.failure = f"{self.name}: {problem}"
            self.feedback_message = problem
            if self.decorated.status != Status.INVALID:
                self.decorated.stop(Status.INVALID)
            self.status = Status.FAILURE
            self.stop(self.status)
            yield self
            return
        yield from self.decorated.tick()
        self.status = self.update()
        if self.status != Status.RUNNING:
            self.stop(self.status)
        yield self

    def update(self) -> Status:
        return self.decorated.status


class StopGuard(Guard):
    """Lets the STOP branch run while a stop is requested (and until its brake reaches rest).

    Its "no stop requested" on every other tick is not a failure of anything.
    """

    TASK_GUARD = False

    def check(self) -> str | None:
        return None if self.ctx.gate.stop_requested else "no stop requested"

    def publish(self, verdict: GuardVerdict, message: str) -> None:
        """The STOP branch's idle verdict is not a safety event."""


class ProximityGuard(Guard):
    """Slow down near people, halt when one is too close, resume when clear.

    Distances are from the base's footprint and from both tool centre points. ``exempt`` is the
    person the task works with (followed, escorted, handed an object): their distance counts
    from the base's footprint only, so they may take an object from the hand, and the robot
    moves slowly while they are within the slow radius. Halted for ``block_timeout`` seconds,
    the task fails as blocked (the robot is braked and ready for the next command).
    """

    PARAMETERS = ("slow_radius", "halt_radius", "resume_radius", "slow_scale", "exempt", "block_timeout")

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        slow_radius: float = 1.0,
        halt_radius: float = 0.4,
        resume_radius: float = 0.6,
        slow_scale: float = 0.4,
        exempt: str = "",
        block_timeout: float = 30.0,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, child=child, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.block_timeout = block_timeout  # [s] halted this long: the task fails as blocked
        self._halted_since: float | None = None
        self.slow_radius = slow_radius  # [m]
        self.halt_radius = halt_radius  # [m]
        self.resume_radius = resume_radius  # [m] hysteresis: halted until everyone is beyond this
        self.slow_scale = slow_scale  # fraction of nominal speed inside slow_radius
        self.exempt = exempt

    def _tool_distance(self, person: str) -> float:
        """Distance [m] from the nearer tool centre point to a person."""
        p = self.ctx.scene.person(person).position
        return min(
            math.hypot(p[0] - t[0], p[1] - t[1])
            for t in (self.ctx.robot.tcp_world(side).translation for side in ("left", "right"))
        )

    def _distance(self, *, skip: Collection[str] = (), only: str | None = None) -> tuple[float, str | None]:
        """Nearest person to the base footprint or a tool; ``only`` measures one person to the base."""
        robot = self.ctx.robot
        base = robot.base_state()
        if only is not None:
            p = self.ctx.scene.person(only).position
            return math.hypot(p[0] - base.x, p[1] - base.y) - BASE_RADIUS, only
        d_base, who_base = nearest_person_distance(self.ctx.scene, [(base.x, base.y)], skip=skip)
        if d_base - ARM_REACH > self.slow_radius:
            # Nobody near enough for a hand to matter: skip the tools' forward kinematics.
            return d_base - BASE_RADIUS, who_base
        tcps = [robot.tcp_world(side).translation for side in ("left", "right")]
        d_tcp, who_tcp = nearest_person_distance(self.ctx.scene, tcps, skip=skip)
        if d_base - BASE_RADIUS <= d_tcp:
            return d_base - BASE_RADIUS, who_base
        return d_tcp, who_tcp

    def check(self) -> str | None:
        gate = self.ctx.gate
        memory = self.ctx.memory
        scene = self.ctx.scene
        if (
            memory.reached
            and memory.reached != self.exempt
            and (
                scene.kind_of(memory.reached) != "person"
                or self._tool_distance(memory.reached) > self.resume_radius
            )
        ):
            memory.reached = ""  # the hand an earlier task held out to them is back away from them
        # The person the task works with, and one a hand is still out to, may come close to the
        # hand (a hand-over), never into the base's way.
        exempt = [
            p for p in dict.fromkeys((self.exempt, memory.reached)) if p and scene.kind_of(p) == "person"
        ]
        others, who = self._distance(skip=exempt)
        closest, who_close = others, who
        for partner_id in exempt:
            partner, _ = self._distance(only=partner_id)
            if partner < closest:
                closest, who_close = partner, partner_id
        if (
            self.exempt in exempt
            and self._distance(only=self.exempt)[0] < ARM_REACH + self.slow_radius  # skip FK when far
            and self._tool_distance(self.exempt) < self.slow_radius
        ):
            memory.reached = self.exempt  # the hand is out to them (a hand-over)
        halted = "proximity" in gate.holds
        limit = self.resume_radius if halted else self.halt_radius
        now = self.ctx.clock.now()
        if closest < limit:
            if self._halted_since is None:
                self._halted_since = now
            elif now - self._halted_since >= self.block_timeout:
                return f"blocked: {who_close} stayed within {self.resume_radius:.2f} m for {self.block_timeout:.0f} s"
            gate.hold("proximity", f"{who_close} is {closest:.2f} m away")
            self.publish("halt", f"halt: {who_close} within {self.halt_radius:.2f} m ({closest:.2f} m)")
            gate.speed_scale = self.slow_scale
            return None
        self._halted_since = None
        gate.release("proximity")
        if others < self.slow_radius or (exempt and closest < self.slow_radius):
            gate.speed_scale = self.slow_scale
            self.publish("slow", f"slow: {who_close} within {self.slow_radius:.2f} m ({closest:.2f} m)")
        else:
            gate.speed_scale = 1.0
            self.publish("ok", "clear: nobody within the slow radius")
        return None

    def terminate(self, new_status: Status) -> None:
        self._halted_since = None
        self.ctx.gate.release("proximity")
        self.ctx.gate.speed_scale = 1.0
        if self._verdict != "ok":
            self.publish("inactive", "guard inactive: the task ended")
        self._verdict = "ok"


class LimitsGuard(Guard):
    """Fail the task when a joint leaves its limits by more than ``margin`` or the base leaves the floor.

    The floor is the union of the scene's rooms; restricted rooms are outside it.
    """

    PARAMETERS = ("margin",)

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        margin: float = 0.01,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, child=child, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.margin = margin  # [rad or m]
        self._low = ctx.model.limits.lower - margin
        self._high = ctx.model.limits.upper + margin
        self._rooms: list[Place] = []
        self._depth = 0.0  # [m] how far from the allowed floor the base is allowed to be
        self._checked_at: tuple[float, float] | None = None  # base x, y [m] ``_inside`` is for
        self._inside: list[Place] = []  # the rooms the base is in there

    def initialise(self) -> None:
        model = self.ctx.model
        self._low = model.limits.lower - self.margin
        self._high = model.limits.upper + self.margin
        self._rooms = [p for p in self.ctx.scene.places.values() if p.kind == "room"]
        self._checked_at = None
        base = self.ctx.robot.base_state()
        self._depth = floor_plan(self.ctx.scene).depth(base.x, base.y) if self._rooms else 0.0

    def check(self) -> str | None:
        q = self.ctx.robot.joint_state().q
        outside = (q < self._low) | (q > self._high)
        if outside.any():
            model = self.ctx.model
            i = int(outside.argmax())
            return (
                f"joint {model.joint_names[i]} at {q[i]:.3f} is outside "
                f"[{model.limits.lower[i]:.3f}, {model.limits.upper[i]:.3f}]"
            )
        if self._rooms:
            base = self.ctx.robot.base_state()
            if self._checked_at != (base.x, base.y):  # the rooms do not move: only the base does
                self._checked_at = (base.x, base.y)
                self._inside = [r for r in self._rooms if r.contains_point(base.x, base.y)]
            inside = self._inside
            if not inside or all(r.restricted for r in inside):
                # Where the base may not be. A task that started there may only take it out:
                # never deeper than it was (the way out of a restricted room stays open).
                depth = floor_plan(self.ctx.scene).depth(base.x, base.y)
                if depth > self._depth + DEPTH_TOLERANCE:
                    if not inside:
                        return f"the base at ({base.x:.2f}, {base.y:.2f}) has left the floor plan"
                    return f"the base entered restricted {inside[0].id}"
                self._depth = min(self._depth, depth)
                self.publish("leaving", f"leaving: {depth:.2f} m from the allowed floor")
                return None
            self._depth = 0.0
        self.publish("ok", "within limits")
        return None


class HoldingGuard(Guard):
    """Fail the task when an object the task verified in a hand is no longer there."""

    def check(self) -> str | None:
        for side, item in list(self.ctx.memory.holding.items()):
            if self.ctx.robot.gripper(side).holding != item:
                del self.ctx.memory.holding[side]
                return f"lost {item} from the {side} hand"
        self.publish("ok", "holding what is expected")
        return None


class SimTimeout(Guard):
    """Fail the child when it has run longer than ``duration`` on the executive's clock.

    ``duration`` of 0 disables the timeout (follow runs until told to stop).
    """

    PARAMETERS = ("duration",)

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        duration: float = 0.0,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, child=child, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.duration = duration  # [s]
        self._start = 0.0

    def initialise(self) -> None:
        self._start = self.ctx.clock.now()

    def check(self) -> str | None:
        if self.duration > 0 and self.ctx.clock.now() - self._start >= self.duration - 1e-9:
            return f"timed out after {self.duration:.1f} s"
        return None
