"""What the recogniser may hear: a language model built from the parser's words and the scene.

Free dictation with a general English model is poor on short commands spoken to a robot: "pick
up the red cup" comes back as "the the on the signal". The recogniser is therefore constrained to
the commands this robot can understand *here*: sentences generated from the verb frames
(``executive/language/data/frames.yaml``), the lexicon's directions, units, numbers, speeds,
manners, politeness and fillers, the household nouns, and the scene's own names, colours,
attributes, people and vision labels. A trigram model estimated on those sentences lets the
recogniser hear new combinations of the same words, and nothing else.

The model depends on the scene: :func:`language_for` keys it on the scene's words
(:func:`scene_signature`), so a new ``:scene`` or a new vision context gives a new model and an
unchanged scene reuses the one it has.
"""

from __future__ import annotations

import functools
import hashlib
import io
import math
import random
import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Final, TypeVar

from executive.language import lexicon as lx
from executive.language.pipeline import normalise
from executive.safety import SafetyPolicy
from primitives.vocabulary import vocabulary_for
from primitives.world import Scene

SENTENCES: Final = 12000  # generated sentences per scene: enough for every name in every frame
# Share of each n-gram's mass given to backing off. The model builder's default, 0.5, lets the
# decoder string together word pairs no command has ("put the the sink"); 0.2 keeps it closer to
# the generated commands. On held-out commands (bench_voice.py --calibrate --discount) it heard as
# many clean utterances as typed (66 %) and 33 % rather than 28 % at 10 dB; 0.1 dropped words
# a command needs ("say hello to everyone" heard as "say hello everyone").
DISCOUNT: Final = 0.2
T = TypeVar("T")
WORD: Final = re.compile(r"^[a-z]+(?:'[a-z]+)?$")
AN_BEFORE_VOWEL: Final = re.compile(r"\ba (?=[aeiou])")  # "an apple", as it is said

# Sentence heads of the control senses that need no object; every one of them is in the model.
CONTROL_SENTENCES: Final = (
    "stop", "halt", "stop moving", "stop now", "stop right now", "stop everything", "stop right there",
    "stop there", "freeze",
    "pause", "wait", "hold on", "resume", "continue", "carry on", "go on", "cancel", "cancel that",
    "never mind", "forget it", "slow down", "speed up", "go faster", "go slower", "stay",
    "keep going", "you can continue",
    "stay there", "stay here", "come here", "come back", "repeat", "do it again", "yes", "no",
    "hold on a minute", "hold on a second", "hold it", "stay put", "pause for a moment", "go ahead",
    "you can carry on", "you can resume", "you can go on", "okay continue", "alright carry on",
    "yes please", "no thanks", "yeah", "nope", "that is right", "emergency stop",
)  # fmt: skip
# What a robot is asked to say; the parser takes anything after "say", these are the likely ones.
SAYINGS: Final = (
    "hello", "hi", "hello everyone", "good morning", "good afternoon", "good evening", "goodbye",
    "thank you", "welcome", "dinner is ready", "lunch is ready", "it is time to go", "i am here",
    "i am coming", "excuse me", "sorry", "well done", "happy birthday", "how are you",
)  # fmt: skip
# What is said before a command, each part or none: an interjection, the robot addressed, a
# request ("okay robot could you …", "hey robot …", "um please …"). A subset of lx.FILLERS, those
# short enough to be said before any command.
INTERJECTIONS: Final = ("okay", "ok", "um", "uh", "hey", "alright", "so", "now")
VOCATIVES: Final = ("robot",)
REQUESTS: Final = (
    "please", "could you", "can you", "would you", "could you please", "can you please",
    "i want you to", "i need you to", "please could you", "would you please", "just",
)  # fmt: skip
WANTS: Final = ("get me", "i would like", "i'd like", "i need", "i want")  # "i'd like the apple"
CLOSERS: Final = ("please", "now", "thanks", "thank you", "right now", "for me", "for me please")
CONNECTIVES: Final = ("and", "and then", "then", "after that", "and after that")
NUMBERS: Final = (
    "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
    "twelve", "fifteen", "twenty", "thirty", "forty", "forty five", "fifty", "sixty", "ninety",
    "one hundred", "one hundred and eighty", "two hundred and seventy", "three hundred and sixty",
    "half a", "one point five", "two point five", "zero point five", "one and a half", "two and a half",
    "one hundred twenty",
)  # fmt: skip
LENGTHS: Final = ("meters", "meter", "metres", "metre", "centimeters", "steps", "step", "feet", "foot")
# One spelling per pronunciation: the decoder splits a word's posterior between spellings that
# sound alike ("metres" at 0.39 beside "meters" in a recorded "go forward ten meters"), and the
# parser reads either. The US spelling is heard, or the scene's own where it names a thing so.
SPELLINGS: Final = (
    ("meters", "metres"), ("meter", "metre"), ("centimeters", "centimetres"), ("center", "centre"),
    ("gray", "grey"), ("recognize", "recognise"), ("color", "colour"), ("okay", "ok"),
)  # fmt: skip
ANGLES: Final = ("degrees", "degree")
DURATIONS: Final = ("seconds", "second", "minutes", "minute")
DIRECTIONS: Final = ("forward", "forwards", "backward", "backwards", "back", "left", "right", "ahead")
TURNS: Final = ("left", "right", "around", "to the left", "to the right", "clockwise", "counterclockwise")
RELATIONS: Final = ("on", "in", "into", "onto", "near", "next to", "on top of", "inside", "beside", "by")
# News a person is told ("tell bob that his taxi is here"): subjects, things one has, what is so.
NEWS_SUBJECTS: Final = (
    "dinner", "lunch", "breakfast", "the coffee", "the tea", "the food", "the meeting", "the kettle",
    "the printer", "the taxi", "the delivery", "the door", "the guests", "the oven", "the water",
    "the phone", "the doctor", "everyone", "it",
)  # fmt: skip
NEWS_THINGS: Final = (
    "package", "parcel", "visitor", "guest", "taxi", "coffee", "tea", "meeting", "order", "food",
    "call", "phone", "lunch", "dinner", "mail", "car", "appointment", "friend", "mother", "boss",
)  # fmt: skip
NEWS: Final = (
    "is ready", "is on", "is here", "is waiting", "is waiting for you", "has arrived", "arrived",
    "is starting", "is starting soon", "starts soon", "starts now", "is about to start", "is over",
    "is done", "is finished", "is fixed", "is broken", "is late", "is running late", "is getting cold",
    "is outside", "is at the door", "is looking for you", "wants to see you", "needs help", "is coming",
    "came", "was delivered", "is cancelled", "will be late", "is on the way", "is on the phone",
    "called", "is ready to go", "is in ten minutes", "starts in five minutes", "is back",
)  # fmt: skip
PERSON_WORDS: Final = ("person", "man", "woman", "guy", "lady", "visitor", "guest", "child", "people")
DETERMINERS: Final = ("the", "the", "the", "a", "my", "that", "this")
# Answers to "Did you say …?" (:mod:`executive.voice.commands`).
YES: Final = frozenset(
    ["yes", "yeah", "yep", "yes please", "correct", "right", "that is right", "that's right", "exactly",
     "sure", "ok", "okay", "affirmative", "yes i did", "i did", "do it", "go ahead"]
)  # fmt: skip
NO: Final = frozenset(
    ["no", "nope", "no thanks", "wrong", "that is wrong", "that's wrong", "no i did not",
     "no i didn't", "i did not", "i didn't", "negative", "not that", "incorrect"]
)  # fmt: skip


