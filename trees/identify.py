"""``identify``: look for an object, a kind of object or a person; count or report it.

The search is a fallback over ever wider looks — what is in view now, a head scan left and
right (ending centred), then turning the base 60° at a time, less than the camera's field of
view, so nothing around is missed — and it stops as soon as the thing is seen.
Counting looks everywhere (every view accumulates) before answering; so do the questions about
what is somewhere (``query``: ``list`` and the superlatives), which look only at the piece of
furniture when the area is one (in view and a head scan, no turns of the base). A question about
a person (``query``: ``name``, ``pose``, ``gesture``) is a search: it finds them first. The
``pose``, ``gesture`` and ``clothes`` filters keep only the people the camera sees so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import py_trees

from primitives.actions import Step
from primitives.behaviours.motion import DriveRelative, DriveTo
from primitives.behaviours.perception import Detect, MoveHead, Report
from trees.build import BuildContext

HEAD_SCAN = (0.9, -0.9, 0.0)  # [rad] head pan angles of a scan, positive to the left; ends centred
BASE_TURN = 60.0  # [deg] each turn of the base after the head scan: under the camera's 70° view
BASE_TURNS = 5  # turns of the base: with the first heading, all the way round


def make_subtree(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build the search subtree for an identify step; the result goes to the task memory.

    A search (not a count, no area given) that finds nothing here goes on to the other rooms,
    nearest first (never a restricted one). Whatever the search finds, the report step says it
    (when asked to report) and fails the step if nothing was found.
    """
    task = ctx.task
    item = step.object or (step.person if step.person and step.person != "person" else "") or ""
    kind = "" if item else (step.type or ("person" if step.person == "person" else ""))
    query = step.query or ""
    if not item and not kind and query in SCENE_QUERIES:
        kind = "object"
    what = item or kind or "anything"
    area = step.area or ""
    look = Look(
        item=item,
        kind=kind,
        area=area,
        pose=step.pose or "",
        gesture=step.gesture or "",
        clothes=step.clothes or "",
        seen="",
    )
    root = py_trees.composites.Sequence(ctx.unique(f"Identify {what}"), memory=True)
    look = replace(look, seen=root.name)  # the blackboard key: one a step (node names are unique)
    if area:
        root.add_child(DriveTo(ctx.unique(f"Go to {area}"), ctx=task, target=area, mode="at"))
    if step.count or query in SCENE_QUERIES:
        verb = "Count" if step.count else "Look over"
        scan: py_trees.composites.Composite = py_trees.composites.Sequence(
            ctx.unique(f"{verb} {what}"), memory=True
        )
        surface = bool(area) and query in SCENE_QUERIES and ctx.scene.place(area).kind != "room"
        if surface:  # a piece of furniture: what the camera sees of it now, then a head scan
            scan.add_child(_detect(ctx, look, True, "in view"))
        for move, detect in _views(ctx, look, True, "", turns=not surface):
            scan.add_children([move, detect])
    else:
        scan = _search(ctx, look, ctx.unique(f"Search for {what}"), "")
        if not area:
            for room in _other_rooms(ctx):
                visit = py_trees.composites.Sequence(ctx.unique(f"Search the {room}"), memory=True)
                visit.add_children(
                    [
                        DriveTo(ctx.unique(f"Go to {room} to look"), ctx=task, target=room, mode="at"),
                        _search(ctx, look, ctx.unique(f"Look around the {room}"), room),
                    ]
                )
                scan.add_child(visit)
    root.add_children(
        [
            py_trees.decorators.FailureIsSuccess(name=ctx.unique(f"Searched for {what}"), child=scan),
            Report(
                ctx.unique(f"Report {what}"),
                ctx=task,
                item=item,
                kind=kind,
                count=bool(step.count),
                speak=bool(step.report or step.count or query),
                query=query,
                area=area,
                pose=look.pose,
                gesture=look.gesture,
                clothes=look.clothes,
                to=step.to or "",
                seen=look.seen,
            ),
        ]
    )
    if item:
        ctx.last_object = item
    return root


SCENE_QUERIES = ("list", "biggest", "smallest", "thinnest", "heaviest", "lightest")
"""Questions about what is in an area: every view is looked at before the answer."""


@dataclass(frozen=True)
class Look:
    """What each detection of the step looks for: an entity, or a type with the people filters."""

    item: str
    kind: str
    area: str
    pose: str
    gesture: str
    clothes: str
    seen: str  # the blackboard key the step's detections write to and its report reads


def _views(
    ctx: BuildContext, look: Look, accumulate: bool, where: str, *, turns: bool = True
) -> list[tuple[py_trees.behaviour.Behaviour, Detect]]:
    """Each look of a scan: a head pan or a turn of the base, then a detection."""
    task = ctx.task
    at = f" in the {where}" if where else ""
    views: list[tuple[py_trees.behaviour.Behaviour, Detect]] = []
    for i, pan in enumerate(HEAD_SCAN):
        move: py_trees.behaviour.Behaviour = MoveHead(
            ctx.unique(f"Head pan {math.degrees(pan):+.0f} deg{at}"), ctx=task, pan=pan, tilt=0.3
        )
        views.append((move, _detect(ctx, look, accumulate, f"view {i + 1}{at}")))
    for turn in range(BASE_TURNS if turns else 0):
        move = DriveRelative(ctx.unique(f"Turn to look ({turn + 1}){at}"), ctx=task, turn=BASE_TURN)
        views.append((move, _detect(ctx, look, accumulate, f"turn {turn + 1}{at}")))
    return views


def _search(ctx: BuildContext, look: Look, name: str, where: str) -> py_trees.composites.Selector:
    """A fallback over ever wider looks from where the robot stands; succeeds at the first sighting."""
    scan = py_trees.composites.Selector(name, memory=True)
    if where:
        look = replace(look, area="")  # another room: look around it all
    scan.add_child(_detect(ctx, look, False, f"in view in the {where}" if where else "in view"))
    for move, detect in _views(ctx, look, False, where):
        attempt = py_trees.composites.Sequence(ctx.unique(f"Look: {move.name}"), memory=True)
        attempt.add_children([move, detect])
        scan.add_child(attempt)
    return scan


def _other_rooms(ctx: BuildContext) -> list[str]:
    """The scene's other rooms the robot may enter, nearest first."""
    scene = ctx.scene
    state = ctx.task.robot.base_state()
    here = scene.room_at(state.x, state.y)
    rooms = [p for p in scene.places.values() if p.kind == "room" and not p.restricted and p.id != here]
    rooms.sort(key=lambda p: (p.pose[0] - state.x) ** 2 + (p.pose[1] - state.y) ** 2)
    return [p.id for p in rooms]


def _detect(ctx: BuildContext, look: Look, accumulate: bool, label: str) -> Detect:
    return Detect(
        ctx.unique(f"Detect {look.item or look.kind} ({label})"),
        ctx=ctx.task,
        item=look.item,
        kind=look.kind,
        area=look.area,
        accumulate=accumulate,
        pose=look.pose,
        gesture=look.gesture,
        clothes=look.clothes,
        seen=look.seen,
    )
