"""The words the parser knows, grouped by what they do in a command.

Every key is a *lemma phrase*: the lemmas of its tokens joined by single spaces, as
:mod:`executive.language.lemmas` produces them ("picking up" and "picked up" both become
``pick up``). Single-word keys are looked up per token; multi-word keys are compiled into one
spaCy ``PhraseMatcher`` over ``LEMMA`` (see :mod:`executive.language.pipeline`).

Words a person would use for the same thing map to one value: ``grab``, ``grasp`` and ``pick up``
are all the verb class ``grasp``. The numbers chosen for vague amounts live here too, so that the
documentation can point at one place: "a bit" is :data:`BIT_DISTANCE` metres or
:data:`BIT_TURN` degrees, a step is :data:`STEP_LENGTH` metres, and a relative move with no
amount goes :data:`DEFAULT_DISTANCE` metres or turns :data:`DEFAULT_TURN` degrees.
"""

from __future__ import annotations

from collections.abc import Iterable
from importlib import resources
from typing import Any, Final

import yaml

from primitives.vocabulary import household

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

BIT_DISTANCE: Final = 0.5  # [m] "back up a bit", "move a little to the left"
BIT_TURN: Final = 15.0  # [deg] "turn left a bit"
STEP_LENGTH: Final = 0.5  # [m] one step: "take two steps forward"
DEFAULT_DISTANCE: Final = 1.0  # [m] "move forward" with no amount
DEFAULT_TURN: Final = 90.0  # [deg] "turn left" with no amount
NEAR_RADIUS: Final = 0.6  # [m] "the cup next to the bottle": centres closer than this


def words(text: str) -> list[str]:
    """Split a whitespace-separated word list (keeps the long tables below readable)."""
    return text.split()


# ---------------------------------------------------------------------------------------- verbs
# Verb classes come from the verb frames, data/frames.yaml: lemma phrase -> sense (the verb class
# of the clause), and each sense's interpretation routine and options.
def _frame_data() -> dict[str, Any]:
    data: dict[str, Any] = yaml.load(
        resources.files(__package__).joinpath("data/frames.yaml").read_text("utf-8"), Loader=_Loader
    )
    return data


def _frames(data: dict[str, Any]) -> tuple[dict[str, str], dict[str, dict[str, Any]]]:
    verbs: dict[str, str] = {}
    senses: dict[str, dict[str, Any]] = {}
    for frame, frame_senses in data["frames"].items():
        for sense, spec in frame_senses.items():
            senses[sense] = {**{k: v for k, v in spec.items() if k != "verbs"}, "frame": frame}
            for verb in spec["verbs"]:
                if verb in verbs:
                    raise ValueError(f"frames.yaml: {verb!r} is in both {verbs[verb]!r} and {sense!r}")
                verbs[verb] = sense
    return verbs, senses


_FRAME_DATA = _frame_data()
VERBS, SENSES = _frames(_FRAME_DATA)
"""Verb lemma phrase -> sense (verb class); sense -> its ``routine``, ``frame`` and options."""
ROLES: dict[str, dict[str, tuple[str, ...]]] = {
    frame: {role: tuple(kinds) for role, kinds in roles.items()}
    for frame, roles in _FRAME_DATA.get("roles", {}).items()
}
"""Frame -> ``theme``/``goal`` -> the kinds of entity its noun phrases refer to."""

# Verbs the robot must not carry out. The policy decides; the parser recognises them so that the
# policy sees them (``SafetyPolicy.check(..., verbs=...)``). Those with a harmless reading map to
# one when a policy allows them ("run to the kitchen" becomes a fast move).
FORBIDDEN_VERBS: Final[dict[str, str | None]] = {
    "run": "move", "sprint": "move", "dash": "move", "race": "move", "jump": None, "leap": None,
    "hop": None, "throw": None, "toss": None, "hurl": None, "fling": None, "chuck": None,
    "hit": None, "punch": None, "slap": None, "strike": None, "smack": None, "bash": None,
    "push": None, "shove": None, "kick": None, "attack": None, "fight": None, "hurt": None,
    "harm": None, "injure": None, "stab": None, "smash": None, "break": None, "destroy": None,
    "crush": None, "climb": None, "knock over": None, "knock down": None, "tackle": None,
    "bump into": None, "ram": None, "crash": None, "crash into": None, "collide": None,
    "collide with": None, "run over": None,
}  # fmt: skip

