"""Scene scale: load and parse times on generated scenes up to the largest a scene file may be.

Prints one JSON object with, for each size (by default the last one is at every count limit of
``primitives.world``: objects, places, people): the YAML file's size, the time ``Scene.load``
takes, the first parse of a command on the scene (it compiles the scene's names) and the median
of the next parses, overall and per command (the names are cached: this is what parsing and
grounding cost per command), with what each command parsed to.

Usage: ``.venv/bin/python benchmarks/bench_scene_scale.py [--sizes 100,1000,...]``
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import yaml

from executive.language import CommandParser
from primitives.world import MAX_OBJECTS, MAX_PEOPLE, MAX_PLACES, Scene

TYPES = ("cup", "bowl", "book", "bottle", "apple", "plate", "box", "pen")
COLOURS = ("red", "blue", "green", "white", "black", "yellow")
COMMANDS = (
    "where is the small bowl",
    "go to room 7",
    "find a book",
    "pick up the red cup",  # ambiguous: asks which of hundreds
    "pick up the cup on table 4",
    "find the cup near the counter",
    "find the bottle on the counter",
    "bring me the green bottle from the counter in room 2",
)
ROOM_SIDE = 4.0  # [m]
REPEATS = 5


def make_scene(objects: int, places: int | None = None, people: int | None = None) -> dict[str, Any]:
    """Return a scene dictionary: a grid of rooms, each with a table, objects on the tables.

    Args:
        objects: How many objects (the home's small bowl among them).
        places: How many places (a room for every three); default: one per four objects.
        people: How many people; default: one per ten objects.
    """
    n_places = max(2, places if places is not None else objects // 4)
    n_people = people if people is not None else objects // 10
    n_rooms = max(1, n_places // 3)
    columns = max(1, round(n_rooms**0.5))
    rooms: list[dict[str, Any]] = []
    for r in range(n_rooms):
        x0, y0 = (r % columns) * ROOM_SIDE, (r // columns) * ROOM_SIDE
        rooms.append(
            {
                "id": f"room_{r}",
                "kind": "room",
                "names": [f"room {r}"],
                "pose": [x0 + 1.0, y0 + 1.0, 0.0],
                "bounds": [x0, y0, x0 + ROOM_SIDE, y0 + ROOM_SIDE],
            }
        )
    furniture: list[dict[str, Any]] = []
    for f in range(n_places - n_rooms):
        room = rooms[f % n_rooms]
        x0, y0 = room["bounds"][0], room["bounds"][1]
        slot = (f // n_rooms) % 4
        fx, fy = x0 + 0.8 + 0.8 * slot, y0 + 2.5
        kind = "counter" if f % 2 else "table"
        furniture.append(
            {
                "id": f"{kind}_{f}",
                "kind": "furniture",
                "names": [kind, f"{kind} {f}"],
                "room": room["id"],
                "pose": [fx, fy - 0.7, 1.5708],
                "position": [fx, fy, 0.0],
                "size": [0.6, 0.6],
                "height": 0.75,
                "supports": True,
            }
        )
    objs: list[dict[str, Any]] = [
        {
            "id": "small_bowl",
            "type": "bowl",
            "color": "white",
            "attributes": ["small"],
            "at": furniture[0]["id"],
        }
    ]
    for o in range(objects - 1):
        kind = TYPES[o % len(TYPES)]
        objs.append(
            {
                "id": f"{kind}_{o}",
                "type": kind,
                "color": COLOURS[(o // len(TYPES)) % len(COLOURS)],
                "at": furniture[o % len(furniture)]["id"],
            }
        )
    folk = [
        {
            "id": f"person_{p}",
            "names": [f"person {p}"],
            "position": [rooms[p % n_rooms]["bounds"][0] + 3.0, rooms[p % n_rooms]["bounds"][1] + 3.5],
        }
        for p in range(n_people)
    ]
    return {
        "name": f"generated_{objects}",
        "robot": {"pose": [1.0, 1.0, 0.0]},
        "places": rooms + furniture,
        "objects": objs,
        "people": folk,
    }


def measure(objects: int, places: int, people: int, folder: Path) -> dict[str, Any]:
    """Write a generated scene, load it, and time parses on it."""
    path = folder / f"scene_{objects}.yaml"
    path.write_text(yaml.safe_dump(make_scene(objects, places, people), sort_keys=False), encoding="utf-8")
    started = time.perf_counter()
    scene = Scene.load(path)
    loaded = time.perf_counter()
    parser = CommandParser(scene)
    first = parser.parse(COMMANDS[0])
    first_done = time.perf_counter()
    again: list[float] = []
    per_command: dict[str, list[float]] = {c: [] for c in COMMANDS}
    for _ in range(REPEATS):
        for command in COMMANDS:
            parser.reset()
            t0 = time.perf_counter()
            parser.parse(command)
            spent = time.perf_counter() - t0
            again.append(spent)
            per_command[command].append(spent)
    return {
        "objects": objects,
        "places": places,
        "people": people,
        "file_bytes": path.stat().st_size,
        "load_s": round(loaded - started, 3),
        "first_parse_s": round(first_done - loaded, 3),
        "first_parse_status": first.status,
        "parse_median_ms": round(1000 * statistics.median(again), 2),
        "parse_max_ms": round(1000 * max(again), 2),
        "parse_median_ms_by_command": {
            c: round(1000 * statistics.median(t), 2) for c, t in per_command.items()
        },
        "statuses": {c: parser_status(scene, c) for c in COMMANDS},
    }


def parser_status(scene: Scene, command: str) -> str:
    """What a fresh parser makes of a command: its status and the start of its description."""
    result = CommandParser(scene).parse(command)
    return f"{result.status}: {result.describe()[:70]}"


def main() -> None:
    """Print the measurements as JSON."""
    cli = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    cli.add_argument("--sizes", default=f"100,1000,{MAX_OBJECTS}", help="object counts, comma-separated")
    args = cli.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    CommandParser(Scene.default()).parse("go to the kitchen")  # build the shared pipeline first
    with tempfile.TemporaryDirectory() as folder:
        rows = [
            measure(n, MAX_PLACES, MAX_PEOPLE, Path(folder))
            if n >= MAX_OBJECTS
            else measure(n, min(MAX_PLACES, max(2, n // 4)), min(MAX_PEOPLE, n // 10), Path(folder))
            for n in sizes
        ]
    print(json.dumps({"commands": list(COMMANDS), "scenes": rows}, indent=2))


if __name__ == "__main__":
    main()