def reply(text: str) -> str:
    """A reply as :data:`YES` and :data:`NO` spell it: "Yes!" -> "yes"."""
    return normalise(text).strip(" .!?,")


# While "Did you say …?" waits, the answers' share of the language: a yes or a no is then as
# likely as any command. (A short "no" is otherwise heard as "who" or "move": the commands'
# words outweigh it.)
ANSWER_SHARE: Final = 0.5


@dataclass(frozen=True, kw_only=True)
class CommandLanguage:
    """The sentences and words the recogniser is constrained to, for one scene.

    Attributes:
        scene: The scene's name.
        signature: A digest of the scene's words; a scene with other words gets a new language.
        sentences: The generated training sentences, lower case, one command each.
        words: Every word of the sentences.
    """

    scene: str
    signature: str
    sentences: tuple[str, ...]
    words: frozenset[str]

    def arpa(self, discount: float = DISCOUNT) -> str:
        """Return the trigram language model (ARPA text) estimated on the sentences (made once).

        Args:
            discount: The share of every n-gram's probability given to backing off to the
                shorter one: lower keeps the model closer to the generated commands' own word
                sequences, higher lets it hear more new combinations of their words.
        """
        key = (self.signature, len(self.sentences), discount)
        if key not in _ARPA:
            if len(_ARPA) > 16:
                _ARPA.clear()
            _ARPA[key] = self._estimate(discount)
        return _ARPA[key]

    def _estimate(self, discount: float) -> str:
        from pocketsphinx.lm import ArpaBoLM  # type: ignore[import-untyped]  # pure Python; part of the recogniser's package

        model = ArpaBoLM(add_start=True, discount_mass=discount)
        model.read_corpus(io.StringIO("\n".join(self.sentences)))
        model.compute()
        out = io.StringIO()
        model.write(out)
        return out.getvalue()