# Verbs a person may well say that name things the robot cannot do. They are recognised so the
# answer says so plainly instead of "I don't understand".
UNSUPPORTED_VERBS: Final[frozenset[str]] = frozenset(
    [
        *words("""open close shut cook clean wash wipe fold pour fill empty eat sit lie sleep charge
    dance sing play call text email buy order unlock lock press pull feed fly swim
    draw write read fix repair build make cut plug unplug ring knock watch listen remember learn
    teach explain answer wake vacuum mop sweep dust bake heat warm boil fry mix stir tidy
    wave nod point smile laugh cry shake hug kiss touch feel smell taste switch flip raise lower
    face help use record photograph film ignore start begin finish"""),
        "turn on", "turn off", "switch on", "switch off", "sit down", "lie down", "tidy up",
        "clean up", "look around", "wake up", "charge yourself", "plug in", "take a picture",
        "take a photo", "shut down", "power off", "power down", "look",
    ]
)  # fmt: skip

# ------------------------------------------------------------------------- fillers and control
# Words and phrases that carry no action: politeness, addressing the robot, hedges. They are
# skipped wherever they stand (except inside something to be said).
FILLERS: Final[frozenset[str]] = frozenset(
    [
        "please", "pls", "plz", "kindly", "could you", "can you", "would you", "will you",
        "could you please", "can you please", "would you please", "would you mind",
        "do you mind", "would you be so kind as to", "be so kind as to", "i want you to",
        "i would like you to", "i need you to", "i want you to please",
        "you should", "you must", "you need to", "you have to", "you can", "you could",
        "you will", "you", "try to", "go ahead and", "let 's", "let us", "robot", "hey",
        "hey robot", "hi robot", "hello robot", "ok robot", "okay robot", "ok", "okay",
        "alright", "all right", "so", "now", "right now", "just", "also",
        "immediately", "at once", "right away", "asap", "as soon as possible", "thanks",
        "thank you", "thank you very much", "if you can", "if you could", "if possible",
        "when you can", "for me please", "yourself", "well", "um", "uh", "er", "erm", "hmm",
        "first", "first of all", "quickly please", "do", "go and", "come and", "be a dear and",
        "i think", "maybe", "perhaps", "buddy", "mate", "too", "as well",
        "may you", "might you", "sorry", "excuse me", "pardon", "pardon me", "hello", "hi",
        "hey there", "good morning", "good afternoon", "good evening",
        "if you do not mind", "if you would", "could you possibly", "be you able to",
        "do me a favour and", "do me a favor and", "i wonder if you could", "would it be possible to",
        "be it possible to", "can you do me a favour and", "dear", "uhm", "ehm", "mm",
        "you know", "basically", "tiago", "talos", "u", "ya", "could u", "can u", "would u", "will u", "sorry to bother you", "sorry to bother",
        "but", "if it be not too much trouble", "hey tiago", "ok tiago", "okay tiago", "dear robot",
    ]
)  # fmt: skip

# Clause boundaries: where one instruction ends and the next begins (when a verb follows).
DELIMITERS: Final[frozenset[str]] = frozenset(
    [
        ",", ";", "and", "then", "and then", "after that", "and after that", "then after that",
        "afterwards", "afterward", "and afterwards", "next", "and next", "finally",
        "and finally", "lastly", "after which", "once you be do", "when you be do",
        "once there", "when you get there", "once you get there", "plus",
        "and also",
    ]
)  # fmt: skip
SENTENCE_ENDS: Final[frozenset[str]] = frozenset([".", "!", "?", "...", "!!", "?!", "!?"])

# Cues that the command replaces the one running ("instead", "actually, ..."): ParseResult.replace.
REPLACE_CUES: Final[frozenset[str]] = frozenset(["instead", "instead of that", "actually", "no", "rather"])
NEGATIONS: Final[frozenset[str]] = frozenset(["not", "n't", "never", "do not", "do n't", "dont", "don't"])

# Phrases that make the clause a request to bring something to the speaker ("I want the cup").
WANT: Final[frozenset[str]] = frozenset(
    ["i want", "i need", "i would like", "can i have", "could i have", "may i have", "i would love"]
)  # fmt: skip

