"""The world model: places, objects, people, the operator and the vision context.

A :class:`Scene` is both the file format users write (YAML or JSON, see the README) and the live
world the simulator updates: when the robot carries a cup to the table, ``scene.obj("red_cup")``
says so. Validation happens once, at load time, and every error names the file and the field
path (``objects[3].at: no place 'tabel'``). Beyond types, a scene must be plausible: at most
:data:`MAX_PLACES` places, :data:`MAX_OBJECTS` objects and :data:`MAX_PEOPLE` people; sizes,
masses, speeds and points within physical bounds (points inside the floor plan, when the scene
has rooms with bounds); no object in itself or in a cycle of containers; holders that are a hand
or a person of the scene; and a robot that starts in a room, outside every restricted place.
"""

from __future__ import annotations

import copy
import difflib
import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from primitives.errors import SceneError
from primitives.yamlio import FieldReader, Range, field_path, load_yaml, read_data_file

PLACE_KINDS = ("room", "furniture", "area")
HAZARDS = ("sharp", "hot", "toxic", "fragile", "heavy")
RELATIONS = ("on", "in")
HANDS = ("left", "right")  # ``held_by`` values meaning the robot holds the object
BUILTIN_SCENES = ("home", "office", "flat")

# What one scene may hold. A large house or an office floor has tens of rooms, hundreds of pieces
# of furniture and a few thousand things; at these counts a scene file is 1-2 MB and the first
# command on it (which compiles its names) parses in about a second.
MAX_PLACES = 2000
MAX_OBJECTS = 5000
MAX_PEOPLE = 500
MAX_DETECTIONS = 1000  # per vision context
# Physical plausibility: a value beyond these is a typo (or degrees written for radians).
MAX_EXTENT = 1000.0  # [m] |x|, |y| of any point, pose or bound
MAX_HEIGHT = 20.0  # [m] z of an object, height of a surface
MAX_OBJECT_SIZE = 10.0  # [m] each extent of an object
MAX_FOOTPRINT = 100.0  # [m] each side of a piece of furniture
MAX_MASS = 2000.0  # [kg]
MAX_YAW = 2 * math.pi  # [rad]
MAX_WALKING_SPEED = 5.0  # [m/s] of a scripted person
MAX_DELAY = 3600.0  # [s] before a scripted person starts walking
MAX_BOX = 100_000.0  # [px] image coordinates of a detection box

Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]


def no_such_scene(text: str) -> str:
    """Say that ``text`` is neither a built-in scene nor a file, naming the built-ins."""
    near = difflib.get_close_matches(text, BUILTIN_SCENES, n=1, cutoff=0.6)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    return f"no built-in scene and no scene file {text!r} (built-in: {', '.join(BUILTIN_SCENES)}{hint})"


@dataclass
class Place:
    """A room, a piece of furniture or an area the robot can go to.

    Attributes:
        id: Scene id, used in every step that refers to this place.
        kind: ``room``, ``furniture`` or ``area``.
        names: Words people use for it ("table", "kitchen table").
        pose: Where the robot stands to be "at" the place: x, y [m], yaw [rad].
        room: The room a piece of furniture or an area is in.
        position: Centre of the footprint at floor level, x, y, z [m] (furniture).
        size: Footprint extent along x and y in the world frame [m] (furniture).
        height: Height of the supporting surface or container rim [m].
        supports: Objects can be put on it.
        contains: Objects can be put in it.
        restricted: The robot must not enter or reach into it.
        bounds: Axis-aligned extent x_min, y_min, x_max, y_max [m] (rooms and areas).
        attributes: Adjectives that describe it ("big", "wooden").
    """

    id: str
    kind: str
    names: list[str]
    pose: tuple[float, float, float]
    room: str | None = None
    position: Vec3 | None = None
    size: Vec2 | None = None
    height: float | None = None
    supports: bool = False
    contains: bool = False
    restricted: bool = False
    bounds: tuple[float, float, float, float] | None = None
    attributes: list[str] = field(default_factory=list)

    def contains_point(self, x: float, y: float) -> bool:
        """Tell whether a floor point lies inside the place's bounds or footprint."""
        if self.bounds is not None:
            x0, y0, x1, y1 = self.bounds
            return x0 <= x <= x1 and y0 <= y <= y1
        if self.position is not None and self.size is not None:
            return (
                abs(x - self.position[0]) <= self.size[0] / 2
                and abs(y - self.position[1]) <= self.size[1] / 2
            )
        return False


@dataclass
class SceneObject:
    """A movable object.

    Attributes:
        id: Scene id.
        type: Category ("cup"), used by "find a cup" and for counting.
        names: Words people use for it.
        color: Colour word, if it has one.
        attributes: Other adjectives ("big", "glass", "empty").
        at: The place it stands on or in; ``None`` while held.
        relation: ``on`` or ``in`` the place.
        position: Centre of the object in the world, x, y, z [m].
        size: Bounding box extent x, y, z [m].
        mass: [kg].
        hazards: Subset of ``sharp, hot, toxic, fragile, heavy``.
        held_by: ``left``/``right`` gripper of the robot, or a person id, while held.
        contains: It is a container things can be put in.
        content: What it holds, as a word ("water" for a glass of water).
    """

    id: str
    type: str
    names: list[str]
    position: Vec3
    color: str | None = None
    attributes: list[str] = field(default_factory=list)
    at: str | None = None
    relation: str = "on"
    size: Vec3 = (0.08, 0.08, 0.1)
    mass: float = 0.2
    hazards: list[str] = field(default_factory=list)
    held_by: str | None = None
    contains: bool = False
    content: str | None = None


