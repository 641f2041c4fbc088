"""Base paths go around furniture and never through a restricted room."""

from __future__ import annotations

import math

import pytest

from executive.testing import TreeTest
from primitives.motion import InvalidTargetError
from primitives.motion.planner import BASE_RADIUS, FloorPlan, floor_plan
from primitives.world import Scene


@pytest.fixture
def plan() -> FloorPlan:
    return floor_plan(Scene.builtin("home"))


def samples(start: tuple[float, float], points: list[tuple[float, float]], step: float = 0.02):
    here = start
    for there in points:
        n = max(1, math.ceil(math.dist(here, there) / step))
        for k in range(n + 1):
            yield (here[0] + (there[0] - here[0]) * k / n, here[1] + (there[1] - here[1]) * k / n)
        here = there


def test_a_free_straight_drive_stays_straight(plan: FloorPlan) -> None:
    assert plan.plan((1.8, 1.0), (2.0, 2.78)) == [(2.0, 2.78)]


@pytest.mark.parametrize("goal", [(7.03, 2.2), (0.6, 6.93), (5.0, 5.5), (7.03, 0.7), (0.77, 2.0)])
def test_paths_keep_clear_of_furniture_and_restricted_rooms(
    plan: FloorPlan, goal: tuple[float, float]
) -> None:
    points = plan.plan((1.8, 1.0), goal)
    assert points[-1] == goal
    scene = Scene.builtin("home")
    server = scene.place("server_room")
    for x, y in samples((1.8, 1.0), points):
        assert not server.contains_point(x, y)
        for place in scene.places.values():
            if place.kind == "furniture" and place.position is not None and place.size is not None:
                dx = max(abs(x - place.position[0]) - place.size[0] / 2, 0.0)
                dy = max(abs(y - place.position[1]) - place.size[1] / 2, 0.0)
                assert math.hypot(dx, dy) >= BASE_RADIUS - 1e-6, (x, y, place.id)


def test_a_goal_in_a_restricted_room_is_refused(plan: FloorPlan) -> None:
    with pytest.raises(InvalidTargetError, match="restricted"):
        plan.plan((1.8, 1.0), (7.0, 6.0))


def test_the_robot_drives_around_the_kitchen_table_to_the_counter() -> None:
    t = TreeTest("go to the counter")
    table = t.ex.scene.place("kitchen_table")
    assert table.position is not None and table.size is not None
    closest = math.inf
    while not t.handle.done:
        t.tick()
        b = t.ex.robot.base_state()
        dx = max(abs(b.x - table.position[0]) - table.size[0] / 2, 0.0)
        dy = max(abs(b.y - table.position[1]) - table.size[1] / 2, 0.0)
        closest = min(closest, math.hypot(dx, dy))
    assert t.handle.status == "succeeded", t.handle.messages
    assert closest >= BASE_RADIUS - 0.02
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


def test_paths_never_graze_a_restricted_room(plan: FloorPlan) -> None:
    scene = Scene.builtin("home")
    server = scene.place("server_room")
    assert server.bounds is not None
    x0, y0, x1, y1 = server.bounds
    start = (7.03, 2.2)  # at the kitchen counter, just south of the server room
    points = plan.plan(start, (4.3, 7.0))
    for x, y in samples(start, points):
        dx = max(x0 - x, 0.0, x - x1)
        dy = max(y0 - y, 0.0, y - y1)
        assert math.hypot(dx, dy) >= BASE_RADIUS - 1e-6, (x, y)


def test_the_quick_free_check_never_calls_a_blocked_point_free() -> None:
    import random

    from primitives.motion.planner import FloorPlan
    from primitives.world import Scene

    for name in ("home", "office"):
        plan = FloorPlan(Scene.builtin(name))
        rnd = random.Random(7)
        for _ in range(20000):
            x = rnd.uniform(plan.x0 - 0.5, plan.x0 + plan.nx * plan.resolution + 0.5)
            y = rnd.uniform(plan.y0 - 0.5, plan.y0 + plan.ny * plan.resolution + 0.5)
            if plan._surely_free(x, y):
                assert plan._footprint_inside(x, y)
                assert not any(
                    b.x0 < x < b.x1 and b.y0 < y < b.y1 for b in [*plan.restricted, *plan.obstacles]
                )
