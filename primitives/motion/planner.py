"""Base path planning on the floor plan: around furniture, never through a restricted room.

The free space is the union of the scene's rooms that are not restricted, minus every piece of
furniture's footprint grown by the base's radius. A straight drive is kept when it is free;
otherwise A* on an occupancy grid finds a path, which is shortened to the fewest straight
segments that stay free (line of sight between kept waypoints). Each segment is then driven
turn–drive–turn by :class:`~primitives.motion.BaseMotion`.

People standing somewhere are kept at a distance when a path around them exists; they move,
so otherwise the path ignores them and the human-proximity guard slows and halts the robot.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from primitives.motion.errors import InvalidTargetError
from primitives.world import Scene

BASE_RADIUS = 0.28  # [m] footprint radius of the mobile base, plus a little margin
RESOLUTION = 0.1  # [m] occupancy grid cell size (the final legs go to exact points)
PERSON_CLEARANCE = 0.9  # [m] base centre to a standing person, when a path around them exists


@dataclass(frozen=True)
class _Box:
    x0: float
    y0: float
    x1: float
    y1: float
    what: str = ""  # the place it is (for "the kitchen table is in the way")

    def contains(self, x: float, y: float) -> bool:
        return self.x0 <= x <= self.x1 and self.y0 <= y <= self.y1


class FloorPlan:
    """Where the base may drive in a scene, and paths through it.

    Args:
        scene: The scene (its places; objects and people do not matter).
        radius: Base radius [m] furniture footprints are grown by.
        resolution: Grid cell size [m].
    """

    def __init__(self, scene: Scene, *, radius: float = BASE_RADIUS, resolution: float = RESOLUTION) -> None:
        rooms = [p for p in scene.places.values() if p.kind == "room" and p.bounds is not None]
        self.rooms = [_Box(*p.bounds, what=p.id) for p in rooms if not p.restricted]  # type: ignore[misc]
        self.restricted_rooms = [_Box(*p.bounds, what=p.id) for p in rooms if p.restricted]  # type: ignore[misc]
        # The base must not even overlap a restricted room: grow them by its radius too.
        self.restricted = [
            _Box(b.x0 - radius, b.y0 - radius, b.x1 + radius, b.y1 + radius, b.what)
            for b in self.restricted_rooms
        ]
        self.obstacles = [
            _Box(
                p.position[0] - p.size[0] / 2 - radius,
                p.position[1] - p.size[1] / 2 - radius,
                p.position[0] + p.size[0] / 2 + radius,
                p.position[1] + p.size[1] / 2 + radius,
                p.id,
            )
            for p in scene.places.values()
            if p.kind == "furniture" and p.position is not None and p.size is not None
        ]
        self.resolution = resolution
        self._radius = radius
        self._footprint = [
            (radius * math.cos(k * math.pi / 4), radius * math.sin(k * math.pi / 4)) for k in range(8)
        ]
        if self.rooms:
            self.x0 = min(b.x0 for b in self.rooms)
            self.y0 = min(b.y0 for b in self.rooms)
            x1 = max(b.x1 for b in self.rooms)
            y1 = max(b.y1 for b in self.rooms)
        else:
            self.x0 = self.y0 = x1 = y1 = 0.0
        self.nx = max(1, math.ceil((x1 - self.x0) / resolution) + 1)
        self.ny = max(1, math.ceil((y1 - self.y0) / resolution) + 1)
        xs = self.x0 + np.arange(self.nx) * resolution
        ys = self.y0 + np.arange(self.ny) * resolution
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        free = np.zeros((self.nx, self.ny), dtype=bool)
        for b in self.rooms:
            free |= (gx >= b.x0) & (gx <= b.x1) & (gy >= b.y0) & (gy <= b.y1)
        allowed = free.copy()
        for b in self.restricted_rooms:
            allowed &= ~((gx >= b.x0) & (gx <= b.x1) & (gy >= b.y0) & (gy <= b.y1))
        self.allowed = allowed  # where the base centre may be at all (rooms, not restricted ones)
        for b in [*self.restricted, *self.obstacles]:
            free &= ~((gx > b.x0) & (gx < b.x1) & (gy > b.y0) & (gy < b.y1))
        self.free = free
        # Cells around which every point is surely free, whole footprint inside the plan included:
        # a cell and its 8 neighbours free, their footprints (grown by half a cell) inside rooms.
        # Checks of points there need no geometry; everything else is checked exactly.
        reach = radius + resolution
        inside = np.ones_like(free)
        for k in range(16):
            angle = k * math.pi / 8
            px, py = gx + reach * math.cos(angle), gy + reach * math.sin(angle)
            inside &= (
                np.logical_or.reduce(
                    [(px >= b.x0) & (px <= b.x1) & (py >= b.y0) & (py <= b.y1) for b in self.rooms]
                )
                if self.rooms
                else inside
            )
        sure = free & inside
        padded = np.pad(sure, 1, constant_values=False)
        for di in (0, 1, 2):
            for dj in (0, 1, 2):
                sure = sure & padded[di : di + self.nx, dj : dj + self.ny]
        self._sure = sure
        self._free_points = np.argwhere(free)

    def allowed_at(self, x: float, y: float) -> bool:
        """Whether the base centre may be at a floor point: in a room, not in a restricted one."""
        if not self.rooms:
            return True
        return any(b.contains(x, y) for b in self.rooms) and not any(
            b.contains(x, y) for b in self.restricted_rooms
        )

    def depth(self, x: float, y: float) -> float:
        """How far [m] the base centre is from where it may be (0 inside the allowed floor)."""
        if self.allowed_at(x, y):
            return 0.0
        cells = np.argwhere(self.allowed)
        if cells.size == 0:
            return math.inf
        px = self.x0 + cells[:, 0] * self.resolution
        py = self.y0 + cells[:, 1] * self.resolution
        return float(np.sqrt(np.min((px - x) ** 2 + (py - y) ** 2)))

    def blocker(
        self, x: float, y: float, people: Sequence[tuple[str, tuple[float, float]]] = ()
    ) -> str | None:
        """What keeps the base from standing at a point: a person, a restricted room, furniture, the walls."""
        for who, (px, py) in people:
            if math.hypot(x - px, y - py) < PERSON_CLEARANCE:
                return who
        if not self.rooms or self._surely_free(x, y):
            return None
        for b in self.restricted:
            if b.x0 < x < b.x1 and b.y0 < y < b.y1:
                return f"the restricted {b.what.replace('_', ' ')}"
        if not self._footprint_inside(x, y):
            return "the edge of the floor plan"  # the outer walls: the whole footprint stays inside
        for b in self.obstacles:
            if b.x0 < x < b.x1 and b.y0 < y < b.y1:
                return f"the {b.what.replace('_', ' ')}"
        return None

    def clip(
        self,
        start: tuple[float, float],
        goal: tuple[float, float],
        people: Sequence[tuple[str, tuple[float, float]]] = (),
    ) -> tuple[tuple[float, float], str | None]:
        """The farthest point towards ``goal`` along the straight line that the base may reach.

        Returns:
            The point, and what stopped the line short of the goal (``None`` when it reaches it).
            From a start that is not free (in a restricted room, off the plan, brushing a table)
            the line may cross what is not free until it reaches free floor: the way out.
        """
        length = math.dist(start, goal)
        n = max(1, math.ceil(length / (self.resolution / 4)))
        leaving = self.blocker(*start, people) is not None
        depth = self._penetration(start, people) if leaving else 0.0
        last = start
        why: str | None = None
        for k in range(1, n + 1):
            point = (start[0] + (goal[0] - start[0]) * k / n, start[1] + (goal[1] - start[1]) * k / n)
            blocked = self.blocker(*point, people)
            if blocked is None:
                leaving = False
                last = point
                continue
            if leaving:
                deeper = self._penetration(point, people)
                if deeper <= depth + 1e-9:  # on the way out: never deeper in, never closer to anyone
                    depth = deeper
                    continue
            why = blocked
            break
        else:
            if leaving:  # never reached free floor: no way out along this line
                return start, self.blocker(*start, people)
        return last, why

    def _penetration(
        self, p: tuple[float, float], people: Sequence[tuple[str, tuple[float, float]]]
    ) -> float:
        """How deep a point is in what is not free: into people's clearance, rooms, furniture [m]."""
        x, y = p
        total = sum(max(0.0, PERSON_CLEARANCE - math.hypot(x - px, y - py)) for _, (px, py) in people)
        total += self.depth(x, y)
        for b in [*self.restricted, *self.obstacles]:
            if b.x0 < x < b.x1 and b.y0 < y < b.y1:
                total += min(x - b.x0, b.x1 - x, y - b.y0, b.y1 - y)
        return total

    def nearest_free(self, x: float, y: float) -> tuple[float, float] | None:
        """The free floor point nearest to ``(x, y)`` (``None`` when there is none)."""
        if self._free_points.size == 0:
            return None
        px = self.x0 + self._free_points[:, 0] * self.resolution
        py = self.y0 + self._free_points[:, 1] * self.resolution
        k = int(np.argmin((px - x) ** 2 + (py - y) ** 2))
        return (float(px[k]), float(py[k]))

    def is_free(self, x: float, y: float, people: Sequence[tuple[float, float]] = ()) -> bool:
        """Whether the base may stand at a floor point (keeping ``PERSON_CLEARANCE`` from people)."""
        if any(math.hypot(x - px, y - py) < PERSON_CLEARANCE for px, py in people):
            return False
        if not self.rooms or self._surely_free(x, y):
            return True
        if not any(b.contains(x, y) for b in self.rooms):
            return False
        inside = [*self.restricted, *self.obstacles]
        return not any(b.x0 < x < b.x1 and b.y0 < y < b.y1 for b in inside)

    def segment_free(
        self, a: tuple[float, float], b: tuple[float, float], people: Sequence[tuple[float, float]] = ()
    ) -> bool:
        """Whether the straight drive from ``a`` to ``b`` stays free (checked every half cell)."""
        n = max(1, math.ceil(math.dist(a, b) / (self.resolution / 2)))
        return all(
            self.is_free(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n, people)
            for k in range(n + 1)
        )

    def plan(
        self,
        start: tuple[float, float],
        goal: tuple[float, float],
        people: Sequence[tuple[float, float]] = (),
    ) -> list[tuple[float, float]]:
        """Waypoints from ``start`` to ``goal`` (the goal last; the start not included).

        People standing around are avoided (``PERSON_CLEARANCE``) when a path around them exists;
        when none does, the path ignores them and the proximity guard slows or halts the robot.
        People at the start or the goal are never in the way. A start or goal that is itself
        not free (the robot already brushing a table) is joined to the nearest free cell.

        Raises:
            InvalidTargetError: No free path exists, or the goal is in a restricted room.
        """
        if any(b.contains(*goal) for b in self.restricted_rooms):
            raise InvalidTargetError("base goal", f"({goal[0]:.2f}, {goal[1]:.2f}) is in a restricted room")
        around = [
            p
            for p in people
            if math.dist(p, start) > PERSON_CLEARANCE and math.dist(p, goal) > PERSON_CLEARANCE
        ]
        if not self.rooms:
            return [goal]
        for obstacles in [around, []] if around else [[]]:
            if self.segment_free(start, goal, obstacles):
                return [goal]
            free = self._free_with(obstacles)
            cells = self._astar(
                self._nearest_free(self._cell(start), free), self._nearest_free(self._cell(goal), free), free
            )
            if cells is not None:
                points = [start, *(self._point(c) for c in cells[1:-1]), goal]
                return self._shortcut(points, obstacles)[1:]
        raise InvalidTargetError(
            "base goal",
            f"no free path from ({start[0]:.2f}, {start[1]:.2f}) to ({goal[0]:.2f}, {goal[1]:.2f})",
        )

    # ----------------------------------------------------------------------------- internals

    def _footprint_inside(self, x: float, y: float) -> bool:
        """Whether the base's whole footprint at ``(x, y)`` is on the rooms' floor."""
        r = self._radius
        if any(b.x0 + r <= x <= b.x1 - r and b.y0 + r <= y <= b.y1 - r for b in self.rooms):
            return True  # well inside one room
        return all(any(b.contains(x + dx, y + dy) for b in self.rooms) for dx, dy in self._footprint)

    def _surely_free(self, x: float, y: float) -> bool:
        i = round((x - self.x0) / self.resolution)
        j = round((y - self.y0) / self.resolution)
        return 0 <= i < self.nx and 0 <= j < self.ny and bool(self._sure[i, j])

    def _cell(self, p: tuple[float, float]) -> tuple[int, int]:
        i = round((p[0] - self.x0) / self.resolution)
        j = round((p[1] - self.y0) / self.resolution)
        return (min(max(i, 0), self.nx - 1), min(max(j, 0), self.ny - 1))

    def _point(self, c: tuple[int, int]) -> tuple[float, float]:
        return (self.x0 + c[0] * self.resolution, self.y0 + c[1] * self.resolution)

    def _free_with(self, people: Sequence[tuple[float, float]]) -> npt.NDArray[np.bool_]:
        if not people:
            return self.free
        xs = self.x0 + np.arange(self.nx) * self.resolution
        ys = self.y0 + np.arange(self.ny) * self.resolution
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        free = self.free.copy()
        for px, py in people:
            free &= (gx - px) ** 2 + (gy - py) ** 2 >= PERSON_CLEARANCE**2
        return free

    def _nearest_free(self, c: tuple[int, int], free: npt.NDArray[np.bool_]) -> tuple[int, int]:
        if free[c]:
            return c
        idx = np.argwhere(free)
        if idx.size == 0:
            return c
        d = (idx[:, 0] - c[0]) ** 2 + (idx[:, 1] - c[1]) ** 2
        i, j = idx[int(np.argmin(d))]
        return (int(i), int(j))

    def _astar(
        self, s: tuple[int, int], g: tuple[int, int], free: npt.NDArray[np.bool_]
    ) -> list[tuple[int, int]] | None:
        steps = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0)] + [
            (dx, dy, math.sqrt(2)) for dx in (-1, 1) for dy in (-1, 1)
        ]
        came: dict[tuple[int, int], tuple[int, int]] = {}
        cost = {s: 0.0}
        frontier = [(math.dist(s, g), s)]
        while frontier:
            _, c = heapq.heappop(frontier)
            if c == g:
                path = [c]
                while c in came:
                    c = came[c]
                    path.append(c)
                return path[::-1]
            for dx, dy, w in steps:
                n = (c[0] + dx, c[1] + dy)
                if not (0 <= n[0] < self.nx and 0 <= n[1] < self.ny) or not free[n]:
                    continue
                new = cost[c] + w
                if new < cost.get(n, math.inf):
                    cost[n] = new
                    came[n] = c
                    heapq.heappush(frontier, (new + math.dist(n, g), n))
        return None

    def _shortcut(
        self, points: list[tuple[float, float]], people: Sequence[tuple[float, float]]
    ) -> list[tuple[float, float]]:
        """Keep the fewest waypoints whose straight segments stay free."""
        out = [points[0]]
        i = 0
        while i < len(points) - 1:
            j = len(points) - 1
            while j > i + 1 and not self.segment_free(points[i], points[j], people):
                j -= 1
            out.append(points[j])
            i = j
        return out


_PLANS: dict[tuple[object, ...], FloorPlan] = {}


def floor_plan(scene: Scene) -> FloorPlan:
    """The scene's floor plan, built once per layout of its places (furniture does not move)."""
    key = tuple(
        (p.id, p.kind, p.restricted, p.bounds, p.position, p.size)
        for p in sorted(scene.places.values(), key=lambda p: p.id)
    )
    plan = _PLANS.get(key)
    if plan is None:
        if len(_PLANS) > 16:
            _PLANS.clear()
        plan = _PLANS[key] = FloorPlan(scene)
    return plan
