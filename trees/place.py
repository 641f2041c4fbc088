"""``place``: fetch the object if needed, go to the target, put it down (or hand it over)."""

from __future__ import annotations

import math

import py_trees

from primitives.actions import Step
from primitives.behaviours.manipulation import CheckReleased, OpenGripper, WaitForPerson
from primitives.behaviours.motion import DriveRelative, DriveTo, LookAt, MovePosture, Reach
from primitives.errors import SceneError
from trees import grasp
from trees.build import BuildContext


def make_subtree(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build the subtree that puts ``step.object`` on/in ``step.target``.

    With no object, the step places what the robot holds (the only held object). With no
    target, the robot puts the object down on the surface it stands at, or hands it over when
    the target is a person (``operator`` is the person speaking). ``relation: near`` puts it on
    the surface nearest the target, at the free spot closest to it. The free spot on a surface is
    chosen when the drive starts, from the live world, so earlier steps of the same command are
    taken into account.

    Raises:
        SceneError: Nothing to place, or the target cannot take objects.
    """
    scene = ctx.scene
    item = step.object or _only_held(ctx)
    target = step.target or _surface_here(ctx)
    task = ctx.task
    root = py_trees.composites.Sequence(
        ctx.unique(f"Place {item} {step.relation or 'on'} {target}"), memory=True
    )
    side = ctx.side_holding(item)
    if side is None:
        root.add_child(grasp.make_subtree(Step(action="grasp", object=item), ctx))
        side = ctx.side_holding(item)
        assert side is not None  # the grasp subtree just put it in a hand
    kind = scene.kind_of(target)
    if kind == "person":
        ctx.exempt = target
        root.add_children(
            [
                DriveTo(ctx.unique(f"Go to {target}"), ctx=task, target=target, mode="near", standoff=0.9),
                LookAt(ctx.unique(f"Look at {target}"), ctx=task, target=target),
                MovePosture(
                    ctx.unique(f"Hold out {item}"), ctx=task, posture=f"handover_{side}", group=f"{side}_arm"
                ),
                WaitForPerson(ctx.unique(f"Wait for {target}"), ctx=task, person=target, side=side),
                OpenGripper(ctx.unique(f"Let go of {item}"), ctx=task, side=side),
                CheckReleased(
                    ctx.unique(f"{target} has {item}?"), ctx=task, side=side, item=item, target=target
                ),
                MovePosture(
                    ctx.unique(f"Arm home ({side})"), ctx=task, posture="home", group=f"{side}_arm_torso"
                ),
            ]
        )
    else:
        near = target if step.relation == "near" else ""
        surface = _surface_near(ctx, target) if near else _surface_for(ctx, target)
        root.add_children(
            [
                DriveTo(
                    ctx.unique(f"Approach {surface}"),
                    ctx=task,
                    target=surface,
                    mode="place",
                    side=side,
                    item=item,
                    near=near,
                ),
                LookAt(ctx.unique(f"Look at {surface}"), ctx=task, target=surface),
                Reach(
                    ctx.unique(f"Above {surface}"),
                    ctx=task,
                    side=side,
                    stage="above",
                    item=item,
                    target=surface,
                    near=near,
                ),
                Reach(
                    ctx.unique(f"Lower {item}"),
                    ctx=task,
                    side=side,
                    stage="place",
                    item=item,
                    target=surface,
                    near=near,
                ),
                OpenGripper(ctx.unique(f"Release {item}"), ctx=task, side=side),
                CheckReleased(
                    ctx.unique(f"{item} on {surface}?"), ctx=task, side=side, item=item, target=surface
                ),
                Reach(ctx.unique(f"Retreat from {item}"), ctx=task, side=side, stage="retreat", item=item),
                MovePosture(
                    ctx.unique(f"Arm home ({side})"), ctx=task, posture="home", group=f"{side}_arm_torso"
                ),
                DriveRelative(ctx.unique("Step back"), ctx=task, direction="backward", distance=0.15),
            ]
        )
    ctx.holding.pop(side, None)
    ctx.last_object = item
    return root


def _only_held(ctx: BuildContext) -> str:
    held = [item for item in ctx.holding.values() if item]
    if len(held) == 1:
        return held[0]
    problem = "the robot holds nothing to put down" if not held else f"which one: {' or '.join(held)}?"
    raise SceneError(ctx.scene.source, "steps", problem)


def _surface_here(ctx: BuildContext) -> str:
    """The supporting surface whose standing pose is nearest the robot now."""
    state = ctx.task.robot.base_state()
    surfaces = [p for p in ctx.scene.places.values() if p.supports]
    if not surfaces:
        raise SceneError(ctx.scene.source, "places", "no surface to put things on")
    best = min(surfaces, key=lambda p: (p.pose[0] - state.x) ** 2 + (p.pose[1] - state.y) ** 2)
    return best.id


def _surface_near(ctx: BuildContext, target: str) -> str:
    """The supporting surface to put something on next to a target (an object, a place)."""
    scene = ctx.scene
    if scene.kind_of(target) == "object":
        support = scene.support_of(target)
        if support is None:
            raise SceneError(scene.source, "steps", f"{target} is not standing anywhere")
        if support.supports:
            return support.id
        target = support.id
    place = scene.place(target)
    if place.supports:
        return place.id
    here = place.position[:2] if place.position is not None else place.pose[:2]
    room = scene.room_of(place.id)
    surfaces = [
        p
        for p in scene.places.values()
        if p.supports and p.position is not None and (room is None or scene.room_of(p.id) == room)
    ]
    if not surfaces:
        raise SceneError(scene.source, "steps", f"nothing to put things on near {target}")
    assert all(p.position is not None for p in surfaces)
    best = min(surfaces, key=lambda p: math.dist(p.position[:2], here))  # type: ignore[index]
    return best.id


def _surface_for(ctx: BuildContext, target: str) -> str:
    """Resolve a place target: a room means its first surface; a container object stays itself."""
    scene = ctx.scene
    kind = scene.kind_of(target)
    if kind == "object":
        holder = scene.obj(target)
        if not holder.contains:
            raise SceneError(scene.source, "steps", f"{target} cannot hold other objects")
        if scene.support_of(target) is None:
            raise SceneError(scene.source, "steps", f"{target} is not standing anywhere")
        return target
    place = scene.place(target)
    if place.supports or place.contains:
        return place.id
    inside = [p for p in scene.places.values() if p.room == place.id and p.supports]
    if not inside:
        raise SceneError(scene.source, "steps", f"{target} has nothing to put things on")
    return inside[0].id
