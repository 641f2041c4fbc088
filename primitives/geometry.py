"""Task geometry on the floor plan: where to stand, where to put things, who is how close.

Pure functions of the scene and the robot's pose, so that every leaf that needs the same answer
(the base drive and the arm reach of one place step) computes the same one.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping

import numpy as np

from primitives.actions import Side
from primitives.world import Place, Scene, SceneObject, resting_position, surface_top

REACH_OFFSET = 0.22  # [m] lateral offset of a tool from the base centreline in the pre-grasp posture
EDGE_MARGIN = 0.06  # [m] keep placed objects this far inside a surface's edge
CLEARANCE = 0.03  # [m] free gap kept between placed objects
NEAR_EDGE_SETBACK = 0.04  # [m] preferred gap between a placed object and the edge margin


def world_to_base(pose: tuple[float, float, float], point: Iterable[float]) -> np.ndarray:
    """Express a world point in the base frame of a robot standing at ``pose`` (x, y, yaw)."""
    p = np.asarray(list(point), dtype=float)
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = p[0] - x, p[1] - y
    out = np.array([c * dx + s * dy, -s * dx + c * dy, 0.0])
    if p.shape[0] > 2:
        out[2] = p[2]
    return out


def stand_pose_facing(place: Place, point: Iterable[float], side: str) -> tuple[float, float, float]:
    """Where to stand at a place so that ``point`` lies in front of the ``side`` arm.

    The robot keeps the place's standing yaw and distance to the furniture and slides along the
    furniture's edge, within the furniture's extent, until the point is straight ahead of the
    chosen tool (``REACH_OFFSET`` to that side of the centreline).
    """
    x, y, yaw = place.pose
    local = world_to_base(place.pose, point)
    lateral = local[1] - (REACH_OFFSET if side == "left" else -REACH_OFFSET)
    if place.size is not None:
        # Extent of the furniture along the robot's lateral axis (size is given in world x/y).
        extent = abs(math.sin(yaw)) * place.size[0] + abs(math.cos(yaw)) * place.size[1]
        limit = max(0.0, extent / 2 - 0.1)
        lateral = max(-limit, min(limit, lateral))
    return (x - math.sin(yaw) * lateral, y + math.cos(yaw) * lateral, yaw)


def choose_side(scene: Scene, place: Place, point: Iterable[float], holding: Mapping[str, str]) -> Side:
    """Pick the arm for a point at a place: the free arm, preferring the side the point is on."""
    local = world_to_base(place.pose, point)
    preferred: Side = "left" if local[1] >= 0 else "right"
    other: Side = "right" if preferred == "left" else "left"
    if holding.get(preferred) is None:
        return preferred
    if holding.get(other) is None:
        return other
    return preferred


def person_standoff_pose(
    robot_pose: tuple[float, float, float], person_xy: tuple[float, float], standoff: float
) -> tuple[float, float, float]:
    """A pose ``standoff`` metres short of a person on the line from the robot, facing them."""
    dx, dy = person_xy[0] - robot_pose[0], person_xy[1] - robot_pose[1]
    dist = math.hypot(dx, dy)
    if dist < 1e-6:
        return robot_pose
    yaw = math.atan2(dy, dx)
    if dist <= standoff:
        return (robot_pose[0], robot_pose[1], yaw)
    k = (dist - standoff) / dist
    return (robot_pose[0] + k * dx, robot_pose[1] + k * dy, yaw)


def free_spot(
    scene: Scene,
    place: Place,
    obj: SceneObject,
    relation: str = "on",
    near: tuple[float, float] | None = None,
) -> tuple[float, float, float]:
    """Choose where to put ``obj`` on (or in) a place: a free spot near the robot's side.

    Candidates are laid on a grid over the surface (inside ``EDGE_MARGIN``), ordered by how close
    they are to a line just inside the near edge (the robot stands facing it) and to the
    standing pose's centreline — or, given ``near`` (a floor point), by how close they are to
    it; the first that clears every other object on the surface by ``CLEARANCE`` wins.
    Containers take the object at their centre.

    Returns:
        The object's centre in the world, x, y, z [m].

    Raises:
        ValueError: The place has no free spot large enough.
    """
    if relation == "in" and place.contains:
        return resting_position(place, "in", obj.size)
    if place.position is None or place.size is None:
        return resting_position(place, relation, obj.size)
    cx, cy, _ = place.position
    sx, sy = place.size
    half = max(obj.size[0], obj.size[1]) / 2
    others = [o for o in scene.objects_at(place.id) if o.id != obj.id]
    step = 0.05
    centre = world_to_base(place.pose, (cx, cy))
    yaw = place.pose[2]
    depth = abs(math.cos(yaw)) * sx + abs(math.sin(yaw)) * sy  # extent along the standing direction
    preferred = centre[0] - depth / 2 + EDGE_MARGIN + half + NEAR_EDGE_SETBACK
    candidates = []
    nx = max(1, int((sx - 2 * (EDGE_MARGIN + half)) / step) + 1)
    ny = max(1, int((sy - 2 * (EDGE_MARGIN + half)) / step) + 1)
    for i in range(nx):
        for j in range(ny):
            x = cx - sx / 2 + EDGE_MARGIN + half + i * step if nx > 1 else cx
            y = cy - sy / 2 + EDGE_MARGIN + half + j * step if ny > 1 else cy
            local = world_to_base(place.pose, (x, y))
            # Prefer just inside the near edge (what the arm reaches best, low surfaces too),
            # close to the centreline.
            cost = abs(local[0] - preferred) + 0.5 * abs(local[1])
            if near is not None:
                cost = math.hypot(x - near[0], y - near[1]) + 0.1 * cost
            candidates.append((cost, x, y))
    candidates.sort()
    for _, x, y in candidates:
        if all(_clear(x, y, half, o) for o in others):
            return (x, y, surface_top(place) + obj.size[2] / 2)
    raise ValueError(f"no free spot for {obj.id} on {place.id}")


def place_point(scene: Scene, target: str, obj: SceneObject, near: str = "") -> tuple[float, float, float]:
    """Where ``obj``'s centre goes when put on or in ``target`` (a place or a container object).

    Into a container (a bowl, a sink) the hand lets go just above the rim, over its centre.
    ``near`` names an entity the spot should be next to ("put it next to the bottle").
    """
    if scene.kind_of(target) == "object":
        holder = scene.obj(target)
        rim = holder.position[2] + holder.size[2] / 2
        return (holder.position[0], holder.position[1], rim + 0.02 + obj.size[2] / 2)
    place = scene.place(target)
    if place.contains and not place.supports:
        # Into a sink or a box: let go above the rim, over the middle; it drops in.
        x, y = (place.position[0], place.position[1]) if place.position is not None else place.pose[:2]
        return (x, y, surface_top(place) + 0.02 + obj.size[2] / 2)
    near_xy = None
    if near:
        kind = scene.kind_of(near)
        if kind == "object":
            near_xy = scene.obj(near).position[:2]
        elif kind == "person":
            near_xy = scene.person(near).position
        elif kind == "place":
            other = scene.place(near)
            near_xy = other.position[:2] if other.position is not None else other.pose[:2]
    return free_spot(scene, place, obj, "on", near_xy)


def support_place(scene: Scene, target: str) -> Place:
    """The piece of furniture to stand at for a target (a place, or an object on one)."""
    if scene.kind_of(target) == "object":
        place = scene.support_of(target)
        if place is None:
            raise ValueError(f"{target} is not standing anywhere")
        return place
    return scene.place(target)


def _clear(x: float, y: float, half: float, other: SceneObject) -> bool:
    other_half = max(other.size[0], other.size[1]) / 2
    return math.hypot(x - other.position[0], y - other.position[1]) >= half + other_half + CLEARANCE


def nearest_person_distance(
    scene: Scene, points: Iterable[Iterable[float]], *, skip: Collection[str] = ()
) -> tuple[float, str | None]:
    """Smallest floor distance from any person (operator included) to any of the points.

    Args:
        scene: The live world.
        points: World points of the robot (base centre, tool centre points) [m].
        skip: Person ids to ignore (the one being handed an object or escorted).

    Returns:
        The distance [m] and who it is (``inf``, ``None`` with nobody around).
    """
    pts = [tuple(p)[:2] for p in points]
    best, who = math.inf, None
    for person in scene.all_people():
        if person.id in skip:
            continue
        for px, py in pts:
            d = math.hypot(person.position[0] - px, person.position[1] - py)
            if d < best:
                best, who = d, person.id
    return best, who
