"""``follow``: keep a set distance behind a person until stopped or the person is lost."""

from __future__ import annotations

import py_trees

from primitives.actions import Step
from primitives.behaviours.motion import DriveTo, FollowPerson
from primitives.behaviours.people import NearbyPerson
from primitives.errors import SceneError
from trees.build import BuildContext

FOLLOW_DISTANCE = 1.0  # [m]
LOST_TIMEOUT = 5.0  # [s]


def make_subtree(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build the follow subtree: join the person, then keep up until stopped or they are lost."""
    person = step.person
    if person is None or ctx.scene.kind_of(person) != "person":
        raise SceneError(ctx.scene.source, "steps", f"follow needs a person, got {person!r}")
    ctx.exempt = person
    root = py_trees.composites.Sequence(ctx.unique(f"Go after {person}"), memory=True)
    root.add_children(
        [
            # In sight: follow at once. Out of sight (another room): join them first.
            py_trees.composites.Selector(
                ctx.unique(f"Find {person}"),
                memory=True,
                children=[
                    NearbyPerson(ctx.unique(f"{person} nearby?"), ctx=ctx.task, person=person),
                    DriveTo(
                        ctx.unique(f"Join {person}"),
                        ctx=ctx.task,
                        target=person,
                        mode="near",
                        standoff=FOLLOW_DISTANCE,
                    ),
                ],
            ),
            FollowPerson(
                ctx.unique(f"Follow {person}"),
                ctx=ctx.task,
                person=person,
                distance=FOLLOW_DISTANCE,
                lost_timeout=LOST_TIMEOUT,
                until=step.target or "",
            ),
        ]
    )
    return root