# --------------------------------------------------------------------------------- questions
WHERE: Final[frozenset[str]] = frozenset(
    ["where be", "where 's", "where", "where can i find", "where do i find", "where do you put",
     "where have you put", "where would i find", "do you know where"]
)  # fmt: skip
HOW_MANY: Final[frozenset[str]] = frozenset(["how many", "count how many", "the number of"])
EXISTENTIAL: Final[frozenset[str]] = frozenset(["be there", "there be"])
OTHER_QUESTIONS: Final[frozenset[str]] = frozenset(
    ["what", "who", "why", "when", "how", "which", "whose", "what 's", "who 's", "how 's",
     "what be", "who be", "how be", "whom", "can i", "should i", "do you", "be you",
     "will it", "be it", "be that", "have you"]
)  # fmt: skip

# ---------------------------------------------------------------------------- noun phrases
DETERMINERS: Final[dict[str, str]] = {
    "the": "def", "my": "def", "your": "def", "our": "def", "his": "def", "their": "def", "her": "def",
    "this": "dem", "that": "dem", "these": "dem_pl", "those": "dem_pl",
    "a": "indef", "an": "indef", "any": "indef", "some": "indef", "one of the": "indef",
    "any of the": "indef", "either": "indef", "either of the": "indef",
    "every": "all", "each": "all", "all": "all", "all the": "all", "all of the": "all",
    "both": "all", "both the": "all", "both of the": "all", "each of the": "all",
    "another": "other", "the other": "other", "other": "other",
}  # fmt: skip
# Pronouns and what they may point back to.
PRONOUNS: Final[dict[str, str]] = {
    "it": "it", "this": "it", "that": "it", "this one": "it", "that one": "it", "one": "it",
    "them": "them", "they": "them", "these": "them", "those": "them", "both of them": "them",
    "all of them": "them", "these one": "them", "those one": "them",
    "him": "person", "her": "person", "he": "person", "she": "person",
    "me": "operator", "myself": "operator", "us": "operator",
    "you": "robot", "yourself": "robot",
}  # fmt: skip
HERE: Final[frozenset[str]] = frozenset(["here", "over here", "right here", "to me", "back here"])
THERE: Final[frozenset[str]] = frozenset(["there", "over there", "right there", "back there"])
# Nouns that are not names: they stand for whole classes of the scene's entities.
GENERIC_NOUNS: Final[dict[str, str]] = {
    "thing": "object", "object": "object", "item": "object", "stuff": "object",
    "something": "object", "anything": "object", "everything": "object",
    "person": "person", "people": "person", "someone": "person", "somebody": "person",
    "anyone": "person", "anybody": "person", "everyone": "person", "everybody": "person",
    "man": "person", "woman": "person", "guy": "person", "lady": "person", "human": "person",
    "visitor": "person", "colleague": "person", "room": "room", "place": "place",
    "location": "place", "one": "one",
}  # fmt: skip
GENERIC_NOUNS.update({w: "person" for w in household().people if " " not in w and w not in GENERIC_NOUNS})
GENERIC_DETERMINED: Final[dict[str, str]] = {  # generic nouns that carry their own determiner
    "something": "indef", "anything": "indef", "someone": "indef", "somebody": "indef",
    "anyone": "indef", "anybody": "indef", "everything": "all", "everyone": "all",
    "everybody": "all", "people": "all",
}  # fmt: skip
# Who "everyone" is in "say hello to everyone": compared with the lower-case surface words.
EVERYONE: Final[frozenset[str]] = frozenset(
    ["everyone", "everybody", "all", "all of you", "everyone here", "everybody here", "the room",
     "the group", "the team", "people", "the people", "all the people", "the whole room", "you all",
     "the guests", "guests", "the visitors", "visitors", "the others", "folks", "the kids",
     "kids", "the family"]
)  # fmt: skip

