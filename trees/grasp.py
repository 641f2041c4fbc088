"""``grasp``: walk to the object, look at it, reach, close the hand, verify, lift, carry."""

from __future__ import annotations

import py_trees

from primitives.actions import Step
from primitives.behaviours.manipulation import CheckHolding, CloseGripper, OpenGripper
from primitives.behaviours.motion import DriveTo, LookAt, MovePosture, Reach
from primitives.behaviours.perception import Detect
from primitives.errors import SceneError
from primitives.geometry import choose_side
from trees.build import BuildContext


def make_subtree(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build the subtree that picks up ``step.object``.

    The arm is chosen now from where the object is and which hand is free; the grasp itself is
    solved by IK when the reach starts, from wherever the robot then stands.

    Raises:
        SceneError: The object does not exist, or both hands will be full.
    """
    item = step.object
    if item is None:
        raise SceneError(ctx.scene.source, "steps", "grasp needs an object")
    obj = ctx.scene.obj(item)
    held_in = ctx.side_holding(item)
    if held_in is not None:
        ctx.last_object = item
        return CheckHolding(ctx.unique(f"Already holding {item}"), ctx=ctx.task, side=held_in, item=item)
    place = ctx.scene.support_of(item)
    if place is None:
        raise SceneError(ctx.scene.source, "steps", f"{item} is not on anything the robot can reach")
    if all(ctx.holding.get(side) for side in ("left", "right")):
        raise SceneError(ctx.scene.source, "steps", f"both hands are full: cannot pick up {item}")
    side = choose_side(ctx.scene, place, obj.position, ctx.holding)
    task = ctx.task
    root = py_trees.composites.Sequence(ctx.unique(f"Grasp {item}"), memory=True)
    root.add_children(
        [
            DriveTo(ctx.unique(f"Approach {item}"), ctx=task, target=item, mode="grasp", side=side),
            LookAt(ctx.unique(f"Look at {item}"), ctx=task, target=item),
            Detect(ctx.unique(f"See {item}"), ctx=task, item=item),
            OpenGripper(ctx.unique(f"Open {side} gripper"), ctx=task, side=side),
            Reach(ctx.unique(f"Pre-grasp {item}"), ctx=task, side=side, stage="pregrasp", item=item),
            Reach(ctx.unique(f"Reach {item}"), ctx=task, side=side, stage="grasp", item=item),
            CloseGripper(ctx.unique(f"Close {side} gripper"), ctx=task, side=side),
            CheckHolding(ctx.unique(f"Holding {item}?"), ctx=task, side=side, item=item),
            Reach(ctx.unique(f"Lift {item}"), ctx=task, side=side, stage="lift", item=item),
            MovePosture(ctx.unique(f"Carry {item}"), ctx=task, posture="carry", group=f"{side}_arm"),
        ]
    )
    ctx.holding[side] = item
    ctx.last_object = item
    return root
