"""Compile parsed steps into one guarded py_trees subtree per command."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from types import MappingProxyType

import py_trees

from executive.errors import SaytreeError
from primitives.actions import Step
from primitives.behaviours.motion import MotionLeaf
from primitives.context import TaskContext
from trees import follow, grasp, identify, move, place, repeat, speak, wait
from trees.build import BuildContext
from trees.root import guard
from trees.time import bound

Factory = Callable[[Step, BuildContext], py_trees.behaviour.Behaviour]


def _repeat(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build a repeat: each repeated step compiled as a command's step is (profile, bounds)."""

    def compile_step(inner: Step) -> py_trees.behaviour.Behaviour:
        inherited = inner.with_(speed=inner.speed or step.speed, manner=inner.manner or step.manner)
        try:
            return _compile_step(inherited, ctx, settle=True)
        except SaytreeError as exc:
            problem = getattr(exc, "problem", str(exc))
        except KeyError as exc:
            problem = f"unknown name {exc}"
        raise StepError(f"repeated step ({inner.describe()}): {problem}")

    return repeat.make_subtree(step, ctx, compile_step)


FACTORIES: MappingProxyType[str, Factory] = MappingProxyType(
    {
        "move": move.make_subtree,
        "grasp": grasp.make_subtree,
        "place": place.make_subtree,
        "speak": speak.make_subtree,
        "identify": identify.make_subtree,
        "follow": follow.make_subtree,
        "wait": wait.make_subtree,
        "repeat": _repeat,
    }
)
"""One subtree factory a verb. ``stop``/``pause``/``resume``/``cancel`` are executive signals."""

DEFAULT_TIMEOUT = 600.0  # [s] of sim time a command may run beyond the time its steps ask for


class StepError(SaytreeError):
    """A step that cannot become a subtree (the compiler names the step)."""

    def __init__(self, problem: str) -> None:
        self.problem = problem
        super().__init__(problem)


class CompileError(SaytreeError):
    """Steps that cannot become a tree in the current world (named step and reason)."""

    def __init__(self, index: int, step: Step, problem: str) -> None:
        self.index = index
        self.step = step
        self.problem = problem
        super().__init__(f"step {index + 1} ({step.describe()}): {problem}")


def compile_steps(
    steps: Sequence[Step], ctx: TaskContext, *, name: str, timeout: float | None = None
) -> py_trees.behaviour.Behaviour:
    """Build the guarded subtree of one command: its steps in sequence, under the task guards.

    Args:
        steps: The command's steps, in order.
        ctx: The runtime handles.
        name: The command's node name ("cmd-3: go to the kitchen").
        timeout: Sim seconds the command may run; ``None``: the default (none for follow).

    Raises:
        CompileError: A step refers to something the world cannot provide now.
    """
    build = BuildContext.for_scene(
        ctx, {name, "saytree", "STOP requested?", "Brake to rest", "Idle: hold still"}
    )
    sequence = py_trees.composites.Sequence(name, memory=True)
    for index, step in enumerate(steps):
        try:
            # A step that ends on time or on a condition comes to rest before the next one starts.
            subtree = _compile_step(step, build, settle=index < len(steps) - 1)
            subtree.setup_with_descendants()  # leaves acquire their handles: a bad name fails here
        except SaytreeError as exc:
            raise CompileError(index, step, getattr(exc, "problem", str(exc))) from None
        sequence.add_child(subtree)
    if timeout is None:
        timeout = 0.0 if any(_endless(s) for s in steps) else DEFAULT_TIMEOUT + _time_asked(steps)
    return guard(sequence, ctx, timeout=timeout, exempt=build.exempt)


def _compile_step(step: Step, build: BuildContext, *, settle: bool) -> py_trees.behaviour.Behaviour:
    """Build one step's subtree: its factory's, its motions at its speed, under its own bounds."""
    factory = FACTORIES.get(step.action)
    if factory is None:
        raise StepError(f"{step.action!r} is not an action a subtree exists for")
    subtree = factory(step, build)
    if step.action != "repeat":  # a repeat's steps have theirs (its own speed is their default)
        for node in subtree.iterate():
            if isinstance(node, MotionLeaf):  # the step's speed and manner are its motions' limits
                node.set_profile(step.speed, step.manner)
    return bound(step, subtree, build, settle=settle)


def _endless(step: Step) -> bool:
    """Whether a step may run until it is stopped (following someone with no end given)."""
    if step.duration is not None or step.until is not None or step.timeout is not None:
        return False
    if step.action == "follow":
        return True
    return step.action == "repeat" and any(_endless(s) for s in step.steps or ())


def _time_asked(steps: Sequence[Step]) -> float:
    """Sim seconds the steps' own durations and timeouts may take, at most (repeats counted)."""
    total = 0.0
    for step in steps:
        asked = step.duration or 0.0
        if step.until is not None and step.timeout is not None:
            asked = max(asked, step.timeout)
        if step.action == "repeat":
            rounds = _time_asked(step.steps or ()) * (step.times or 1)
            asked = max(asked, rounds) if step.until is None else max(asked, step.timeout or 0.0)
        total += asked
    return total