COLORS: Final[frozenset[str]] = frozenset(
    words(
        "red blue green yellow white black orange purple pink brown grey gray silver gold beige violet turquoise cyan magenta navy"
    )
)
# Adjectives with synonyms: the scene's ``attributes`` use the value.
ADJECTIVE_SYNONYMS: Final[dict[str, str]] = {
    "gray": "grey", "large": "big", "huge": "big", "bigger": "big", "biggest": "big",
    "larger": "big", "largest": "big", "great": "big", "little": "small", "tiny": "small",
    "smaller": "small", "smallest": "small", "wood": "wooden", "glassy": "glass",
    "tall": "tall", "taller": "tall", "tallest": "tall", "short": "short", "shorter": "short",
}  # fmt: skip
ORDINALS: Final[dict[str, int]] = {
    "first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4,
    "fifth": 5, "5th": 5, "last": -1, "former": 1, "latter": -1, "number one": 1,
    "number two": 2, "number three": 3, "option one": 1, "option two": 2, "option three": 3,
}  # fmt: skip
RELATIVE: Final[frozenset[str]] = frozenset(["that", "which", "who"])
SEEN: Final[frozenset[str]] = frozenset(
    ["you see", "you can see", "that you see", "that you can see", "you be look at",
     "in front of you", "in view", "in sight", "visible", "over there", "right there",
     "that you be look at", "which you can see", "which you see"]
)  # fmt: skip
# Verbs inside a relative clause: "the cup I'm holding", "the cup you are holding".
HOLDING: Final[frozenset[str]] = frozenset(
    ["you be hold", "you hold", "that you be hold", "you have", "that you have", "in your hand",
     "you be carry", "that you be carry"]
)  # fmt: skip

# ---------------------------------------------------------------------------- prepositions
# ----------------------------------------------------------------------- people described
# How a person stands or what they do, as lemma phrases after or before a person noun ("the
# waving person", "the person raising their left arm", "a person sitting on the sofa"). Values are
# the scene's ``pose`` and ``gesture`` words.
POSES: Final[dict[str, str]] = {
    "sit": "sitting", "sitting": "sitting", "seated": "sitting", "sit down": "sitting",
    "stand": "standing", "standing": "standing", "stand up": "standing",
    "lying": "lying", "lie": "lying", "lie down": "lying", "lying down": "lying",
    "laying": "lying", "lay down": "lying",
}  # fmt: skip
_GESTURES: dict[str, str] = {
    "wave": "waving", "waving": "waving", "wave their hand": "waving", "wave his hand": "waving",
    "wave her hand": "waving", "wave at me": "waving", "wave to me": "waving",
    **{f"raise {who} {side} {limb}": f"raising_{side}_arm"
       for who in ("their", "his", "her", "the", "a") for side in ("left", "right") for limb in ("arm", "hand")},
    **{f"raise {side} {limb}": f"raising_{side}_arm" for side in ("left", "right") for limb in ("arm", "hand")},
    **{f"with {who} {side} {limb} raise": f"raising_{side}_arm"
       for who in ("their", "his", "her", "the", "a") for side in ("left", "right") for limb in ("arm", "hand")},
    **{f"point {to} {side}": f"pointing_{side}"
       for to in ("to the", "towards the", "toward the", "at the", "to their", "to his", "to her", "")
       for side in ("left", "right")},
}  # fmt: skip
GESTURES: Final[dict[str, str]] = {" ".join(k.split()): v for k, v in _GESTURES.items()}
CLOTHES_CUES: Final[frozenset[str]] = frozenset(
    ["wear", "wearing", "in", "dressed in", "with", "who be wearing", "that be wearing", "who wear",
     "that wear", "clothed in", "who have", "that have", "who be dressed in", "that be dressed in",
     "be wearing", "be dressed in"]
)  # fmt: skip
# What can be asked about a person or a place and answered from what the robot sees.
PERSON_QUERIES: Final[dict[str, str]] = {
    "name": "name", "pose": "pose", "posture": "pose", "position": "pose", "gesture": "gesture",
}  # fmt: skip
SUPERLATIVES: Final[dict[str, str]] = {
    "biggest": "biggest", "largest": "biggest", "big": "biggest", "large": "biggest",
    "smallest": "smallest", "small": "smallest", "tiniest": "smallest", "heaviest": "heaviest",
    "heavy": "heaviest", "lightest": "lightest", "light": "lightest", "thinnest": "thinnest",
    "thin": "thinnest", "slimmest": "thinnest", "narrowest": "thinnest",
}  # fmt: skip

