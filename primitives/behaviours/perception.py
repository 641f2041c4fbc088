"""Perception and speech leaves: look around, detect what is wanted, say things.

What counts as seen is decided in :mod:`primitives.sensing`.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np
from py_trees.common import Status

from primitives.actions import EscortRequest
from primitives.behaviours.base import Leaf, one_of
from primitives.behaviours.motion import JointLeaf
from primitives.context import TaskContext
from primitives.sensing import ANY_OBJECT, Sighting, as_seen, candidates, matches, sight
from primitives.world import Scene

SPEECH_RATE = 2.8  # [words/s], about 170 words a minute
SPEECH_PAUSE = 0.3  # [s] before and after an utterance


class MoveHead(JointLeaf):
    """Turn the head to a pan/tilt (a step of a head scan)."""

    PARAMETERS = ("pan", "tilt")

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        pan: float = 0.0,
        tilt: float = 0.0,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, group="head", behaviour_class_name=behaviour_class_name)
        self.pan = pan  # [rad], positive to the left
        self.tilt = tilt  # [rad], positive down

    def goal_q(self) -> np.ndarray:
        lo = self.ctx.model.limits.lower[self._indices]
        hi = self.ctx.model.limits.upper[self._indices]
        return np.asarray(np.clip(np.array([self.pan, self.tilt]), lo, hi), dtype=float)


class Detect(Leaf):
    """Check which of the looked-for entities are visible now; record them in the task memory.

    ``accumulate`` (for counting) always succeeds and adds to what was found so far; otherwise
    the leaf succeeds when at least one is visible and fails when none is. ``pose``, ``gesture``
    and ``clothes`` keep only the people whose detection shows them so. What this look saw, as
    the camera reported it, is written to the task's blackboard under the key ``seen`` (when
    set), where the step's :class:`Report` reads it.
    """

    BTCPP_KIND = "Condition"

    PARAMETERS = ("item", "kind", "area", "accumulate", "pose", "gesture", "clothes", "seen")

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        item: str = "",
        kind: str = "",
        area: str = "",
        accumulate: bool = False,
        pose: str = "",
        gesture: str = "",
        clothes: str = "",
        seen: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.item = item
        self.kind = kind
        self.area = area
        self.accumulate = accumulate
        self.pose = pose
        self.gesture = gesture
        self.clothes = clothes
        self.seen = seen  # the blackboard key this look writes what it saw to

    def update(self) -> Status:
        wanted = candidates(self.ctx.scene, item=self.item, kind=self.kind, area=self.area)
        seen: dict[str, Sighting] = {}
        for e in wanted:
            s = sight(self.ctx, e)
            if s is not None and matches(s, pose=self.pose, gesture=self.gesture, clothes=self.clothes):
                seen[e] = s
        memory = self.ctx.memory
        if self.seen:
            memory.sightings.setdefault(self.seen, {})[self.name] = seen
        for e in seen:
            if e not in memory.found:
                memory.found.append(e)
        if self.accumulate:
            self.feedback_message = f"seen so far: {', '.join(memory.found) or 'nothing'}"
            return Status.SUCCESS
        if seen:
            self.feedback_message = f"sees {', '.join(seen)}"
            return Status.SUCCESS
        looked_for = (self.item or self.kind) + _filters(self.pose, self.gesture, self.clothes)
        if self.ctx.scene.detections and self.item:
            shown = sorted(self.ctx.scene.seen_ids()) or [d.label for d in self.ctx.scene.detections]
            self.feedback_message = (
                f"{looked_for} is not in the vision context (it shows: {', '.join(shown)})"
            )
        else:
            self.feedback_message = f"cannot see {looked_for}"
        return Status.FAILURE


class Say(Leaf):
    """Say a sentence through the speaker; take as long as saying it takes."""

    PARAMETERS: ClassVar[tuple[str, ...]] = ("text", "to", "escort")

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        text: str,
        to: str = "",
        escort: EscortRequest | None = None,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.text = text
        self.to = to
        self.escort = one_of(name, "escort", escort, EscortRequest) if escort is not None else None
        self._end = 0.0

    def utterance(self) -> str:
        """Return the text to say (subclasses compose it at activation)."""
        return self.text

    def initialise(self) -> None:
        text = self.utterance()
        self._end = self.ctx.clock.now() + speech_duration(text)
        self.ctx.memory.said.append(text)
        self.ctx.speaker.say(text, self.to or None)
        self.ctx.events("/speech", {"text": text, "to": self.to or None})
        if self.escort is not None and self.to:
            self.ctx.robot.escort(self.to, self.escort)  # the request itself, not words in a sentence
        self.feedback_message = f"saying {text!r}"

    def update(self) -> Status:
        return Status.SUCCESS if self.ctx.clock.now() >= self._end else Status.RUNNING


class Report(Say):
    """Say what an identify step found, how many, or the answer to its ``query``.

    The answer comes from what the step's :class:`Detect` leaves saw (their camera reports), not
    from the scene: a person's name (when the robot knows their face), pose or gesture; the
    objects seen in ``area`` (``list``); the ``biggest``/``smallest`` (by volume), ``thinnest``
    (by the smaller horizontal extent) or ``heaviest``/``lightest`` of them. A search or a
    question about someone that found nothing fails the step; a count, a list, a superlative or
    an "is there ..." that found nothing is answered ("I see nothing on the table.").
    """

    PARAMETERS = (
        "item",
        "kind",
        "count",
        "speak",
        "query",
        "area",
        "pose",
        "gesture",
        "clothes",
        "to",
        "seen",
    )

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        item: str = "",
        kind: str = "",
        count: bool = False,
        speak: bool = True,
        query: str = "",
        area: str = "",
        pose: str = "",
        gesture: str = "",
        clothes: str = "",
        to: str = "",
        seen: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, text="", to=to, behaviour_class_name=behaviour_class_name)
        self.seen = seen  # the blackboard key the step's looks wrote what they saw to
        self.item = item
        self.kind = kind
        self.count = count
        self.speak = speak
        self.query = query
        self.area = area
        self.pose = pose
        self.gesture = gesture
        self.clothes = clothes
        self._found_nothing = False

    def sightings(self) -> list[Sighting]:
        """What the step's looks saw, each entity once (its latest sighting), in the order first seen.

        The looks are the :class:`Detect` leaves that wrote to the blackboard key ``seen``. Without
        a key (a report on its own), the task memory's found entities, as they are now.
        """
        looks = self.ctx.memory.sightings.get(self.seen, {}) if self.seen else {}
        if not self.seen:
            now = self.ctx.clock.now()
            return [as_seen(self.ctx.scene, e, now) for e in self.ctx.memory.found]
        first: dict[str, float] = {}
        latest: dict[str, Sighting] = {}
        for look in looks.values():
            for e, s in look.items():
                first[e] = min(first.get(e, s.time), s.time)
                if e not in latest or s.time >= latest[e].time:
                    latest[e] = s
        return [latest[e] for e in sorted(latest, key=lambda e: first[e])]

    def utterance(self) -> str:
        scene = self.ctx.scene
        seen = self.sightings()
        filters = _filters(self.pose, self.gesture, self.clothes)
        if self.query in PERSON_QUERIES:
            if not seen:
                self._found_nothing = True
                return f"I could not find {self._wanted(filters)}."
            return _about_person(scene, seen[0], self.query)
        if self.query == "list":
            return _listing(scene, seen, self.kind, self._where())
        if self.query in SUPERLATIVES:
            return _superlative(scene, seen, self.kind, self._where(), self.query)
        found = [s.id for s in seen]
        if self.count and filters:
            n = len(found)
            where = self._where()
            if n == 1:
                return f"There is 1 {self.kind or 'thing'}{filters} {where}."
            return f"There are {n or 'no'} {plural(self.kind or 'thing')}{filters} {where}."
        if self.count:
            noun = self.kind if len(found) == 1 else plural(self.kind or "thing")
            room = self._room()
            here = f" {self._where()}" if room or self.area else ""
            if not found:
                return f"I see no {noun}{here}."
            listed = "; ".join(describe(scene, e, with_room=not room) for e in found)
            return f"I see {len(found)} {noun}{here}: {listed}."
        if not found and self.kind and self.speak:
            # "Are there any people in the kitchen?": none is an answer, not a failure.
            here = f" {self._where()}" if self._room() or self.area else ""
            return f"I see no {plural(self.kind)}{filters}{here}."
        if not found:
            self._found_nothing = True
            return f"I could not find {self._wanted(filters)}."
        return describe(scene, found[0], sentence=True)

    def _wanted(self, filters: str) -> str:
        if self.item:
            return _name(self.ctx.scene, self.item) if self.ctx.scene.kind_of(self.item) else self.item
        return f"{_article(self.kind)}{filters}" if self.kind else "anything"

    def _room(self) -> str | None:
        base = self.ctx.robot.base_state()
        return self.ctx.scene.room_at(base.x, base.y)

    def _where(self) -> str:
        """Where the step looked: its area ("on the table", "in the kitchen"), else the room here."""
        if self.area:
            return _place_phrase(self.ctx.scene, self.area)
        room = self._room()
        return _place_phrase(self.ctx.scene, room) if room else "here"

    def initialise(self) -> None:
        self._found_nothing = False
        if self.speak:
            super().initialise()
        else:
            self.utterance()
            self._end = self.ctx.clock.now()

    def update(self) -> Status:
        status = super().update()
        if status == Status.SUCCESS and self._found_nothing:
            what = (self.item or self.kind) + _filters(self.pose, self.gesture, self.clothes)
            self.feedback_message = f"could not find {what}"
            return Status.FAILURE
        return status


PERSON_QUERIES = ("name", "pose", "gesture")
"""Questions about one person, answered from how the camera sees them."""
SUPERLATIVES = ("biggest", "smallest", "thinnest", "heaviest", "lightest")
"""Questions that pick one of the objects seen, by size or mass."""
GESTURE_PHRASES = {
    "waving": "waving",
    "raising_left_arm": "raising their left arm",
    "raising_right_arm": "raising their right arm",
    "pointing_left": "pointing to their left",
    "pointing_right": "pointing to their right",
}
POSE_PHRASES = {"standing": "standing", "sitting": "sitting", "lying": "lying down"}


def _filters(pose: str, gesture: str, clothes: str) -> str:
    """The people filters as words after a noun: " sitting and waving, wearing a blue jacket"."""
    doing = [w for w in (POSE_PHRASES.get(pose, pose), GESTURE_PHRASES.get(gesture, gesture)) if w]
    words = " and ".join(doing)
    if clothes:
        worn = " ".join(clothes.split())
        plain = worn in _COLOURS or worn.endswith(("s", "wear"))  # "blue", "jeans", "sportswear"
        worn = worn if plain else _article(worn)
        words += (", wearing " if words else "wearing ") + worn
    return f" {words}" if words else ""


_COLOURS = frozenset(
    ("black", "white", "gray", "grey", "red", "blue", "green", "yellow", "orange", "purple", "pink", "brown")
)


def _person_subject(scene: Scene, s: Sighting) -> str:
    if s.id == scene.operator.id:
        return "You"
    return s.name or "The person"


def _about_person(scene: Scene, s: Sighting, query: str) -> str:
    """Answer a name, pose or gesture question from a sighting of a person."""
    if s.label != "person":
        return f"{_name(scene, s.id)[:1].upper()}{_name(scene, s.id)[1:]} is not a person."
    subject = _person_subject(scene, s)
    verb = "are" if subject == "You" else "is"
    if query == "name":
        if s.name:
            return f"Their name is {s.name}."
        return "I don't know your name." if subject == "You" else "I don't know their name."
    if query == "pose":
        return f"{subject} {verb} {POSE_PHRASES.get(s.pose or '', s.pose or 'standing')}."
    if s.gesture:
        return f"{subject} {verb} {GESTURE_PHRASES.get(s.gesture, s.gesture.replace('_', ' '))}."
    return f"{subject} {verb} not making any gesture."


def _noun(kind: str) -> str:
    return "object" if not kind or kind in ANY_OBJECT else kind


def _listing(scene: Scene, seen: list[Sighting], kind: str, where: str) -> str:
    """Say which objects were seen: "On the table I see a red cup, a fork and two plates."."""
    objects = [s for s in seen if s.label != "person"]
    if not objects:
        return f"I see nothing {where}." if _noun(kind) == "object" else f"I see no {plural(kind)} {where}."
    counts: dict[str, int] = {}
    for s in objects:
        noun = _object_noun(scene, s)
        counts[noun] = counts.get(noun, 0) + 1
    items = [_article(noun) if n == 1 else f"{_number(n)} {plural(noun)}" for noun, n in counts.items()]
    return f"{where[:1].upper()}{where[1:]} I see {_and(items)}."


def _superlative(scene: Scene, seen: list[Sighting], kind: str, where: str, query: str) -> str:
    """Say which seen object is the biggest, smallest, thinnest, heaviest or lightest."""
    objects = [s for s in seen if s.label != "person"]
    noun = _noun(kind)
    if not objects:
        return f"I see no {plural(noun)} {where}."
    if len(objects) == 1:
        return f"The only {noun} {where} is {_name(scene, objects[0].id)}."
    value = {s.id: _measure(s, query) for s in objects}
    pick = max if query in ("biggest", "heaviest") else min
    best = pick(value.values())
    winners = [s for s in objects if math.isclose(value[s.id], best, rel_tol=1e-9, abs_tol=1e-12)]
    if len(winners) > 1:
        names = _and([_name(scene, s.id) for s in winners])
        return f"The {query} {plural(noun)} {where} are {names}."
    return f"The {query} {noun} {where} is {_name(scene, winners[0].id)}."


def _measure(s: Sighting, query: str) -> float:
    """Size or mass of a sighting for a superlative: volume, smaller horizontal extent, or mass."""
    size = s.size or (0.0, 0.0, 0.0)
    if query in ("heaviest", "lightest"):
        return s.mass if s.mass is not None else 0.0
    if query == "thinnest":
        return min(size[0], size[1])
    return size[0] * size[1] * size[2]


def _object_noun(scene: Scene, s: Sighting) -> str:
    """The colour seen and the object's name ("red cup")."""
    o = scene.obj(s.id)
    noun = o.names[0] if o.names else s.label.replace("_", " ")
    return f"{s.color} {noun}" if s.color else noun


