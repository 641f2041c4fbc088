"""Time and conditions over any step's subtree: sim-clock decorators, and how a step gets them.

py_trees' own ``Timeout`` reads the wall clock; these read the executive's clock, and count only
unpaused time (:class:`~primitives.behaviours.conditions.ActiveTime`), so a paused command's
timers stand still. Like the guards they check first and only then tick the child::

    Until alice arrives            Until: SUCCESS as soon as the condition holds
      └─ Give up after 120 s       GiveUpAfter: FAILURE after 120 s, "gave up after 120 s: alice did not arrive"
          └─ For 30 s              ForDuration: SUCCESS after 30 s
              └─ the step's subtree

A decorator that ends its child (its time is up, its condition holds) invalidates it, which drops
its motion, and sends the first braking setpoint of base and joints in the same tick. With
``settle`` it then brakes to rest before it succeeds, so that a step after it (or the next round
of a repeat) starts from rest; the last step of a command does not settle: the command ends on
time and the executive's idle brake carries on braking (the next command starts only at rest).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any, ClassVar

import py_trees
from py_trees.common import Status
from py_trees.ports import PortInformation, PortsMixin

from primitives.actions import Step
from primitives.behaviours.conditions import ActiveTime, WorldCondition, make_condition
from primitives.behaviours.motion import Brake
from primitives.behaviours.perception import Report
from primitives.context import TaskContext
from trees.build import BuildContext


class Bound(PortsMixin, py_trees.decorators.Decorator, register=False):
    """Base of the time and condition decorators: :meth:`verdict` before every tick of the child.

    Subclasses return ``None`` from :meth:`verdict` to let the child run, or the status to end
    the step with (the child is invalidated and the robot braked).
    """

    INPUT_PORTS: dict[str, PortInformation] = {}  # noqa: RUF012 - py_trees' declaration style
    OUTPUT_PORTS: dict[str, PortInformation] = {}  # noqa: RUF012
    PARAMETERS: ClassVar[tuple[str, ...]] = ()

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        settle: bool = False,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name=name, child=child, behaviour_class_name=behaviour_class_name)
        self.ctx = ctx
        self.settle = settle
        self.timer = ActiveTime(ctx)
        self._brake = Brake(f"{name}: brake", ctx=ctx, hold=False)
        self._settling = False

    def parameters(self) -> dict[str, Any]:
        """Return the constructor parameters (what a dump writes and the XML parser passes back)."""
        return {key: getattr(self, key) for key in self.PARAMETERS}

    def initialise(self) -> None:
        self.timer.start()
        self._settling = False

    def verdict(self) -> Status | None:
        """Return ``None`` to tick the child, or the status that ends it now."""
        raise NotImplementedError

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        """Decide, then tick the child (or brake to rest after ending it)."""
        if self.status != Status.RUNNING:
            self.initialise()
        if self._settling:
            status = self._brake.update()
            self.feedback_message = self._brake.feedback_message
        else:
            verdict = self.verdict()
            if verdict is None:
                yield from self.decorated.tick()
                status = self.decorated.status
            else:
                status = self._end(verdict)
        self.status = status
        if status != Status.RUNNING:
            self.stop(status)
        yield self

    def _end(self, verdict: Status) -> Status:
        """Invalidate the child and start braking in this tick; settle first when asked to."""
        if self.decorated.status != Status.INVALID:
            self.decorated.stop(Status.INVALID)
        self._brake.initialise()
        at_rest = self._brake.update() == Status.SUCCESS
        if verdict == Status.SUCCESS and self.settle and not at_rest:
            self._settling = True
            return Status.RUNNING
        return verdict

    def update(self) -> Status:
        return self.status

    def terminate(self, new_status: Status) -> None:
        self._settling = False


class ForDuration(Bound):
    """End the child, succeeded, after ``duration`` seconds of unpaused sim time (sooner if it ends)."""

    PARAMETERS = ("duration", "settle")

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        duration: float,
        settle: bool = False,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, child=child, ctx=ctx, settle=settle, behaviour_class_name=behaviour_class_name)
        self.duration = duration  # [s]

    def verdict(self) -> Status | None:
        if self.timer.reached(self.duration):
            self.feedback_message = f"{self.duration:g} s are up"
            return Status.SUCCESS
        self.feedback_message = f"{self.timer.elapsed:.1f} of {self.duration:g} s"
        return None


class Until(Bound):
    """End the child, succeeded, as soon as a condition on the world holds (checked every tick first).

    The condition is one of :mod:`primitives.behaviours.conditions`' leaves, built from ``event``,
    ``person``, ``item`` and ``place``; its feedback says how things stand.
    """

    PARAMETERS = ("event", "person", "item", "place", "settle")

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        event: str,
        person: str = "",
        item: str = "",
        place: str = "",
        settle: bool = False,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, child=child, ctx=ctx, settle=settle, behaviour_class_name=behaviour_class_name)
        self.event = event
        self.person = person
        self.item = item
        self.place = place
        self.condition: WorldCondition = make_condition(
            f"{name}?", ctx=ctx, event=event, person=person, item=item, place=place
        )

    def verdict(self) -> Status | None:
        holds, how = self.condition.holds()
        if holds:
            self.feedback_message = f"{self.condition.describe()}: {how}"
            return Status.SUCCESS
        self.feedback_message = f"until {self.condition.describe()}: {how}"
        return None


class GiveUpAfter(Bound):
    """Fail the child after ``duration`` seconds of unpaused sim time, saying what did not happen.

    The failure is the command's status message: ``gave up after 120 s: alice did not arrive``.
    """

    PARAMETERS = ("duration", "reason")

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: TaskContext,
        duration: float,
        reason: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, child=child, ctx=ctx, settle=False, behaviour_class_name=behaviour_class_name)
        self.duration = duration  # [s]
        self.reason = reason

    def verdict(self) -> Status | None:
        if self.timer.reached(self.duration):
            message = f"gave up after {self.duration:g} s" + (f": {self.reason}" if self.reason else "")
            self.feedback_message = message
            self.ctx.memory.failure = message
            return Status.FAILURE
        self.feedback_message = f"{max(0.0, self.duration - self.timer.elapsed):.1f} s left"
        return None


def has_bounds(step: Step) -> bool:
    """Whether a step ends on a duration, a condition or a timeout of its own (``wait``'s are its own)."""
    own_duration = step.duration is not None and step.action != "wait"
    return own_duration or step.until is not None or step.timeout is not None


def bound(
    step: Step, subtree: py_trees.behaviour.Behaviour, ctx: BuildContext, *, settle: bool
) -> py_trees.behaviour.Behaviour:
    """Wrap a step's subtree in the decorators its ``duration``, ``until`` and ``timeout`` ask for.

    An identify step's bounds go round its search, not its report: "look for the keys for 30
    seconds" looks for up to 30 s, then says what it found ("I could not find the keys." is then
    an answer, not a failure).

    Args:
        step: The step (a ``wait`` step's duration is its timer's, not a decorator).
        subtree: What the step's factory built.
        ctx: The command's build state (for unique names and the runtime handles).
        settle: Brake to rest before succeeding (a step follows: see the module notes).

    Raises:
        SceneError: The condition names what the world cannot evaluate.
    """
    if not has_bounds(step):
        return subtree
    if step.action == "identify" and isinstance(subtree, py_trees.composites.Sequence):
        searches = [c for c in subtree.children if isinstance(c, py_trees.decorators.FailureIsSuccess)]
        if searches:
            search = searches[0]
            index = subtree.children.index(search)
            subtree.replace_child(search, _decorate(step, search, ctx, settle=True))
            if step.duration is not None or step.until is not None:
                for report in subtree.children[index + 1 :]:
                    if isinstance(report, Report):
                        report.speak = True  # the search was cut short: say what it found
                    subtree.replace_child(
                        report,
                        py_trees.decorators.FailureIsSuccess(
                            name=ctx.unique(f"Say what was found ({report.name})"), child=report
                        ),
                    )
            return subtree
    return _decorate(step, subtree, ctx, settle=settle)


def _decorate(
    step: Step, node: py_trees.behaviour.Behaviour, ctx: BuildContext, *, settle: bool
) -> py_trees.behaviour.Behaviour:
    task = ctx.task
    if step.duration is not None and step.action != "wait":
        node = ForDuration(
            ctx.unique(f"For {step.duration:g} s"),
            child=node,
            ctx=task,
            duration=step.duration,
            settle=settle,
        )
    condition = step.until
    if condition is not None:
        what = {
            "event": condition.event,
            "person": condition.person or "",
            "item": condition.object or "",
            "place": condition.place or "",
        }
        if step.timeout is not None:
            unmet = make_condition("", ctx=task, **what).unmet()
            node = GiveUpAfter(
                ctx.unique(f"Give up after {step.timeout:g} s"),
                child=node,
                ctx=task,
                duration=step.timeout,
                reason=unmet,
            )
        return Until(ctx.unique(f"Until {condition.describe()}"), child=node, ctx=task, settle=settle, **what)
    if step.timeout is not None:
        node = GiveUpAfter(
            ctx.unique(f"Give up after {step.timeout:g} s"),
            child=node,
            ctx=task,
            duration=step.timeout,
            reason=f"{step.describe()} did not finish",
        )
    return node