def scene_words(scene: Scene) -> list[str]:
    """Return the scene's own phrases: names, types, colours, attributes, people, vision labels."""
    out: list[str] = []
    for place in scene.places.values():
        out += [*place.names, *place.attributes]
    for obj in scene.objects.values():
        out += [obj.type, *obj.names, *obj.attributes]
        if obj.color:
            out.append(obj.color)
    for person in scene.all_people():
        out += person.names
    out += [d.label for d in scene.detections]
    return sorted({_spoken(w) for w in out if _spoken(w)})


def scene_signature(scene: Scene) -> str:
    """Return a digest of everything in the scene the language model depends on."""
    return hashlib.sha256("\n".join(scene_words(scene)).encode()).hexdigest()[:16]


_LANGUAGES: dict[tuple[str, int, int], CommandLanguage] = {}
_ARPA: dict[tuple[str, int, float], str] = {}


def language_for(
    scene: Scene, *, sentences: int = SENTENCES, seed: int = 0, policy: SafetyPolicy | None = None
) -> CommandLanguage:
    """Return the command language of a scene (cached on the scene's and the policy's words).

    Args:
        scene: The live scene; read now, never kept.
        sentences: How many sentences to generate.
        seed: The generator's seed; the same scene and seed give the same language.
        policy: The safety policy whose refused verbs and manners are heard too (default: the
            shipped one): a refused command must be heard as said, and refused.
    """
    verbs, manners = (policy if policy is not None else SafetyPolicy.default()).refused_words()
    signature = hashlib.sha256(
        "\n".join([scene_signature(scene), *verbs, "", *manners]).encode()
    ).hexdigest()[:16]
    key = (signature, sentences, seed)
    cached = _LANGUAGES.get(key)
    if cached is not None:
        return cached
    generator = _Generator(scene, random.Random(f"{signature}:{seed}"), refused=(verbs, manners))
    generated = _one_spelling(generator.sentences(sentences), scene)
    words = frozenset(w for s in generated for w in s.split())
    language = CommandLanguage(scene=scene.name, signature=signature, sentences=tuple(generated), words=words)
    if len(_LANGUAGES) > 16:
        _LANGUAGES.clear()
    _LANGUAGES[key] = language
    return language


def _one_spelling(sentences: list[str], scene: Scene) -> list[str]:
    """Write each word that has two spellings one way (:data:`SPELLINGS`)."""
    own = {w for phrase in scene_words(scene) for w in phrase.split()}
    spelled: dict[str, str] = {}
    for us, other in SPELLINGS:
        keep, drop = (other, us) if other in own and us not in own else (us, other)
        spelled[drop] = keep
    return [" ".join(spelled.get(w, w) for w in s.split()) for s in sentences]


def answer_language(language: CommandLanguage) -> CommandLanguage:
    """The command language while a "Did you say …?" waits for its answer.

    The same commands, with yes and no (:data:`YES`, :data:`NO`) together as likely as all the
    commands (:data:`ANSWER_SHARE`): what is said next is most likely an answer, and may still be
    a new command.
    """
    answers = sorted(YES | NO)
    copies = max(1, round(len(language.sentences) * ANSWER_SHARE / (1.0 - ANSWER_SHARE) / len(answers)))
    sentences = language.sentences + tuple(a for a in answers for _ in range(copies))
    return CommandLanguage(
        scene=language.scene,
        signature=f"{language.signature}-answers",
        sentences=sentences,
        words=language.words | {w for a in answers for w in a.split()},
    )


def _spoken(text: str) -> str:
    """Lower-case words as they are said: "server_room" and "T-shirt" become "server room", "t shirt"."""
    text = re.sub(r"[_\-/]", " ", text.lower())
    text = re.sub(r"[^a-z' ]", " ", text)
    return " ".join(text.split())


def the(noun: str) -> str:
    """A noun phrase with its article: "the sofa", but "carol's desk"."""
    return noun if "'s " in f"{noun} " else f"the {noun}"


def _plural(noun: str) -> str:
    head, _, last = noun.rpartition(" ")
    if last.endswith(("s", "x", "ch", "sh")):
        last += "es"
    elif last.endswith("y") and last[-2:-1] not in tuple("aeiou"):
        last = last[:-1] + "ies"
    elif last.endswith("knife"):
        last = last[:-2] + "ves"
    else:
        last += "s"
    return f"{head} {last}".strip()


def _surface_verbs(verbs: Iterable[str]) -> list[str]:
    """Keep the verb phrases a person says as they are (lemma artefacts like "keep look" go)."""
    out = []
    for verb in verbs:
        words = verb.split()
        if (
            "be" in words
            or "-" in words
            or (
                words[0] == "keep"
                and len(words) > 1
                and words[1] in ("look", "search", "go", "follow", "try")
            )
        ):
            continue  # fmt: skip
        out.append(verb)
    return out


