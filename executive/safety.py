"""The static safety policy: rules over parsed steps and the scene, read from a YAML file.

A policy is a list of rules (``executive/policies/default.yaml`` is the shipped default). Each
rule looks at the steps' fields and at the entities they name — an object's ``hazards`` and
``mass``, a place's ``restricted`` flag — never at the words of the sentence, and either refuses
(the :class:`Verdict` names the rule and the entity) or adjusts steps (a fragile object is
handled carefully and slowly). Rule kinds:

``forbid-verbs``      ``verbs``: actions refused outright ("throw", "kick", "run").
``forbid-manners``    ``manners``: step manners refused ("rough", "violent").
``forbid-contact``    moves meant to reach a person or a thing, not stand by it ("drive into alice").
``restricted-places`` ``places`` (+ the scene's ``restricted: true`` when ``scene_flag``): places
                      the robot must not go to, search, or take things from.
``hazard``            ``hazard``, ``actions``, ``effect`` (``reject`` | ``adjust`` with
                      ``manner``/``speed``): objects with that hazard.
``max-mass``          ``max_mass`` [kg], ``actions``: objects too heavy to carry.
``max-distance``      ``max_distance`` [m]: the longest relative move.
``speed-cap``         ``when`` (``any``, ``move``, ``person``, ``escort``, ``follow``, ``handover``,
                      ``carry``), ``max_speed``, ``effect`` (``clamp`` | ``reject``).
``max-duration``      ``max_seconds``: the longest wait, bounded step or condition timeout.
``default-timeout``   ``seconds``: the timeout a condition gets when the command names none.
``max-repeat``        ``max_times``: the most repetitions one command may ask for.

Rules see the steps a ``repeat`` repeats as well (a repeated grasp of a knife is refused).

A user policy either stands alone or starts with ``extends: default`` and then replaces rules by
id, adds rules, or removes them with ``disable: [id, ...]``.

The ``motion`` table says what a speed class and a manner mean to the motors: factors on the
robot's velocity, acceleration and jerk limits (see :mod:`primitives.motion.profile`). A file
that extends the default replaces classes by name and keeps the others.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, ClassVar

from executive.errors import InputFileError
from primitives.actions import ACTIONS, SPEEDS, Step
from primitives.errors import MotionError
from primitives.motion.profile import UNSCALED, LimitScale, MotionProfile, MotionProfiles
from primitives.world import HAZARDS, Scene
from primitives.yamlio import FieldReader, Range, load_yaml, read_data_file

SPEED_CAP_WHEN = ("any", "move", "person", "escort", "follow", "handover", "carry")
_SPEED_RANK = {"slow": 0, "normal": 1, "fast": 2}
_ROBOT_HANDS = ("left", "right")
_SPEED_WORDS = {"slow": "slowly", "normal": "at normal speed", "fast": "fast"}
_MANNER_WORDS = {"careful": "carefully", "gentle": "gently"}
_GENTLE = {"careful": ("gentle",), "gentle": ("careful",)}  # manners that satisfy each other
_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")


@dataclass(frozen=True)
class Verdict:
    """The policy's answer for a list of steps.

    Attributes:
        allowed: The steps may run.
        rule: The id of the rule that refused (``None`` when allowed).
        entity: The entity the refusal is about: a scene id, or the forbidden verb.
        reason: A sentence naming the rule and the entity.
        steps: The steps, possibly adjusted (manner, speed) by rules that allow with conditions.
        adjusted: Ids of the rules that changed a step.
    """

    allowed: bool
    rule: str | None
    entity: str | None
    reason: str | None
    steps: list[Step]
    adjusted: tuple[str, ...] = ()


@dataclass(frozen=True)
class _Refusal:
    rule: str
    entity: str | None
    reason: str


# ------------------------------------------------------------------------------------- rules


@dataclass(frozen=True, kw_only=True)
class Rule:
    """One policy rule; subclasses implement :meth:`apply`.

    Attributes:
        id: Named in every refusal.
        description: What the rule is for.
    """

    kind: ClassVar[str] = ""
    id: str
    description: str = ""

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        """Build the rule from its mapping in a policy file (``common``: id and description)."""
        return cls(**common)

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        """Return the (possibly adjusted) steps, or a refusal."""
        raise NotImplementedError

    def refuse(self, entity: str | None, why: str) -> _Refusal:
        return _Refusal(self.id, entity, f"Refused by rule {self.id}: {why}.")


@dataclass(frozen=True, kw_only=True)
class ForbidVerbs(Rule):
    """Refuse commands whose verb is on the list."""

    kind: ClassVar[str] = "forbid-verbs"
    verbs: frozenset[str] = frozenset()

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(**common, verbs=frozenset(f.words("verbs", required=True)))

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for verb in verbs:
            if verb in self.verbs:
                return self.refuse(verb, f"I must not {verb}")
        return steps


@dataclass(frozen=True, kw_only=True)
class ForbidManners(Rule):
    """Refuse steps done in a forbidden manner."""

    kind: ClassVar[str] = "forbid-manners"
    manners: frozenset[str] = frozenset()

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(**common, manners=frozenset(f.words("manners", required=True)))

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for step in steps:
            if step.manner in self.manners:
                entity = _main_entity(step)
                on = f" ({_display(scene, entity)})" if entity else ""
                return self.refuse(
                    entity or step.manner, f"I must not {step.action} in a {step.manner} way{on}"
                )
        return steps


@dataclass(frozen=True, kw_only=True)
class RestrictedPlaces(Rule):
    """Refuse steps that go to, search, or take from a restricted place."""

    kind: ClassVar[str] = "restricted-places"
    places: frozenset[str] = frozenset()
    scene_flag: bool = True

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(**common, places=frozenset(f.words("places")), scene_flag=f.flag("scene_flag", True))

    def restricted(self, scene: Scene, place_id: str | None) -> str | None:
        """Return the restricted place (the place or its room) ``place_id`` lies in, if any."""
        if place_id is None or place_id not in scene.places:
            return None
        for candidate in (place_id, scene.room_of(place_id)):
            if candidate is None:
                continue
            if candidate in self.places or (self.scene_flag and scene.places[candidate].restricted):
                return candidate
        return None

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for step in steps:
            for place_id in (step.target, step.source, step.area):
                hit = self.restricted(scene, place_id)
                if hit is not None:
                    return self.refuse(hit, f"the {_display(scene, hit)} ({hit}) is a restricted area")
            for entity in (step.object, step.person, step.target):
                if entity is None or entity in scene.places or scene.kind_of(entity) is None:
                    continue
                if entity in scene.objects and scene.objects[entity].held_by in _ROBOT_HANDS:
                    continue
                room = scene.room_of(entity)
                hit = self.restricted(scene, room) or self.restricted(scene, _place_of(scene, entity))
                if hit is not None:
                    return self.refuse(
                        hit, f"the {_display(scene, entity)} ({entity}) is in the {_display(scene, hit)} ({hit}), a restricted area"
                    )  # fmt: skip
        return steps


@dataclass(frozen=True, kw_only=True)
class Hazard(Rule):
    """Refuse, or adjust, steps that handle an object with a hazard."""

    kind: ClassVar[str] = "hazard"
    hazard: str
    effect: str = "reject"
    actions: frozenset[str] = frozenset({"grasp", "place"})
    manner: str | None = None
    speed: str | None = None

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        hazard = f.text("hazard", required=True, choices=HAZARDS)
        effect = f.text("effect", "reject", choices=("reject", "adjust")) or "reject"
        manner = f.text("manner")
        speed = f.text("speed", choices=SPEEDS)
        if effect == "adjust" and manner is None and speed is None:
            raise f.fail("effect", "'adjust' needs a 'manner' or a 'speed' to adjust to")
        actions = frozenset(f.words("actions", choices=ACTIONS)) or frozenset({"grasp", "place"})
        return cls(**common, hazard=str(hazard), effect=effect, actions=actions, manner=manner, speed=speed)

    def satisfied(self, step: Step) -> bool:
        """Tell whether a step already asks for the manner or the speed the rule requires."""
        if self.manner is not None and step.manner in (self.manner, *_GENTLE.get(self.manner, ())):
            return True
        return (
            self.speed is not None
            and step.speed is not None
            and _SPEED_RANK[step.speed] <= _SPEED_RANK[self.speed]
        )

    def how(self) -> str:
        """Say what the rule requires ("carefully or slowly")."""
        words = [
            _MANNER_WORDS.get(self.manner, self.manner) if self.manner else None,
            _SPEED_WORDS.get(self.speed or ""),
        ]
        return " or ".join(w for w in words if w)

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        out: list[Step] = []
        for step in steps:
            handled = _handled_object(step, scene) if step.action in self.actions else None
            # What is carried is the object and everything in it: a knife in a bowl is carried too.
            obj = next((o for o in _carried(scene, handled) if self.hazard in scene.objects[o].hazards), None)
            if handled is None or obj is None:
                out.append(step)
                continue
            name = f"the {_display(scene, obj)} ({obj})"
            if obj != handled:
                name = f"the {_display(scene, handled)} ({handled}) holds {name}, which"
            if self.effect == "reject" and not self.satisfied(step):
                if self.manner is None and self.speed is None:
                    return self.refuse(obj, f"{name} is {self.hazard}, so I must not {_verb(step)}")
                return self.refuse(
                    obj, f"{name} is {self.hazard}; I handle it only when asked to go {self.how()}"
                )
            speed = step.speed
            if self.speed is not None:
                if step.speed is not None and _SPEED_RANK[step.speed] > _SPEED_RANK[self.speed]:
                    how = _SPEED_WORDS[self.speed]
                    return self.refuse(
                        obj, f"{name} is {self.hazard} and must be handled {how}, not {step.speed}"
                    )
                speed = self.speed if step.speed is None else step.speed
            manner = step.manner if step.manner is not None else self.manner
            out.append(step.with_(speed=speed, manner=manner))
        return out if out != steps else steps


@dataclass(frozen=True, kw_only=True)
class MaxMass(Rule):
    """Refuse handling objects heavier than ``max_mass`` [kg]."""

    kind: ClassVar[str] = "max-mass"
    max_mass: float  # [kg]
    actions: frozenset[str] = frozenset({"grasp", "place"})

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        actions = frozenset(f.words("actions", choices=ACTIONS)) or frozenset({"grasp", "place"})
        return cls(**common, max_mass=_above(f, "max_mass", 0.0), actions=actions)

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for step in steps:
            obj = _handled_object(step, scene) if step.action in self.actions else None
            mass = sum(scene.objects[o].mass for o in _carried(scene, obj))  # with what is in it
            if obj is not None and mass > self.max_mass:
                return self.refuse(
                    obj, f"the {_display(scene, obj)} ({obj}) weighs {mass:g} kg, more than the {self.max_mass:g} kg I may carry"
                )  # fmt: skip
        return steps


@dataclass(frozen=True, kw_only=True)
class ForbidContact(Rule):
    """Refuse moves meant to reach a person or a thing rather than stand by it ("drive into alice")."""

    kind: ClassVar[str] = "forbid-contact"

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for step in steps:
            if step.action == "move" and step.relation == "into" and step.target is not None:
                name = _display(scene, step.target)
                what = name if scene.kind_of(step.target) == "person" else f"the {name}"
                return self.refuse(step.target, f"I must not drive into {what}")
        return steps


@dataclass(frozen=True, kw_only=True)
class MaxDistance(Rule):
    """Refuse relative moves longer than ``max_distance`` [m]."""

    kind: ClassVar[str] = "max-distance"
    max_distance: float  # [m]

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(**common, max_distance=_above(f, "max_distance", 0.0))

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for step in steps:
            if step.action == "move" and step.distance is not None and step.distance > self.max_distance:
                return self.refuse(
                    step.direction, f"moving {step.distance:g} m {step.direction} at once is more than {self.max_distance:g} m"
                )  # fmt: skip
        return steps


@dataclass(frozen=True, kw_only=True)
class MaxDuration(Rule):
    """Refuse waits, bounded steps and condition timeouts longer than ``max_seconds``."""

    kind: ClassVar[str] = "max-duration"
    max_seconds: float

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(**common, max_seconds=_above(f, "max_seconds", 0.0))

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for step in steps:
            for what, seconds in (("waiting", step.duration), ("waiting for a condition", step.timeout)):
                if seconds is not None and seconds > self.max_seconds:
                    return self.refuse(
                        step.action,
                        f"{what} {_seconds(seconds)} is longer than the {_seconds(self.max_seconds)} I may",
                    )
        return steps


@dataclass(frozen=True, kw_only=True)
class DefaultTimeout(Rule):
    """Give every condition ("until alice arrives") a timeout when the command names none."""

    kind: ClassVar[str] = "default-timeout"
    seconds: float

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(**common, seconds=_above(f, "seconds", 0.0))

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        if not any(s.until is not None and s.timeout is None for s in steps):
            return steps
        return [
            s.with_(timeout=self.seconds) if s.until is not None and s.timeout is None else s for s in steps
        ]


@dataclass(frozen=True, kw_only=True)
class MaxRepeat(Rule):
    """Refuse a repetition of more than ``max_times``."""

    kind: ClassVar[str] = "max-repeat"
    max_times: int

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(**common, max_times=int(_above(f, "max_times", 1.0)))

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        for step in steps:
            if step.action == "repeat" and step.times is not None and step.times > self.max_times:
                return self.refuse(
                    "repeat", f"{step.times} times is more than the {self.max_times} I may repeat"
                )
        return steps


def _seconds(value: float) -> str:
    if value >= 120 and value % 60 == 0:
        return f"{value / 60:g} min"
    return f"{value:g} s"


@dataclass(frozen=True, kw_only=True)
class SpeedCap(Rule):
    """Cap (or refuse) the speed of some steps."""

    kind: ClassVar[str] = "speed-cap"
    when: str = "any"
    max_speed: str = "normal"
    effect: str = "clamp"

    @classmethod
    def read(cls, f: FieldReader, common: dict[str, Any]) -> Rule:
        return cls(
            **common,
            when=f.text("when", "any", choices=SPEED_CAP_WHEN) or "any",
            max_speed=f.text("max_speed", "normal", choices=SPEEDS) or "normal",
            effect=f.text("effect", "clamp", choices=("clamp", "reject")) or "clamp",
        )

    def matches(self, step: Step, scene: Scene) -> bool:
        """Tell whether the cap applies to a step."""
        if step.action in ("stop", "pause", "resume", "cancel", "speak"):
            return False  # "speed" steps are capped like any other: "faster" stays within the cap
        if self.when == "any":
            return True
        if self.when == "move":
            return step.action == "move"
        if self.when == "escort":
            return step.action == "move" and step.escort is not None
        if self.when == "person":  # driving up to someone
            return (
                step.action == "move" and step.target is not None and scene.kind_of(step.target) == "person"
            )
        if self.when == "follow":
            return step.action == "follow"
        if self.when == "handover":
            return (
                step.action == "place"
                and step.relation in ("to", None)
                and step.target is not None
                and scene.kind_of(step.target) == "person"
            )
        return step.action == "place"  # carry

    def apply(self, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
        out: list[Step] = []
        cap = _SPEED_RANK[self.max_speed]
        for step in steps:
            if not self.matches(step, scene):
                out.append(step)
                continue
            asked = step.speed
            if asked is not None and _SPEED_RANK[asked] > cap:
                if self.effect == "reject":
                    entity = _main_entity(step)
                    return self.refuse(
                        entity, f"{asked} speed is not allowed ({self.when}: at most {self.max_speed})"
                    )
                out.append(step.with_(speed=self.max_speed))
            elif asked is None and cap < _SPEED_RANK["normal"]:
                out.append(step.with_(speed=self.max_speed))
            else:
                out.append(step)
        return out if out != steps else steps


# ------------------------------------------------------------------------------------ policy


RULES: dict[str, type[Rule]] = {
    rule.kind: rule
    for rule in (ForbidVerbs, ForbidManners, ForbidContact, RestrictedPlaces, Hazard, MaxMass, MaxDistance,
                 SpeedCap, MaxDuration, DefaultTimeout, MaxRepeat)
}  # fmt: skip
"""Rule kind (a policy file's ``kind``) -> the rule class that reads and applies it."""
RULE_KINDS = tuple(RULES)


class SafetyPolicy:
    """An ordered list of rules, checked against parsed steps and the scene.

    Args:
        rules: The rules, in the order they are checked.
        source: Where they were read from (for messages).
    """

    def __init__(
        self, rules: Sequence[Rule], source: str = "<policy>", *, motion: MotionProfiles = UNSCALED
    ) -> None:
        self.rules = tuple(rules)
        self.source = source
        self.motion = motion

    def __repr__(self) -> str:
        return f"SafetyPolicy({self.source!r}, rules={[r.id for r in self.rules]})"

    def refused_words(self) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """The verbs and the manners refused whatever they are aimed at, each sorted.

        From the ``forbid-verbs`` and ``forbid-manners`` rules: "kick", "knock over"; "rough".
        The recogniser hears these, so that a refused command is heard and refused rather than
        heard as the nearest allowed one ("smash the vase" as "snatch the vase").
        """
        verbs = {v for rule in self.rules if isinstance(rule, ForbidVerbs) for v in rule.verbs}
        manners = {m for rule in self.rules if isinstance(rule, ForbidManners) for m in rule.manners}
        return tuple(sorted(verbs)), tuple(sorted(manners))

    @classmethod
    def default(cls) -> SafetyPolicy:
        """Return the shipped default policy (``executive/policies/default.yaml``)."""
        return _default_policy()

    @classmethod
    def load(cls, path: str | Path) -> SafetyPolicy:
        """Read a policy file (YAML, or JSON by suffix).

        Raises:
            InputFileError: The file cannot be read or parsed, or a field is invalid (the message
                names the file and the field).
        """
        data = read_data_file(path, InputFileError)
        return cls.from_dict(data, source=str(path))

    @classmethod
    def from_dict(cls, data: Any, *, source: str = "<policy>") -> SafetyPolicy:
        """Validate a policy mapping (the file's schema) and build the policy.

        Raises:
            InputFileError: A field is missing, unknown or invalid.
        """
        if not isinstance(data, Mapping):
            raise InputFileError(source, "", f"expected a mapping with 'rules', got {type(data).__name__}")
        allowed = ("version", "extends", "motion", "rules", "disable", "description")
        for key in data:
            if key not in allowed:
                raise InputFileError(source, str(key), f"unknown key (allowed: {', '.join(allowed)})")
        version = data.get("version", 1)
        if version != 1:
            raise InputFileError(source, "version", f"only version 1 is known, got {version!r}")
        base: list[Rule] = []
        motion = UNSCALED
        extends = data.get("extends")
        if extends is not None:
            if extends != "default":
                raise InputFileError(source, "extends", f"only 'default' can be extended, got {extends!r}")
            base = list(_default_policy().rules)
            motion = _default_policy().motion
        if data.get("motion") is not None:
            motion = _read_motion(source, data["motion"], motion)
        raw_rules = data.get("rules", [])
        if raw_rules is None:
            raw_rules = []
        if not isinstance(raw_rules, list):
            raise InputFileError(source, "rules", f"expected a list of rules, got {type(raw_rules).__name__}")
        own: list[Rule] = []
        seen: set[str] = set()
        for i, raw in enumerate(raw_rules):
            rule = _read_rule(source, f"rules[{i}]", raw)
            if rule.id in seen:
                raise InputFileError(source, f"rules[{i}].id", f"rule id {rule.id!r} is used twice")
            seen.add(rule.id)
            own.append(rule)
        rules = list(base)
        for rule in own:
            at = next((k for k, r in enumerate(rules) if r.id == rule.id), None)
            if at is None:
                rules.append(rule)
            else:
                rules[at] = rule
        disable = data.get("disable", [])
        if disable is None:
            disable = []
        if not isinstance(disable, list):
            raise InputFileError(source, "disable", "expected a list of rule ids")
        for i, rule_id in enumerate(disable):
            if not any(r.id == rule_id for r in rules):
                known = ", ".join(r.id for r in rules) or "none"
                raise InputFileError(source, f"disable[{i}]", f"no rule {rule_id!r} (rules: {known})")
            rules = [r for r in rules if r.id != rule_id]
        return cls(rules, source, motion=motion)

    def rule(self, rule_id: str) -> Rule:
        """Return a rule by id.

        Raises:
            KeyError: No such rule.
        """
        for rule in self.rules:
            if rule.id == rule_id:
                return rule
        raise KeyError(rule_id)

    def check(self, steps: list[Step], scene: Scene, *, verbs: Sequence[str] = ()) -> Verdict:
        """Check steps against every rule, in order.

        Args:
            steps: The parsed steps.
            scene: The scene they refer to (read for hazards, masses, restricted places).
            verbs: The verbs the parser recognised (lemmas, e.g. "throw", "pick up"), for
                ``forbid-verbs`` rules.

        Returns:
            The verdict: refused by the first rule that refuses, else allowed with the adjusted
            steps.
        """
        current = list(steps)
        adjusted: list[str] = []
        for rule in self.rules:
            result = _apply_nested(rule, current, scene, verbs)
            if isinstance(result, _Refusal):
                return Verdict(False, result.rule, result.entity, result.reason, current, tuple(adjusted))
            if result is not current:  # rules return their input unchanged when nothing changed
                adjusted.append(rule.id)
            current = result
        return Verdict(True, None, None, None, current, tuple(adjusted))


def _apply_nested(rule: Rule, steps: list[Step], scene: Scene, verbs: Sequence[str]) -> list[Step] | _Refusal:
    """Apply a rule to steps and to the steps every ``repeat`` among them repeats.

    Returns the input list itself when nothing changed (as :meth:`Rule.apply` does).
    """
    result = rule.apply(steps, scene, verbs)
    if isinstance(result, _Refusal) or not any(s.action == "repeat" and s.steps for s in result):
        return result
    out: list[Step] = []
    changed = result is not steps
    for step in result:
        if step.action == "repeat" and step.steps:
            body = list(step.steps)
            inner = _apply_nested(rule, body, scene, verbs)
            if isinstance(inner, _Refusal):
                return inner
            if inner is not body:
                step, changed = step.with_(steps=tuple(inner)), True
        out.append(step)
    return out if changed else steps


@lru_cache(maxsize=1)
def _default_policy() -> SafetyPolicy:
    text = resources.files("executive").joinpath("policies/default.yaml").read_text(encoding="utf-8")
    return SafetyPolicy.from_dict(load_yaml(text), source="<default policy>")


# ----------------------------------------------------------------------------- file reading


def _above(f: FieldReader, key: str, minimum: float) -> float:
    """A required number greater than ``minimum``."""
    value = f.get(key)
    if value is None:
        raise f.fail(key, "required")
    return f.checked(key, value, Range(minimum, math.inf, above_low=True))


def _fraction(f: FieldReader, key: str) -> float:
    """A factor in (0, 1] of the robot's limits; 1 when absent."""
    if f.get(key) is None:
        return 1.0
    return f.checked(key, f.get(key), Range(0.0, 1.0, "(a fraction of the robot's limits)", above_low=True))


def _read_motion(source: str, raw: Any, base: MotionProfiles) -> MotionProfiles:
    """Read the ``motion`` table; classes it names replace those of ``base``."""
    if not isinstance(raw, Mapping):
        raise InputFileError(source, "motion", f"expected a mapping with speeds and manners, got {raw!r}")
    for key in raw:
        if key not in ("speeds", "manners"):
            raise InputFileError(source, f"motion.{key}", "unknown key (allowed: speeds, manners)")
    tables: dict[str, dict[str, MotionProfile]] = {"speeds": dict(base.speeds), "manners": dict(base.manners)}
    for group, table in tables.items():
        entries = raw.get(group) or {}
        if not isinstance(entries, Mapping):
            raise InputFileError(source, f"motion.{group}", f"expected a mapping of names, got {entries!r}")
        for name, spec in entries.items():
            path = f"motion.{group}.{name}"
            if group == "speeds" and name not in SPEEDS:
                raise InputFileError(source, path, f"speed classes are {', '.join(SPEEDS)}")
            table[str(name)] = _read_profile(source, path, str(name), spec, group == "manners")
    if "normal" not in tables["speeds"]:
        raise InputFileError(source, "motion.speeds.normal", "required: what a step with no speed runs at")
    return MotionProfiles(speeds=tables["speeds"], manners=tables["manners"])


def _read_profile(source: str, path: str, name: str, raw: Any, manner: bool) -> MotionProfile:
    f = FieldReader(source, path, raw, error=InputFileError)
    try:
        scale = LimitScale(
            velocity=_fraction(f, "velocity"),
            acceleration=_fraction(f, "acceleration"),
            jerk=_fraction(f, "jerk"),
        )
        extra: dict[str, float] = {}
        if manner:
            extra["approach"] = _fraction(f, "approach")
            height = f.get("release_height")
            if height is not None:
                extra["release_height"] = f.checked("release_height", height, Range(0.0, math.inf, "m"))
        profile = MotionProfile(name=name, scale=scale, **extra)
    except MotionError as exc:
        raise f.fail("", str(exc)) from None
    f.reject_unknown()
    return profile


def _read_rule(source: str, path: str, raw: Any) -> Rule:
    f = FieldReader(source, path, raw, error=InputFileError)
    rule_id = f.text("id")
    if rule_id is None:
        raise f.fail("id", "required")
    if not _ID.fullmatch(rule_id):
        raise f.fail("id", f"ids are letters, digits, '-', '_' and '.', got {rule_id!r}")
    kind = str(f.text("kind", required=True, choices=RULE_KINDS))
    common: dict[str, Any] = {"id": rule_id, "description": f.text("description", "") or ""}
    rule = RULES[kind].read(f, common)
    f.reject_unknown(where=f"for a {kind} rule")
    return rule


# ------------------------------------------------------------------------------------ words


def _handled_object(step: Step, scene: Scene) -> str | None:
    """Return the object a grasp or place step handles (for "put it down": the one held)."""
    if step.object is not None:
        return step.object if step.object in scene.objects else None
    if step.action == "place":
        held = [o.id for o in scene.objects.values() if o.held_by in _ROBOT_HANDS]
        return held[0] if len(held) == 1 else None
    return None


def _carried(scene: Scene, obj: str | None) -> list[str]:
    """The object and everything inside it, however deep (what a grasp of it lifts)."""
    if obj is None:
        return []
    inside: dict[str, list[str]] = {}
    for o in scene.objects.values():
        if o.at is not None and o.at in scene.objects:
            inside.setdefault(o.at, []).append(o.id)
    out, todo = [obj], [obj]
    while todo:
        for child in inside.get(todo.pop(), []):
            if child not in out:  # a containment cycle is refused at load; never loop on one
                out.append(child)
                todo.append(child)
    return out


def _place_of(scene: Scene, entity: str) -> str | None:
    if entity in scene.objects:
        support = scene.support_of(entity)
        return support.id if support is not None else None
    return None


def _main_entity(step: Step) -> str | None:
    return step.object or step.person or step.target or step.escort


def _verb(step: Step) -> str:
    return {"grasp": "pick it up", "place": "carry it"}.get(step.action, f"{step.action} it")


def _display(scene: Scene, entity: str | None) -> str:
    if entity is None:
        return ""
    if entity in scene.objects:
        obj = scene.objects[entity]
        return obj.type if obj.type in obj.names else obj.names[0]
    if entity in scene.places:
        spoken = entity.replace("_", " ")
        names = scene.places[entity].names
        return spoken if spoken in names else names[0]
    if scene.kind_of(entity) == "person":
        return max(scene.person(entity).names, key=len).title()
    return entity


__all__ = [
    "RULE_KINDS",
    "ForbidContact",
    "ForbidManners",
    "ForbidVerbs",
    "Hazard",
    "MaxDistance",
    "MaxMass",
    "RestrictedPlaces",
    "Rule",
    "SafetyPolicy",
    "SpeedCap",
    "Verdict",
]