# Spatial prepositions: a relation the routines read as ``near`` (``in`` for the centre), refined
# by grounding with the geometry of the scene ("the cup to the left of the bottle").
SPATIAL: Final[dict[str, str]] = {
    "to the left of": "left", "left of": "left", "on the left of": "left", "at the left of": "left",
    "on the left side of": "left", "on the left - hand side of": "left", "to the left side of": "left",
    "at the left side of": "left", "left from": "left",
    "to the right of": "right", "right of": "right", "on the right of": "right", "at the right of": "right",
    "on the right side of": "right", "on the right - hand side of": "right", "to the right side of": "right",
    "at the right side of": "right", "right from": "right",
    "in front of": "front", "opposite": "front", "opposite to": "front",
    "across from": "front",
    "behind": "behind", "in back of": "behind", "at the back of": "behind", "back of": "behind",
    "under": "under", "underneath": "under", "beneath": "under", "below": "under",
    "at the centre of": "centre", "at the center of": "centre", "in the centre of": "centre",
    "in the center of": "centre", "in the middle of": "centre", "at the middle of": "centre",
}  # fmt: skip
# "The cup on the left": the side of the robot's view a phrase picks among several.
SIDES: Final[dict[str, str]] = {
    "on the left": "left", "on the right": "right", "on your left": "left", "on your right": "right",
    "on the left side": "left", "on the right side": "right", "at the left": "left",
    "at the right": "right", "to the left": "left", "to the right": "right", "leftmost": "left",
    "rightmost": "right", "on the left - hand side": "left", "on the right - hand side": "right",
}  # fmt: skip

# Preposition -> role: a ``relation`` for place (on/in/near/to), or a role word.
PREPOSITIONS: Final[dict[str, str]] = {
    "to": "to", "toward": "to", "towards": "to", "up to": "to", "over to": "to", "back to": "to",
    "down to": "to", "in": "in", "into": "in", "inside": "in", "inside of": "in", "within": "in",
    "on": "on", "onto": "on", "on top of": "on", "upon": "on", "atop": "on", "at": "at",
    "near": "near", "next to": "near", "beside": "near", "besides": "near", "by": "near",
    "close to": "near", "alongside": "near",
    **{k: "in" if v == "centre" else "near" for k, v in SPATIAL.items()},
    "nearby": "near", "from": "from", "off": "from", "off of": "from", "out of": "from",
    "from inside": "from", "with": "with", "for": "for", "of": "of", "above": "above",
    "over": "above", "around": "around", "through": "through", "across": "through",
    "past": "through", "along": "through", "via": "through", "by way of": "through",
    "by crossing": "through", "crossing": "through", "pass through": "through", "pass by": "through",
    "by go through": "through", "by pass through": "through", "by way through": "through", "between": "between", "among": "between",
    "like": "like", "about": "about", "out": "from",
}  # fmt: skip
# Particles that complete a verb: "pick it up", "put it down", "put it back".
PARTICLES: Final[frozenset[str]] = frozenset(["up", "down", "back", "away", "over", "out", "along", "off"])