def _number(n: int) -> str:
    words = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
    return words[n] if n < len(words) else str(n)


def _and(items: list[str]) -> str:
    return items[0] if len(items) == 1 else f"{', '.join(items[:-1])} and {items[-1]}"


def _place_phrase(scene: Scene, place_id: str) -> str:
    """Where an area is, with its preposition: "in the kitchen", "on the table", "in the sink"."""
    place = scene.place(place_id)
    preposition = "on" if place.kind == "furniture" and (place.supports or not place.contains) else "in"
    return f"{preposition} {_place_name(scene, place_id)}"


def _place_name(scene: Scene, place_id: str) -> str:
    """The place's first name ("the table"), or one no other place has when another shares it."""
    place = scene.place(place_id)
    if not place.names:
        return "the " + place_id.replace("_", " ")
    shared = {n for p in scene.places.values() if p.id != place_id for n in p.names}
    own = [n for n in place.names if n not in shared]
    return "the " + (place.names[0] if place.names[0] not in shared or not own else own[0])


def speech_duration(text: str) -> float:
    """How long saying a text takes [s]: proportional to its words, with short pauses."""
    return 2 * SPEECH_PAUSE + len(text.split()) / SPEECH_RATE


def plural(noun: str) -> str:
    """A plain English plural, good enough for object types."""
    irregular = {"person": "people", "knife": "knives", "shelf": "shelves", "child": "children"}
    if noun in irregular:
        return irregular[noun]
    if noun.endswith(("s", "sh", "ch", "x")):
        return noun + "es"
    if noun.endswith("y") and noun[-2:-1] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


