"""The grammar: from items to clauses, and from a clause's words to its constituents.

Nothing here looks at the scene's state; only the scene's adjective words are needed, to tell
"the big bowl" (an adjective) from "the giraffe bowl" (a word we do not know).

A command is split into sentences at ``.``/``!``/``?``/``;`` and into clauses at delimiters
("and", "then", "after that", commas) *when a verb follows*: "pick up the red cup and the blue
cup" stays one clause with two objects, "pick up the cup and put it down" becomes two. A clause
has a head (its verb, or a question phrase like "where is") and arguments, parsed into a flat list
of constituents — noun phrases, prepositional phrases and marks (speed, manner, amount, direction,
particle, conjunction). Which prepositional phrase belongs to which noun phrase is decided later,
with the scene at hand ("put the cup on the counter in the sink").
"""

from __future__ import annotations

from dataclasses import dataclass, field

from executive.language import lexicon as lx
from executive.language.pipeline import Item, SceneNames

VERB_GROUPS: tuple[tuple[frozenset[str] | dict[str, str] | dict[str, str | None], str], ...] = (
    (lx.WANT, "want"),
    (lx.WHERE, "where"),
    (lx.HOW_MANY, "how_many"),
    (lx.EXISTENTIAL, "exists"),
)
_HEAD_NOUNS = frozenset(lx.GENERIC_NOUNS)
_RELATIVE_BE = frozenset(["who be", "who 's", "that be", "that 's", "which be"])
_PARTITIVES = frozenset(
    ["piece", "slice", "bit", "kind", "type", "sort", "bunch", "portion", "chunk", "serving"]
)
_SERIAL = frozenset(["move", "come"])  # verb classes that may lead into another verb
_HEDGES = frozenset(["by", "almost", "about", "around", "roughly", "approximately", "nearly", "exactly",
                     "some", "just", "like", "maybe", "precisely", "circa", "approx"])  # fmt: skip


def known_word(key: str) -> bool:
    """Tell whether a lemma phrase is a word of the lexicon (any group)."""
    return _known(key)


def _known(key: str) -> bool:
    return any(
        key in group
        for group in (
            lx.VERBS, lx.FORBIDDEN_VERBS, lx.UNSUPPORTED_VERBS, lx.FILLERS, lx.DELIMITERS,
            lx.REPLACE_CUES, lx.NEGATIONS, lx.WANT, lx.WHERE, lx.HOW_MANY, lx.EXISTENTIAL,
            lx.OTHER_QUESTIONS, lx.DETERMINERS, lx.PRONOUNS, lx.HERE, lx.THERE, lx.GENERIC_NOUNS,
            lx.ORDINALS, lx.SEEN, lx.HOLDING, lx.PREPOSITIONS, lx.PARTICLES, lx.DIRECTIONS,
            lx.VAGUE_AMOUNTS, lx.SPEEDS, lx.MANNERS, lx.ROBOT_HANDS, lx.RELATIVE,
        )
    )  # fmt: skip


@dataclass
class NounPhrase:
    """A noun phrase as written: "the big white bowl on the table that you see".

    Attributes:
        text: The words as written.
        start: Character offset of the phrase; identifies it in a clarification.
        end: Offset after its last character.
        det: ``def``, ``dem``, ``dem_pl``, ``indef``, ``all``, ``other`` or ``None``.
        count: A number before the noun ("two cups").
        ordinal: "first" → 1, "last" → -1.
        adjectives: Colour, size and attribute words (lemmas, synonyms not yet folded).
        unknown: Words before the head that nobody knows.
        modifiers: Names used as noun modifiers ("kitchen" in "the kitchen cup").
        head: The head item (a name, generic noun, pronoun or unknown word).
        head_kind: ``name``, ``generic``, ``pronoun``, ``here``, ``there``, ``unknown`` or ``none``
            ("the red", "the first").
        head_value: Generic class, pronoun class or unknown word.
        plural: The phrase refers to several things.
        possessor: "Alice's" in "Alice's cup".
        postmods: Prepositional phrases that certainly belong to it (from "that is on ...").
        seen: "the cup you see", "the cup over there".
        held: "the cup you're holding".
        side: "the cup on the left": ``left`` or ``right`` of the robot's view.
        one_of: "one of the cups": one of several, which the speaker has not said.
        pose: For a person: ``standing``, ``sitting`` or ``lying`` ("the sitting man").
        gesture: For a person: ``waving``, ``pointing_left`` ... ("the person raising their left arm").
        clothes: For a person: what they wear, "blue jacket", "jacket" or "blue".
    """

    text: str
    start: int
    end: int
    det: str | None = None
    count: int | None = None
    ordinal: int | None = None
    adjectives: list[str] = field(default_factory=list)
    unknown: list[Item] = field(default_factory=list)
    modifiers: list[Item] = field(default_factory=list)
    head: Item | None = None
    head_kind: str = "none"
    head_value: str = ""
    plural: bool = False
    possessor: NounPhrase | None = None
    postmods: list[PrepPhrase] = field(default_factory=list)
    seen: bool = False
    held: bool = False
    side: str | None = None
    one_of: bool = False
    pose: str | None = None
    gesture: str | None = None
    clothes: str | None = None

    @property
    def head_word(self) -> str:
        """Return the head's lemma ("cup" for "the red cups"), or "one" when there is none."""
        if self.head is None or self.head_kind in ("pronoun", "none"):
            return "one"
        return self.head.key