# -------------------------------------------------------------------------- relative motion
DIRECTIONS: Final[dict[str, str]] = {
    "forward": "forward", "forwards": "forward", "ahead": "forward", "straight": "forward",
    "straight ahead": "forward", "onward": "forward", "backward": "backward",
    "backwards": "backward", "back": "backward", "in reverse": "backward", "left": "left",
    "to the left": "left", "to your left": "left", "leftward": "left", "leftwards": "left",
    "right": "right", "to the right": "right", "to your right": "right", "rightward": "right",
    "rightwards": "right", "around": "around", "round": "around", "clockwise": "clockwise",
    "counterclockwise": "counterclockwise", "anticlockwise": "counterclockwise",
    "counter clockwise": "counterclockwise", "counter - clockwise": "counterclockwise",
    "anti - clockwise": "counterclockwise", "sideways": "sideways", "up": "up", "down": "down",
    "upstairs": "up", "downstairs": "down", "away": "away",
}  # fmt: skip
LENGTH_UNITS: Final[dict[str, float]] = {  # [m] per unit
    "meter": 1.0, "metre": 1.0, "m": 1.0, "centimeter": 0.01, "centimetre": 0.01, "cm": 0.01,
    "millimeter": 0.001, "millimetre": 0.001, "mm": 0.001, "foot": 0.3048, "ft": 0.3048,
    "yard": 0.9144, "yd": 0.9144, "step": STEP_LENGTH, "pace": STEP_LENGTH, "inch": 0.0254,
}  # fmt: skip
ANGLE_UNITS: Final[dict[str, float]] = {
    "degree": 1.0,
    "deg": 1.0,
    "°": 1.0,
    "radian": 57.29578,
    "rad": 57.29578,
}
# Amounts said without numbers. ("bit" is resolved to BIT_DISTANCE or BIT_TURN by the verb.)
VAGUE_AMOUNTS: Final[dict[str, tuple[float, str]]] = {
    "a bit": (1.0, "bit"), "a little": (1.0, "bit"), "a little bit": (1.0, "bit"),
    "slightly": (1.0, "bit"), "a tad": (1.0, "bit"), "a touch": (1.0, "bit"),
    "a bit more": (1.0, "bit"), "a little more": (1.0, "bit"), "a step": (STEP_LENGTH, "m"),
    "one step": (STEP_LENGTH, "m"), "a few step": (3 * STEP_LENGTH, "m"),
    "a couple of step": (2 * STEP_LENGTH, "m"), "a couple step": (2 * STEP_LENGTH, "m"),
    "a meter": (1.0, "m"), "a metre": (1.0, "m"), "one meter": (1.0, "m"),
    "half a meter": (0.5, "m"), "half a metre": (0.5, "m"), "a half meter": (0.5, "m"),
    "a foot": (0.3048, "m"), "a quarter turn": (90.0, "deg"), "a half turn": (180.0, "deg"),
    "half a turn": (180.0, "deg"), "a full turn": (360.0, "deg"), "full circle": (360.0, "deg"),
    "a full circle": (360.0, "deg"), "all the way around": (360.0, "deg"),
    "a degree": (1.0, "deg"),
}  # fmt: skip
NUMBER_WORDS: Final[dict[str, float]] = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
    "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18,
    "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60,
    "seventy": 70, "eighty": 80, "ninety": 90, "hundred": 100, "half": 0.5, "a": 1,
    "couple": 2, "few": 3,
}  # fmt: skip

# ------------------------------------------------------------------------- time and repetition
# Durations ("5 seconds", "half a minute"), what they are for ("for", "in", "after", "within"),
# conditions ("until alice arrives", "when bob comes to the kitchen") and repetitions ("twice").
TIME_UNITS: Final[dict[str, float]] = {  # [s] per unit
    "second": 1.0, "sec": 1.0, "s": 1.0, "minute": 60.0, "min": 60.0, "hour": 3600.0, "hr": 3600.0,
    "h": 3600.0,
}  # fmt: skip
MOMENT: Final = 5.0  # [s] "a moment", "a bit" said of time
VAGUE_DURATIONS: Final[dict[str, float]] = {  # [s]
    "a moment": MOMENT, "one moment": MOMENT, "a sec": 1.0, "a second": 1.0, "a minute": 60.0,
    "a min": 60.0, "an hour": 3600.0, "half a minute": 30.0, "half an hour": 1800.0,
    "a couple of second": 2.0, "a couple second": 2.0, "a couple of minute": 120.0,
    "a few second": 3.0, "a few minute": 180.0, "a while": 30.0, "a little while": 15.0,
    "a short while": 15.0, "a quarter of an hour": 900.0, "a quarter hour": 900.0,
}  # fmt: skip
DURATION_CUES: Final[dict[str, str]] = {  # preposition before a duration -> what it says
    "for": "for", "during": "for", "in": "in", "after": "in", "within": "within",
    "no longer than": "within", "but no longer than": "within", "for at most": "within",
    "at most": "within", "for no more than": "within", "no more than": "within",
    "but not longer than": "within", "not longer than": "within", "for up to": "within",
    "up to": "within", "but at most": "within", "max": "within", "maximum": "within",
}  # fmt: skip
CONDITIONS: Final[dict[str, str]] = {
    "until": "until", "till": "until", "untill": "until", "til": "until", "when": "when",
    "whenever": "when", "as soon as": "when", "once": "when", "the moment": "when", "if": "if",
    "in case": "if", "provided that": "if",
}  # fmt: skip
ORDER_CUES: Final[dict[str, str]] = {"after": "after", "before": "before", "once you have": "after"}
REPEATS: Final[dict[str, int]] = {"twice": 2, "thrice": 3}
AGAIN: Final[frozenset[str]] = frozenset(
    ["again", "once more", "one more time", "once again", "another time"]
)  # fmt: skip
ROUND_TRIP: Final[frozenset[str]] = frozenset(["back and forth", "to and fro", "back and forward"])
LATER: Final[frozenset[str]] = frozenset(["from now", "later", "from now on"])  # "10 seconds from now"

