"""Grounding: which scene entity a noun phrase means.

A phrase's head gives a pool of entities ("cup" → every entity named cup; "one" → things like the
last one mentioned; "it" → the last object mentioned), its words filter the pool (colour,
attributes, "on the counter", "in the kitchen", "next to the bottle", "Alice's", "that you see"),
and when several entities are left for a definite singular phrase, tie-breakers are tried in
order, each only when it singles one out:

1. what the robot holds, for the object of "put"/"give"/"bring" (and what it does *not* hold,
   for "pick up");
2. the conversation: the candidate mentioned most recently;
3. the vision context: the only candidate a current detection is associated with
   (detections with an ``id`` and at least :data:`MIN_CONFIDENCE`).

If that still leaves several, the result is a question (:class:`Ambiguous`), never a guess; a
phrase that matches nothing is :class:`Unsupported`, naming the words. Indefinite phrases ("a
cup", "any cup") pick one on purpose: one that is seen, else the one nearest the robot.

Grounding scales with the scene: what does not move (objects by type, how many places share a
name) is indexed once per set of scene names, and "on the table", "in the kitchen", "near the
sofa" compare each candidate with the few targets around it, never every pair.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from weakref import WeakKeyDictionary

from executive.language import lexicon as lx
from executive.language.pipeline import SceneNames
from executive.language.syntax import NounPhrase, PrepPhrase
from primitives.actions import Step
from primitives.vocabulary import Vocabulary, vocabulary_for
from primitives.world import PERSON_AT, Person, Place, Scene

MIN_CONFIDENCE = 0.5  # detections below this do not count as "seen"
ROBOT_HANDS = ("left", "right")  # ``held_by`` values meaning the robot holds the object
OBJECT = frozenset({"object"})
PLACE = frozenset({"place"})
PERSON = frozenset({"person"})
ANYTHING = frozenset({"object", "place", "person"})
_MAX_MENTIONS = 24


@dataclass(frozen=True)
class _SceneIndex:
    """What grounding looks up in a scene and that only changes with its names.

    Attributes:
        by_type: Object type → ids of the objects of that type, in scene order.
        place_names: Name → how many places are called that.
    """

    by_type: dict[str, tuple[str, ...]]
    place_names: Counter[str]


# One index per compiled set of names: the pipeline compiles a new SceneNames whenever ids,
# names or types change, and those are all an index depends on.
_INDEXES: WeakKeyDictionary[SceneNames, _SceneIndex] = WeakKeyDictionary()


def _index_for(scene: Scene, names: SceneNames) -> _SceneIndex:
    index = _INDEXES.get(names)
    if index is None:
        by_type: dict[str, list[str]] = {}
        for obj in scene.objects.values():
            by_type.setdefault(obj.type, []).append(obj.id)
        place_names = Counter(name for place in scene.places.values() for name in set(place.names))
        index = _SceneIndex({k: tuple(v) for k, v in by_type.items()}, place_names)
        _INDEXES[names] = index
    return index


class _Neighbours:
    """Entities filed by floor position, to find those within a radius of a point quickly."""

    def __init__(self, entries: Iterable[tuple[str, tuple[float, float] | None]], radius: float) -> None:
        self.radius = radius  # [m]
        self.cell = radius * 1.01  # [m] a little wider, so that a neighbour is never two cells away
        self.cells: dict[tuple[int, int], list[tuple[str, tuple[float, float]]]] = {}
        for entity, where in entries:
            if where is not None:
                self.cells.setdefault(self._key(where), []).append((entity, where))

    def _key(self, point: tuple[float, float]) -> tuple[int, int]:
        return (math.floor(point[0] / self.cell), math.floor(point[1] / self.cell))

    def within(self, point: tuple[float, float] | None, exclude: str | None) -> set[str]:
        """Return the entities within the radius of a point (``math.dist(point, theirs)``)."""
        if point is None:
            return set()
        i, j = self._key(point)
        return {
            entity
            for di in (-1, 0, 1)
            for dj in (-1, 0, 1)
            for entity, where in self.cells.get((i + di, j + dj), ())
            if entity != exclude and math.dist(point, where) <= self.radius
        }


_SUPERLATIVE_FORMS = frozenset(
    ["biggest", "largest", "smallest", "tiniest", "heaviest", "lightest", "thinnest", "slimmest", "narrowest"]
)
_SPATIAL_RADIUS = 3.0  # [m] how far "left of the sofa" reaches from a place or a person
_SPATIAL_RADIUS_OBJECT = 0.8  # [m] ... from an object ("the cup left of the bottle")


class Unsupported(Exception):  # noqa: N818 - a parse outcome, raised to unwind the grammar
    """The phrase cannot be grounded; ``reason`` says which words were not understood."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


class Ambiguous(Exception):  # noqa: N818 - a parse outcome, raised to unwind the grammar
    """The phrase fits several entities equally; the user must say which.

    Attributes:
        np: The phrase.
        phrase: The phrase as written ("the cup").
        candidates: The ids it may mean.
        question: What to ask ("Which cup do you mean: ...?").
    """

    def __init__(self, np: NounPhrase, phrase: str, candidates: list[str], question: str) -> None:
        super().__init__(question)
        self.np = np
        self.phrase = phrase
        self.candidates = candidates
        self.question = question