POSES = ("standing", "sitting", "lying")
PERSON_AT = 1.5  # [m] this close to furniture or an area, in its room, a person is "at" or "by" it
GESTURES = ("waving", "raising_left_arm", "raising_right_arm", "pointing_left", "pointing_right")


@dataclass
class Person:
    """A person in the scene (the operator is one too).

    Attributes:
        id: Scene id (``operator`` for the person speaking).
        names: Names and words for them ("alice", "me").
        position: x, y on the floor [m].
        room: The room they are in, if known.
        path: Scripted waypoints x, y [m] they walk through, for simulated people.
        speed: Walking speed along the path [m/s].
        start_after: Sim time before they start walking [s].
        pose: ``standing``, ``sitting`` or ``lying`` (:data:`POSES`).
        gesture: One of :data:`GESTURES`, or ``None``.
        clothes: What they wear, as (colour, garment) pairs ("blue", "jacket").
        named: The robot knows their name (``names: []`` in the file: it does not).
    """

    id: str
    names: list[str]
    position: Vec2
    room: str | None = None
    path: list[Vec2] = field(default_factory=list)
    speed: float = 0.5
    start_after: float = 0.0
    pose: str = "standing"
    gesture: str | None = None
    clothes: list[tuple[str, str]] = field(default_factory=list)
    named: bool = True


@dataclass
class Detection:
    """One entry of the vision context, as a detector would publish it.

    Attributes:
        label: Detected category ("cup", "person").
        confidence: Detector score in [0, 1].
        box: Image box x_min, y_min, x_max, y_max [px], if given.
        id: The scene entity this detection was associated with, if known.
    """

    label: str
    confidence: float = 1.0
    box: tuple[float, float, float, float] | None = None
    id: str | None = None


def _read(source: str, path: str, data: Any, keys: tuple[str, ...]) -> FieldReader:
    """A scene mapping's reader: its errors are :class:`SceneError`."""
    return FieldReader(source, path, data, keys, error=SceneError)


_COORDINATE = Range(-MAX_EXTENT, MAX_EXTENT, "m")
_ELEVATION = Range(0.0, MAX_HEIGHT, "m")
_YAW = Range(-MAX_YAW, MAX_YAW, "rad")
_EXTENT = Range(0.0, MAX_OBJECT_SIZE, "m", above_low=True)
_FOOTPRINT = Range(0.0, MAX_FOOTPRINT, "m", above_low=True)
_MASS = Range(0.0, MAX_MASS, "kg")
_SPEED = Range(0.0, MAX_WALKING_SPEED, "m/s")
_DELAY = Range(0.0, MAX_DELAY, "s")
_CONFIDENCE = Range(0.0, 1.0, "")
_PIXEL = Range(0.0, MAX_BOX, "px")
_POINT = (_COORDINATE, _COORDINATE)
_POSE = (_COORDINATE, _COORDINATE, _YAW)
_POSITION = (_COORDINATE, _COORDINATE, _ELEVATION)
_BOUNDS = (_COORDINATE, _COORDINATE, _COORDINATE, _COORDINATE)


def _clean_id(reader: FieldReader, key: str = "id") -> str:
    value = reader.req_str(key)
    if not value.replace("_", "").replace("-", "").isalnum():
        raise reader.fail(key, f"ids are letters, digits, '_' and '-', got {value!r}")
    return value


_PLACE_KEYS = (
    "id", "kind", "names", "pose", "room", "position", "size", "height", "supports",
    "contains", "restricted", "bounds", "attributes",
)  # fmt: skip
_OBJECT_KEYS = (
    "id", "type", "names", "color", "attributes", "at", "relation", "position", "size", "mass",
    "hazards", "held_by", "contains", "content",
)  # fmt: skip
_PERSON_KEYS = (
    "id", "names", "position", "room", "path", "speed", "start_after", "pose", "gesture", "clothes",
)  # fmt: skip
_CLOTHING_KEYS = ("color", "garment")
_DETECTION_KEYS = ("label", "confidence", "box", "id")
_SCENE_KEYS = ("name", "operator", "robot", "places", "objects", "people", "detections", "vocabulary")