@dataclass
class PrepPhrase:
    """A preposition and its noun phrase: "on the kitchen table".

    Attributes:
        relation: The preposition's role (:data:`lexicon.PREPOSITIONS` value: ``on``, ``to``...).
        word: The preposition as written.
        np: The noun phrase.
        spatial: For a spatial preposition (:data:`lexicon.SPATIAL`), the geometry grounding
            checks: ``left``, ``right``, ``front``, ``behind``, ``under`` or ``centre``.
        other: For "between A and B", B.
    """

    relation: str
    word: str
    np: NounPhrase
    spatial: str | None = None
    other: NounPhrase | None = None


@dataclass
class Mark:
    """A constituent that is not a phrase.

    Attributes:
        kind: ``speed``, ``manner``, ``amount``, ``direction``, ``particle``, ``conj``,
            ``quote``, ``replace``, ``here``, ``there``, ``hands``, ``unknown``; for time,
            ``duration`` (a bare duration), ``for``, ``in`` (a delay) or ``within`` (a timeout),
            each with ``amount`` in seconds, ``times`` (``amount``: how many), ``again``,
            ``roundtrip`` ("back and forth").
        value: Its value ("slow", "careful", "left", "up", "and", the unknown word...).
        item: The item it came from.
        amount: For an amount, the number.
        unit: For an amount, ``m``, ``deg``, ``bit`` or ``None`` (no unit given).
    """

    kind: str
    value: str
    item: Item
    amount: float | None = None
    unit: str | None = None


Constituent = NounPhrase | PrepPhrase | Mark


@dataclass
class Clause:
    """One instruction: its head and the items after it.

    Attributes:
        items: Every item of the clause.
        head: The verb or question item, if any.
        kind: Verb class (a :data:`lexicon.VERBS` value), ``forbidden``, ``unsupported``,
            ``want``, ``where``, ``how_many``, ``exists``, ``question`` or ``none``.
        verb: The head's lemma phrase ("pick up").
        args: The items after the head.
        negated: "don't ...".
        replace: "instead", "actually, ...".
        question: The sentence ended with "?".
    """

    items: list[Item]
    head: Item | None
    kind: str
    verb: str
    args: list[Item]
    negated: bool = False
    replace: bool = False
    question: bool = False

    def text_in(self, source: str) -> str:
        """Return the clause's words as written in the normalised command ``source``."""
        real = [i for i in self.items if i.start >= 0]
        return source[real[0].start : real[-1].end] if real else ""


def _clause_kind(key: str) -> str | None:
    if key in lx.VERBS:
        return lx.VERBS[key]
    if key in lx.FORBIDDEN_VERBS:
        return "forbidden"
    if key in lx.UNSUPPORTED_VERBS:
        return "unsupported"
    for group, kind in VERB_GROUPS:
        if key in group:
            return kind
    if key in lx.OTHER_QUESTIONS:
        return "question"
    return None


def _skippable(item: Item) -> bool:
    return item.kind == "punct" or item.key in lx.FILLERS or item.key in lx.DELIMITERS