@functools.cache
def english_weights(phrases: tuple[str, ...]) -> tuple[float, ...]:
    """How often English says each phrase's first word, tempered: the chance to draw it with.

    From the unigrams of the general English model that ships with the recogniser
    (``en-us.lm.bin``, read for this and let go: 27 MB): "run" is said 60 times as often as
    "shove", and drawn 8 times as often (the square root), so that a rare word is still heard
    when it is said. All equal when the recogniser's package is not installed.
    """
    try:
        import pocketsphinx  # type: ignore[import-untyped]
    except ImportError:
        return (1.0,) * len(phrases)
    model = pocketsphinx.NGramModel.readfile(
        str(Path(pocketsphinx.get_model_path()) / "en-us" / "en-us.lm.bin")
    )
    base = math.log(1.0001)  # the model's log base (pocketsphinx's LogMath default)
    floor = math.log(1e-7)  # a word it does not know: rarer than any it does
    return tuple(math.exp(0.5 * max(model.prob([p.split()[0]]) * base, floor)) for p in phrases)


def _to(verb: str) -> str:
    """A verb of going as it is said before a place: "go to", "head into", "approach"."""
    if verb.endswith((" to", " into", " at", " towards")) or verb in ("approach", "enter", "reach"):
        return verb
    return f"{verb} to"