class Scene:
    """The robot's world: what exists, where it is, and what the robot currently sees.

    Build one with :meth:`load`, :meth:`from_dict`, :meth:`builtin` or :meth:`default`; all of
    them validate. ``to_dict()`` writes the file schema back and round-trips through
    ``from_dict``.
    """

    def __init__(
        self,
        *,
        name: str,
        operator: Person,
        places: list[Place],
        objects: list[SceneObject],
        people: list[Person],
        detections: list[Detection] | None = None,
        robot_pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
        source: str = "<scene>",
    ) -> None:
        self.name = name
        self.operator = operator
        self.places = {p.id: p for p in places}  # fixed once the scene is built
        self._rooms = _RoomGrid([p for p in places if p.kind == "room"])
        self.objects = {o.id: o for o in objects}
        self.people = {p.id: p for p in people}
        self.detections = list(detections or [])
        self.robot_pose = robot_pose
        self.source = source
        self.vocabulary: dict[str, Any] = {}  # the scene's own words (primitives.vocabulary keys)

    # ------------------------------------------------------------------ construction

    @classmethod
    def load(cls, path: str | Path) -> Scene:
        """Load and validate a scene file (YAML or JSON).

        Raises:
            SceneError: The file cannot be read or parsed, or a field is invalid.
        """
        data = read_data_file(path, SceneError)
        return cls.from_dict(data, source=str(path))

    @classmethod
    def builtin(cls, name: str) -> Scene:
        """Load one of the scenes shipped with saytree (``home``, ``office``)."""
        if name not in BUILTIN_SCENES:
            raise SceneError(name, "", f"no built-in scene {name!r} (built-in: {', '.join(BUILTIN_SCENES)})")
        text = resources.files("primitives").joinpath(f"scenes/{name}.yaml").read_text(encoding="utf-8")
        return cls.from_dict(load_yaml(text), source=f"<built-in {name}>")

    @classmethod
    def default(cls) -> Scene:
        """Return the built-in ``home`` scene."""
        return cls.builtin("home")

    @classmethod
    def resolve(cls, spec: str | Path | Scene | None, base: Path | None = None) -> Scene:
        """Turn a built-in name, a path (relative to ``base``) or a scene into a scene."""
        if isinstance(spec, Scene):
            return spec
        if spec is None:
            return cls.default()
        text = str(spec)
        if text in BUILTIN_SCENES:
            return cls.builtin(text)
        path = Path(text)
        if base is not None and not path.is_absolute():
            path = base / path
        if not path.exists():
            raise SceneError(text, "", no_such_scene(text))
        return cls.load(path)

    @classmethod
    def from_dict(cls, data: Any, *, source: str = "<dict>") -> Scene:
        """Validate a scene dictionary (the file schema) and build the scene.

        Raises:
            SceneError: A field is missing, has the wrong type, or refers to something unknown.
        """
        top = _read(source, "", data, _SCENE_KEYS)
        places = [
            _read_place(source, f"places[{i}]", d)
            for i, d in enumerate(top.items("places", MAX_PLACES, "scene"))
        ]
        _unique(source, "places", [p.id for p in places])
        place_ids = {p.id: p for p in places}
        for i, p in enumerate(places):
            if p.room is not None and (p.room not in place_ids or place_ids[p.room].kind != "room"):
                raise SceneError(source, f"places[{i}].room", f"no room {p.room!r}")
        plan = _FloorPlan(places)
        for i, p in enumerate(places):
            plan.check(source, f"places[{i}].pose", p.pose)
            if p.position is not None:
                plan.check(source, f"places[{i}].position", p.position)
        people = [
            _read_person(source, f"people[{i}]", d)
            for i, d in enumerate(top.items("people", MAX_PEOPLE, "scene"))
        ]
        operator = (
            _read_person(source, "operator", top.data["operator"], default_id="operator")
            if top.has("operator")
            else Person(id="operator", names=["me"], position=(0.0, 0.0))
        )
        written = [("operator", operator)] if top.has("operator") else []
        for where, person in [*written, *((f"people[{i}]", p) for i, p in enumerate(people))]:
            if person.room is not None and person.room not in place_ids:
                raise SceneError(source, f"{where}.room", f"no place {person.room!r}")
            plan.check(source, f"{where}.position", person.position)
            for k, point in enumerate(person.path):
                plan.check(source, f"{where}.path[{k}]", point)
        objects = [
            _read_object(source, f"objects[{i}]", d, place_ids)
            for i, d in enumerate(top.items("objects", MAX_OBJECTS, "scene"))
        ]
        ids: dict[str, str] = {}
        sections: list[tuple[str, list[str]]] = [
            ("places", [p.id for p in places]),
            ("objects", [o.id for o in objects]),
            ("people", [p.id for p in (operator, *people)]),
        ]
        for section, section_ids in sections:
            for i, entry_id in enumerate(section_ids):
                if entry_id in ids:
                    raise SceneError(
                        source, f"{section}[{i}].id", f"id {entry_id!r} is already used in {ids[entry_id]}"
                    )
                ids[entry_id] = section
        _check_holding(source, objects, place_ids, ids)
        for i, o in enumerate(objects):
            plan.check(source, f"objects[{i}].position", o.position)
        detections = read_detections(
            top.items("detections", MAX_DETECTIONS, "scene"), source=source, known=ids
        )
        robot_pose = (0.0, 0.0, 0.0)
        if top.has("robot"):
            robot = _read(source, "robot", top.data["robot"], ("pose",))
            pose = robot.vector("pose", _POSE)
            if pose is not None:
                robot_pose = (pose[0], pose[1], pose[2])
        _check_robot_pose(source, robot_pose, places, plan)
        name = top.text("name", Path(source).stem if source[:1] != "<" else "scene") or "scene"
        scene = cls(
            name=name, operator=operator, places=places, objects=objects, people=people,
            detections=detections, robot_pose=robot_pose, source=source,
        )  # fmt: skip
        if top.has("vocabulary"):
            scene.vocabulary = read_vocabulary(source, top.data["vocabulary"])
        for person in [operator, *people]:
            if person.room is None:
                person.room = scene.room_at(*person.position)
        return scene

    def to_dict(self) -> dict[str, Any]:
        """Write the scene back in the file schema (the live state: where things are now)."""
        return {
            "name": self.name,
            "robot": {"pose": list(self.robot_pose)},
            "operator": _person_dict(self.operator),
            "places": [_place_dict(p) for p in self.places.values()],
            "objects": [_object_dict(o) for o in self.objects.values()],
            "people": [_person_dict(p) for p in self.people.values()],
            "detections": [_detection_dict(d) for d in self.detections],
            **({"vocabulary": copy.deepcopy(self.vocabulary)} if self.vocabulary else {}),
        }

    def copy(self) -> Scene:
        """Return an independent deep copy (the executive works on its own copy)."""
        return copy.deepcopy(self)

    # ------------------------------------------------------------------ queries

    def place(self, place_id: str) -> Place:
        """Return a place by id, or raise :class:`SceneError` naming the known ones."""
        try:
            return self.places[place_id]
        except KeyError:
            raise SceneError(self.source, "places", f"no place {place_id!r}") from None

    def obj(self, object_id: str) -> SceneObject:
        """Return an object by id, or raise :class:`SceneError`."""
        try:
            return self.objects[object_id]
        except KeyError:
            raise SceneError(self.source, "objects", f"no object {object_id!r}") from None

    def spoken_name(self, person_id: str) -> str:
        """How the robot names a person when it speaks to the operator: "you" for the operator."""
        if person_id == self.operator.id:
            return "you"
        person = self.person(person_id)
        return person.names[0].title() if person.names and person.named else "someone"

    def person(self, person_id: str) -> Person:
        """Return a person (``operator`` included) by id, or raise :class:`SceneError`."""
        if person_id == self.operator.id:
            return self.operator
        try:
            return self.people[person_id]
        except KeyError:
            raise SceneError(self.source, "people", f"no person {person_id!r}") from None

    def kind_of(self, entity_id: str) -> str | None:
        """Say whether an id names a ``place``, ``object`` or ``person`` (``None``: nothing)."""
        if entity_id in self.places:
            return "place"
        if entity_id in self.objects:
            return "object"
        if entity_id in self.people or entity_id == self.operator.id:
            return "person"
        return None

    def all_people(self) -> Iterator[Person]:
        """Iterate over the operator and every other person."""
        yield self.operator
        yield from self.people.values()

    def room_at(self, x: float, y: float) -> str | None:
        """Return the id of the room containing a floor point, if any (the first listed, if several)."""
        return self._rooms.room_at(x, y)

    def room_of(self, entity_id: str) -> str | None:
        """Return the room an entity is in (a place's own room, an object's place's room)."""
        kind = self.kind_of(entity_id)
        if kind == "place":
            place = self.places[entity_id]
            if place.kind == "room":
                return place.id
            return place.room or self.room_at(place.pose[0], place.pose[1])
        if kind == "object":
            o = self.objects[entity_id]
            seen = {entity_id}  # containers followed so far: a cycle ends the walk
            while o.at is not None and o.at in self.objects and o.at not in seen:
                seen.add(o.at)
                o = self.objects[o.at]
            if o.at is not None and o.at not in seen:
                return self.room_of(o.at)
            return self.room_at(o.position[0], o.position[1])
        if kind == "person":
            p = self.person(entity_id)
            return self.room_at(*p.position) or p.room
        return None

    def distance_to_place(self, xy: tuple[float, float], place_id: str) -> float:
        """How far a floor point is from a place's footprint or bounds [m] (0 inside)."""
        place = self.place(place_id)
        if place.bounds is not None:
            x0, y0, x1, y1 = place.bounds
        elif place.position is not None and place.size is not None:
            cx, cy, sx, sy = place.position[0], place.position[1], place.size[0] / 2, place.size[1] / 2
            x0, y0, x1, y1 = cx - sx, cy - sy, cx + sx, cy + sy
        else:
            centre = place.position or place.pose
            return math.hypot(xy[0] - centre[0], xy[1] - centre[1])
        return math.hypot(max(x0 - xy[0], 0.0, xy[0] - x1), max(y0 - xy[1], 0.0, xy[1] - y1))

    def person_at(self, person_id: str, place_id: str) -> bool:
        """Tell whether a person is at a piece of furniture or an area ("the person at the door").

        That is within :data:`PERSON_AT` of its footprint, in its room.
        """
        person = self.person(person_id)
        place = self.place(place_id)
        if place.kind == "room":
            return self.room_of(person_id) == place_id
        room = place.room or self.room_at(*(place.position or place.pose)[:2])
        here = self.room_of(person_id)
        if room is not None and here is not None and here != room:
            return False
        return self.distance_to_place(person.position, place_id) <= PERSON_AT

    def support_of(self, object_id: str) -> Place | None:
        """The place an object ultimately stands on (through containers), ``None`` when held."""
        seen: set[str] = set()
        current = self.obj(object_id)
        while current.at is not None and current.at not in self.places:
            if current.at in seen:
                return None
            seen.add(current.at)
            current = self.obj(current.at)
        return None if current.at is None else self.places[current.at]

    def objects_at(self, place_id: str) -> list[SceneObject]:
        """Return the objects standing on or in a place."""
        return [o for o in self.objects.values() if o.at == place_id]

    def seen_ids(self) -> set[str]:
        """Return the ids the current vision context has associated detections with."""
        return {d.id for d in self.detections if d.id is not None}

    def set_detections(
        self, detections: list[Detection] | list[dict[str, Any]], *, source: str = "<vision>"
    ) -> None:
        """Replace the vision context (dicts are validated like the file's ``detections``).

        Raises:
            SceneError: A detection is invalid, names no entity of the scene, or there are more
                than :data:`MAX_DETECTIONS`.
        """
        self.detections = read_detections(detections, source=source, known=self)