def starts_clause(items: list[Item], i: int) -> bool:
    """Tell whether a new instruction begins at ``items[i]`` (fillers and cues skipped)."""
    n = len(items)
    while i < n and (
        _skippable(items[i])
        or items[i].key in lx.REPLACE_CUES
        or items[i].key in lx.SPEEDS
        or items[i].key in lx.MANNERS
    ):
        i += 1
    if i >= n or items[i].kind not in ("word", "phrase"):
        return False
    key = items[i].key
    return key in lx.NEGATIONS or _clause_kind(key) is not None


def split_clauses(items: list[Item]) -> list[Clause]:
    """Split a command's items into clauses (see the module docstring)."""
    clauses: list[Clause] = []
    sentence: list[Item] = []
    for item in [*items, Item("punct", ".", ".", -1, -1)]:
        if item.kind == "punct" and (item.key in lx.SENTENCE_ENDS or item.key == ";"):
            question = item.key.endswith("?") or item.key.startswith("?")
            for segment in _segments(sentence):
                clauses.append(_head(segment, question))
            sentence = []
        else:
            sentence.append(item)
    return [c for c in clauses if c.items]


def _segments(items: list[Item]) -> list[list[Item]]:
    segments: list[list[Item]] = []
    current: list[Item] = []
    meaningful = False  # the current segment has more than fillers and cues
    for i, item in enumerate(items):
        if item.key in lx.DELIMITERS and meaningful and starts_clause(items, i + 1):
            segments.append([*current, item] if item.kind == "punct" else current)  # "Alice, ..."
            current = []
            meaningful = False
            continue
        current.append(item)
        meaningful = meaningful or not (_skippable(item) or item.key in lx.REPLACE_CUES)
    segments.append(current)
    return [s for s in segments if any(not _skippable(i) for i in s)]


def make_clause(items: list[Item], question: bool = False) -> Clause:
    """Make a clause of some words ("pick up the cup" out of "after you pick up the cup, ...")."""
    return _head(items, question)


def _head(items: list[Item], question: bool) -> Clause:
    i = 0
    n = len(items)
    replace = False
    negated = False
    adverbs: list[Item] = []  # "slowly go to the kitchen": the adverb joins the arguments
    while i < n:
        item = items[i]
        if _skippable(item):
            i += 1
        elif item.key in lx.SPEEDS or item.key in lx.MANNERS:
            adverbs.append(item)
            i += 1
        elif item.key in lx.DURATION_CUES and duration_at(items, i + 1) is not None and i + 2 < n:
            adverbs.extend(items[i : i + 2])  # "in 10 seconds go to the kitchen"
            i += 2
        elif duration_at(items, i) is not None and i + 2 < n and items[i + 1].key in lx.LATER:
            adverbs.extend(items[i : i + 2])  # "10 seconds from now go to the study"
            i += 2
        elif item.key in lx.REPLACE_CUES and i + 1 < n:
            replace = True
            i += 1
        elif item.key in lx.NEGATIONS and not negated:
            negated = True
            i += 1
        else:
            break
    if i >= n:
        return Clause(items, None, "none", "", adverbs, negated, replace, question)
    head = items[i]
    kind = _clause_kind(head.key) if head.kind in ("word", "phrase") else None
    if kind in _SERIAL and i + 1 < n and items[i + 1].kind in ("word", "phrase"):
        second = _clause_kind(items[i + 1].key)  # "go get the cup", "come take this": the second verb
        if (
            second is not None
            and second in lx.SENSES
            and lx.SENSES[second]["routine"] not in ("move", "control")
        ):
            i += 1
            head, kind = items[i], second
    if kind is None:
        return Clause(items, None, "none", "", [*adverbs, *items[i:]], negated, replace, question)
    return Clause(items, head, kind, head.key, [*adverbs, *items[i + 1 :]], negated, replace, question)


# ------------------------------------------------------------------------------ constituents