@dataclass
class Discourse:
    """What the conversation has established so far.

    Attributes:
        mentions: Entity ids, most recently mentioned last.
        group: The ids of the last phrase that meant several things ("them").
        place: The last place mentioned ("there").
        expected_held: Objects earlier commands grasped and did not put down since (the robot
            may not have executed them yet; the live scene is asked first).
        origins: Where each mentioned object stood when it was last seen at a place:
            id → (place id, relation), for "put it back".
        last_steps: The steps of the last command that parsed, for "do it again".
    """

    mentions: list[str] = field(default_factory=list)
    group: list[str] = field(default_factory=list)
    place: str | None = None
    expected_held: list[str] = field(default_factory=list)
    origins: dict[str, tuple[str, str]] = field(default_factory=dict)
    last_steps: tuple[Step, ...] = ()

    def restore(self, other: Discourse) -> None:
        """Take over another conversation state, in place (undo a tentative grounding)."""
        self.mentions[:] = other.mentions
        self.group[:] = other.group
        self.place = other.place
        self.expected_held[:] = other.expected_held
        self.origins.clear()
        self.origins.update(other.origins)
        self.last_steps = other.last_steps

    def copy(self) -> Discourse:
        """Return an independent copy (one command works on a copy, committed when it parses)."""
        return Discourse(
            list(self.mentions),
            list(self.group),
            self.place,
            list(self.expected_held),
            dict(self.origins),
            self.last_steps,
        )


@dataclass
class Ref:
    """A grounded phrase.

    Attributes:
        ids: The entities (one unless the phrase is plural).
        kind: ``object``, ``place`` or ``person``.
        np: The phrase.
        indefinite: "a cup": any one would do (identify searches the category instead).
        category: The common ``type`` of the entities, for "find a cup" and counting.
    """

    ids: list[str]
    kind: str
    np: NounPhrase | None = None
    indefinite: bool = False
    category: str | None = None

    @property
    def id(self) -> str:
        """Return the single entity (the first, for a plural reference)."""
        return self.ids[0]