def _article(noun: str) -> str:
    return ("an " if noun[:1] in "aeiou" else "a ") + noun


def _name(scene: Scene, entity: str) -> str:
    kind = scene.kind_of(entity)
    if kind == "object":
        o = scene.obj(entity)
        return f"the {o.color + ' ' if o.color else ''}{o.names[0] if o.names else o.type}"
    if kind == "person":
        if entity == scene.operator.id:
            return "you"
        person = scene.person(entity)
        return person.names[0].title() if person.named and person.names else "the person"
    if kind == "place":
        return "the " + scene.place(entity).names[0]
    return entity


def describe(scene: Scene, entity: str, *, sentence: bool = False, with_room: bool = True) -> str:
    """Say where an entity is: "the red cup on the kitchen table in the kitchen"."""
    name = _name(scene, entity)
    kind = scene.kind_of(entity)
    where = ""
    if kind == "object":
        o = scene.obj(entity)
        if o.held_by in ("left", "right"):
            where = f"in my {o.held_by} hand"
        elif o.held_by:
            where = f"with {_name(scene, o.held_by)}"
        elif o.at is not None:
            place = scene.place(o.at)
            where = f"{o.relation} {_name(scene, o.at)}"
            room = scene.room_of(entity)
            if place.kind != "room" and room and with_room:
                where += f" in {_name(scene, room)}"
    elif kind == "person":
        room = scene.room_of(entity)
        where = f"in {_name(scene, room)}" if room else "here"
    if sentence:
        verb = "are" if name == "you" else "is"
        return f"{name[:1].upper()}{name[1:]} {verb} {where}.".replace("  ", " ")
    return f"{name} {where}".strip()
