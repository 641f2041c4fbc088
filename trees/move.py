"""``move``: drive to a place, a person or an object's place, or move relative to here."""

from __future__ import annotations

import py_trees

from primitives.actions import Step
from primitives.behaviours.motion import DriveMode, DriveRelative, DriveTo
from primitives.behaviours.people import EscortCheck
from primitives.behaviours.perception import Say
from trees.build import BuildContext


def make_subtree(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build the subtree for a move step.

    A named target drives to its standing pose (a person: 1 m short of them, facing them).
    ``direction``/``distance``/``turn`` drive relative to the robot. With ``escort``, the drive
    runs in parallel with a check that the person keeps up (the robot waits and asks them to
    follow when they fall behind).
    """
    task = ctx.task
    if step.target is None:
        direction = step.direction or "forward"
        label = _relative_label(step)
        return DriveRelative(
            ctx.unique(f"Drive {label}"),
            ctx=task,
            direction=direction,
            distance=float(step.distance or 0.0),
            away=step.away or "",
            turn=float(step.turn or 0.0),
        )
    kind = ctx.scene.kind_of(step.target)
    mode: DriveMode = "near" if kind == "person" else "at"
    drive = DriveTo(
        ctx.unique(f"Drive to {step.target}"),
        ctx=task,
        target=step.target,
        mode=mode,
        standoff=1.0,
        ignore=step.escort or "",
    )
    if not step.escort:
        return drive
    ctx.exempt = step.escort
    escort = EscortCheck(ctx.unique(f"{step.escort} keeps up"), ctx=task, person=step.escort)
    root = py_trees.composites.Sequence(ctx.unique(f"Escort {step.escort} to {step.target}"), memory=True)
    name = ctx.scene.person(step.escort).names[0].title()
    root.add_children(
        [
            Say(
                ctx.unique(f"Ask {step.escort} to follow"),
                ctx=task,
                text=f"Please follow me, {name}.",
                to=step.escort,
                escort="follow_me",
            ),
            py_trees.composites.Parallel(
                ctx.unique(f"Guide {step.escort}"),
                policy=py_trees.common.ParallelPolicy.SuccessOnOne(),  # the drive; the check never ends
                children=[drive, escort],
            ),
            Say(
                ctx.unique(f"Tell {step.escort} we arrived"),
                ctx=task,
                text=f"We are here, {name}.",
                to=step.escort,
                escort="arrived",
            ),
        ]
    )
    return root


def _relative_label(step: Step) -> str:
    if step.direction == "out":
        return "out to the nearest free floor"
    if step.direction == "away":
        return f"{step.distance or 0:g} m away from {step.away}"
    parts = []
    if step.distance:
        parts.append(f"{step.direction or 'forward'} {step.distance:g} m")
    elif step.direction in ("left", "right") and not step.turn:
        parts.append(step.direction)
    if step.turn:
        parts.append(f"turn {step.turn:+g} deg")
    return ", ".join(parts) or "nowhere"