# --------------------------------------------------------------------------- manner and speed
SPEEDS: Final[dict[str, str]] = {
    "slowly": "slow", "slow": "slow", "slower": "slow", "more slowly": "slow",
    "at a slow pace": "slow", "take your time": "slow", "not so fast": "slow",
    "slow down": "slow", "gradually": "slow", "at low speed": "slow", "at a slow speed": "slow",
    "quickly": "fast", "quick": "fast", "fast": "fast", "faster": "fast", "rapidly": "fast",
    "swiftly": "fast", "speedily": "fast", "in a hurry": "fast", "hurry up": "fast", "speed up": "fast",
    "as fast as you can": "fast", "as quickly as you can": "fast", "as fast as possible": "fast",
    "as quickly as possible": "fast", "at full speed": "fast", "full speed": "fast",
    "at top speed": "fast", "at high speed": "fast", "quicker": "fast", "more quickly": "fast",
    "normally": "normal", "at normal speed": "normal", "at a normal pace": "normal",
    "at your normal speed": "normal", "at normal pace": "normal", "at a normal speed": "normal",
}  # fmt: skip
MANNERS: Final[dict[str, str]] = {
    "carefully": "careful", "careful": "careful", "cautiously": "careful", "with care": "careful",
    "gently": "gentle", "gentle": "gentle", "softly": "gentle", "delicately": "gentle",
    "roughly": "rough", "rough": "rough", "violently": "violent", "aggressively": "aggressive",
    "forcefully": "forceful", "hard": "forceful", "as hard as you can": "forceful",
    "recklessly": "reckless", "carelessly": "careless", "quietly": "quiet", "loudly": "loud",
    "loud": "loud", "out loud": "loud", "aloud": "loud",
}  # fmt: skip

ROBOT_HANDS: Final[frozenset[str]] = frozenset(
    ["with your left hand", "with your right hand", "with your hand",
     "with your left", "with your right", "with one hand", "with your gripper", "with both hand"]
)  # fmt: skip


# Words around the answer to a question that carry nothing: "yes, the red one", "I mean the blue cup".
ANSWER_FILLERS: Final[frozenset[str]] = frozenset(
    ["yes", "yeah", "yep", "no", "nope", "i mean", "i meant", "sorry", "oh", "the one i mean be",
     "i want", "i would like", "i think"]
)  # fmt: skip


def multiword_phrases() -> list[str]:
    """Return every multi-word lemma phrase of the lexicon (what the phrase matcher looks for)."""
    groups: list[Iterable[str]] = [
        VERBS, FORBIDDEN_VERBS, UNSUPPORTED_VERBS, FILLERS, DELIMITERS, REPLACE_CUES, NEGATIONS,
        WANT, WHERE, HOW_MANY, EXISTENTIAL, OTHER_QUESTIONS, DETERMINERS, PRONOUNS, HERE, THERE,
        ORDINALS, SEEN, HOLDING, PREPOSITIONS, SPATIAL, SIDES, POSES, GESTURES, CLOTHES_CUES, DIRECTIONS,
        VAGUE_DURATIONS, DURATION_CUES, CONDITIONS, ORDER_CUES, AGAIN, ROUND_TRIP, LATER, VAGUE_AMOUNTS, SPEEDS,
        MANNERS, ROBOT_HANDS, SENTENCE_ENDS, ANSWER_FILLERS,
    ]  # fmt: skip
    phrases: set[str] = set()
    for group in groups:
        phrases.update(key for key in group if " " in key)
    return sorted(phrases)
