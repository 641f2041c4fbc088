"""Grounding and room look-ups scale with the scene, and answer exactly as the pairwise checks do.

The scene here is generated: a grid of rooms, furniture in each, hundreds of objects (some in
bowls, some held), people. Counts of the work done (distance checks, room tests) stand in for
time, which a shared machine cannot measure reliably.
"""

from __future__ import annotations

import math
import random
from typing import Any

import pytest

from executive.language import CommandParser
from executive.language.grounding import Discourse, Grounder
from executive.language.pipeline import shared_pipeline
from primitives.world import Place, Scene

SIDE = 4.0  # [m] of a room
TYPES = ("cup", "bowl", "book", "bottle")


def generated_scene(columns: int = 6, objects: int = 600, people: int = 30, seed: int = 7) -> Scene:
    rng = random.Random(seed)
    rooms = [
        {
            "id": f"room_{r}",
            "kind": "room",
            "names": [f"room {r}"],
            "pose": [(r % columns) * SIDE + 1, (r // columns) * SIDE + 1, 0.0],
            "bounds": [
                (r % columns) * SIDE,
                (r // columns) * SIDE,
                (r % columns + 1) * SIDE,
                (r // columns + 1) * SIDE,
            ],
        }
        for r in range(columns * columns)
    ]
    furniture = []
    for r, room in enumerate(rooms):
        x0, y0 = room["bounds"][0], room["bounds"][1]
        for k, kind in enumerate(("table", "counter", "shelf")):
            fx, fy = x0 + 1.0 + k * 1.0, y0 + 2.5
            furniture.append(
                {
                    "id": f"{kind}_{r}",
                    "names": [kind],
                    "room": room["id"],
                    "pose": [fx, fy - 0.7, 1.5708],
                    "position": [fx, fy, 0.0],
                    "size": [0.6, 0.6],
                    "height": 0.75,
                    "supports": True,
                }
            )
    folk = [
        {
            "id": f"person_{p}",
            "names": [f"person {p}"],
            "position": [rng.uniform(0, columns * SIDE), rng.uniform(0, columns * SIDE)],
        }
        for p in range(people)
    ]
    things: list[dict[str, Any]] = []
    bowls: list[dict[str, Any]] = []
    for o in range(objects):
        kind = TYPES[o % len(TYPES)]
        thing: dict[str, Any] = {"id": f"{kind}_{o}", "type": kind, "color": rng.choice(["red", "blue"])}
        chance = rng.random()
        if chance < 0.05:
            thing["held_by"] = rng.choice(["left", "right", folk[o % people]["id"]])
            thing["position"] = [rng.uniform(0, columns * SIDE), rng.uniform(0, columns * SIDE), 1.0]
        elif chance < 0.15 and bowls:
            bowl = rng.choice(bowls)
            thing.update(
                at=bowl["id"], relation="in", position=[bowl["position"][0], bowl["position"][1], 0.8]
            )
        else:
            table = rng.choice(furniture)
            x, y = (
                table["position"][0] + rng.uniform(-0.3, 0.3),
                table["position"][1] + rng.uniform(-0.3, 0.3),
            )
            thing.update(at=table["id"], position=[x, y, 0.8])
            if kind == "bowl":
                thing["contains"] = True
                bowls.append(thing)
        things.append(thing)
    return Scene.from_dict(
        {"robot": {"pose": [1.0, 1.0, 0.0]}, "places": rooms + furniture, "objects": things, "people": folk},
        source="generated",
    )


@pytest.fixture(scope="module")
def scene() -> Scene:
    return generated_scene()


def grounder(scene: Scene) -> Grounder:
    return Grounder(scene, shared_pipeline().names_for(scene), "", Discourse())


def pairwise(
    g: Grounder, pool: list[str], relation: str, targets: list[str], exclude_self: bool
) -> tuple[list[str], set[str]]:
    """The answer of asking ``_located`` about every pair: what the index must reproduce."""
    kept = [i for i in pool if any(g._located(i, relation, t) for t in targets if t != i or not exclude_self)]
    hits = {t for t in targets if any(g._located(i, relation, t) for i in kept)}
    return kept, hits


@pytest.mark.parametrize("relation", ["in", "near"])
@pytest.mark.parametrize("exclude_self", [True, False])
@pytest.mark.parametrize("seed", range(6))
def test_indexed_location_filters_answer_as_pairwise_checks(
    scene: Scene, relation: str, exclude_self: bool, seed: int
) -> None:
    rng = random.Random(seed)
    everything = [*scene.objects, *scene.places, *(p.id for p in scene.all_people())]
    pool = rng.sample(everything, 250)
    targets = rng.sample(everything, 20) + rng.sample(pool, 10)  # some targets are candidates too
    if seed % 2:  # targets of one kind, as "on the table" or "in the bowl" give
        kind = rng.choice([scene.objects, scene.places])
        targets = rng.sample(list(kind), 40)
    g = grounder(scene)
    assert g._locate(pool, relation, targets, exclude_self=exclude_self) == pairwise(
        g, pool, relation, targets, exclude_self
    )


def test_a_location_filter_does_not_compare_every_pair(scene: Scene, monkeypatch: pytest.MonkeyPatch) -> None:
    cups = [o for o in scene.objects.values() if o.type == "cup"]
    counters = [p for p in scene.places.values() if "counter" in p.names]
    calls = [0]
    dist = math.dist

    def counting(a: Any, b: Any) -> float:
        calls[0] += 1
        return dist(a, b)

    parser = CommandParser(scene)
    parser.parse("go to room 1")  # compile the scene's names first
    monkeypatch.setattr(math, "dist", counting)
    result = parser.parse("find the blue cup near the counter")
    assert result.status in ("ok", "clarify"), result.describe()
    assert calls[0] <= 10 * (len(cups) + len(counters)), f"{calls[0]} distance checks"
    assert calls[0] < len(cups) * len(counters) / 10


def test_room_at_tests_a_few_rooms_and_answers_as_a_scan(
    scene: Scene, monkeypatch: pytest.MonkeyPatch
) -> None:
    rooms = [p for p in scene.places.values() if p.kind == "room"]
    rng = random.Random(3)
    points = [(rng.uniform(-2, 26), rng.uniform(-2, 26)) for _ in range(300)]
    points += [(x * SIDE, y * SIDE) for x in range(7) for y in range(7)]  # on the walls
    expected = [next((r.id for r in rooms if r.contains_point(x, y)), None) for x, y in points]
    calls = [0]
    contains = Place.contains_point

    def counting(self: Place, x: float, y: float) -> bool:
        calls[0] += 1
        return contains(self, x, y)

    monkeypatch.setattr(Place, "contains_point", counting)
    assert [scene.room_at(x, y) for x, y in points] == expected
    assert calls[0] <= 4 * len(points)


def test_overlapping_rooms_answer_the_first_listed() -> None:
    scene = Scene.from_dict(
        {
            "robot": {"pose": [1, 1, 0]},
            "places": [
                {"id": "hall", "kind": "room", "pose": [1, 1], "bounds": [0, 0, 10, 10]},
                {"id": "nook", "kind": "room", "pose": [5, 5], "bounds": [4, 4, 6, 6]},
                {"id": "yard", "kind": "room", "pose": [1, 1], "bounds": [-900, -900, 900, 900]},
            ],
        }
    )
    assert scene.room_at(5, 5) == "hall"
    assert scene.room_at(500, -500) == "yard"
    assert scene.room_at(950, 0) is None