class Grammar:
    """Parses one command's argument items into constituents.

    Args:
        text: The normalised command (phrases quote their words from it).
        adjectives: The scene's adjective words (colours, attributes).
        place_ids: The scene's place ids: a place name before a noun modifies it ("kitchen cup").
    """

    def __init__(
        self,
        text: str,
        adjectives: frozenset[str],
        place_ids: frozenset[str],
        person_ids: frozenset[str] = frozenset(),
        garments: dict[str, str] | None = None,
        colors: dict[str, str] | None = None,
    ) -> None:
        self.text = text
        self.adjectives = adjectives
        self.place_ids = place_ids
        self.person_ids = person_ids
        self.garments = garments or {}
        self.colors = colors or {}

    @classmethod
    def for_names(cls, text: str, names: SceneNames) -> Grammar:
        """A grammar with a scene's compiled words."""
        return cls(text, names.adjectives, names.place_ids, names.person_ids, names.garments, names.colors)

    def _describes_person(self, item: Item) -> bool:
        return item.kind in ("word", "phrase") and (item.key in lx.POSES or item.key in lx.GESTURES)

    def _person_head(self, np: NounPhrase) -> bool:
        if np.head is None:
            return False
        if np.head_kind == "generic":
            return np.head_value == "person"
        return np.head_kind == "name" and bool(np.head.ids) and all(i in self.person_ids for i in np.head.ids)

    def _attach_person(self, out: list[Constituent], items: list[Item], i: int) -> int | None:
        """Attach "... are wearing black jackets", "... are sitting" to the person phrase before.

        Returns the index after the description, or ``None`` when there is none to attach.
        """
        np = next((x for x in reversed(out) if isinstance(x, NounPhrase)), None)
        if np is None or not self._person_head(np):
            return None
        key = items[i].key
        if key in lx.CLOTHES_CUES:
            clothes = self._clothes_at(items, i + 1)
            if clothes is None:
                return None
            np.clothes = clothes[0]
            return clothes[1]
        if key in lx.POSES:
            np.pose = lx.POSES[key]
        else:
            np.gesture = lx.GESTURES[key]
        return i + 1

    def _clothes_at(self, items: list[Item], i: int) -> tuple[str, int] | None:
        """Parse "a blue jacket", "white", "black t-shirts" at ``items[i]``: (clothes, index after)."""
        n = len(items)
        if i < n and items[i].key in ("a", "an", "the", "some", "their", "his", "her"):
            i += 1
        color = self.colors.get(items[i].key) if i < n else None
        if color is not None:
            i += 1
        garment = self.garments.get(items[i].key) if i < n else None
        if garment is not None:
            i += 1
        if garment is None and (color is None or (i < n and self._head_capable(items, i))):
            return None
        return " ".join(w for w in (color, garment) if w), i

    def is_adjective(self, item: Item) -> bool:
        return item.kind == "word" and item.key in self.adjectives

    def _unknown(self, item: Item) -> bool:
        return item.kind == "word" and not _known(item.key) and not self.is_adjective(item)

    def _head_capable(self, items: list[Item], i: int) -> bool:
        """Tell whether ``items[i]`` can be (or lead to) the head of a noun phrase."""
        while i < len(items) and (self.is_adjective(items[i]) or self._describes_person(items[i])):
            i += 1
        if i >= len(items):
            return False
        item = items[i]
        return item.kind == "name" or item.key in _HEAD_NOUNS or self._unknown(item)

    def np_starts(self, items: list[Item], i: int) -> bool:
        """Tell whether a noun phrase can start at ``items[i]``."""
        if i >= len(items):
            return False
        item = items[i]
        key = item.key
        if item.kind == "name" or item.kind == "quote":
            return item.kind == "name"
        if item.kind == "number":
            return item.unit is None and self._head_capable(items, i + 1)
        if item.kind == "punct":
            return False
        if key in lx.ORDINALS:
            return i + 1 < len(items) and items[i + 1].key == "one"
        return (
            key in lx.DETERMINERS
            or key in lx.PRONOUNS
            or key in lx.GENERIC_NOUNS
            or self.is_adjective(item)
            or self._unknown(item)
            or (self._describes_person(item) and self._head_capable(items, i + 1))
        )

    def parse_np(self, items: list[Item], i: int) -> tuple[NounPhrase, int]:
        """Parse the noun phrase starting at ``items[i]``; return it and the index after it."""
        n = len(items)
        first = items[i]
        np = NounPhrase(text="", start=first.start, end=first.end)
        key = first.key
        if key in lx.DETERMINERS and (
            key not in lx.PRONOUNS or self._head_capable(items, i + 1) or _ordinal_next(items, i + 1)
        ):
            np.det = lx.DETERMINERS[key]
            if key in ("one of the", "either of the", "either"):  # "one of the cups": which one?
                np.det, np.one_of = "def", True
            i += 1
            if i < n and np.det == "all" and items[i].key in lx.DETERMINERS:
                i += 1
        if i < n and items[i].kind == "number" and items[i].unit is None and items[i].value is not None:
            np.count = int(items[i].value or 0)
            i += 1
        if i < n and items[i].key in lx.ORDINALS and (np.det is not None or _one_next(items, i + 1)):
            np.ordinal = lx.ORDINALS[items[i].key]
            np.det = np.det or "def"  # "last one", said without its article
            i += 1
        while i < n:
            item = items[i]
            if item.kind == "name":
                if i + 1 < n and items[i + 1].kind == "name" and all(x in self.place_ids for x in item.ids):
                    np.modifiers.append(item)
                    i += 1
                    continue
                np.head, np.head_kind, np.head_value = item, "name", item.key
                if np.det is None and item.key.split(" ")[0] in ("something", "anything"):
                    np.det = "indef"  # "something to drink"
                i += 1
                break
            if self.is_adjective(item):
                np.adjectives.append(item.key)
                i += 1
                continue
            if self._describes_person(item) and self._head_capable(items, i + 1):
                if item.key in lx.POSES:  # "the sitting man", "waving persons"
                    np.pose = lx.POSES[item.key]
                else:
                    np.gesture = lx.GESTURES[item.key]
                i += 1
                continue
            if item.key in lx.GENERIC_NOUNS:
                np.head, np.head_kind, np.head_value = item, "generic", lx.GENERIC_NOUNS[item.key]
                i += 1
                break
            if item.key in lx.PRONOUNS and np.det is None and not np.adjectives:
                np.head, np.head_kind, np.head_value = item, "pronoun", lx.PRONOUNS[item.key]
                i += 1
                break
            if self._unknown(item):
                if i + 1 < n and self._head_capable(items, i + 1):
                    np.unknown.append(item)
                    i += 1
                    continue
                np.head, np.head_kind, np.head_value = item, "unknown", item.text
                i += 1
                break
            break
        if (
            np.head is not None
            and np.head_kind == "name"
            and i + 1 < n
            and items[i].key == "'s"
            and self._head_capable(items, i + 1)
        ):
            possessor = NounPhrase(
                text=np.head.text,
                start=np.head.start,
                end=np.head.end,
                head=np.head,
                head_kind="name",
                head_value=np.head.key,
            )
            inner, i = self.parse_np(items, i + 1)
            inner.possessor = possessor
            inner.start = np.start
            inner.det = inner.det or "def"
            np = inner
        elif np.head is not None and i + 1 < n and items[i].key == "of" and self.np_starts(items, i + 1):
            inner, j = self.parse_np(items, i + 1)
            if np.head_kind in ("generic", "unknown") and np.head.key in _PARTITIVES | {"one"}:
                # "a piece of fruit", "one of the cups": the inner phrase is what is meant
                outer_det = np.det
                inner.start = np.start
                if np.head.key == "one":
                    inner.det, inner.plural, inner.one_of = "def", False, True
                elif outer_det is not None and inner.det is None:
                    inner.det = outer_det
                np = inner
            else:  # "a glass of water", "the counter of the kitchen"
                np.postmods.append(PrepPhrase("of", items[i].text, inner))
            i = self._postmodifiers(items, j, np)
        else:
            i = self._postmodifiers(items, i, np)
        last = items[i - 1] if i > 0 else first
        np.end = max(np.end, last.end)
        np.text = self.text[np.start : np.end]
        np.plural = self._plural(np)
        if np.head is not None and np.head_kind == "pronoun" and i < n and items[i].key in ("all", "both"):
            i += 1
            np.plural = True
        return np, i

    def _postmodifiers(self, items: list[Item], i: int, np: NounPhrase) -> int:
        n = len(items)
        person = self._person_head(np)
        while i < n:
            key = items[i].key
            if person and (key in lx.RELATIVE or key in _RELATIVE_BE):
                j = i + 1 if key in _RELATIVE_BE else i + 2  # "who is waving", "that is sitting ..."
                if key in lx.RELATIVE and not (i + 1 < n and items[i + 1].key in ("be", "'s")):
                    j = i + 1  # "who waves"
                if j < n and (self._describes_person(items[j]) or items[j].key in lx.CLOTHES_CUES):
                    i = j
                    continue
            if person and self._describes_person(items[i]):
                if key in lx.POSES:
                    np.pose = lx.POSES[key]
                else:
                    np.gesture = lx.GESTURES[key]
                i += 1
                if (
                    i + 1 < n
                    and items[i].key in lx.PREPOSITIONS
                    and key in lx.POSES
                    and self.np_starts(items, i + 1)
                ):
                    prep = items[i]  # "sitting on the sofa"
                    inner, i = self.parse_np(items, i + 1)
                    np.postmods.append(_prep(prep, inner))
                continue
            if person and key in lx.CLOTHES_CUES:
                clothes = self._clothes_at(items, i + 1)
                if clothes is not None:
                    np.clothes, i = clothes
                    continue
            if key in lx.SIDES and not (i + 1 < n and items[i + 1].key == "of"):
                np.side = lx.SIDES[key]
                i += 1
                continue
            if key in lx.SEEN and key not in lx.THERE:
                np.seen = True
                i += 1
                continue
            if key in lx.HOLDING:
                np.held = True
                i += 1
                continue
            if key in lx.RELATIVE:
                j = i + 1
                while j < n and items[j].key in ("be", "'s", "currently", "now", "still"):
                    j += 1
                if j >= n:
                    return i
                if items[j].key in lx.SEEN or items[j].key in lx.HOLDING:
                    np.seen = np.seen or items[j].key in lx.SEEN
                    np.held = np.held or items[j].key in lx.HOLDING
                    i = j + 1
                    continue
                if j > i + 1 and self.is_adjective(items[j]):
                    while j < n and (self.is_adjective(items[j]) or items[j].key == "and"):
                        if items[j].key != "and":
                            np.adjectives.append(items[j].key)
                        j += 1
                    i = j
                    continue
                if j > i + 1 and items[j].key in lx.PREPOSITIONS and self.np_starts(items, j + 1):
                    prep = items[j]
                    inner, j = self.parse_np(items, j + 1)
                    np.postmods.append(_prep(prep, inner))
                    i = j
                    continue
                return i
            return i
        return i

    def _plural(self, np: NounPhrase) -> bool:
        if np.one_of:
            return False
        if np.det in ("all", "dem_pl"):
            return True
        if np.count is not None and np.count > 1:
            return True
        if np.head_kind == "pronoun":
            return np.head_value == "them"
        if np.head is not None and np.head_kind in ("name", "generic"):
            return np.head.plural or lx.GENERIC_DETERMINED.get(np.head.key) == "all"
        return False

    def constituents(self, items: list[Item]) -> list[Constituent]:
        """Parse argument items into a flat list of constituents."""
        out: list[Constituent] = []
        i = 0
        n = len(items)
        while i < n:
            item = items[i]
            key = item.key
            if item.kind == "quote":
                out.append(Mark("quote", item.text, item))
            elif item.kind == "punct":
                if key == ",":
                    out.append(Mark("conj", ",", item))
            elif key in lx.ROBOT_HANDS:
                out.append(Mark("hands", key, item))
            elif key in lx.DELIMITERS:
                out.append(Mark("conj", key, item))
            elif key in ("instead", "instead of that", "rather"):
                out.append(Mark("replace", key, item))
            elif key in lx.SPEEDS:
                out.append(Mark("speed", lx.SPEEDS[key], item))
            elif key in lx.MANNERS:
                out.append(Mark("manner", lx.MANNERS[key], item))
            elif key in lx.DURATION_CUES and (seconds := duration_at(items, i + 1)) is not None:
                out.append(Mark(lx.DURATION_CUES[key], item.text, item, amount=seconds, unit="s"))
                i += 2  # "for 2 minutes", "in 10 seconds", "but no longer than a minute"
                continue
            elif (seconds := duration_at(items, i)) is not None:
                out.append(Mark("duration", item.text, item, amount=seconds, unit="s"))  # "wait 5 seconds"
            elif item.kind == "number" and item.unit == "time":
                out.append(Mark("times", item.text, item, amount=item.value or 0.0))  # "three times"
            elif key in lx.REPEATS:
                out.append(Mark("times", key, item, amount=float(lx.REPEATS[key])))
            elif key in lx.AGAIN:
                out.append(Mark("again", key, item))
            elif key in lx.ROUND_TRIP:
                out.append(Mark("roundtrip", key, item))
            elif (
                key in _HEDGES
                and i + 1 < n
                and (
                    (items[i + 1].kind == "number" and not self.np_starts(items, i + 1))
                    or items[i + 1].key in lx.VAGUE_AMOUNTS
                    or items[i + 1].key in _HEDGES
                )
            ):
                pass  # "turn right by almost 90 degrees": the amount is what counts
            elif item.kind == "number" and not self.np_starts(items, i):
                unit = None
                if item.unit in lx.LENGTH_UNITS:
                    unit = "m"
                elif item.unit in lx.ANGLE_UNITS:
                    unit = "deg"
                scale = lx.LENGTH_UNITS.get(item.unit or "", lx.ANGLE_UNITS.get(item.unit or "", 1.0))
                out.append(Mark("amount", item.text, item, amount=(item.value or 0.0) * scale, unit=unit))
            elif key in lx.VAGUE_AMOUNTS:
                amount, unit = lx.VAGUE_AMOUNTS[key]
                out.append(Mark("amount", key, item, amount=amount, unit=unit))
            elif key in lx.HERE:
                out.append(Mark("here", key, item))
            elif key in lx.THERE:
                out.append(Mark("there", key, item))
            elif (
                key in lx.PREPOSITIONS
                and i + 1 < n
                and (
                    self.np_starts(items, i + 1)
                    or items[i + 1].key in lx.HERE
                    or items[i + 1].key in lx.THERE
                )
            ):
                nxt = items[i + 1]
                if nxt.key in lx.HERE or nxt.key in lx.THERE:
                    kind = "here" if nxt.key in lx.HERE else "there"
                    place_np = NounPhrase(
                        text=nxt.text, start=nxt.start, end=nxt.end, head=nxt, head_kind=kind, head_value=kind
                    )
                    out.append(PrepPhrase(lx.PREPOSITIONS[key], item.text, place_np))
                    i += 2
                    continue
                np, j = self.parse_np(items, i + 1)
                pp = _prep(item, np)
                if (
                    pp.relation == "between"
                    and j + 1 < n
                    and items[j].key == "and"
                    and self.np_starts(items, j + 1)
                ):
                    pp.other, j = self.parse_np(items, j + 1)  # "between the apple and the juice"
                if out and isinstance(out[-1], NounPhrase) and pp.relation == "between":
                    out[-1].postmods.append(pp)  # the thing between them
                else:
                    out.append(pp)
                i = j
                continue
            elif (key in lx.CLOTHES_CUES or self._describes_person(item)) and (
                after := self._attach_person(out, items, i)
            ) is not None:
                i = after
                continue
            elif key in lx.PARTICLES:
                out.append(Mark("particle", key, item))
            elif key in lx.DIRECTIONS:
                out.append(Mark("direction", lx.DIRECTIONS[key], item))
            elif key in lx.FILLERS or key in ("'s",):
                pass
            elif self.np_starts(items, i):
                np, j = self.parse_np(items, i)
                if j > i:
                    out.append(np)
                    i = j
                    continue
                out.append(Mark("unknown", item.text, item))  # a phrase that took no word
            else:
                out.append(Mark("unknown", item.text, item))
            i += 1
        return out


def duration_at(items: list[Item], i: int) -> float | None:
    """The seconds a duration at ``items[i]`` says ("5 seconds", "half a minute"), or ``None``."""
    if i >= len(items):
        return None
    item = items[i]
    if item.kind == "number" and item.unit in lx.TIME_UNITS:
        return (item.value or 0.0) * lx.TIME_UNITS[item.unit]
    return lx.VAGUE_DURATIONS.get(item.key)


def _prep(item: Item, np: NounPhrase) -> PrepPhrase:
    return PrepPhrase(lx.PREPOSITIONS[item.key], item.text, np, lx.SPATIAL.get(item.key))


def _one_next(items: list[Item], i: int) -> bool:
    return i < len(items) and items[i].key == "one"


def _ordinal_next(items: list[Item], i: int) -> bool:
    return i < len(items) and items[i].key in lx.ORDINALS