class Grounder:
    """Resolves noun phrases against a scene, the conversation and the vision context.

    Args:
        scene: The live scene (read now; nothing that can move is cached).
        names: The scene's compiled names.
        text: The normalised command (for quoting phrases).
        discourse: The conversation so far; updated as phrases are grounded.
        overrides: Phrase start offset → id, from answers to earlier questions.
        restrict: Candidate ids an answer chooses among ("the red one", "the first one").
    """

    def __init__(
        self,
        scene: Scene,
        names: SceneNames,
        text: str,
        discourse: Discourse,
        overrides: dict[int, str] | None = None,
        restrict: list[str] | None = None,
    ) -> None:
        self.scene = scene
        self.names = names
        self.text = text
        self.discourse = discourse
        self.overrides = overrides or {}
        self.restrict = restrict
        self._seen: set[str] | None = None
        self._held: list[str] | None = None
        self._index: _SceneIndex | None = None
        self.assumed: list[str] = []  # unknown words set aside (ParseResult.assumed)

    @property
    def index(self) -> _SceneIndex:
        """The scene's index (built on first use, then shared by every parse on these names)."""
        if self._index is None:
            self._index = _index_for(self.scene, self.names)
        return self._index

    # ------------------------------------------------------------------ state of the world

    def held(self) -> list[str]:
        """Return the objects the robot holds (live), then those it is expected to hold."""
        if self._held is None:  # the scene does not change while one command is grounded
            self._held = [o.id for o in self.scene.objects.values() if o.held_by in ROBOT_HANDS]
        live = self._held
        return live + [i for i in self.discourse.expected_held if i not in live and i in self.scene.objects]

    def seen(self) -> set[str]:
        """Return the ids current detections are associated with."""
        if self._seen is None:
            self._seen = {
                d.id for d in self.scene.detections if d.id is not None and d.confidence >= MIN_CONFIDENCE
            }
        return self._seen

    def there(self) -> str:
        """Return the place "there" means: the last place mentioned, else where the last object stands.

        Raises:
            Unsupported: Nothing was mentioned that has a place.
        """
        if self.discourse.place is not None:
            return self.discourse.place
        for entity in reversed(self.discourse.mentions):
            if entity in self.scene.objects:
                obj = self.scene.objects[entity]
                if obj.at is not None and obj.held_by is None:
                    return obj.at
        raise Unsupported("I don't know where 'there' is.")

    def kind_of(self, entity_id: str) -> str:
        return self.scene.kind_of(entity_id) or "object"

    # ------------------------------------------------------------------ resolution

    def resolve(self, np: NounPhrase, kinds: frozenset[str], purpose: str, *, prefer: str = "") -> Ref:
        """Ground a phrase to entities of the given kinds.

        Args:
            np: The phrase.
            kinds: Which kinds of entity may be meant (``object``, ``place``, ``person``).
            purpose: What the robot would do with it, for messages ("pick up", "go to").
            prefer: ``held`` or ``free``: the first tie-breaker (see the module docstring).

        Returns:
            The grounded reference; also recorded in the conversation.

        Raises:
            Unsupported: Nothing fits; the reason names the words.
            Ambiguous: Several entities fit equally.
        """
        if np.start in self.overrides:
            entity = self.overrides[np.start]
            ref = Ref([entity], self.kind_of(entity), np)
            self.mention(ref)
            return ref
        pronoun = self._pronoun(np, kinds, purpose)
        if pronoun is not None:
            self.mention(pronoun)
            return pronoun
        pool = self.candidates(np, kinds, purpose)
        indefinite = np.det == "indef" or (
            np.head is not None and lx.GENERIC_DETERMINED.get(np.head.key) == "indef"
        )
        if np.plural and np.count is None:
            ref = Ref(pool, self.kind_of(pool[0]), np, category=self.category(pool, np))
        elif np.count is not None and np.count > 1:
            if np.count > len(pool):
                raise Unsupported(f"There are only {len(pool)} of {np.text!r} here, not {np.count}.")
            ref = Ref(
                self._rank(pool, prefer)[: np.count],
                self.kind_of(pool[0]),
                np,
                category=self.category(pool, np),
            )
        elif indefinite:
            ref = Ref(self._rank(pool, prefer)[:1], self.kind_of(pool[0]), np, True, self.category(pool, np))
        else:
            # Words we do not know ("coffee" in "the coffee mug") are set aside only when the rest
            # of the phrase names one entity; they never decide between several.
            chosen = pool if len(pool) == 1 or np.unknown else self.tie_break(pool, prefer)
            if len(chosen) != 1:
                raise Ambiguous(np, np.text, chosen, self.question(np, chosen))
            ref = Ref(chosen, self.kind_of(chosen[0]), np, category=self.category(chosen, np))
        for word in np.unknown:
            if word.text.lower() not in self.assumed:
                self.assumed.append(word.text.lower())
        self.mention(ref)
        return ref

    def candidates(self, np: NounPhrase, kinds: frozenset[str], purpose: str) -> list[str]:
        """Return every entity the phrase's words fit, before tie-breaking (never empty).

        Raises:
            Unsupported: Nothing fits.
        """
        pool = self._pool(np, kinds, purpose)
        pool = self._filter(np, pool, kinds)
        if self.restrict is not None and np.ordinal is not None:
            restricted = [i for i in self.restrict if i in pool] or pool
            index = np.ordinal - 1 if np.ordinal > 0 else len(restricted) + np.ordinal
            if not 0 <= index < len(restricted):
                raise Unsupported(f"There is no {np.text!r}: I asked about {len(restricted)}.")
            return [restricted[index]]
        if np.ordinal is not None:
            raise Unsupported(f"I don't know which one is {np.text!r}; please describe it.")
        return pool

    def _pronoun(self, np: NounPhrase, kinds: frozenset[str], purpose: str) -> Ref | None:
        if np.head_kind == "here":
            return Ref(["operator"], "person", np)
        if np.head_kind == "there":
            return Ref([self.there()], "place", np)
        if np.head_kind != "pronoun":
            return None
        value = np.head_value
        word = np.head.text if np.head is not None else np.text
        if value == "operator":
            if "person" not in kinds:
                raise Unsupported(f"I can't {purpose} you.")
            return Ref(["operator"], "person", np)
        if value == "robot":
            raise Unsupported(f"{word!r} is me; I can't {purpose} myself.")
        if value == "person" or (value == "them" and kinds == PERSON):
            people = [
                i
                for i in reversed(self.discourse.mentions)
                if self.kind_of(i) == "person" and i != "operator"
            ]
            if value == "them":
                group = [i for i in self.discourse.group if self.kind_of(i) == "person"]
                if group:
                    return Ref(group, "person", np)
            if not people or "person" not in kinds:
                raise Unsupported(f"I don't know who {word!r} is.")
            return Ref(people[:1], "person", np)
        if value == "them":
            group = [i for i in self.discourse.group if self.kind_of(i) in kinds]
            if group:
                return Ref(group, self.kind_of(group[0]), np, category=self.category(group, np))
            plural = [  # "get the cookies and put them ...": one thing with a plural name
                i
                for i in reversed(self.discourse.mentions)
                if self.kind_of(i) == "object" and "object" in kinds and self._plural_named(i)
            ]
            if plural:
                return Ref(plural[:1], "object", np, category=self.category(plural[:1], np))
            raise Unsupported(f"I don't know what {word!r} refers to.")
        recent = [
            i for i in reversed(self.discourse.mentions) if self.kind_of(i) in kinds and i != "operator"
        ]
        if kinds == OBJECT or "object" in kinds:
            objects = [i for i in recent if self.kind_of(i) == "object"]
            if objects:
                return Ref(objects[:1], "object", np, category=self.category(objects[:1], np))
            held = self.held()
            if len(held) == 1:
                return Ref(held, "object", np, category=self.category(held, np))
        if recent:
            return Ref(recent[:1], self.kind_of(recent[0]), np)
        raise Unsupported(f"I don't know what {word!r} refers to.")

    def _pool(self, np: NounPhrase, kinds: frozenset[str], purpose: str) -> list[str]:
        scene = self.scene
        kind = np.head_kind
        if kind == "name" and np.head is not None:
            ids = [i for i in np.head.ids if scene.kind_of(i) is not None]
            pool = [i for i in ids if self.kind_of(i) in kinds]
            if not pool:
                if ids:
                    raise Unsupported(self._wrong_kind(np, ids[0], purpose))
                raise Unsupported(f"I don't know of any {np.head.text!r} here.")
            return pool
        if kind == "unknown":
            raise Unsupported(f"I don't know of any {np.head_value!r} here.")
        if kind == "generic":
            value = np.head_value
            if value == "object" and "object" in kinds:
                return list(scene.objects)
            if value == "person" and "person" in kinds:
                return list(scene.people)
            if value == "room" and "place" in kinds:
                return [p.id for p in scene.places.values() if p.kind == "room"]
            if value == "place" and "place" in kinds:
                return list(scene.places)
            if value != "one":
                raise Unsupported(f"I can't {purpose} {np.text!r}.")
        # "one", or no head at all: "the red one", "the first", "the big"
        if np.head is None and not np.adjectives and np.ordinal is None and np.det != "other":
            raise Unsupported(f"I don't understand {np.text!r}.")
        if self.restrict is not None:
            return list(self.restrict)
        recent = [
            i
            for i in reversed(self.discourse.mentions)
            if self.kind_of(i) in kinds and self.kind_of(i) == "object"
        ]
        if recent:
            category = scene.objects[recent[0]].type
            same = list(self.index.by_type.get(category, ()))
            if np.det == "other" or len(same) > 1:
                return same
        pool = [o for o in scene.objects if "object" in kinds]
        if not pool:
            raise Unsupported(f"I don't know what {np.text!r} means here.")
        return pool

    def _filter(self, np: NounPhrase, pool: list[str], kinds: frozenset[str]) -> list[str]:
        scene = self.scene
        noun = self._noun(np)
        for adjective in np.adjectives:
            if adjective in _SUPERLATIVE_FORMS:
                continue  # "the heaviest drink": decided among what the rest of the phrase fits
            value = lx.ADJECTIVE_SYNONYMS.get(adjective, adjective)
            kept = [i for i in pool if self._has_adjective(i, adjective, value)]
            if not kept:
                raise Unsupported(f"There is no {adjective} {noun} here.")
            pool = kept
        if np.pose or np.gesture or np.clothes:
            vocabulary = vocabulary_for(scene)
            kept = [
                i for i in pool if self.kind_of(i) == "person" and _looks(scene.person(i), np, vocabulary)
            ]
            if not kept:
                raise Unsupported(f"I don't know of anyone here who fits {np.text!r}.")
            pool = kept
        for modifier in np.modifiers:
            kept, _ = self._locate(pool, "in", list(modifier.ids), exclude_self=False)
            if not kept:
                raise Unsupported(f"There is no {noun} in the {modifier.text} here.")
            pool = kept
        if np.possessor is not None and self._names_place(np.possessor):
            pool = self.filter_location(pool, "in", "'s", np.possessor, noun)  # "the kitchen's counter"
        elif np.possessor is not None:
            owners = self.candidates(np.possessor, PERSON, "find")
            kept = [i for i in pool if i in scene.objects and scene.objects[i].held_by in owners]
            if not kept:
                raise Unsupported(f"{np.possessor.text.title()} is not holding any {noun}.")
            pool = kept
        for pp in np.postmods:
            if pp.relation == "of":
                pool = self._filter_of(np, pool, pp, noun)
                continue
            if pp.relation == "between" and pp.other is not None:
                pool = self._between(pool, pp, noun)
                continue
            try:
                pool = self.filter_location(pool, pp.relation, pp.word, pp.np, noun, pp.spatial)
            except Unsupported as problem:
                if self._only_one(np, pool, pp):
                    continue  # "the woman in the white blouse in the study": people move
                if len(pool) == 1 and self.kind_of(pool[0]) == "object":
                    raise Unsupported(
                        f"{problem.reason[:-1]}: {self.describe(pool[0])} is the only one."
                    ) from None
                raise
            if pp.spatial is not None and not np.plural and len(pool) > 1:
                pool = pool[:1] if pp.spatial != "centre" else self._central(pool, pp.np)
        superlative = next((lx.SUPERLATIVES[a] for a in np.adjectives if a in _SUPERLATIVE_FORMS), None)
        if superlative is not None and len(pool) > 1 and not np.plural:
            pool = self._extreme(pool, superlative)
        if np.side is not None and len(pool) > 1:
            pool = self._side(pool, np.side)
        if np.seen:
            kept = [i for i in pool if i in self.seen()]
            if not kept:
                raise Unsupported(f"I don't see {np.text!r} right now.")
            pool = kept
        if np.held:
            held = self.held()
            kept = [i for i in pool if i in held]
            if not kept:
                raise Unsupported(f"I'm not holding {np.text!r}.")
            pool = kept
        if np.det == "other" and len(pool) > 1:
            recent = [i for i in reversed(self.discourse.mentions) if i in pool]
            if recent:
                pool = [i for i in pool if i != recent[0]]
        return pool

    def _only_one(self, np: NounPhrase, pool: list[str], pp: PrepPhrase) -> bool:
        """Tell whether a phrase names one person without where it is said to be.

        Then the place is where the speaker last saw them, not a description that rules them out
        (people move): "greet the woman in the white blouse in the study". Someone described by
        the place alone ("the person in the study") is never kept so, nor a thing (the scene knows
        where things are: "the apple on the counter" when it is on the table is a mistake to point
        out, not to act on).
        """
        if len(pool) != 1 or pp.spatial is not None or pp.relation not in ("in", "on", "at", "near", "from"):
            return False
        if self.kind_of(pool[0]) != "person":
            return False
        if np.head_kind == "generic":
            return bool(np.pose or np.gesture or np.clothes) and np.head_value == "person"
        return np.head_kind == "name" and not np.plural

    def _names_place(self, np: NounPhrase) -> bool:
        return (
            np.head is not None and bool(np.head.ids) and all(self.kind_of(i) == "place" for i in np.head.ids)
        )

    def _filter_of(self, np: NounPhrase, pool: list[str], pp: PrepPhrase, noun: str) -> list[str]:
        """Filter by an "of" phrase: where it is ("the counter of the kitchen") or what it holds."""
        inner = pp.np
        if inner.head_kind == "name" and inner.head is not None and set(inner.head.ids) & set(pool):
            return [i for i in pool if i in inner.head.ids]  # "a bottle of water": the water bottle
        if inner.head_kind == "name" and inner.head is not None:
            kinds = {self.kind_of(i) for i in inner.head.ids if self.scene.kind_of(i) is not None}
            if kinds & {"place", "object"}:
                return self.filter_location(pool, "in", "of", inner, noun)
        word = (inner.head.key if inner.head is not None else inner.text).lower()
        if inner.head_kind in ("unknown", "name", "generic") and inner.head is not None:
            holding, unknown = [], []
            for entity in pool:
                obj = self.scene.objects.get(entity)
                if obj is None:
                    continue
                if obj.content == word or any(word in name.split() for name in obj.names):
                    holding.append(entity)
                elif obj.content is None:
                    unknown.append(entity)
            if holding:
                return holding
            if unknown:  # nothing says what they hold: "of water" is set aside like an unknown word
                if word not in self.assumed:
                    self.assumed.append(word)
                np.unknown.append(inner.head)
                return unknown
            raise Unsupported(f"There is no {noun} of {inner.text} here.")
        raise Unsupported(f"I don't understand {np.text!r}.")

    def filter_location(
        self,
        pool: list[str],
        relation: str,
        word: str,
        where: NounPhrase,
        noun: str,
        spatial: str | None = None,
    ) -> list[str]:
        """Keep the entities that stand ``relation`` ("on", "in", "near", "from") the phrase ``where``.

        The location phrase may itself be ambiguous ("the cup on the table" with two tables): every
        entity it could mean counts, and the one that was used is mentioned.

        Raises:
            Unsupported: The preposition is not a location, or nothing stands there.
        """
        if relation not in ("on", "in", "at", "from", "near", "to"):
            raise Unsupported(f"I don't understand {word!r} in {noun!r} {word} {where.text!r}.")
        if where.head_kind in ("here", "there") or where.head_kind == "pronoun":
            places = self._pronoun(where, ANYTHING, "find")
            targets = places.ids if places is not None else []
        else:
            targets = self.candidates(where, ANYTHING, "find")
        rel = "near" if relation == "near" else "in"
        if all(self.kind_of(i) == "person" for i in pool) and any(
            self.kind_of(t) == "object" or (t in self.scene.places and self.scene.places[t].kind != "room")
            for t in targets
        ):
            kept_people = self._people_by(pool, targets)  # "the person at the door", "by the sofa"
            if kept_people:
                return kept_people
        if spatial is not None and spatial != "centre":
            kept, hits = self._spatial(pool, spatial, targets)
        else:
            kept, hits = self._locate(pool, rel, targets, exclude_self=True)
        if not kept:
            raise Unsupported(f"There is no {noun} {'at' if relation == 'from' else word} {where.text}.")
        used = [t for t in targets if t in hits]
        if len(used) == 1:
            self.mention(Ref(used, self.kind_of(used[0])))
        return kept

    def _locate(
        self, pool: list[str], relation: str, targets: list[str], *, exclude_self: bool
    ) -> tuple[list[str], set[str]]:
        """Find which of a pool are ``relation`` (``in``/``near``) any of the targets.

        The same answers as asking :meth:`_located` for every pair, in time that grows with the
        pool and the targets, not their product: an entity is looked up in the set of targets it
        stands on or in, and distances are measured to the targets filed around it only.

        Args:
            pool: The candidates.
            relation: ``in`` (on, in, at) or ``near``.
            targets: Where they should be.
            exclude_self: An entity does not count as located relative to itself.

        Returns:
            The candidates located so (in pool order), and every target some kept candidate is
            located relative to (itself included).
        """
        scene = self.scene
        kept: list[str] = []
        hits: set[str] = set()
        target_set = set(targets)
        if relation == "near":
            near = _Neighbours(((t, self.position(t)) for t in targets), lx.NEAR_RADIUS)
            for entity in pool:
                found = near.within(self.position(entity), entity if exclude_self else None)
                if found:
                    kept.append(entity)
                    hits |= found
            hits.update(e for e in kept if e in target_set and self.position(e) is not None)
            return kept, hits
        objects = [t for t in targets if t in scene.objects]
        close = _Neighbours(((t, self.position(t)) for t in objects), lx.NEAR_RADIUS / 2) if objects else None
        for entity in pool:
            found = self._places_of(entity) & target_set
            found.discard(entity)
            if close is not None and entity in scene.objects:
                found |= close.within(self.position(entity), entity if exclude_self else None)
            if found:
                kept.append(entity)
                hits |= found
        hits.update(e for e in kept if e in target_set and e in scene.objects)
        return kept, hits

    def _people_by(self, pool: list[str], targets: list[str]) -> list[str]:
        """The people at a piece of furniture, an area or a thing (at, by, next to it)."""
        scene = self.scene
        kept = []
        for person in pool:
            for target in targets:
                if target in scene.places:
                    at = scene.person_at(person, target)
                else:  # a thing: within reach of where it stands
                    here, there = self.position(person), self.position(target)
                    at = here is not None and there is not None and math.dist(here, there) <= PERSON_AT
                if at:
                    kept.append(person)
                    break
        return kept

    def _extreme(self, pool: list[str], superlative: str) -> list[str]:
        """The biggest/smallest (volume), thinnest (smallest extent) or heaviest/lightest one."""
        objects = [i for i in pool if i in self.scene.objects]
        if not objects:
            return pool

        def measure(entity: str) -> float:
            obj = self.scene.objects[entity]
            if superlative in ("heaviest", "lightest"):
                return obj.mass
            if superlative == "thinnest":
                return min(obj.size)
            return obj.size[0] * obj.size[1] * obj.size[2]

        pick = max if superlative in ("biggest", "heaviest") else min
        return [pick(objects, key=measure)]

    def _central(self, pool: list[str], where: NounPhrase) -> list[str]:
        """The one nearest the middle of a place ("the object at the centre of the table")."""
        try:
            centre = self.position(self.candidates(where, ANYTHING, "find")[0])
        except (Unsupported, IndexError):
            return pool
        if centre is None:
            return pool
        at = centre
        return [min(pool, key=lambda e: math.dist(self.position(e) or at, at))]

    def _between(self, pool: list[str], pp: PrepPhrase, noun: str) -> list[str]:
        """Keep what stands between two things: near the segment joining them, inside its ends."""
        assert pp.other is not None
        ends: list[tuple[str, tuple[float, float]]] = []
        for np in (pp.np, pp.other):
            ref = self.candidates(np, ANYTHING, "find")
            at = self.position(ref[0]) if len(ref) == 1 else None
            if at is None:
                raise Unsupported(f"I don't know which {np.text!r} you mean.")
            ends.append((ref[0], at))
        (a_id, a), (b_id, b) = ends
        length = math.dist(a, b)
        kept: list[tuple[float, str]] = []
        for entity in pool:
            at = self.position(entity)
            if at is None or entity in (a_id, b_id) or length < 1e-6:
                continue
            t = ((at[0] - a[0]) * (b[0] - a[0]) + (at[1] - a[1]) * (b[1] - a[1])) / length**2
            off = abs((at[0] - a[0]) * (b[1] - a[1]) - (at[1] - a[1]) * (b[0] - a[0])) / length
            if 0.0 < t < 1.0 and off <= 0.25 * length + 0.05:
                kept.append((off, entity))
        if not kept:
            raise Unsupported(f"There is no {noun} between {pp.np.text} and {pp.other.text}.")
        return [e for _, e in sorted(kept)]

    def _view(self, reference: str) -> tuple[tuple[float, float], tuple[float, float]] | None:
        """Where the robot would look at a reference from, and the direction it would face.

        A place is seen from its ``pose`` (where the robot stands to be at it); an object from the
        pose of the furniture it stands on, else from the robot's current position; a person from
        the robot's current position.
        """
        scene = self.scene
        at = self.position(reference)
        if at is None:
            return None
        stand: tuple[float, float, float] | None = None
        if reference in scene.places:
            stand = scene.places[reference].pose
        elif reference in scene.objects:
            support = scene.support_of(reference)
            if support is not None:
                stand = support.pose
        if stand is not None:
            return at, (math.cos(stand[2]), math.sin(stand[2]))
        rx, ry = scene.robot_pose[0], scene.robot_pose[1]
        d = math.dist((rx, ry), at)
        if d < 1e-6:
            yaw = scene.robot_pose[2]
            return at, (math.cos(yaw), math.sin(yaw))
        return at, ((at[0] - rx) / d, (at[1] - ry) / d)

    def _spatial(self, pool: list[str], spatial: str, targets: list[str]) -> tuple[list[str], set[str]]:
        """Keep the candidates left/right of, in front of, behind or under a target.

        Sides are as seen from where the robot looks at the target (see :meth:`_view`). The kept
        ones come first that stand on the target (furthest to that side first), then the others,
        nearest first: "the book on the left of the shelf", "the cup left of the bottle".
        """
        scene = self.scene
        order: dict[str, tuple[int, float]] = {}
        hits: set[str] = set()
        for target in targets:
            view = self._view(target)
            if view is None:
                continue
            (tx, ty), (fx, fy) = view
            radius = _SPATIAL_RADIUS_OBJECT if target in scene.objects else _SPATIAL_RADIUS
            for entity in pool:
                at = self.position(entity)
                if entity == target or at is None or math.dist(at, (tx, ty)) > radius:
                    continue
                dx, dy = at[0] - tx, at[1] - ty
                ahead = dx * fx + dy * fy  # along the view, away from the robot
                left = -dx * fy + dy * fx  # to the robot's left
                on = self._on(entity, target)
                if spatial == "under":
                    support = scene.support_of(entity) if entity in scene.objects else None
                    ok = (
                        target in scene.places
                        and (support is None or support.kind == "room")
                        and self._under(entity, target)
                    )
                elif spatial == "left":
                    ok = left > 0.02 and (on or left > abs(ahead) * 0.5)
                elif spatial == "right":
                    ok = -left > 0.02 and (on or -left > abs(ahead) * 0.5)
                elif spatial == "front":
                    ok = -ahead > 0.02 and -ahead >= abs(left) * 0.5
                else:  # behind
                    ok = ahead > 0.02 and ahead >= abs(left) * 0.5
                if ok and entity not in order:
                    side = abs(left) if spatial in ("left", "right") else 0.0
                    beside = self._same_support(entity, target)  # "right of the laptop": on its desk
                    order[entity] = (0, -side) if on else (1 if beside else 2, math.dist(at, (tx, ty)))
                    hits.add(target)
        return sorted(order, key=lambda e: order[e]), hits

    def _same_support(self, entity: str, target: str) -> bool:
        if entity not in self.scene.objects or target not in self.scene.objects:
            return False
        a, b = self.scene.support_of(entity), self.scene.support_of(target)
        return a is not None and b is not None and a.id == b.id

    def _on(self, entity: str, target: str) -> bool:
        support = self.scene.support_of(entity) if entity in self.scene.objects else None
        return support is not None and support.id == target

    def _under(self, entity: str, place_id: str) -> bool:
        place = self.scene.places[place_id]
        if place.position is None or place.size is None or entity not in self.scene.objects:
            return False
        obj = self.scene.objects[entity]
        half = (place.size[0] / 2, place.size[1] / 2)
        inside = (
            abs(obj.position[0] - place.position[0]) <= half[0]
            and abs(obj.position[1] - place.position[1]) <= half[1]
        )
        return inside and obj.position[2] < (place.height or 0.0)

    def _plural_named(self, entity: str) -> bool:
        """An object whose name is plural ("keys", "scissors", "cookies"): "them" may mean it."""
        obj = self.scene.objects[entity]
        last = [n.lower().rsplit(" ", 1)[-1] for n in (*obj.names, obj.type)]
        return any(w.endswith("s") and not w.endswith(("ss", "us", "is")) for w in last)

    def _side(self, pool: list[str], side: str) -> list[str]:
        """The candidate furthest to the left or right.

        Seen as the robot would stand at the furniture they all stand on ("the marker on the right"
        of the table), else as it stands now.
        """
        supports = {p.id if p is not None else "" for p in map(self._support, pool)}
        only = next(iter(supports)) if len(supports) == 1 else ""
        support = self.scene.places.get(only) if only else None
        rx, ry, yaw = support.pose if support is not None else self.scene.robot_pose
        lx_, ly_ = -math.sin(yaw), math.cos(yaw)

        def leftness(entity: str) -> float:
            at = self.position(entity)
            return -math.inf if at is None else (at[0] - rx) * lx_ + (at[1] - ry) * ly_

        ranked = sorted(pool, key=leftness, reverse=side == "left")
        return ranked[:1]

    def _support(self, entity: str) -> Place | None:
        if entity not in self.scene.objects:
            return None
        support = self.scene.support_of(entity)
        return support if support is not None and support.kind != "room" else None

    def _places_of(self, entity: str) -> set[str]:
        """Return every entity but objects that ``entity`` is ``in`` (see :meth:`_located`)."""
        scene = self.scene
        room = scene.room_of(entity)
        rooms = {room} if room is not None and room in scene.places else set()
        if entity in scene.objects:
            obj = scene.objects[entity]
            found: set[str] = set()
            if obj.at is not None and scene.kind_of(obj.at) != "person":  # of a person: held_by
                found.add(obj.at)
            if obj.held_by is not None and scene.kind_of(obj.held_by) == "person":
                found.add(obj.held_by)
            if room is not None and room in scene.places and scene.places[room].kind != "furniture":
                found.add(room)
            support = scene.support_of(entity)
            if support is not None and support.kind == "furniture":
                found.add(support.id)
            return found
        if entity in scene.places:
            place = scene.places[entity]
            if place.room is not None and place.room in scene.places:
                rooms.add(place.room)
        return rooms

    def _located(self, entity: str, relation: str, where: str) -> bool:
        """Tell whether an entity is at/on/in (``in``) or near (``near``) another."""
        scene = self.scene
        kind = scene.kind_of(where)
        if relation == "near":
            a, b = self.position(entity), self.position(where)
            return a is not None and b is not None and math.dist(a, b) <= lx.NEAR_RADIUS
        if entity in scene.objects:
            obj = scene.objects[entity]
            if kind == "person":
                return obj.held_by == where
            if obj.at == where:
                return True
            if kind == "place" and scene.places[where].kind != "furniture":
                return scene.room_of(entity) == where
            if kind == "place":
                support = scene.support_of(entity)  # "the apple on the table", inside a bowl on it
                return support is not None and support.id == where
            if kind == "object":
                a, b = self.position(entity), self.position(where)
                return a is not None and b is not None and math.dist(a, b) <= lx.NEAR_RADIUS / 2
            return False
        if entity in scene.places:
            place = scene.places[entity]
            return (
                kind == "place"
                and (place.room == where or scene.room_of(entity) == where)
                and entity != where
            )
        if kind == "place":
            return scene.room_of(entity) == where
        return False

    def position(self, entity: str) -> tuple[float, float] | None:
        """Return an entity's floor position x, y [m] (a held object is where the robot is)."""
        scene = self.scene
        if entity in scene.objects:
            obj = scene.objects[entity]
            if obj.held_by in ROBOT_HANDS:
                return (scene.robot_pose[0], scene.robot_pose[1])
            return (obj.position[0], obj.position[1])
        if entity in scene.places:
            place = scene.places[entity]
            if place.position is not None:
                return (place.position[0], place.position[1])
            return (place.pose[0], place.pose[1])
        if scene.kind_of(entity) == "person":
            person = scene.person(entity)
            return (person.position[0], person.position[1])
        return None

    def _has_adjective(self, entity: str, word: str, value: str) -> bool:
        scene = self.scene
        if entity in scene.objects:
            obj = scene.objects[entity]
            colour = lx.ADJECTIVE_SYNONYMS.get(obj.color or "", obj.color)
            described = (*obj.attributes, *obj.hazards)  # "the big bowl", "the sharp knife"
            return value in (colour, obj.color) or value in described or word in described
        if entity in scene.places:
            return value in scene.places[entity].attributes or word in scene.places[entity].attributes
        return False

    # ------------------------------------------------------------------ tie-breaking

    def tie_break(self, pool: list[str], prefer: str) -> list[str]:
        """Narrow an ambiguous pool (see the module docstring); may return several."""
        if prefer in ("held", "free"):
            held = set(self.held())
            narrowed = [i for i in pool if (i in held) == (prefer == "held")]
            if len(narrowed) == 1:
                return narrowed
            if narrowed and prefer == "free":
                pool = narrowed
        recency = {entity: rank for rank, entity in enumerate(self.discourse.mentions)}
        mentioned = [i for i in pool if i in recency]
        if mentioned:
            return [max(mentioned, key=recency.__getitem__)]
        seen = [i for i in pool if i in self.seen()]
        if len(seen) == 1:
            return seen
        return seen or pool

    def rank(self, pool: list[str]) -> list[str]:
        """Order a pool for an indefinite choice (seen first, then nearest to the robot)."""
        return self._rank(pool, "")

    def locate(self, pool: list[str], place: str) -> tuple[list[str], set[str]]:
        """Keep those of a pool that are in or on a place (people: at it)."""
        if all(self.kind_of(i) == "person" for i in pool) and self.scene.places[place].kind != "room":
            return self._people_by(pool, [place]), {place}
        return self._locate(pool, "in", [place], exclude_self=True)

    def _rank(self, pool: list[str], prefer: str) -> list[str]:
        """Order a pool for an indefinite choice: preferred, seen, nearest to the robot."""
        held = set(self.held())
        seen = self.seen()
        x, y = self.scene.robot_pose[0], self.scene.robot_pose[1]

        def key(entity: str) -> tuple[int, int, float]:
            first = 0
            if prefer == "held":
                first = 0 if entity in held else 1
            elif prefer == "free":
                first = 0 if entity not in held else 1
            where = self.position(entity)
            distance = math.dist((x, y), where) if where is not None else math.inf
            return (first, 0 if entity in seen else 1, distance)

        return sorted(pool, key=key)

    # ------------------------------------------------------------------ conversation

    def mention(self, ref: Ref) -> None:
        """Record a grounded reference in the conversation ("it", "them", "there")."""
        d = self.discourse
        for entity in ref.ids:
            if entity in d.mentions:
                d.mentions.remove(entity)
            d.mentions.append(entity)
            if entity in self.scene.objects:
                obj = self.scene.objects[entity]
                if obj.at is not None and obj.held_by is None:
                    d.origins[entity] = (obj.at, obj.relation)
        del d.mentions[:-_MAX_MENTIONS]
        if len(ref.ids) > 1:
            d.group = list(ref.ids)
        if ref.kind == "place" and len(ref.ids) == 1:
            d.place = ref.ids[0]

    # ------------------------------------------------------------------ words for people

    def category(self, ids: list[str], np: NounPhrase | None) -> str | None:
        """Return the common type of some objects (or the head noun), for category searches."""
        if np is not None and np.head is not None and np.head_kind == "name":
            vocabulary = vocabulary_for(self.scene)
            if vocabulary.is_category(np.head.key) and not any(
                vocabulary.kind(np.head.key) == vocabulary.kind(self.scene.objects[i].type)
                for i in ids
                if i in self.scene.objects
            ):
                return vocabulary.kind(np.head.key)  # "find a drink": any drink, not only bottles
        types = {self.scene.objects[i].type for i in ids if i in self.scene.objects}
        if len(types) == 1:
            return types.pop()
        if np is not None and np.head is not None and np.head_kind == "name":
            return np.head.key
        return None

    def _noun(self, np: NounPhrase) -> str:
        if np.head is None or np.head_kind in ("pronoun", "none"):
            return "one"
        if np.head_kind == "generic" and np.head_value == "one":
            return "one"
        return np.head.key

    def _wrong_kind(self, np: NounPhrase, entity: str, purpose: str) -> str:
        kind = self.kind_of(entity)
        if kind == "place":
            what = "a room" if self.scene.places[entity].kind == "room" else "a piece of furniture"
        elif kind == "person":
            what = "a person"
        else:
            what = "an object"
        return f"I can't {purpose} {np.text!r}: it is {what}."

    def display(self, entity: str) -> str:
        """Return how to name an entity to a person ("kitchen table", "Alice")."""
        scene = self.scene
        spoken = entity.replace("_", " ")
        if entity in scene.places:
            names = scene.places[entity].names
            if spoken in names:
                return spoken
            unique = [n for n in names if self.index.place_names[n] <= 1]  # no other place's name
            return min(unique, key=len) if unique else names[0]
        if entity in scene.objects:
            obj = scene.objects[entity]
            return obj.type if obj.type in obj.names else obj.names[0]
        if scene.kind_of(entity) == "person":
            if entity == scene.operator.id:
                return "you"
            person = scene.person(entity)
            if not person.names:  # someone whose name the robot does not know: by how they look
                return _looks_like(person)
            return max(person.names, key=len).title()
        return spoken

    def describe(self, entity: str, noun: str | None = None) -> str:
        """Describe an entity so a person can tell it apart ("the red cup on the kitchen table")."""
        scene = self.scene
        if entity in scene.objects:
            obj = scene.objects[entity]
            word = noun if noun is not None and noun in obj.names else self.display(entity)
            words = ["the", *obj.attributes, *([obj.color] if obj.color else []), word]
            if obj.held_by in ROBOT_HANDS:
                words.append("that I'm holding")
            elif obj.held_by is not None and scene.kind_of(obj.held_by) == "person":
                words.append(f"that {self.display(obj.held_by)} is holding")
            elif obj.at is not None:
                words.append(f"{obj.relation} the {self.display(obj.at)}")
            return " ".join(words)
        if entity in scene.places:
            place = scene.places[entity]
            text = f"the {self.display(entity)}"
            room = place.room if place.kind != "room" else None
            return f"{text} in the {self.display(room)}" if room else text
        if scene.kind_of(entity) == "person":
            room = scene.room_of(entity)
            name = self.display(entity)
            return f"{name} in the {self.display(room)}" if room else name
        return entity

    def question(self, np: NounPhrase, candidates: list[str]) -> str:
        """Ask which of several entities a phrase means."""
        noun = self._noun(np)
        descriptions = [self.describe(c, noun) for c in candidates]
        if len(set(descriptions)) < len(descriptions):
            descriptions = [f"{d} ({c})" for d, c in zip(descriptions, candidates, strict=True)]
        if (
            np.head is not None
            and np.head_kind == "name"
            and all(self.kind_of(c) == "person" for c in candidates)
        ):
            noun = np.head.text
        listed = (
            descriptions[0]
            if len(descriptions) == 1
            else ", ".join(descriptions[:-1]) + " or " + descriptions[-1]
        )
        return f"Which {noun} do you mean: {listed}?"


def _looks(person: Person, np: NounPhrase, vocabulary: Vocabulary) -> bool:
    """Tell whether a person fits a description's pose, gesture and clothes."""
    if np.pose is not None and person.pose != np.pose:
        return False
    if np.gesture is not None and person.gesture != np.gesture:
        return False
    if np.clothes is not None:
        return vocabulary.wears(person.clothes, np.clothes)
    return True


def _looks_like(person: Person) -> str:
    """Describe someone by how they look: "the sitting person in the black coat"."""
    words = ["the"]
    if person.gesture:
        words.append(person.gesture.split("_")[0])
    elif person.pose != "standing":
        words.append(person.pose)
    words.append("person")
    if person.clothes:
        color, garment = person.clothes[0]
        words.append(" ".join(w for w in ("in the", color, garment) if w))
    return " ".join(words)