class _Generator:
    """Draws commands from the frames' senses, filled with the scene's things, places and people."""

    def __init__(
        self, scene: Scene, rng: random.Random, *, refused: tuple[Sequence[str], Sequence[str]] = ((), ())
    ) -> None:
        self.rng = rng
        verbs, manners = refused
        self.refused_verbs = [_spoken(v) for v in verbs if _spoken(v)]
        self.refused_weights = english_weights(tuple(self.refused_verbs))
        self.refused_manners = [w for w, manner in lx.MANNERS.items() if manner in manners]
        self._numbers: dict[tuple[str, int], int] = {}  # where each place's numbers have got to
        vocab = vocabulary_for(scene)
        senses: dict[str, list[str]] = {}
        for verb, sense in lx.VERBS.items():
            senses.setdefault(str(lx.SENSES[sense]["routine"]), []).append(verb)
        self.verbs = {routine: _surface_verbs(v) or v for routine, v in senses.items()}
        rooms = [p for p in scene.places.values() if p.kind == "room"]
        furniture = [p for p in scene.places.values() if p.kind != "room"]
        self.rooms = [_spoken(n) for p in rooms for n in p.names] or ["room"]
        self.furniture = [_spoken(n) for p in furniture for n in p.names] or ["table"]
        self.furniture += [
            f"{_spoken(a)} {_spoken(n)}"
            for p in furniture
            for a in p.attributes
            for n in p.names
            if "'s" not in n  # "carol's desk" is not said "wooden carol's desk"
        ]
        named_rooms = {p.id: _spoken(p.names[0]) for p in rooms if p.names}
        self.furnished = [
            (_spoken(n), named_rooms[p.room]) for p in furniture if p.room in named_rooms for n in p.names
        ] or [(self.furniture[0], self.rooms[0])]
        self.objects: list[str] = []
        self.kinds: list[str] = []
        for obj in scene.objects.values():
            names = [_spoken(n) for n in dict.fromkeys((obj.type, *obj.names))]  # in order: no hash seed
            adjectives = [_spoken(a) for a in ([obj.color] if obj.color else []) + list(obj.attributes)]
            for name in names:
                self.objects.append(name)
                self.objects += [f"{a} {name}" for a in adjectives]
                self.objects += [
                    f"{a} {b} {name}" for a in adjectives[1:] for b in adjectives[:1]
                ]  # "big white bowl"
                self.kinds.append(name)
        self.objects += [_spoken(d.label) for d in scene.detections]
        self.objects = self.objects or ["cup"]
        self.household = sorted({_spoken(k) for k in vocab.groups if " " not in k and WORD.match(k)})
        self.categories = sorted(
            {_spoken(c) for c in vocab.members if " " not in c}
            & {c for k in self.kinds for c in vocab.categories(k)}
        ) or ["thing"]
        self.spatial = [k for k in lx.SPATIAL if "-" not in k] + [k for k in lx.SIDES if "-" not in k]
        self.superlatives = sorted({v for v in lx.SUPERLATIVES.values()})
        self.colors = sorted(
            {_spoken(c) for c in lx.COLORS} | {_spoken(c) for c in vocab.colors if " " not in c}
        )
        self.people = [_spoken(n) for p in scene.all_people() for n in p.names if n not in ("me", "myself")]
        self.people = self.people or ["alice"]

    # ---------------------------------------------------------------- noun phrases

    def pick(self, items: Sequence[T]) -> T:
        return items[self.rng.randrange(len(items))]

    def thing(self) -> str:
        roll = self.rng.random()
        if roll < 0.06:
            return self.pick(("it", "this", "that", "them", "it", "this one", "that one"))
        if roll < 0.08:
            return f"{self.pick(('the', 'a'))} {self.pick(self.household)}"
        if roll < 0.11:
            return f"the {self.pick(self.colors)} {self.pick(self.kinds)}"
        if roll < 0.18:
            return f"{self.pick(('the', 'a'))} {self.pick(self.objects)} on {self.furnishing()}"
        if roll < 0.21:
            return f"{self.pick(('the', 'a'))} {self.pick(self.objects)} in {self.room()}"
        if roll < 0.25:
            where = self.pick(self.spatial)
            side = where if where in lx.SIDES else f"{where} the {self.pick(self.objects)}"
            return f"the {self.pick((*self.kinds, 'thing', 'object', 'one'))} {side}"
        if roll < 0.29:
            return self.pick(
                (f"a {self.pick(self.categories)}", f"something to {self.pick(('drink', 'eat', 'read'))}",
                 f"a piece of {self.pick(self.categories)}", f"the {self.pick(self.categories)}",
                 "something", "anything", "everything")
            )  # fmt: skip
        if roll < 0.31:
            return f"the {self.pick(self.superlatives)} {self.pick((*self.kinds, 'object', 'thing'))}"
        return f"{self.pick(DETERMINERS)} {self.pick(self.objects)}"

    def place(self) -> str:
        roll = self.rng.random()
        if roll < 0.5:
            return self.room()
        if roll < 0.58:  # "the fridge in the kitchen"
            furniture, room = self.pick(self.furnished)
            return f"{the(furniture)} in {the(room)}"
        return self.furnishing()

    def room(self) -> str:
        """A room with its article: "the kitchen", "bob's bedroom"."""
        return the(self.pick(self.rooms))

    def furnishing(self) -> str:
        """A piece of furniture with its article: "the sofa", "carol's desk"."""
        return the(self.pick(self.furniture))

    def person(self) -> str:
        roll = self.rng.random()
        if roll < 0.2:
            return "me"
        if roll < 0.3:
            return self.pick(("him", "her", "them", "everyone", "everybody"))
        if roll < 0.36:
            where = self.place() if self.rng.random() < 0.6 else self.furnishing()
            return f"{self.pick(('the', 'a'))} {self.pick(PERSON_WORDS)} {self.pick(('in', 'at', 'on', 'by', 'near'))} {where}"
        if roll < 0.4:
            return f"the {self.pick(PERSON_WORDS)}"
        return self.pick(self.people)

    def amount(self, units: Sequence[str], after: str) -> str:
        """An amount of ``units`` said after the word ``after``: "two meters", "a little"."""
        if self.rng.random() < 0.15:
            return self.pick(("a bit", "a little", "a little bit", "slightly", "a step"))
        return f"{self.number(after, NUMBERS)} {self.pick(units)}"

    def number(self, after: str, numbers: Sequence[str]) -> str:
        """The next of ``numbers`` in turn after the word ``after``.

        Every number is as likely as any other wherever a number is said, so its count in the
        sentences is the same in each place: drawn at random, "forward ten" came 0 times in 12,000
        sentences and "forward one" 11, and a recorded "go forward ten meters" was heard as "one".
        """
        key = (after, len(numbers))
        start = self._numbers.setdefault(key, self.rng.randrange(len(numbers)))
        self._numbers[key] = start + 1
        return numbers[start % len(numbers)]

    # ---------------------------------------------------------------- clauses

    def common(self, items: Sequence[str]) -> str:
        """Pick with Zipf's weights: the frames list the common verbs of a sense first."""
        weights = [1.0 / (rank + 1) for rank in range(len(items))]
        return self.rng.choices(items, weights)[0]

    def verb(self, routine: str) -> str:
        return self.common(self.verbs.get(routine) or [routine])

    def clause(self) -> str:
        makers: list[tuple[float, Callable[[], str]]] = [
            (5, self.move), (3, self.relative), (2, self.turn), (5, self.grasp), (5, self.place_it),
            (4, self.bring), (1.5, self.escort), (2, self.say), (1.5, self.tell), (1.5, self.greet),
            (3, self.identify), (1.5, self.follow), (1, self.control),
        ]  # fmt: skip
        if self.refused_verbs:
            makers.append((1.5, self.refused))
        roll = self.rng.random() * sum(w for w, _ in makers)
        for weight, make in makers:
            roll -= weight
            if roll <= 0:
                return make()
        return self.move()

    def move(self) -> str:
        verb = self.verb("move")
        roll = self.rng.random()
        if verb in ("come", "come here") or roll < 0.08:
            return self.pick(("come here", "come to me", "come back", "go back", "come over here"))
        target = self.place() if roll < 0.8 else (self.person() if roll < 0.9 else self.thing())
        if roll < 0.2:
            via = self.pick(("through", "via", "by crossing", "by way of", "past", "by going through"))
            target = f"{target} {via} {self.place()}"
        elif roll < 0.24:
            return f"{verb} through {self.place()} to {self.place()}"
        return f"{_to(verb)} {target}"

    def relative(self) -> str:
        verb = self.pick(("move", "go", "drive", "walk", "step", "back up", "roll", "move back"))
        if self.rng.random() < 0.3:
            return f"{verb} {self.pick(DIRECTIONS)}"
        direction = self.pick(DIRECTIONS)
        return f"{verb} {direction} {self.amount(LENGTHS, direction)}"

    def turn(self) -> str:
        verb = self.verb("turn")
        roll = self.rng.random()
        if roll < 0.5:
            return f"{verb} {self.pick((*TURNS, 'all the way around'))}"
        if roll < 0.65:  # "turn ninety degrees to the left"
            return f"{verb} {self.amount(ANGLES, verb)} {self.pick(TURNS)}"
        by = "by " if self.rng.random() < 0.2 else ""  # "turn right by forty five degrees"
        turn = self.pick(TURNS)
        return f"{verb} {turn} {by}{self.amount(ANGLES, turn)}"

    def grasp(self) -> str:
        verb = self.verb("grasp")
        roll = self.rng.random()
        if roll < 0.15:  # "take the vase off the shelf"
            return f"{verb} {self.thing()} {self.pick(('from', 'from', 'off'))} {self.furnishing()}"
        if roll < 0.22 and verb == "pick up":
            return f"pick {self.pick(('it', 'that', 'this'))} up"
        return f"{verb} {self.thing()}"

    def place_it(self) -> str:
        verb = self.verb("place")
        roll = self.rng.random()
        if roll < 0.12:
            return f"{self.pick(('put', 'set', 'place', 'lay'))} {self.thing()} down"
        if roll < 0.2:
            return f"{self.pick(('put', 'place', 'set'))} it {self.pick(('back', 'down', 'there', 'here'))}"
        if roll < 0.27:  # "put the book back on the shelf"
            return f"{self.pick(('put', 'place', 'set'))} {self.thing()} {self.pick(('down', 'back'))} {self.pick(('on', 'in'))} {self.furnishing()}"
        return f"{verb} {self.thing()} {self.pick(RELATIONS)} {self.place() if roll < 0.8 else self.thing()}"

    def bring(self) -> str:
        verb = self.verb("bring")
        roll = self.rng.random()
        if roll < 0.1:  # what a person wants: "i'd like the apple", "get me the mug"
            return f"{self.pick(WANTS)} {self.thing()}"
        if roll < 0.45:
            return f"{verb} {self.person()} {self.thing()}"
        over = " over" if self.rng.random() < 0.15 else ""  # "bring the package over to dave"
        if roll < 0.85:
            return f"{verb} {self.thing()}{over} to {self.person()}"
        return f"{self.pick((verb, 'take', 'carry'))} {self.thing()}{over} to {self.place()}"

    def _said_with(self, routine: str, verb: str) -> str:
        """A verb of a routine with what it is said with: a place, a person, or a thing."""
        if routine == "move":
            return f"{_to(verb)} {self.place()}"
        if routine == "escort":
            return self._escort(verb)
        return f"{verb} {self.thing()}"

    def escort(self) -> str:
        return self._escort("take" if self.rng.random() < 0.2 else self.verb("escort"))

    def _escort(self, verb: str) -> str:
        if verb == "show the way":  # "show alice the way to the kitchen"
            return f"show {self.person()} the way to {self.place()}"
        return f"{verb} {self.person()} to {self.place()}"

    def say(self) -> str:
        verb = self.pick(("say", "say", "say", "announce", "shout", "whisper"))
        if self.rng.random() < 0.3:
            return f"{verb} {self.pick(SAYINGS)} to {self.person()}"
        return f"{verb} {self.pick(SAYINGS)}"

    def message(self) -> str:
        """What a person is told: a saying, or news ("the kettle is on", "her package arrived")."""
        if self.rng.random() < 0.4:
            return self.pick(SAYINGS)
        roll = self.rng.random()
        if roll < 0.35:
            subject = self.pick(NEWS_SUBJECTS)
        elif roll < 0.65:
            subject = f"{self.pick(('his', 'her', 'their', 'your', 'my', 'the'))} {self.pick(NEWS_THINGS)}"
        elif roll < 0.8:
            subject = (
                self.pick(self.people) if self.rng.random() < 0.5 else self.pick(("he", "she", "someone"))
            )
        else:
            subject = f"the {self.pick(self.kinds)}"
        if self.rng.random() < 0.15:
            return f"{subject} is {self.pick(('in', 'on', 'at'))} {self.place()}"
        return f"{subject} {self.pick(NEWS)}"

    def tell(self) -> str:
        roll = self.rng.random()
        who = self.person()
        if roll < 0.4:
            that = self.pick(("", "", "that "))  # "tell alice the kettle is on"
            return f"{self.pick(('tell', 'tell', 'tell', 'remind'))} {who} {that}{self.message()}"
        if roll < 0.7:
            return f"tell {who} where {self.thing()} is"
        if roll < 0.85:
            return (
                f"ask {who} {self.pick(('to come here', 'to follow me', 'how they are', 'what they want'))}"
            )
        if roll < 0.9:  # "tell bob to come to the living room"
            return f"{self.pick(('tell', 'ask'))} {who} to come to {self.place()}"
        if roll < 0.95:
            return f"let {who} know {self.pick(('', 'that '))}{self.message()}"
        return f"tell {who} that {self.message()}"

    def greet(self) -> str:
        verb = self.common(self.verbs.get("greet") or ["greet"])
        return f"{verb} {self.person()}"

    def identify(self) -> str:
        return self._contracted(self._identify())

    def _identify(self) -> str:
        roll = self.rng.random()
        if roll < 0.15:
            return f"where is {self.thing()}"
        if roll < 0.21:
            ask = self.pick(("do you know where", "can you tell me where", "tell me where"))
            return f"{ask} {self.thing()} is"
        if roll < 0.25:
            return self.pick(
                (f"what is {self.thing()}", f"what is on {self.furnishing()}",
                 f"who is in {self.room()}", f"tell me the name of {self.person()}",
                 f"what is the {self.pick(self.superlatives)} {self.pick(('object', 'thing'))} on {self.furnishing()}",
                 f"is {self.person()} in {self.room()}", f"what is {self.person()} doing",
                 f"is there anything on {self.furnishing()}", f"what is in {self.furnishing()}",
                 f"who is at {self.furnishing()}",
                 f"{self.pick(('which', 'what'))} {self.pick(('objects', 'things'))} are {self.pick(('on', 'in'))} {self.furnishing()}")
            )  # fmt: skip
        if roll < 0.4:
            area = f" in {self.place()}" if self.rng.random() < 0.5 else ""
            if self.rng.random() < 0.3:  # "how many cups are on the counter"
                return f"how many {_plural(self.pick(self.kinds))} are {self.pick(('on', 'in'))} {self.furnishing()}"
            return f"how many {_plural(self.pick(self.kinds))} are there{area}"
        if roll < 0.5:
            return f"is there a {self.pick(self.kinds)} in {self.place()}"
        if roll < 0.6:
            return f"find {self.person()}"
        if roll < 0.7:
            return f"{self.pick(('look for', 'find', 'search for'))} {self.pick(('a', 'the'))} {self.pick(self.kinds)} {self.pick(('in', 'on'))} {self.place()}"
        if roll < 0.8:
            verb = self.pick(("count", "check", "look at", "inspect", "count the people in"))
            return f"{verb} {self.thing() if verb != 'count the people in' else self.place()}"
        verb = self.verb("identify")
        return f"{verb} {self.thing()}"

    def _contracted(self, question: str) -> str:
        """A question as it is often said: "where is" as "where's", "what is" as "what's"."""
        if self.rng.random() < 0.4:
            return re.sub(r"^(where|what) is\b", r"\1's", question)
        return question

    def follow(self) -> str:
        if self.rng.random() < 0.1:
            return f"keep following {self.person()}"
        return f"{self.verb('follow')} {self.person()}"

    def refused(self) -> str:
        """What the policy refuses, said as it is aimed: "kick the bin", "run to the kitchen"."""
        verb = self.rng.choices(self.refused_verbs, self.refused_weights)[0]
        roll = self.rng.random()
        if " " in verb or roll < 0.35:  # "knock over the vase", "push alice"
            return f"{verb} {self.thing() if roll < 0.2 else self.person()}"
        if roll < 0.6:
            return f"{verb} {self.pick(('to', 'into', 'towards'))} {self.place()}"
        if roll < 0.75:
            return f"{verb} into {self.person()}"
        if roll < 0.9:
            return f"{verb} {self.pick(('over', 'on', 'onto'))} {self.furnishing()}"
        return f"{verb} {self.thing()} at {self.person()}"

    def control(self) -> str:
        if self.rng.random() < 0.3:
            return f"{self.pick(('wait', 'stay', 'wait there', 'wait here', 'stay there', 'stay put'))} {self.when()}"
        if self.rng.random() < 0.1:  # "wait by the printer", "wait in the lobby until sam arrives"
            where = self.pick((f"by {self.furnishing()}", f"in {self.room()}", f"at {self.furnishing()}"))
            return f"wait {where}" + (f" {self.when()}" if self.rng.random() < 0.5 else "")
        return self.pick(CONTROL_SENTENCES)

    def when(self) -> str:
        """A time, a condition or a repetition after a clause: "in 10 seconds", "until alice arrives"."""
        roll = self.rng.random()
        if roll < 0.35:
            amount = self.pick(("5", "10", "20", "30", "two", "five", "ten", "thirty"))
            word = self.pick(("for", "in", "after", "within"))
            amount = self.number(word, NUMBERS[:12]) if amount.isdigit() else amount
            return f"{word} {amount} {self.pick(DURATIONS)}"
        if roll < 0.45:
            return self.pick(
                ("for a moment", "for a while", "for a minute", "in a minute", "later", "for a bit",
                 "for a second", "for a few minutes")
            )  # fmt: skip
        if roll < 0.8:
            cue = self.pick(("until", "when", "once", "as soon as", "if"))
            who = self.person() if self.rng.random() < 0.8 else self.pick(("he", "she"))
            # "when she comes in"; "until me comes back" is never said
            who = {"him": "he", "her": "she", "them": "he", "me": self.pick(self.people)}.get(who, who)
            event = self.pick(
                (f"is in {self.room()}", "arrives", "comes back", "leaves",
                 f"comes to {self.room()}", "waves", "is here", "sits down", "stops", "comes in",
                 "gets here", "gets back", "is back", "is ready", "is done")
            )  # fmt: skip
            return f"{cue} {who} {event}"
        return self.pick(("twice", "again", "three times", "once more", "one more time"))

    def opener(self) -> str:
        """What is said before a command: "okay robot could you", "hey robot", "please"."""
        while True:
            parts = [
                self.pick(seq) for seq, share in ((INTERJECTIONS, 0.4), (VOCATIVES, 0.35), (REQUESTS, 0.6))
                if self.rng.random() < share
            ]  # fmt: skip
            if parts:
                return " ".join(parts)

    def manner(self) -> str:
        if self.refused_manners and self.rng.random() < 0.15:  # "push the chair violently": refused
            return self.pick(self.refused_manners)
        return self.pick(list(lx.SPEEDS)[:18] + list(lx.MANNERS)[:6])

    def command(self) -> str:
        if self.rng.random() < 0.06:  # a condition first: "once alice is in the kitchen, follow her"
            return f"{self.when()} {self.clause()}"
        parts = [self.clause()]
        if self.rng.random() < 0.04:  # "carefully pick up the vase"
            parts[0] = f"{self.manner()} {parts[0]}"
        elif self.rng.random() < 0.03:  # "go and greet bob"
            parts[0] = f"go and {self.pick((self.grasp, self.greet, self.say))()}"
        if self.rng.random() < 0.12:
            parts.append(self.when())
        if self.rng.random() < 0.3:
            second = self.clause()
            if self.rng.random() < 0.5:  # "find a cup and bring it to me"
                second = self.pick((f"bring it to {self.person()}", f"put it on {self.furnishing()}",
                                    f"give it to {self.person()}", "bring it to me", f"take it to {self.place()}",
                                    f"guide them to {self.place()}", "follow them", f"tell me {self.pick(('where it is', 'what you see'))}",
                                    self.pick(("wait there", "wait", "wait for me there", "leave it there"))))  # fmt: skip
            parts += [self.pick(CONNECTIVES), second]
        if self.rng.random() < 0.12:
            parts.append(self.manner())
        text = " ".join(parts)
        roll = self.rng.random()
        if roll < 0.15:
            text = f"{self.opener()} {text}"
        elif roll < 0.22:
            closer = self.pick(CLOSERS)
            if not set(closer.split()) & set(text.split()[-2:]):  # never "stop now right now"
                text = f"{text} {closer}"
        return text

    def answer(self) -> str:
        """A reply to a question: "the red one", "the first one", "yes", a name."""
        roll = self.rng.random()
        if roll < 0.3:
            return f"the {self.pick(self.colors)} one"
        if roll < 0.5:
            return f"the {self.pick(('first', 'second', 'third', 'last', 'other'))} one"
        if roll < 0.7:
            return f"the one on {self.furnishing()}"
        return self.thing()

    def sentences(self, count: int) -> list[str]:
        out = [_spoken(s) for s in CONTROL_SENTENCES]
        # A stop must be heard however it is said: each stop with the robot addressed, an
        # interjection or a closer ("robot stop now", "okay stop please").
        stops = [s for s in CONTROL_SENTENCES if s.split()[0] in ("stop", "halt", "freeze")]
        out += [f"{o} {s}" for s in stops for o in ("robot", "hey robot", "okay", "okay robot")]
        out += [f"{s} {c}" for s in stops for c in CLOSERS if not set(c.split()) & set(s.split())]
        out += [f"say {s}" for s in SAYINGS]
        out += [
            f"{v} {self.pick(('the', 'a'))} {k}" for v in ("find", "get", "bring me") for k in self.household
        ]
        for routine, verbs in self.verbs.items():
            out += [self._said_with(routine, v) for v in verbs]
        while len(out) < count:
            out.append(_spoken(self.command() if self.rng.random() < 0.92 else self.answer()))
        return [AN_BEFORE_VOWEL.sub("an ", s) for s in out if s]