class _RoomGrid:
    """Rooms bucketed by floor area, so that finding the room at a point checks a few, not all.

    Each room is filed under every grid cell its extent overlaps (a room larger than
    :data:`_MAX_CELLS_A_ROOM` cells is checked for every point instead); the cell is the median
    room side. A point is then tested, in scene order, against its cell's rooms only.
    """

    def __init__(self, rooms: list[Place]) -> None:
        self.rooms = rooms
        extents = [_extent(room) for room in rooms]
        sides = sorted(max(e[2] - e[0], e[3] - e[1]) for e in extents if e is not None)
        self.cell = max(sides[len(sides) // 2], 0.5) if sides else 1.0  # [m]
        self.cells: dict[tuple[int, int], list[int]] = {}
        self.everywhere: list[int] = []
        for index, extent in enumerate(extents):
            if extent is None:
                continue  # a room with neither bounds nor footprint contains no point
            (i0, j0), (i1, j1) = self._key(extent[0], extent[1]), self._key(extent[2], extent[3])
            if (i1 - i0 + 1) * (j1 - j0 + 1) > _MAX_CELLS_A_ROOM:
                self.everywhere.append(index)
                continue
            for i in range(i0, i1 + 1):
                for j in range(j0, j1 + 1):
                    self.cells.setdefault((i, j), []).append(index)

    def _key(self, x: float, y: float) -> tuple[int, int]:
        return (math.floor(x / self.cell), math.floor(y / self.cell))

    def room_at(self, x: float, y: float) -> str | None:
        """Return the first room (in scene order) whose extent contains the point."""
        near = self.cells.get(self._key(x, y), [])
        for index in sorted(near + self.everywhere) if self.everywhere else near:
            if self.rooms[index].contains_point(x, y):
                return self.rooms[index].id
        return None


_MAX_CELLS_A_ROOM = 4096
_EDGE = 1e-6  # [m] rooms are filed a little larger than they are, so that edges stay inside


def _extent(place: Place) -> tuple[float, float, float, float] | None:
    """The rectangle x_min, y_min, x_max, y_max [m] ``contains_point`` may answer yes within."""
    if place.bounds is not None:
        x0, y0, x1, y1 = place.bounds
    elif place.position is not None and place.size is not None:
        x0, x1 = place.position[0] - place.size[0] / 2, place.position[0] + place.size[0] / 2
        y0, y1 = place.position[1] - place.size[1] / 2, place.position[1] + place.size[1] / 2
    else:
        return None
    return (x0 - _EDGE, y0 - _EDGE, x1 + _EDGE, y1 + _EDGE)


def surface_top(place: Place) -> float:
    """Height of a place's supporting surface (or container floor) [m]."""
    return place.height if place.height is not None else 0.0


def resting_position(place: Place, relation: str, size: Vec3) -> Vec3:
    """Where an object of a given size rests when put on or in a place with no further hint.

    On a surface it stands at the footprint's centre; in a container it sits on the container's
    floor, taken as 0.15 m below the rim; in a room it stands on the floor at the robot pose.
    """
    x, y = (place.position[0], place.position[1]) if place.position is not None else place.pose[:2]
    top = surface_top(place)
    if relation == "in" and place.contains:
        top = max(0.0, top - 0.15)
    return (x, y, top + size[2] / 2)


def _unique(source: str, section: str, ids: list[str]) -> None:
    seen: set[str] = set()
    for i, entry_id in enumerate(ids):
        if entry_id in seen:
            raise SceneError(source, f"{section}[{i}].id", f"duplicate id {entry_id!r}")
        seen.add(entry_id)


class _FloorPlan:
    """The rectangle spanning every room and area with bounds; points outside it are typos."""

    def __init__(self, places: list[Place]) -> None:
        self.spaces = [p for p in places if p.kind != "furniture" and p.bounds is not None]
        bounds = [p.bounds for p in self.spaces if p.bounds is not None]
        self.box = (
            (
                min(b[0] for b in bounds),
                min(b[1] for b in bounds),
                max(b[2] for b in bounds),
                max(b[3] for b in bounds),
            )
            if bounds
            else None
        )

    def check(self, source: str, field: str, point: tuple[float, ...]) -> None:
        """Raise unless a point's x, y lie within the floor plan (when the scene has one)."""
        if self.box is None:
            return
        x0, y0, x1, y1 = self.box
        x, y = point[0], point[1]
        if not (x0 <= x <= x1 and y0 <= y <= y1):
            raise SceneError(
                source,
                field,
                f"({x:g}, {y:g}) is outside the floor plan (x {x0:g}..{x1:g}, y {y0:g}..{y1:g} m)",
            )


def _check_holding(
    source: str, objects: list[SceneObject], places: dict[str, Place], ids: dict[str, str]
) -> None:
    """Check what each object is ``at`` and ``held_by``: things that exist, and no cycles."""
    by_id = {o.id: o for o in objects}
    for i, o in enumerate(objects):
        if o.at == o.id:
            raise SceneError(source, f"objects[{i}].at", f"{o.id!r} cannot be at (or in) itself")
        if o.at is not None and o.at not in places and not (o.at in by_id and by_id[o.at].contains):
            raise SceneError(source, f"objects[{i}].at", f"no place or container object {o.at!r}")
        if o.held_by is not None and o.held_by not in HANDS and ids.get(o.held_by) != "people":
            raise SceneError(
                source,
                f"objects[{i}].held_by",
                f"{o.held_by!r} is neither a hand of the robot ({', '.join(HANDS)}) nor a person of the scene",
            )
    settled: set[str] = set()  # objects whose chain of containers ends at a place
    for i, o in enumerate(objects):
        chain: list[str] = []
        current: SceneObject | None = o
        while current is not None and current.id not in settled:
            if current.id in chain:
                cycle = [*chain[chain.index(current.id) :], current.id]
                raise SceneError(source, f"objects[{i}].at", f"containment cycle: {' → '.join(cycle)}")
            chain.append(current.id)
            current = by_id.get(current.at) if current.at is not None else None
        settled.update(chain)


def _check_robot_pose(
    source: str, pose: tuple[float, float, float], places: list[Place], plan: _FloorPlan
) -> None:
    """Refuse a robot that starts in a restricted place or outside every room of the floor plan."""
    x, y = pose[0], pose[1]
    for place in places:
        if place.restricted and place.contains_point(x, y):
            raise SceneError(
                source, "robot.pose", f"({x:g}, {y:g}) is inside {place.id!r}, which is restricted"
            )
    if plan.spaces and not any(p.contains_point(x, y) for p in plan.spaces):
        rooms = ", ".join(p.id for p in plan.spaces[:6]) + (", ..." if len(plan.spaces) > 6 else "")
        raise SceneError(
            source, "robot.pose", f"({x:g}, {y:g}) is outside every room of the floor plan ({rooms})"
        )


def _read_place(source: str, path: str, data: Any) -> Place:
    r = _read(source, path, data, _PLACE_KEYS)
    place_id = _clean_id(r)
    kind = r.text("kind", "furniture")
    if kind not in PLACE_KINDS:
        raise r.fail("kind", f"{kind!r} is not one of {', '.join(PLACE_KINDS)}")
    pose = r.vector("pose", _POSE, short=2, required=True)
    assert pose is not None
    position = r.vector("position", _POSITION, short=2)
    size = r.vector("size", (_FOOTPRINT, _FOOTPRINT))
    bounds = r.vector("bounds", _BOUNDS)
    if bounds is not None and (bounds[0] >= bounds[2] or bounds[1] >= bounds[3]):
        raise r.fail("bounds", "expected x_min < x_max and y_min < y_max")
    supports = r.flag("supports")
    contains = r.flag("contains")
    height = r.number("height", None, _ELEVATION)
    if (supports or contains) and kind == "furniture":
        if height is None:
            raise r.fail("height", "required for a place that supports or contains objects")
        if position is None:
            # Default: the surface is 0.6 m ahead of where the robot stands.
            yaw = pose[2] if len(pose) == 3 else 0.0
            position = (pose[0] + 0.6 * math.cos(yaw), pose[1] + 0.6 * math.sin(yaw), 0.0)
        if size is None:
            size = (0.6, 0.6)
    return Place(
        id=place_id,
        kind=kind,
        names=r.words("names") or [place_id.replace("_", " ")],
        pose=(pose[0], pose[1], pose[2] if len(pose) == 3 else 0.0),
        room=r.text("room"),
        position=None
        if position is None
        else (position[0], position[1], position[2] if len(position) == 3 else 0.0),
        size=None if size is None else (size[0], size[1]),
        height=height,
        supports=supports,
        contains=contains,
        restricted=r.flag("restricted"),
        bounds=None if bounds is None else (bounds[0], bounds[1], bounds[2], bounds[3]),
        attributes=r.words("attributes"),
    )


def _read_object(source: str, path: str, data: Any, places: dict[str, Place]) -> SceneObject:
    r = _read(source, path, data, _OBJECT_KEYS)
    object_id = _clean_id(r)
    obj_type = r.text("type") or object_id.split("_")[-1]
    size_v = r.vector("size", (_EXTENT, _EXTENT, _EXTENT)) or (0.08, 0.08, 0.1)
    size = (size_v[0], size_v[1], size_v[2])
    at = r.text("at")  # a place, or a container object (checked once every object is read)
    relation = r.text("relation", "on") or "on"
    if relation not in RELATIONS:
        raise r.fail("relation", f"{relation!r} is not one of {', '.join(RELATIONS)}")
    held_by = r.text("held_by")  # a hand or a person (checked once every person is read)
    position = r.vector("position", _POSITION)
    if position is None:
        if at is None or at not in places:
            raise r.fail("position", "required when the object is not 'at' a place")
        position = resting_position(places[at], relation, size)
    return SceneObject(
        id=object_id,
        type=obj_type.lower(),
        names=r.words("names") or [obj_type.lower()],
        color=(r.text("color") or "").lower() or None,
        attributes=r.words("attributes"),
        at=at,
        relation=relation,
        position=(position[0], position[1], position[2]),
        size=size,
        mass=r.number("mass", 0.2, _MASS) or 0.0,
        hazards=r.words("hazards", choices=HAZARDS),
        held_by=held_by,
        contains=r.flag("contains"),
        content=(r.text("content") or "").lower() or None,
    )


def read_vocabulary(source: str, data: Any) -> dict[str, Any]:
    """Validate a scene's ``vocabulary:`` (the keys of primitives/data/household.yaml).

    ``synonyms``, ``garments`` and ``colors`` are lists of word groups; ``categories`` and
    ``contents`` map a word to a list of words; ``people`` is a list of words.
    """
    r = _read(
        source, "vocabulary", data, ("synonyms", "categories", "contents", "people", "garments", "colors")
    )

    def words(path: str, value: Any) -> list[str]:
        if not isinstance(value, list) or not all(isinstance(w, str) and w.strip() for w in value):
            raise SceneError(source, path, f"expected a list of words, got {value!r}")
        return [w.strip().lower() for w in value]

    out: dict[str, Any] = {}
    for key in ("synonyms", "garments", "colors"):
        if r.has(key):
            groups = r.data[key]
            if not isinstance(groups, list):
                raise SceneError(
                    source, f"vocabulary.{key}", f"expected a list of word groups, got {groups!r}"
                )
            out[key] = [words(f"vocabulary.{key}[{i}]", g) for i, g in enumerate(groups)]
    for key in ("categories", "contents"):
        if r.has(key):
            table = r.data[key]
            if not isinstance(table, dict):
                raise SceneError(source, f"vocabulary.{key}", f"expected word: [words], got {table!r}")
            out[key] = {str(k).lower(): words(f"vocabulary.{key}.{k}", v) for k, v in table.items()}
    if r.has("people"):
        out["people"] = words("vocabulary.people", r.data["people"])
    return out


def _read_path(r: FieldReader, key: str = "path") -> list[Vec2]:
    waypoints: list[Vec2] = []
    for i, point in enumerate(r.items(key)):
        if not isinstance(point, list | tuple) or len(point) != 2:
            raise r.fail(f"{key}[{i}]", f"expected [x, y], got {point!r}")
        x, y = (r.checked(f"{key}[{i}][{k}]", v, _COORDINATE) for k, v in enumerate(point))
        waypoints.append((x, y))
    return waypoints


def _read_person(source: str, path: str, data: Any, default_id: str | None = None) -> Person:
    r = _read(source, path, data, _PERSON_KEYS)
    person_id = _clean_id(r) if default_id is None or r.has("id") else default_id
    position = r.vector("position", _POINT, required=True)
    assert position is not None
    names = r.words("names")
    pose = r.text("pose", "standing") or "standing"
    if pose not in POSES:
        raise r.fail("pose", f"{pose!r} is not one of {', '.join(POSES)}")
    gesture = r.text("gesture")
    if gesture is not None and gesture not in GESTURES:
        raise r.fail("gesture", f"{gesture!r} is not one of {', '.join(GESTURES)}")
    return Person(
        id=person_id,
        names=names if names or r.has("names") else [person_id.replace("_", " ")],
        position=(position[0], position[1]),
        room=r.text("room"),
        path=_read_path(r),
        speed=r.number("speed", 0.5, _SPEED) or 0.0,
        start_after=r.number("start_after", 0.0, _DELAY) or 0.0,
        pose=pose,
        gesture=gesture,
        clothes=_read_clothes(r),
        named=bool(names) or not r.has("names"),
    )


def _read_clothes(r: FieldReader) -> list[tuple[str, str]]:
    clothes: list[tuple[str, str]] = []
    for i, item in enumerate(r.items("clothes")):
        c = _read(r.source, field_path(r.path, f"clothes[{i}]"), item, _CLOTHING_KEYS)
        clothes.append(((c.text("color") or "").lower(), c.req_str("garment").lower()))
    return clothes


@dataclass(frozen=True, kw_only=True)
class Walk:
    """A walk scripted for a person of a scene (a mission's ``person`` step).

    Attributes:
        person: The person's id.
        path: Waypoints x, y [m] to walk through.
        speed: Walking speed [m/s]; ``None`` keeps the person's own.
        start_after: How long after the step they set off [s].
        pose: The pose they take when they stop (at once, with no path); ``None`` keeps theirs.
        gesture: The gesture they make from now on, ``none`` to stop; ``None`` keeps theirs.
    """

    person: str
    path: tuple[Vec2, ...]
    speed: float | None
    start_after: float
    pose: str | None = None
    gesture: str | None = None


_WALK_KEYS = ("id", "path", "speed", "start_after", "pose", "gesture")


def read_walk(data: Any, *, scene: Scene, source: str, field: str) -> Walk:
    """Validate a scripted walk against a scene, with the limits of a scene's ``people``.

    Raises:
        SceneError: A key is unknown, the person is not in the scene, or a value is out of range.
    """
    r = _read(source, field, data, _WALK_KEYS)
    person = r.req_str("id")
    if scene.kind_of(person) != "person":
        raise r.fail("id", f"no person {person!r} in the scene")
    path = _read_path(r)
    plan = _FloorPlan(list(scene.places.values()))
    for i, point in enumerate(path):
        plan.check(source, field_path(field, f"path[{i}]"), point)
    pose = r.text("pose")
    if pose is not None and pose not in POSES:
        raise r.fail("pose", f"{pose!r} is not one of {', '.join(POSES)}")
    gesture = r.text("gesture")
    if gesture is not None and gesture not in (*GESTURES, "none"):
        raise r.fail("gesture", f"{gesture!r} is not one of {', '.join(GESTURES)}, none")
    return Walk(
        person=person,
        path=tuple(path),
        speed=r.number("speed", None, _SPEED),
        start_after=r.number("start_after", 0.0, _DELAY) or 0.0,
        pose=pose,
        gesture=gesture,
    )


def read_detections(
    items: Any, *, source: str, known: Scene | Mapping[str, str], field: str = "detections"
) -> list[Detection]:
    """Validate a vision context: detections (as written, or already built) of known entities.

    Args:
        items: The list of detections.
        source: The file (or stream) they came from, for errors.
        known: The scene, or the ids of its entities, that an ``id`` must name.
        field: Where the list is in its file.

    Raises:
        SceneError: It is not a list, is longer than :data:`MAX_DETECTIONS`, or a detection is
            invalid or names no entity.
    """
    if not isinstance(items, list):
        raise SceneError(source, field, f"expected a list of detections, got {type(items).__name__}")
    if len(items) > MAX_DETECTIONS:
        raise SceneError(source, field, f"{len(items)} detections, more than the {MAX_DETECTIONS} allowed")
    detections = [
        d if isinstance(d, Detection) else _read_detection(source, f"{field}[{i}]", d)
        for i, d in enumerate(items)
    ]
    for i, det in enumerate(detections):
        exists = det.id in known if isinstance(known, Mapping) else known.kind_of(det.id or "") is not None
        if det.id is not None and not exists:
            raise SceneError(source, f"{field}[{i}].id", f"no entity {det.id!r}")
    return detections


def _read_detection(source: str, path: str, data: Any) -> Detection:
    r = _read(source, path, data, _DETECTION_KEYS)
    confidence = r.number("confidence", 1.0, _CONFIDENCE)
    assert confidence is not None
    box = r.vector("box", (_PIXEL, _PIXEL, _PIXEL, _PIXEL))
    return Detection(
        label=(r.req_str("label")).lower(),
        confidence=confidence,
        box=None if box is None else (box[0], box[1], box[2], box[3]),
        id=r.text("id"),
    )


def _place_dict(p: Place) -> dict[str, Any]:
    d: dict[str, Any] = {"id": p.id, "kind": p.kind, "names": list(p.names), "pose": list(p.pose)}
    for key in ("room", "height"):
        if getattr(p, key) is not None:
            d[key] = getattr(p, key)
    for key in ("position", "size", "bounds"):
        if getattr(p, key) is not None:
            d[key] = list(getattr(p, key))
    for key in ("supports", "contains", "restricted"):
        if getattr(p, key):
            d[key] = True
    if p.attributes:
        d["attributes"] = list(p.attributes)
    return d


def _object_dict(o: SceneObject) -> dict[str, Any]:
    d: dict[str, Any] = {"id": o.id, "type": o.type, "names": list(o.names)}
    if o.color:
        d["color"] = o.color
    if o.attributes:
        d["attributes"] = list(o.attributes)
    if o.at is not None:
        d["at"] = o.at
        d["relation"] = o.relation
    d["position"] = [round(v, 6) for v in o.position]
    d["size"] = list(o.size)
    d["mass"] = o.mass
    if o.hazards:
        d["hazards"] = list(o.hazards)
    if o.held_by is not None:
        d["held_by"] = o.held_by
    if o.contains:
        d["contains"] = True
    if o.content:
        d["content"] = o.content
    return d


def _person_dict(p: Person) -> dict[str, Any]:
    d: dict[str, Any] = {"id": p.id, "names": list(p.names), "position": [round(v, 6) for v in p.position]}
    if p.room is not None:
        d["room"] = p.room
    if p.path:
        d["path"] = [list(w) for w in p.path]
        d["speed"] = p.speed
        if p.start_after:
            d["start_after"] = p.start_after
    if p.pose != "standing":
        d["pose"] = p.pose
    if p.gesture:
        d["gesture"] = p.gesture
    if p.clothes:
        d["clothes"] = [
            {"color": color, "garment": garment} if color else {"garment": garment}
            for color, garment in p.clothes
        ]
    return d


def _detection_dict(det: Detection) -> dict[str, Any]:
    d: dict[str, Any] = {"label": det.label, "confidence": det.confidence}
    if det.box is not None:
        d["box"] = list(det.box)
    if det.id is not None:
        d["id"] = det.id
    return d
