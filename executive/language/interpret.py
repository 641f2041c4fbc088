"""From clauses to steps: one routine per verb class, using the grounder for every phrase.

Each routine takes a clause's constituents, decides which phrase plays which role (object,
destination, recipient, person to follow...), grounds them and builds :class:`primitives.actions.Step`
values. Anything a routine cannot place — an unknown word, a preposition that makes no sense for
the verb — makes the whole command :class:`~executive.language.grounding.Unsupported`, naming
the words: a command is carried out as said or not at all.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from executive.language import lexicon as lx
from executive.language.grounding import (
    ANYTHING,
    OBJECT,
    PERSON,
    PLACE,
    Ambiguous,
    Discourse,
    Grounder,
    Ref,
    Unsupported,
)
from executive.language.pipeline import Item, SceneNames
from executive.language.syntax import (
    Clause,
    Constituent,
    Grammar,
    Mark,
    NounPhrase,
    PrepPhrase,
    duration_at,
    known_word,
    make_clause,
)
from primitives.actions import CONTROL_ACTIONS, Condition, Step
from primitives.world import Scene

CAN_DO = (
    "I can go somewhere, pick up, put down or bring things, say something, find things or people, "
    "follow someone, and stop"
)
_DESTINATION = ("to", "in", "on", "at", "near")
_CONTACT_WORDS = frozenset(["into", "against"])  # prepositions of a move that reaches its target
_MAX_DISTANCE = 1000.0  # [m] larger numbers are not a distance anyone means
_MAX_TURN = 3600.0  # [deg]
_QUESTION_NOISE = frozenset(
    ["be", "'s", "there", "locate", "located", "currently", "now", "right now", "at the moment", "do",
     "you", "see", "can", "you see", "you can see", "have", "here", "in total", "altogether", "exactly",
     "there be", "be there", "at all"]
)  # fmt: skip
_PAUSE_WORDS = frozenset(
    ["here", "there", "right here", "for", "me", "us", "a", "an", "one", "few", "moment", "second",
     "minute", "sec", "while", "bit", "a bit", "a little", "little", "a little bit"]
)  # fmt: skip
_SPEED_WORDS = frozenset(["a bit", "a little", "a little bit", "bit", "little", "much", "now", "even", "way"])
_MOVE_KINDS = frozenset(["move", "proceed", "come", "step", "back", "hurry", "turn", "stay"])


_QUESTION_ROUTINES: dict[str, str] = {  # clause kinds that are not verbs -> routine
    "want": "bring", "where": "identify", "how_many": "identify", "exists": "identify",
}  # fmt: skip


def _routine_of(kind: str) -> str:
    """The Interpreter method name for a clause kind: the verb frame's routine (data/frames.yaml)."""
    sense = lx.SENSES.get(kind)
    routine = sense["routine"] if sense is not None else _QUESTION_ROUTINES.get(kind)
    return f"_{routine}" if routine else ""


@dataclass
class Outcome:
    """What a command's clauses amount to, before the safety policy.

    Attributes:
        steps: The steps, in order.
        verbs: The lemma of every clause's verb (the policy's forbidden-verb rule reads them).
        replace: The command replaces the running one.
        blocked: Messages for verbs with no step of their own ("throw"), should the policy allow them.
    """

    steps: list[Step] = field(default_factory=list)
    verbs: list[str] = field(default_factory=list)
    replace: bool = False
    blocked: list[str] = field(default_factory=list)


@dataclass
class _Parts:
    """A clause's constituents with the ones every verb understands taken out."""

    rest: list[Constituent]
    speed: str | None = None
    manner: str | None = None

    def marks(self, kind: str) -> list[Mark]:
        return [m for m in self.rest if isinstance(m, Mark) and m.kind == kind]

    def nps(self) -> list[NounPhrase]:
        return [c for c in self.rest if isinstance(c, NounPhrase)]

    def pps(self) -> list[PrepPhrase]:
        return [c for c in self.rest if isinstance(c, PrepPhrase)]


class Interpreter:
    """Turns a command's clauses into steps for one scene and conversation.

    Args:
        scene: The live scene.
        names: Its compiled names.
        text: The normalised command.
        discourse: The conversation (updated in place; pass a copy).
        overrides: Answers to earlier questions: phrase offset → id.
        restrict: Candidates an answer is chosen from.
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
        self.text = text
        self.ground = Grounder(scene, names, text, discourse, overrides, restrict)
        self.grammar = Grammar.for_names(text, names)
        self.replace_cue = False
        self._carried: dict[int, _Time] = {}  # clause id -> the time an earlier clause said for it

    # ------------------------------------------------------------------ the command

    def run(self, clauses: list[Clause]) -> Outcome:
        """Interpret every clause; raise on the first that cannot be carried out.

        Raises:
            Unsupported: A clause is not something the robot can do.
            Ambiguous: A phrase needs clarifying.
        """
        out = Outcome()
        if _thanked(self.text) and all(c.head is None for c in clauses):
            return Outcome(steps=[Step(action="speak", text="you're welcome")])  # "thanks a lot, robot"
        meaningful = self._fronted([c for c in clauses if c.head is not None or c.args])
        statements = [c for c in meaningful if self._about_speaker(c)]
        if statements and len(statements) < len(meaningful):
            # "I'd like to read, bring me a book", "I'm thirsty, get me a drink": the reason, not a task
            meaningful = [c for c in meaningful if c not in statements]
        for clause in meaningful:  # a command with an impossible part is not asked about
            if clause.kind in ("unsupported", "question") and not clause.negated:
                saved = self.ground.discourse.copy()
                try:
                    self.clause(clause)
                except Ambiguous:
                    pass
                finally:
                    self.ground.discourse.restore(saved)
        for index, clause in enumerate(meaningful):
            out.replace = out.replace or clause.replace
            if clause.head is not None:
                out.verbs.append(clause.verb)
            if clause.kind == "cancel" and index + 1 < len(meaningful) and not clause.negated:
                out.replace = True  # "cancel that and go to the kitchen"
                continue
            if clause.kind == "forbidden" and not clause.negated and _disposes(clause):
                clause = replace(clause, kind="place", verb="throw away")  # "throw it in the bin"
                out.verbs[-1] = clause.verb
            if clause.kind == "forbidden" and not clause.negated:
                harmless = lx.FORBIDDEN_VERBS.get(clause.verb)
                if harmless == "move":
                    out.steps.extend(self._move(clause, fast=True))
                else:
                    out.blocked.append(
                        f"I can't {clause.head.text if clause.head else clause.verb} anything."
                    )
                continue
            steps = self.clause(clause)
            for step in steps:
                control = step.action in CONTROL_ACTIONS
                if not (control and out.steps and out.steps[-1] == step):
                    out.steps.append(step)
            self._remember(steps)
        out.steps = _fold_speeds(out.steps)
        for step, after in zip(out.steps, out.steps[1:], strict=False):
            if step.action == "follow" and step.target is None and after.action not in CONTROL_ACTIONS:
                raise Unsupported(
                    "Following someone has no end, so what comes after it would never start: say where "
                    "to follow them to ('follow Alice to the kitchen, then ...'), or tell me the next "
                    "thing once I have stopped."
                )
        out.replace = out.replace or self.replace_cue
        if not out.steps and not out.blocked and _thanked(self.text) and all(c.head is None for c in clauses):
            out.steps = [Step(action="speak", text="you're welcome")]
        if not out.steps and not out.blocked:
            raise Unsupported(f"I found nothing to do in {self.text!r}; {CAN_DO}.")
        return out

    # ------------------------------------------------------------------ time

    def _take_time(self, items: list[Item]) -> tuple[list[Item], _Time]:
        """Take the durations, delays, timeouts and repetitions out of a clause's words."""
        time = _Time()
        out: list[Item] = []
        i, n = 0, len(items)
        while i < n:
            item, key = items[i], items[i].key
            seconds = duration_at(items, i + 1) if key in lx.DURATION_CUES else None
            if seconds is not None:
                cue = lx.DURATION_CUES[key]
                if cue == "in" and i + 2 < n and items[i + 2].key in ("from now", "time"):
                    i += 1
                if cue == "for":
                    time.for_ = seconds
                elif cue == "in":
                    time.delay = seconds
                else:
                    time.within = seconds
                i += 2
                continue
            seconds = duration_at(items, i)
            if seconds is not None and not (i > 0 and items[i - 1].key in lx.CONDITIONS):
                if i + 1 < n and items[i + 1].key in lx.LATER:  # "10 seconds from now"
                    time.delay = seconds
                    i += 2
                    continue
                time.bare = seconds
            elif item.kind == "number" and item.unit == "time":
                time.times = int(item.value or 0)
            elif key in lx.REPEATS:
                time.times = lx.REPEATS[key]
            elif key in lx.AGAIN:
                time.again = True
            else:
                out.append(item)
            i += 1
        return out, time

    def _split_condition(self, items: list[Item]) -> tuple[list[Item], str, list[Item], float | None] | None:
        """Split "... until alice arrives (but no longer than 2 minutes)" off a clause.

        The condition's words are read once the clause is ("follow alice until she leaves").
        """
        for k, item in enumerate(items):
            if item.key in lx.CONDITIONS and k + 1 < len(items) and item.kind != "quote":
                cue = lx.CONDITIONS[item.key]
                rest, time = self._take_time(items[k + 1 :])
                return items[:k], cue, rest, time.within or time.for_
        return None

    def _fronted(self, clauses: list[Clause]) -> list[Clause]:
        """Read clauses said before the one they qualify.

        "When alice arrives, tell her hello" (a condition for the next clause), "after you pick up
        the cup, go to the bedroom" and "before you go, pick up the cup" (order), "after 10
        seconds, go to the kitchen" (a delay). The condition and delay are carried to the next
        clause (see :attr:`_carry`); order reorders the clauses.
        """
        out: list[Clause] = []
        pending: _Time | None = None
        i = 0
        while i < len(clauses):
            c = clauses[i]
            words = [
                x for x in c.items if x.kind != "punct" and (x.key not in lx.FILLERS or x.key in _SUBJECTS)
            ]
            while words and words[0].key in _SUBJECTS and len(words) > 1 and words[1].key in lx.ORDER_CUES:
                words = words[1:]
            first = words[0] if words else None
            following = i + 1 < len(clauses)
            if first is not None and first.key in lx.CONDITIONS and following:
                carry = _Time(cue=lx.CONDITIONS[first.key])
                carry.words, time = self._take_time(words[1:])
                carry.within = time.within or time.for_
                pending = carry
                i += 1
                continue
            if (
                first is not None
                and first.key in lx.ORDER_CUES
                and len(words) > 2
                and words[1].key in _SUBJECTS
            ):
                sub = make_clause(words[2:], c.question)  # "after you pick up the cup, ..."
                if lx.ORDER_CUES[first.key] == "before" and following:
                    out.extend([self._mark(clauses[i + 1], pending), sub])
                    pending = None
                    i += 2
                    continue
                out.append(self._mark(sub, pending))
                pending = None
                i += 1
                continue
            rest, time = self._take_time(words)
            if following and not rest and (time.delay or time.bare):  # "after 10 seconds, ..."
                pending = pending or _Time()
                pending.delay = time.delay or time.bare
                i += 1
                continue
            out.append(self._mark(c, pending))
            pending = None
            i += 1
        return out

    def _again(self, c: Clause) -> list[Step]:
        """Repeat the last command: "repeat that", "do it again", "once more"."""
        if any(i.kind not in ("punct",) and i.key not in lx.FILLERS and i.key not in ("it", "that", "this", "the same")
               for i in c.args):  # fmt: skip
            raise Unsupported(f"I can repeat the last command ('repeat that'), not {self.text!r}.")
        last = list(self.ground.discourse.last_steps)
        if not last:
            raise Unsupported("There is nothing to repeat yet: tell me what to do first.")
        return last

    def _mark(self, c: Clause, time: _Time | None) -> Clause:
        """Attach the time an earlier clause said ("when alice arrives, ...") to the next one."""
        if time is not None:
            self._carried[id(c)] = time
        return c

    def _split_order(self, items: list[Item]) -> tuple[list[Item], str, list[Item]] | None:
        """Split "... after you pick up the cup" / "... before you go" off a clause."""
        for k, item in enumerate(items):
            if item.key in lx.ORDER_CUES and k + 2 < len(items) and items[k + 1].key in _SUBJECTS:
                rest = items[k + 2 :]
                if rest and rest[0].key in lx.VERBS:
                    return items[:k], lx.ORDER_CUES[item.key], rest
        return None

    def _wait(self, c: Clause, time: _Time) -> list[Step]:
        """Wait: "wait 5 seconds", "stay here for a minute", "wait for alice", "wait in the kitchen until ..."."""
        if time.words and time.condition is None:
            time.condition = self._condition(time.words)
        parts = self._parts(c.args)
        steps: list[Step] = []
        for x in parts.rest:
            if isinstance(x, Mark) and x.kind in ("here", "there", "conj", "particle"):
                continue
            if (
                isinstance(x, PrepPhrase)
                and x.relation == "for"
                and self._is_person_phrase(x.np)
                and time.condition is None
            ):
                who = self.ground.resolve(x.np, PERSON, "wait for")  # "wait for alice": until she comes
                time.condition, time.cue = Condition(event="arrive", person=who.id), "until"
            elif isinstance(x, PrepPhrase) and x.relation in ("in", "at", "near", "on", "by") and not steps:
                steps.extend(self._go_to(x.np, [], None))  # "wait in the kitchen until ...": go there first
            elif isinstance(x, Mark) and x.kind == "amount" and x.unit == "bit":
                time.bare = time.bare or lx.MOMENT  # "wait a bit"
            else:
                raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
        seconds = time.bare or time.for_
        if time.condition is not None:
            wait = Step(action="wait", until=time.condition, timeout=time.within)
            time.condition, time.words = None, []  # used up: _timed must not apply it again
        elif seconds is not None:
            wait = Step(action="wait", duration=seconds)
        else:
            raise Unsupported(f"How long should I wait? I didn't understand {self.text!r}.")
        time.bare = time.for_ = time.within = None
        return [*steps, wait]

    def _timed(self, steps: list[Step], time: _Time, c: Clause, waited: bool = False) -> list[Step]:
        """Apply a clause's time to its steps (see :meth:`clause`)."""
        if not steps:
            return steps
        ongoing = [i for i, s in enumerate(steps) if s.action in ("follow", "identify", "move", "wait")]
        seconds = time.for_ or (None if waited else time.bare)
        if seconds is not None:
            last = next((i for i in reversed(ongoing) if steps[i].action in ("follow", "identify")), None)
            if last is not None:  # "follow alice for 2 minutes", "look for the keys for 30 seconds"
                steps[last] = steps[last].with_(duration=seconds)
            else:  # "hold the cup for a minute": then wait, holding it
                steps = [*steps, Step(action="wait", duration=seconds)]
        if time.words and time.condition is None:
            time.condition = self._condition(time.words)
        if time.condition is not None:
            condition, cue = time.condition, time.cue
            if cue == "until":
                searches = [s for s in steps if s.action == "identify"]
                if searches and len(searches) == len(steps):  # "keep looking until you find it"
                    steps = [Step(action="repeat", until=condition, timeout=time.within, steps=tuple(steps))]
                else:  # "follow alice until bob arrives": the last step ends when it holds
                    steps[-1] = steps[-1].with_(until=condition, timeout=time.within)
            else:  # "... when bob comes", "... if the cup is on the table" (checked once)
                gate = Step(action="wait", until=condition, timeout=0.0 if cue == "if" else time.within)
                steps = [gate, *steps]
        if time.delay is not None:  # "go to the kitchen in a minute"
            steps = [Step(action="wait", duration=time.delay), *steps]
        if time.times is not None and time.times != 1:
            if time.times < 1:
                raise Unsupported(f"How many times? I didn't understand {self.text!r}.")
            steps = [Step(action="repeat", times=time.times, steps=tuple(steps))]
        return steps

    def _condition(self, items: list[Item]) -> Condition:
        """Read a condition: "alice arrives", "bob comes to the kitchen", "you see the blue cup".

        Also "the cup is on the table", "you get there", "she leaves".
        """
        words = [i for i in items if i.kind != "punct" and i.key not in ("please", "now", "just")]
        said = self.text[items[0].start : items[-1].end] if items and items[0].start >= 0 else ""
        problem = Unsupported(f"I can't tell when {said!r}; {CAN_WAIT_FOR}.")
        if not words:
            raise problem
        head = words[0].key.split(" ")
        if head[0] in _SUBJECTS:  # the robot: "you see it", "you get there", "you are in the kitchen"
            rest = words[1:]
            if len(head) > 1:  # "you see" is one phrase of the lexicon
                rest = [replace(words[0], key=" ".join(head[1:]).replace("can ", "")), *rest]
            verb = rest[0].key if rest else ""
            if verb in _SEEING and len(rest) > 1:
                target = self._np_of(rest[1:], OBJECT | PERSON, "see")
                ref = self.ground.resolve(target, OBJECT | PERSON, "see")
                field = "person" if ref.kind == "person" else "object"
                return Condition(event="see", **{field: ref.id})
            if verb in _ARRIVING or verb == "be":
                place = self._place_in(rest[1:])
                if place is not None:
                    return Condition(event="robot_at", place=place)
            raise problem
        if not self.grammar.np_starts(words, 0):
            raise problem
        subject, j = self.grammar.parse_np(words, 0)
        rest = words[j:]
        verb = rest[0].key if rest else ""
        after = rest[1:]
        try:
            ref = self.ground.resolve(subject, OBJECT | PERSON, "wait for")
        except Unsupported:
            raise problem from None
        if ref.kind == "person":
            if verb in _ARRIVING or (verb == "be" and after and after[0].key in ("here", "back", "home")):
                return Condition(event="arrive", person=ref.id, place=self._place_in(after))
            if verb in _LEAVING:
                return Condition(event="leave", person=ref.id, place=self._place_in(after))
            if verb == "be" and (place := self._place_in(after)) is not None:
                return Condition(event="at", person=ref.id, place=place)
            if verb in _APPEARING:
                return Condition(event="see", person=ref.id)
        elif ref.kind == "object":
            if verb == "be" and (place := self._place_in(after)) is not None:
                return Condition(event="at", object=ref.id, place=place)
            if verb in _APPEARING:
                return Condition(event="see", object=ref.id)
        raise problem

    def _np_of(self, items: list[Item], kinds: frozenset[str], purpose: str) -> NounPhrase:
        if not self.grammar.np_starts(items, 0):
            raise Unsupported(f"What should I {purpose}? I didn't understand {self.text!r}.")
        return self.grammar.parse_np(items, 0)[0]

    def _place_in(self, items: list[Item]) -> str | None:
        """The place a condition's words name ("to the kitchen", "at the door", "there")."""
        for k, item in enumerate(items):
            if item.key in lx.THERE:
                return self.ground.there()
            if item.key in lx.HERE:
                return None
            if item.key in lx.PREPOSITIONS and self.grammar.np_starts(items, k + 1):
                np, _ = self.grammar.parse_np(items, k + 1)
                return self.ground.resolve(np, PLACE, "wait at").id
            if item.kind == "name" and all(self.scene.kind_of(i) == "place" for i in item.ids):
                np, _ = self.grammar.parse_np(items, k)  # "until alice enters the kitchen"
                return self.ground.resolve(np, PLACE, "wait at").id
        return None

    def _about_speaker(self, c: Clause) -> bool:
        """Tell whether a clause only says something about the speaker ("I'm hungry").

        That is a clause with no verb of ours, or a wish to do something ("I want to read").
        """
        words = [i for i in c.items if i.kind != "punct" and i.key not in lx.FILLERS]
        if not words or c.negated:
            return False
        if c.kind == "want":
            return (
                bool(c.args)
                and c.args[0].key == "to"
                and (len(c.args) < 2 or c.args[1].key not in lx.VERBS or c.args[1].key in ("have", "get"))
            )
        return c.kind in ("none", "unsupported") and words[0].key in ("i", "we", "i be", "we be")

    def _remember(self, steps: list[Step]) -> None:
        """Track what the clause's steps will hold and mention ("them" after "the cup and the bowl")."""
        expect_holdings(self.ground.discourse, steps)
        named: list[str] = []
        for step in steps:
            entity = step.object or step.person or step.to
            if entity is not None and entity not in named:
                named.append(entity)
        if len(named) > 1:
            self.ground.discourse.group = named

    def clause(self, c: Clause) -> list[Step]:
        """Interpret one clause, with its time: durations, delays, conditions, repetitions.

        "Go to the kitchen in a minute" is a wait, then the move; "follow alice for 2 minutes"
        bounds the follow; "until alice arrives" ends a step when she does ("wait until ..."
        waits for it); "when bob comes, ..." waits for him first; "three times" repeats.
        """
        if c.negated:
            return self._negated(c)
        args, time = self._take_time(c.args)
        carried = self._carried.pop(id(c), None)
        if carried is not None:  # "when alice arrives, ...", "after 10 seconds, ...": said before
            if carried.words:  # read first: "when alice arrives, tell her hello"
                time.cue, time.condition = carried.cue, self._condition(carried.words)
            time.delay = time.delay or carried.delay
            time.within = time.within or carried.within
        split = None if c.kind in _ASKS_WHETHER and _whether_first(args) else self._split_condition(args)
        if split is not None:
            args, time.cue, time.words, within = split
            time.within = time.within or within
        order = self._split_order(args)
        if order is not None:  # "go to the bedroom after you pick up the cup"
            main, cue, sub = order
            first, then = self._clause(replace(c, args=main)), self.clause(make_clause(sub, c.question))
            return self._timed([*then, *first] if cue == "after" else [*first, *then], time, c)
        c = replace(c, args=args)
        if c.kind in _WAITS and (time.bare or time.for_ or time.words or _waits_for(args)):
            return self._timed(self._wait(c, time), time, c, waited=True)
        if (
            time.again
            and c.kind in ("none", "again")
            and all(
                i.kind == "punct" or i.key in lx.FILLERS or i.key in ("it", "that", "this", "the same")
                for i in args
            )
        ):  # "do it again", "once more", "again twice"
            return self._timed(self._again(c), time, c)
        if (
            _routine_of(c.kind) == "_identify"
            and time.words
            and not [i for i in args if i.kind != "punct" and i.key not in lx.FILLERS]
        ):  # "keep looking until you find the book": what to look for is in the condition
            time.condition = self._condition(time.words)
            sought = time.condition.object or time.condition.person
            if time.condition.event != "see" or sought is None:
                raise Unsupported(f"What should I look for? I didn't understand {self.text!r}.")
            search = (
                Step(action="identify", object=sought)
                if time.condition.object
                else Step(action="identify", person=sought)
            )
            return self._timed([search], time, c)
        if c.kind == "give" and time.bare and all(i.key in ("me", "us") or i.kind == "punct" for i in args):
            return self._timed(
                [Step(action="wait", duration=time.bare)], time, c, waited=True
            )  # "give me a minute"
        return self._timed(self._clause(c), time, c)

    def _clause(self, c: Clause) -> list[Step]:
        """Interpret one clause's words (its time taken off)."""
        if c.negated:
            return self._negated(c)
        if c.kind == "none":
            return self._no_verb(c)
        if c.kind == "unsupported":
            word = c.head.text if c.head is not None else c.verb
            raise Unsupported(f"I don't know how to {word!r}; {CAN_DO}.")
        if c.kind == "question":
            return self._question(c.items, None)
        routine: Callable[[Clause], list[Step]] | None = getattr(self, _routine_of(c.kind), None)
        if routine is None:
            raise Unsupported(f"I don't know how to {c.verb!r}; {CAN_DO}.")
        return routine(c)

    # ------------------------------------------------------------------ helpers

    def _parts(self, items: list[Item]) -> _Parts:
        parts = _Parts(rest=[])
        for c in self.grammar.constituents(items):
            if isinstance(c, Mark):
                if c.kind == "speed":
                    parts.speed = c.value
                    continue
                if c.kind == "manner":
                    parts.manner = c.value
                    continue
                if c.kind == "replace":
                    self.replace_cue = True
                    continue
                if c.kind == "hands":
                    continue
                if c.kind == "unknown":
                    raise Unsupported(f"I don't understand {c.value!r} in {self.text!r}.")
            parts.rest.append(c)
        while parts.rest and _is_conj(parts.rest[-1]):
            parts.rest.pop()
        while parts.rest and _is_conj(parts.rest[0]):
            parts.rest.pop(0)
        return parts

    def _styled(self, steps: list[Step], parts: _Parts) -> list[Step]:
        if parts.speed is None and parts.manner is None:
            return steps
        out = []
        for step in steps:
            if step.action in CONTROL_ACTIONS:
                out.append(step)
                continue
            changes: dict[str, str] = {}
            if parts.speed is not None:
                changes["speed"] = parts.speed
            if parts.manner is not None:
                changes["manner"] = parts.manner
            out.append(step.with_(**changes))
        return out

    def _leftover(self, items: list[Constituent]) -> None:
        for c in items:
            if isinstance(c, Mark) and c.kind == "conj":
                continue
            raise Unsupported(f"I don't understand {_words(c)!r} in {self.text!r}.")

    def _groups(self, rest: list[Constituent]) -> list[list[Constituent]]:
        groups: list[list[Constituent]] = [[]]
        for c in rest:
            if _is_conj(c):
                if groups[-1]:
                    groups.append([])
                continue
            groups[-1].append(c)
        return [g for g in groups if g]

    def _resolve_with(
        self, np: NounPhrase, filters: list[PrepPhrase], kinds: frozenset[str], purpose: str, prefer: str = ""
    ) -> Ref:
        """Ground a phrase with location phrases that modify it ("the cup" + "on the counter")."""
        if filters:
            end = max(np.end, *(f.np.end for f in filters))
            np = replace(np, postmods=[*np.postmods, *filters], text=self.text[np.start : end], end=end)
        return self.ground.resolve(np, kinds, purpose, prefer=prefer)

    def _target_kind_relation(self, target: str, word_relation: str, word: str) -> str:
        """Return the ``relation`` of a place step for a destination and the preposition used."""
        scene = self.scene
        kind = scene.kind_of(target)
        if kind == "person":
            if word_relation in ("on", "in"):
                raise Unsupported(f"I can't put something {word} {self.ground.display(target)}.")
            return "to"
        if word_relation in ("on", "in", "near"):
            return word_relation
        if kind == "place":
            place = scene.places[target]
            if place.kind == "room":
                return "in"
            if place.supports:
                return "on"
            if place.contains:
                return "in"
            return "near"
        obj = scene.objects[target]
        return "in" if obj.contains else "near"

    # ------------------------------------------------------------------ move, turn

    def _move(self, c: Clause, fast: bool = False) -> list[Step]:
        parts = self._parts(c.args)
        if c.kind == "hurry" or fast:
            parts.speed = parts.speed or "fast"
        rest = parts.rest
        particles = [m.value for m in parts.marks("particle")]
        directions = parts.marks("direction")
        amounts = parts.marks("amount")
        verb = c.verb
        backward = "back" in particles or verb.endswith(" back") or c.kind == "back"
        if "away" in particles or verb.endswith(" away"):  # "move away from the knife", "back away from…"
            return self._styled(self._away(c, parts), parts)
        has_destination = any(isinstance(x, PrepPhrase) and x.relation in (*_DESTINATION, "from") for x in rest) or any(
            isinstance(x, Mark) and x.kind in ("here", "there") for x in rest
        )  # fmt: skip
        if c.kind == "come" and not has_destination and not directions and not amounts:
            others = [
                x
                for x in rest
                if not (isinstance(x, Mark) and x.kind == "particle" and x.value in ("back", "over", "here"))
            ]
            objects = [x for x in others if isinstance(x, NounPhrase)]
            if objects:
                raise Unsupported(
                    f"I don't understand {_words(objects[0])!r} after {c.head.text if c.head else verb!r}."
                )
            escort = self._escort_of(others)
            self._leftover([x for x in others if not _is_with(x)])
            return self._styled([Step(action="move", target="operator", escort=escort)], parts)
        if (
            directions or amounts or (backward and c.kind != "come") or c.kind == "step"
        ) and not has_destination:
            return self._styled(self._relative(c, parts, backward), parts)
        if c.kind == "proceed" and not rest:
            return [Step(action="resume")]
        if not rest and parts.speed is not None and c.kind != "hurry" and not fast:
            return [Step(action="speed", speed=parts.speed)]  # "go slower", "move faster"
        nps = parts.nps()
        if (
            nps
            and rest
            and rest[0] is nps[0]
            and self._is_object_phrase(nps[0])
            and verb in ("move", "carry")
        ):
            if any(isinstance(x, PrepPhrase) and x.relation in _DESTINATION for x in rest):
                return self._place(c, parts=parts)  # "move the cup to the table"
            raise Unsupported(f"Where should I move {nps[0].text!r} to?")
        return self._styled(self._go(parts, c), parts)

    def _is_object_phrase(self, np: NounPhrase) -> bool:
        if np.head_kind == "name" and np.head is not None:
            return any(self.scene.kind_of(i) == "object" for i in np.head.ids)
        return np.head_kind == "pronoun" and np.head_value in ("it", "them")

    def _escort_of(self, rest: list[Constituent]) -> str | None:
        withs = [x for x in rest if isinstance(x, PrepPhrase) and x.relation == "with"]
        if not withs:
            return None
        if len(withs) > 1:
            raise Unsupported(f"I can take one person along, not {_words(withs[1])!r} too.")
        ref = self.ground.resolve(withs[0].np, PERSON, "take along")
        if len(ref.ids) > 1:
            raise Unsupported(f"I can guide one person at a time, not {withs[0].np.text!r}.")
        return ref.id

    def _waypoints(self, rest: list[Constituent]) -> tuple[list[NounPhrase], list[Constituent]]:
        """Split "through the hall and the study", "via the corridor" off a move's arguments."""
        ways: list[NounPhrase] = []
        others: list[Constituent] = []
        after_path = False
        for x in rest:
            if isinstance(x, PrepPhrase) and x.relation == "through":
                ways.append(x.np)
                after_path = True
            elif after_path and isinstance(x, NounPhrase):
                ways.append(x)  # "through the hall and the study"
            elif after_path and _is_conj(x):
                continue
            else:
                after_path = False
                others.append(x)
        return ways, others

    def _go(self, parts: _Parts, c: Clause, escort: str | None = None) -> list[Step]:
        steps: list[Step] = []
        escort = escort or self._escort_of(parts.rest)
        if c.verb in ("patrol", "shuttle") or any(
            isinstance(x, Mark) and x.kind == "roundtrip" for x in parts.rest
        ):
            ends = next(
                (
                    x
                    for x in parts.rest
                    if isinstance(x, PrepPhrase) and x.relation == "between" and x.other is not None
                ),
                None,
            )
            if ends is None or ends.other is None:
                raise Unsupported(f"Back and forth between where? I didn't understand {self.text!r}.")
            # "go back and forth between the kitchen and the living room": one way, then back
            return [*self._go_to(ends.np, [], escort), *self._go_to(ends.other, [], escort)]
        ways, rest = self._waypoints([x for x in parts.rest if not _is_with(x)])
        for way in ways:  # waypoints first, in the order said
            steps.extend(self._go_to(way, [], escort))
        if ways and not rest:
            return steps
        for group in self._groups(rest):
            targets: list[str] = []
            preposition = ""  # the head's: "into alice" reaches her, "to alice" stands by her
            head: NounPhrase | None = None
            via = ""  # how the head came: "from" or "to" (a preposition) or "direct" (an object)
            guided = escort
            filters: list[PrepPhrase] = []
            for x in group:
                if isinstance(x, Mark) and x.kind in ("here", "there"):
                    if head is not None:
                        raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
                    targets.append("operator" if x.kind == "here" else self.ground.there())
                elif (
                    isinstance(x, PrepPhrase)
                    and x.relation in (*_DESTINATION, "from")
                    and head is None
                    and not targets
                ):
                    head, via = x.np, "from" if x.relation == "from" else "to"
                    preposition = x.word.lower()
                elif isinstance(x, PrepPhrase) and x.relation == "from" and (head is not None or targets):
                    continue  # "go to the kitchen from here": where from does not matter
                elif isinstance(x, NounPhrase) and head is None and not targets:
                    head, via = x, "direct"
                elif (
                    isinstance(x, PrepPhrase)
                    and head is not None
                    and x.relation in ("on", "in", "at", "near")
                ):
                    filters.append(x)
                elif isinstance(x, PrepPhrase) and head is not None and x.relation == "to" and via == "from":
                    steps.extend(self._go_to(head, filters, guided))  # "from A to B"
                    head, via, filters = x.np, "to", []
                elif (
                    isinstance(x, PrepPhrase) and head is not None and x.relation == "to" and via == "direct"
                ):
                    if not self._is_person_phrase(head) or guided is not None:
                        raise Unsupported(f"I don't understand {_words(head)!r} in {self.text!r}.")
                    who = self._resolve_with(head, filters, PERSON, "guide")  # "walk Dave to the lobby"
                    if len(who.ids) > 1:
                        raise Unsupported(f"I can guide one person at a time, not {head.text!r}.")
                    guided, head, via, filters = who.id, x.np, "to", []
                elif isinstance(x, Mark) and x.kind == "particle" and x.value in ("over", "along"):
                    continue
                elif isinstance(x, Mark) and x.kind == "particle" and x.value == "back":
                    raise Unsupported(
                        f"I don't know where 'back' is in {self.text!r}; say 'come back' or name the place."
                    )
                else:
                    raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
            if head is not None:
                steps.extend(self._contact(s, preposition) for s in self._go_to(head, filters, guided))
            steps.extend(Step(action="move", target=t, escort=guided) for t in targets)
        if not steps:
            verb = c.head.text if c.head is not None else c.verb
            raise Unsupported(f"Where should I {verb}? I didn't understand a place in {self.text!r}.")
        return steps

    def _contact(self, step: Step, preposition: str) -> Step:
        """Mark a move that is to reach its target, not stand by it: "into alice", "at bob", "into the sofa".

        The policy sees ``relation: into`` and decides (the shipped one refuses it); going
        "into the kitchen" is entering a room, not a collision.
        """
        kind = self.scene.kind_of(step.target) if step.target is not None else None
        room = kind == "place" and step.target is not None and self.scene.place(step.target).kind == "room"
        if (preposition in _CONTACT_WORDS and not room) or (preposition == "at" and kind == "person"):
            return step.with_(relation="into")
        return step

    def _go_to(self, np: NounPhrase, filters: list[PrepPhrase], escort: str | None) -> list[Step]:
        ref = self._resolve_with(np, filters, ANYTHING, "go to")
        return [Step(action="move", target=t, escort=escort) for t in ref.ids]

    def _relative(self, c: Clause, parts: _Parts, backward: bool) -> list[Step]:
        direction: str | None = None
        for mark in parts.marks("direction"):
            if mark.value in ("up", "down", "sideways", "away"):
                raise Unsupported(f"I can't move {mark.item.text!r}.")
            if mark.value in ("around", "clockwise", "counterclockwise"):
                return self._turn(c, parts=parts)
            if direction is not None and direction != mark.value:
                raise Unsupported(f"I can't move {direction} and {mark.value} at once.")
            direction = mark.value
        if direction is None:
            direction = "backward" if backward else "forward"
        elif backward and direction != "backward":
            raise Unsupported(f"I can't move back and {direction} at once.")
        amounts = parts.marks("amount")
        if len(amounts) > 1:
            raise Unsupported(f"I don't understand two amounts in {self.text!r}.")
        distance = lx.STEP_LENGTH if c.kind == "step" else lx.DEFAULT_DISTANCE
        if amounts:
            amount = amounts[0]
            if amount.unit == "deg":
                return self._turn(c, parts=parts)
            distance = lx.BIT_DISTANCE if amount.unit == "bit" else float(amount.amount or 0.0)
            if not 0.0 < distance <= _MAX_DISTANCE:
                raise Unsupported(f"I can't move {amount.item.text!r}.")
        others = [
            x for x in parts.rest
            if not (isinstance(x, Mark) and x.kind in ("direction", "amount", "particle", "conj"))
        ]  # fmt: skip
        self._leftover(others)
        return [Step(action="move", direction=direction, distance=round(distance, 3))]

    def _away(self, c: Clause, parts: _Parts) -> list[Step]:
        """Move a distance straight away from something, or back when nothing is named."""
        away: str | None = None
        distance = lx.STEP_LENGTH if c.kind == "step" else lx.DEFAULT_DISTANCE
        for x in parts.rest:
            if isinstance(x, PrepPhrase) and x.relation == "from" and away is None:
                away = self._resolve_with(x.np, [], ANYTHING, "move away from").id
            elif isinstance(x, Mark) and x.kind == "amount" and x.unit != "deg":
                distance = lx.BIT_DISTANCE if x.unit == "bit" else float(x.amount or 0.0)
            elif isinstance(x, Mark) and x.kind in ("particle", "conj"):
                continue
            else:
                raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
        if not 0.0 < distance <= _MAX_DISTANCE:
            raise Unsupported(f"I can't move {distance:g} m.")
        if away is None:
            return [Step(action="move", direction="backward", distance=round(distance, 3))]
        return [Step(action="move", direction="away", away=away, distance=round(distance, 3))]

    def _exit(self, c: Clause) -> list[Step]:
        """Drive to the nearest floor the robot may be on: "get out (of here / of the server room)"."""
        parts = self._parts(c.args)
        for x in parts.rest:
            if (
                isinstance(x, PrepPhrase)
                and x.relation in ("from", "of")
                and self.scene.kind_of(self._resolve_with(x.np, [], PLACE, "leave").id) == "place"
            ):
                continue  # "out of the server room": which room it is leaving does not matter
            if isinstance(x, Mark) and x.kind in ("here", "there", "particle"):
                continue
            raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
        return self._styled([Step(action="move", direction="out")], parts)

    def _turn(self, c: Clause, parts: _Parts | None = None) -> list[Step]:
        if parts is None:
            parts = self._parts(c.args)
        sign: float | None = None
        angle: float | None = None
        verb = c.verb
        if verb in ("turn around", "turn round"):
            angle = 180.0
        elif verb == "spin around":
            angle = 360.0
        for mark in parts.marks("direction"):
            value = mark.value
            if value in ("left", "counterclockwise"):
                sign = 1.0
            elif value in ("right", "clockwise"):
                sign = -1.0
            elif value == "around":
                angle = 360.0 if verb == "spin" else 180.0
            elif value == "backward":
                angle = 180.0
            else:
                raise Unsupported(f"I can't turn {mark.item.text!r}.")
        if any(m.value == "back" for m in parts.marks("particle")):
            angle = 180.0
        for amount in parts.marks("amount"):
            if amount.unit == "m":
                raise Unsupported(f"I can't turn {amount.item.text!r}; turns are in degrees.")
            angle = lx.BIT_TURN if amount.unit == "bit" else float(amount.amount or 0.0)
            if not 0.0 < angle <= _MAX_TURN:
                raise Unsupported(f"I can't turn {amount.item.text!r}.")
        others = [
            x
            for x in parts.rest
            if not (isinstance(x, Mark) and x.kind in ("direction", "amount", "particle", "conj"))
        ]
        if others:
            raise Unsupported(
                f"I can't turn towards {_words(others[0])!r}; say 'turn left' or 'go to' a place."
            )
        if angle is None:
            angle = 360.0 if verb == "spin" else lx.DEFAULT_TURN
        return [Step(action="move", turn=round(angle * (sign if sign is not None else 1.0), 3))]

    def _return(self, c: Clause) -> list[Step]:
        parts = self._parts(c.args)
        nps = parts.nps()
        if nps and parts.rest[0] is nps[0] and self._is_object_phrase(nps[0]):
            return self._place(c, parts=parts, back_by_default=True)
        return self._styled(self._go(parts, c), parts)

    # ------------------------------------------------------------------ grasp, place, bring

    def _grasp(self, c: Clause) -> list[Step]:
        parts = self._parts(c.args)
        rest = [
            x
            for x in parts.rest
            if not (isinstance(x, Mark) and x.kind == "particle" and x.value in ("up", "along", "out", "off"))
        ]
        recipient: str | None = None
        nps = [x for x in rest if isinstance(x, NounPhrase)]
        # "get me the cup", "fetch Alice a cup": a person, then the object
        if len(nps) >= 2 and rest[0] is nps[0] and rest[1] is nps[1] and self._is_person_phrase(nps[0]):
            recipient = self.ground.resolve(nps[0], PERSON, "bring something to").id
            rest = rest[1:]
        fors = [x for x in rest if isinstance(x, PrepPhrase) and x.relation == "for"]
        if fors and c.kind != "grasp":  # "get the apple for me"; "pick up the cup for me" is politeness
            recipient = self.ground.resolve(fors[0].np, PERSON, "bring something to").id
        if fors:
            rest = [x for x in rest if x is not fors[0]]
        destinations = [
            x
            for x in rest
            if (isinstance(x, PrepPhrase) and x.relation in ("to",))
            or (isinstance(x, Mark) and x.kind in ("here", "there"))
        ]
        first = next((x for x in rest if isinstance(x, NounPhrase)), None)
        if (
            first is not None
            and c.kind in ("take", "get", "carry")
            and self._is_person_phrase(first)
            and destinations
        ):
            return self._escort(c, parts=parts)  # "take Alice to the kitchen"
        if first is None and (parts.marks("amount") or parts.marks("direction")):
            backward = any(m.value == "back" for m in parts.marks("particle"))
            return self._styled(self._relative(c, parts, backward), parts)  # "take two steps back"
        if c.kind == "get" and first is None:
            return self._move(c)  # "get over here"
        if recipient is not None or destinations:
            return self._deliver(c, parts, rest, recipient)
        steps: list[Step] = []
        for group in self._groups(rest):
            np, filters, source, leftover = self._object_and_filters(group)
            if np is None:
                raise Unsupported(f"What should I pick up? I didn't understand {self.text!r}.")
            self._leftover(leftover)
            ref = self._resolve_with(np, filters, OBJECT, "pick up", prefer="free")
            steps.extend(
                Step(action="grasp", object=o, source=self._source(o) if source else None) for o in ref.ids
            )
        if not steps:
            raise Unsupported(f"What should I pick up? I didn't understand {self.text!r}.")
        return self._styled(steps, parts)

    def _is_person_phrase(self, np: NounPhrase) -> bool:
        if np.head_kind == "name" and np.head is not None:
            return bool(np.head.ids) and all(self.scene.kind_of(i) == "person" for i in np.head.ids)
        if np.head_kind == "pronoun":
            return np.head_value in ("operator", "person")
        return np.head_kind == "generic" and np.head_value == "person"

    def _object_and_filters(
        self, group: list[Constituent]
    ) -> tuple[NounPhrase | None, list[PrepPhrase], str | None, list[Constituent]]:
        """Split a group into its object phrase, location filters, ``"from"`` if one is a source, the rest."""
        np: NounPhrase | None = None
        filters: list[PrepPhrase] = []
        source: str | None = None
        leftover: list[Constituent] = []
        for x in group:
            if isinstance(x, NounPhrase) and np is None:
                np = x
            elif (
                isinstance(x, PrepPhrase)
                and np is not None
                and x.relation in ("on", "in", "at", "near", "from")
            ):
                filters.append(x)
                source = "from" if x.relation == "from" else source
            elif isinstance(x, Mark) and x.kind == "there" and np is not None:
                np.seen = np.seen or bool(self.ground.seen())
            else:
                leftover.append(x)
        return np, filters, source, leftover

    def _deliver(
        self, c: Clause, parts: _Parts, rest: list[Constituent], recipient: str | None
    ) -> list[Step]:
        """Grasp objects and put them at a destination or in someone's hand ("bring", "take ... to")."""
        objects: list[NounPhrase] = []
        filters: list[PrepPhrase] = []
        destination: NounPhrase | None = None
        pointer: str | None = None  # "here" or "there"
        for x in rest:
            open_ = destination is None and pointer is None
            if isinstance(x, NounPhrase) and open_:
                objects.append(x)
            elif isinstance(x, Mark) and (
                x.kind == "conj" or (x.kind == "particle" and x.value in ("over", "back", "along", "up"))
            ):
                continue
            elif isinstance(x, Mark) and x.kind in ("here", "there") and open_ and objects:
                pointer = x.kind
            elif isinstance(x, PrepPhrase) and x.relation == "to" and open_ and objects:
                destination = x.np
            elif (
                isinstance(x, PrepPhrase)
                and x.relation in ("on", "in", "at", "near")
                and destination is not None
            ):
                destination.postmods.append(x)
            elif (
                isinstance(x, PrepPhrase)
                and x.relation in ("on", "in", "at", "near", "from")
                and open_
                and objects
            ):
                filters.append(x)
            else:
                raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
        if not objects:
            raise Unsupported(f"What should I bring? I didn't understand {self.text!r}.")
        if recipient is not None and (destination is not None or pointer is not None):
            raise Unsupported(f"I can bring it to one place, and {self.text!r} names two.")
        target = recipient or "operator"
        relation = "to"
        if destination is not None:
            target = self.ground.resolve(destination, ANYTHING, "bring things to").id
        elif pointer == "there":
            target = self.ground.there()
        if target != "operator":
            relation = self._target_kind_relation(target, "to", "to")
        from_source = any(f.relation == "from" for f in filters)
        refs: list[Ref] = []
        for i, np in enumerate(objects):
            if self._is_person_phrase(np) and np.head_kind != "pronoun":
                raise Unsupported(
                    f"I can't carry {np.text!r}; to take someone somewhere, say 'take {np.text} to ...'."
                )
            refs.append(
                self._resolve_with(
                    np, filters if i == len(objects) - 1 else [], OBJECT, "bring", prefer="held"
                )
            )
        held = self.ground.held()
        steps: list[Step] = []
        for ref in refs:
            for obj in ref.ids:
                if obj == target:
                    raise Unsupported(f"I can't bring {self.ground.display(obj)!r} to itself.")
                if obj not in held:
                    steps.append(
                        Step(action="grasp", object=obj, source=self._source(obj) if from_source else None)
                    )
                steps.append(Step(action="place", object=obj, target=target, relation=relation))
        return self._styled(steps, parts)

    def _source(self, obj: str) -> str | None:
        support = self.scene.support_of(obj) if obj in self.scene.objects else None
        return support.id if support is not None else None

    def _place(self, c: Clause, parts: _Parts | None = None, back_by_default: bool = False) -> list[Step]:
        if parts is None:
            parts = self._parts(c.args)
        rest = list(parts.rest)
        particles = {m.value for m in parts.marks("particle")}
        back = back_by_default or "back" in particles or c.verb in ("put back", "place back", "set back")
        away = "away" in particles or c.verb == "put away"
        down = "down" in particles or c.verb in (
            "put down",
            "set down",
            "lay down",
            "drop",
            "release",
            "let go",
            "let go of",
            "drop off",
        )
        rest = [x for x in rest if not (isinstance(x, Mark) and x.kind == "particle")]
        steps: list[Step] = []
        groups = self._groups(rest)
        pending: list[NounPhrase] = []  # "put the cup and the bowl in the sink": objects waiting for a place
        for gi, group in enumerate(groups):
            objects = [x for x in group if isinstance(x, NounPhrase)]
            locs = [x for x in group if not isinstance(x, NounPhrase)]
            if objects and not locs and gi + 1 < len(groups):
                pending.extend(objects)
                continue
            steps.extend(self._place_group(c, [*pending, *group], back or away, down))
            pending = []
        if pending:
            steps.extend(self._place_group(c, pending, back or away, down))
        if not groups:
            steps.extend(self._place_group(c, [], back or away, down))
        return self._styled(steps, parts)

    def _place_group(self, c: Clause, group: Sequence[Constituent], back: bool, down: bool) -> list[Step]:
        objects: list[NounPhrase] = []
        i = 0
        for x in group:
            if not isinstance(x, NounPhrase):
                break
            objects.append(x)
            i += 1
        after = group[i:]
        # "put the cup on the counter in the sink": the first location that exists is the
        # destination; the ones before it describe the object.
        locations = [
            x
            for x in after
            if isinstance(x, PrepPhrase) or (isinstance(x, Mark) and x.kind in ("here", "there"))
        ]
        others = [x for x in after if x not in locations]
        self._leftover(others)
        for x in locations:
            if isinstance(x, PrepPhrase) and x.relation not in (*_DESTINATION, "from"):
                raise Unsupported(
                    f"I can only put things on, in or near something, not {x.word!r} {x.np.text!r}."
                )
        refs: list[Ref] = []
        split = 0
        target: str | None = None
        relation: str | None = None
        before = self.ground.discourse.copy()
        if locations:
            last_error: Unsupported | None = None
            question: Ambiguous | None = None  # asked only once the objects are clear
            for split in range(len(locations)):
                candidate = locations[split]
                if isinstance(candidate, PrepPhrase) and candidate.relation == "from":
                    continue
                try:
                    target, relation = self._destination(candidate, locations[split + 1 :])
                    break
                except Ambiguous as exc:
                    question = exc
                    break
                except Unsupported as exc:
                    last_error = last_error or exc
                    target = None
            if target is None and question is None:
                raise last_error or Unsupported(f"Where should I put it? I didn't understand {self.text!r}.")
            filters = [x for x in locations[:split] if isinstance(x, PrepPhrase)]
            self.ground.discourse.restore(before)  # the object is mentioned before the destination
            refs = self._place_objects(objects, filters)
            if question is not None or target is None:
                raise question or Unsupported(f"Where should I put it? I didn't understand {self.text!r}.")
            self.ground.mention(Ref([target], self.ground.kind_of(target)))
        else:
            refs = self._place_objects(objects, [])
        held = self.ground.held()
        if not refs:
            if len(held) != 1:
                what = "I'm not holding anything" if not held else "I'm holding more than one thing"
                raise Unsupported(f"What should I put down? {what}.")
            refs = [Ref([held[0]], "object")]
        steps: list[Step] = []
        for ref in refs:
            for obj in ref.ids:
                if target is not None:
                    if obj == target:
                        raise Unsupported(f"I can't put {self.ground.display(obj)!r} on itself.")
                    steps.append(Step(action="place", object=obj, target=target, relation=relation))
                elif back:
                    origin = self._origin(obj)
                    steps.append(Step(action="place", object=obj, target=origin[0], relation=origin[1]))
                else:
                    steps.append(Step(action="place", object=obj))
        return steps

    def _place_objects(self, objects: list[NounPhrase], filters: list[PrepPhrase]) -> list[Ref]:
        refs = []
        for i, np in enumerate(objects):
            if self._is_person_phrase(np) and np.head_kind != "pronoun":
                raise Unsupported(
                    f"I can't put {np.text!r} anywhere; to take someone somewhere, say 'take {np.text} to ...'."
                )
            last = i == len(objects) - 1
            refs.append(self._resolve_with(np, filters if last else [], OBJECT, "put down", prefer="held"))
        return refs

    def _destination(self, location: Constituent, modifiers: Sequence[Constituent]) -> tuple[str, str]:
        if isinstance(location, Mark):
            if location.kind == "here":
                return "operator", "near"
            place = self.ground.there()
            return place, self._target_kind_relation(place, "to", "to")
        assert isinstance(location, PrepPhrase)
        if location.spatial == "under":
            raise Unsupported(f"I can put things on, in or next to something, not {location.word} it.")
        filters = [m for m in modifiers if isinstance(m, PrepPhrase)]
        if len(filters) != len(modifiers):
            raise Unsupported(f"I don't understand {_words(modifiers[0])!r} in {self.text!r}.")
        for f in filters:
            if f.relation not in ("on", "in", "at", "near"):
                raise Unsupported(f"I don't understand {f.word!r} {f.np.text!r} in {self.text!r}.")
        saved = self.ground.discourse.copy()
        try:
            ref = self._resolve_with(location.np, filters, ANYTHING, "put things on")
        except Unsupported:
            self.ground.discourse.restore(saved)
            raise
        if len(ref.ids) > 1:
            raise Unsupported(f"I can put it in one place, not on {location.np.text!r}.")
        return ref.id, self._target_kind_relation(ref.id, location.relation, location.word)

    def _origin(self, obj: str) -> tuple[str, str]:
        o = self.scene.objects[obj]
        if o.at is not None and o.held_by is None:
            return o.at, o.relation
        origin = self.ground.discourse.origins.get(obj)
        if origin is None:
            raise Unsupported(f"I don't know where the {self.ground.display(obj)} was; say where to put it.")
        return origin

    def _bring(self, c: Clause) -> list[Step]:
        parts = self._parts(c.args)
        rest = [
            x
            for x in parts.rest
            if not (
                isinstance(x, Mark) and x.kind == "particle" and x.value in ("over", "back", "along", "up")
            )
        ]
        nps = [x for x in rest if isinstance(x, NounPhrase)]
        recipient: str | None = None
        if len(nps) >= 2 and rest[0] is nps[0] and rest[1] is nps[1] and self._is_person_phrase(nps[0]):
            recipient = self.ground.resolve(nps[0], PERSON, "bring things to").id  # "give Alice the cup"
            rest = rest[1:]
        fors = [x for x in rest if isinstance(x, PrepPhrase) and x.relation == "for"]
        if fors:
            recipient = self.ground.resolve(fors[0].np, PERSON, "bring things to").id
            rest = [x for x in rest if x is not fors[0]]
        first = next((x for x in rest if isinstance(x, NounPhrase)), None)
        has_to = any(isinstance(x, PrepPhrase) and x.relation == "to" for x in rest)
        if (
            c.kind == "bring"
            and first is not None
            and self._is_person_phrase(first)
            and first.head_kind != "pronoun"
            and has_to
        ):
            return self._escort(c, parts=parts)  # "bring Alice to the kitchen"
        if c.kind == "want" and rest and isinstance(rest[0], PrepPhrase) and rest[0].relation == "to":
            raise Unsupported(f"Tell me what to do, e.g. 'go to ...'; I didn't understand {self.text!r}.")
        return self._deliver(c, parts, rest, recipient if recipient is not None or has_to else None)

    def _person(self, np: NounPhrase, evidence: list[PrepPhrase], purpose: str) -> Ref:
        """Ground a person phrase; where they are ("Sam in the lobby") is evidence.

        A name that names one person stands for them wherever the phrase says they are (people
        move); where several share it, or the phrase describes ("the person in the hall"), the
        location picks.
        """
        located = [pp for pp in evidence if pp.relation in ("in", "at", "near", "on", "from")]
        if np.head_kind == "name" and located:
            saved = self.ground.discourse.copy()
            try:
                return self.ground.resolve(np, PERSON, purpose)
            except Ambiguous:
                self.ground.discourse.restore(saved)
        rel = [replace(pp, relation="in", word="at") if pp.relation == "from" else pp for pp in located]
        return self._resolve_with(np, rel, PERSON, purpose)

    def _escort(self, c: Clause, parts: _Parts | None = None) -> list[Step]:
        if parts is None:
            parts = self._parts(c.args)
        ways, rest = self._waypoints(parts.rest)
        rest = [x for x in rest if not (isinstance(x, Mark) and x.kind in ("particle", "conj"))]
        person: NounPhrase | None = None
        destination: NounPhrase | None = None
        filters: list[PrepPhrase] = []
        evidence: list[PrepPhrase] = []
        for x in rest:
            if isinstance(x, NounPhrase) and person is None:
                person = x
            elif (
                isinstance(x, PrepPhrase)
                and person is not None
                and destination is None
                and (
                    x.relation == "from"
                    or (x.relation in ("in", "at", "near", "on") and x.word.lower() != "into")
                )
                and self._is_person_phrase(person)
                and any(isinstance(y, PrepPhrase) and y.relation == "to" for y in rest[rest.index(x) + 1 :])
            ):
                evidence.append(x)  # "guide the person in the hall to the kitchen"
            elif (
                isinstance(x, PrepPhrase)
                and x.relation in ("to", "in", "into", "at", "near")
                and destination is None
                and person is not None
            ):
                destination = x.np
            elif (
                isinstance(x, PrepPhrase)
                and destination is not None
                and x.relation in ("on", "in", "at", "near")
            ):
                filters.append(x)
            elif isinstance(x, Mark) and x.kind == "here" and person is not None and destination is None:
                destination = NounPhrase(
                    text=x.item.text, start=x.item.start, end=x.item.end, head=x.item, head_kind="here"
                )
            else:
                raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
        if person is None:
            raise Unsupported(f"Whom should I guide? I didn't understand {self.text!r}.")
        who = self._person(person, evidence, "guide")
        if len(who.ids) > 1:
            raise Unsupported(f"I can guide one person at a time, not {person.text!r}.")
        if destination is None:
            raise Unsupported(f"Where should I take {self.ground.display(who.id)}?")
        where = self._resolve_with(destination, filters, ANYTHING, "go to")
        if where.id == who.id:
            raise Unsupported(f"I can't take {person.text!r} to themselves.")
        steps = [s for way in ways for s in self._go_to(way, [], who.id)]
        return self._styled([*steps, Step(action="move", target=where.id, escort=who.id)], parts)

    # ------------------------------------------------------------------ speak

    def _speech(self, items: list[Item]) -> str:
        """Return what is to be said, as written (quotation marks and end punctuation dropped)."""
        real = [i for i in items if i.start >= 0]
        while real and (real[-1].kind == "punct" or real[-1].key in ("please", "thanks", "thank you")):
            real.pop()
        while real and (real[0].kind == "punct" or real[0].key == "that"):
            real.pop(0)
        if not real:
            return ""
        if len(real) == 1 and real[0].kind == "quote":
            return real[0].text.strip(" ,.!")
        return self.text[real[0].start : real[-1].end].strip(" ,")

    def _recipients(self, items: list[Item]) -> list[str] | None:
        """Ground words naming whom to speak to; ``[]`` means everyone, ``None`` not a recipient."""
        words = " ".join(
            i.text.lower() for i in items if i.kind != "punct" and i.key not in ("please", "now", "thanks")
        )
        if not words:
            return None
        if words in lx.EVERYONE:
            return []
        if not self.grammar.np_starts(items, 0):
            return None
        rest = [i for i in items if i.kind != "punct" and i.key not in ("please", "now", "thanks")]
        groups: list[tuple[NounPhrase, list[PrepPhrase]]] = []
        for x in self.grammar.constituents(rest):
            if isinstance(x, NounPhrase):
                groups.append((x, []))
            elif isinstance(x, PrepPhrase) and groups and x.relation in ("in", "at", "near", "on", "from"):
                groups[-1][1].append(x)  # "the person by the window", "Sam in the lobby"
            elif isinstance(x, Mark) and x.kind in ("conj", "here"):
                continue
            else:
                return None
        people: list[str] = []
        for np, where in groups:
            them = np.head_kind == "pronoun" and np.head_value == "them"
            if not (self._is_person_phrase(np) or them):
                return None
            if np.head_kind == "generic" and (
                np.plural or lx.GENERIC_DETERMINED.get(np.head.key if np.head else "") == "all"
            ):
                return []  # "to everyone in the office": said aloud, to the room
            ref = self._person(np, where, "speak to")
            if ref.np is not None and ref.np.plural and np.head_kind == "generic":
                return []
            people.extend(ref.ids)
        return people

    def _speak_steps(
        self, text: str, people: list[str] | None, parts_manner: str | None = None
    ) -> list[Step]:
        if not people:
            return [Step(action="speak", text=text, manner=parts_manner)]
        return [Step(action="speak", text=text, to=p, manner=parts_manner) for p in people]

    def _say(self, c: Clause) -> list[Step]:
        items = c.args
        manner = None
        if items and items[-1].key in lx.MANNERS:
            manner = lx.MANNERS[items[-1].key]
            items = items[:-1]
        people: list[str] | None = None
        quotes = [i for i, item in enumerate(items) if item.kind == "quote"]
        for k in range(len(items) - 1, -1, -1):
            if quotes and k < quotes[-1]:
                break
            if items[k].key == "to me" and k == len(items) - 1:
                people, items = ["operator"], items[:k]  # "say hello to me"
                break
            if items[k].key == "to":
                found = self._recipients(items[k + 1 :])
                if found is not None:
                    people, items = found, items[:k]
                break
        text = self._speech(items)
        if _asks_to_inform(items):  # "say the time", "tell them something about yourself"
            raise Unsupported(f"I can't tell {text!r}; {CAN_ANSWER}.")
        if not text or text.lower() in ("something", "anything", "a thing", "stuff", "words"):
            who = "" if not people else f" to {self.ground.display(people[0])}"
            raise Unsupported(f"What should I say{who}?")
        return self._speak_steps(text, people, manner)

    def _tell(self, c: Clause) -> list[Step]:
        items = c.args
        if not items:
            raise Unsupported("What should I tell, and to whom?")
        if not self.grammar.np_starts(items, 0):
            return self._say(c)
        np, j = self.grammar.parse_np(items, 0)
        while (  # "tell the person at the front door that ...": where they are is part of whom
            self._is_person_phrase(np)
            and j + 1 < len(items)
            and lx.PREPOSITIONS.get(items[j].key) in ("in", "at", "near", "on")
            and self.grammar.np_starts(items, j + 1)
        ):
            _, j = self.grammar.parse_np(items, j + 1)
        rest = items[j:]
        if _is_operator(np):
            answer = self._answer_to(rest)
            if answer is not None:
                return answer
            if rest and rest[0].key in ("what", "who", "why", "when", "how", "about", "a", "something"):
                raise Unsupported(
                    f"I can't tell you {self.text[rest[0].start : rest[-1].end]!r}; {CAN_ANSWER}."
                )
            people: list[str] | None = ["operator"]
        else:
            everyone = " ".join(i.text.lower() for i in items[:j])
            people = [] if everyone in lx.EVERYONE else self._recipients(items[:j])
            if people is None:
                raise Unsupported(f"Whom should I tell? I don't know who {np.text!r} is.")
            if rest and _asks(rest):  # "tell Emma the name of the person at the door"
                asked = self._question(rest, None)
                return [step.with_(to=p) for p in people for step in asked] if people else asked
        if rest and rest[0].key == "to" and len(rest) > 1:
            said = self._speech(rest[1:])
            text = f"please {said}"
        else:
            if _asks_to_inform(rest):  # "tell Bob the time", "tell them something about yourself"
                raise Unsupported(f"I can't tell {self._speech(rest)!r}; {CAN_ANSWER}.")
            text = self._speech(rest)
        if not text:
            raise Unsupported("What should I tell them?")
        return self._speak_steps(text, people)

    def _greet(self, c: Clause) -> list[Step]:
        sense = lx.SENSES[c.kind]
        text = "welcome" if c.verb == "welcome" else str(sense.get("text", "hello"))
        if not c.args:
            return self._speak_steps(text, [])
        people = self._recipients(c.args)
        if people is None:
            raise Unsupported(f"Whom should I {c.verb}? I didn't understand {self.text!r}.")
        steps = self._speak_steps(text, people)
        if sense.get("approach"):  # meet, introduce yourself to: go to them first
            moves = [Step(action="move", target=p) for p in people if p != "operator"]
            steps = (
                [*moves, *steps]
                if len(moves) == 1
                else [
                    x for p in people for x in (Step(action="move", target=p), *self._speak_steps(text, [p]))
                ]
            )
        return steps

    def _ask(self, c: Clause) -> list[Step]:
        items = c.args
        k = next((i for i, item in enumerate(items) if item.key == "to"), None)
        if k is None or k == 0:
            raise Unsupported(
                f"I can ask someone to do something ('ask Alice to come here'), not {self.text!r}."
            )
        people = self._recipients(items[:k])
        if people is None:
            raise Unsupported(f"Whom should I ask? I didn't understand {self.text!r}.")
        said = self._speech(items[k + 1 :])
        if not said:
            raise Unsupported("What should I ask them to do?")
        return self._speak_steps(f"please {said}", people)

    def _let(self, c: Clause) -> list[Step]:
        items = c.args
        k = next((i for i, item in enumerate(items) if item.key == "know"), None)
        if k is None or k == 0:
            raise Unsupported(f"I don't understand {self.text!r}.")
        people = self._recipients(items[:k])
        if people == ["operator"]:
            answer = self._answer_to(items[k + 1 :])  # "let me know where the book is"
            if answer is not None:
                return answer
        if people is None or people == ["operator"]:
            raise Unsupported(f"I can't {self.text!r} yet; ask me where things are instead.")
        said = self._speech(items[k + 1 :])
        if not said:
            raise Unsupported("What should I let them know?")
        return self._speak_steps(said, people)

    # ------------------------------------------------------------------ identify

    def _identify(self, c: Clause) -> list[Step]:
        kind = c.kind
        report = kind in ("show", "see", "where", "how_many", "exists", "count")
        count = kind in ("how_many", "count")
        items = c.args
        if kind in ("where", "how_many", "exists", "see", "show"):
            items = [i for i in items if i.key not in _QUESTION_NOISE]
            if items and items[0].key in lx.WHERE:  # "show me where the cup is"
                items = items[1:]
        if (
            kind in ("show", "identify", "inspect")
            and len(items) > 1
            and (items[0].key in ("me", "us") or items[0].ids == ("operator",))
        ):
            items = items[1:]  # "show me the cup", "find me a cup"
        if kind == "inspect" and items and items[0].key in ("if", "whether"):
            answer = self._answer_to(items)  # "check if there is an apple in the kitchen"
            if answer is not None:
                return answer
        parts = self._parts(items)
        rest = [x for x in parts.rest if not (isinstance(x, Mark) and x.kind in ("particle", "here"))]
        groups = [rest] if kind == "search" else self._groups(rest)  # "find Alice and Bob"
        steps = [self._identify_group(kind, [x for x in g if not _is_conj(x)], count) for g in groups]
        if not steps:
            raise Unsupported(f"What should I look for? I didn't understand {self.text!r}.")
        if report:
            steps = [step.with_(report=True) if step.action == "identify" else step for step in steps]
        return self._styled(steps, parts)

    def _identify_group(self, kind: str, rest: list[Constituent], count: bool) -> Step:
        target: NounPhrase | None = None
        area_np: NounPhrase | None = None
        filters: list[PrepPhrase] = []
        for x in rest:
            if isinstance(x, PrepPhrase) and x.relation == "for" and target is None:
                target = x.np  # "search the kitchen for a cup"
            elif isinstance(x, NounPhrase) and target is None and area_np is None and kind == "search":
                area_np = x
            elif isinstance(x, NounPhrase) and target is None:
                target = x
            elif isinstance(x, NounPhrase) and target is not None and area_np is None and kind == "search":
                area_np = x
            elif (
                isinstance(x, PrepPhrase)
                and x.relation in ("in", "on", "at", "near", "from")
                and target is not None
            ):
                filters.append(x)
            elif (
                isinstance(x, PrepPhrase)
                and x.relation in ("in", "on", "at")
                and target is None
                and kind == "search"
            ):
                area_np = x.np
            elif isinstance(x, Mark) and x.kind == "there" and target is not None:
                continue
            elif isinstance(x, PrepPhrase) and x.relation == "for" and _is_operator(x.np):
                continue  # "can you find it for me"
            else:
                raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
        if target is None and area_np is not None and kind == "search":
            raise Unsupported(f"What should I look for in {area_np.text!r}?")
        if target is None:
            raise Unsupported(f"What should I look for? I didn't understand {self.text!r}.")
        if (
            kind == "exists"
            and target.det is None
            and target.head_kind == "name"
            and not self._is_person_phrase(target)
        ):
            target.det = "indef"  # "is there milk in the fridge": some, not a particular one
        area: str | None = None
        if area_np is not None:
            area = self.ground.resolve(area_np, PLACE, "search").id
        if kind == "where" and not filters and area is None:
            place = self._place_named(target)
            if place is not None:  # "where is the server room": an answer, no search
                return Step(action="speak", text=self._where_place(place))
        return self._identify_step(target, filters, area, count)

    def _place_named(self, np: NounPhrase) -> str | None:
        """The place a phrase names, when it names exactly one place (and nothing else)."""
        try:
            ref = self.ground.resolve(np, PLACE, "find")
        except (Unsupported, Ambiguous):
            return None
        return ref.id if len(ref.ids) == 1 and self.scene.kind_of(ref.id) == "place" else None

    def _where_place(self, place_id: str) -> str:
        """Say where a place is: furniture by its room, a room by the rooms around it."""
        scene = self.scene
        place = scene.place(place_id)
        spoken = place_id.replace("_", " ")
        name = spoken if spoken in place.names or not place.names else place.names[0]
        if place.kind != "room":
            where = f"in the {scene.place(place.room).names[0]}" if place.room in scene.places else "here"
            return f"The {name} is {where}."
        neighbours = [
            other.names[0] if other.names else other.id
            for other in scene.places.values()
            if other.kind == "room" and other.id != place_id and _touching(place.bounds, other.bounds)
        ]
        listed = " and the ".join(
            [", the ".join(neighbours[:-1]), neighbours[-1]] if len(neighbours) > 1 else neighbours
        )
        text = f"The {name} is next to the {listed}." if neighbours else f"The {name} is a room here."
        if place.restricted:
            text += " It is restricted: I do not go in."
        return text

    def _identify_step(
        self, target: NounPhrase, filters: list[PrepPhrase], area: str | None, count: bool
    ) -> Step:
        category_search = target.det in ("indef", "all") or target.plural or count
        generic_person = target.head_kind == "generic" and target.head_value == "person"
        if generic_person and target.det in ("def", "dem") and not target.plural and not count:
            ref = self._person(target, filters, "find")  # "find the sitting person": which one?
            return Step(action="identify", person=ref.id, area=area)
        if generic_person:
            located = [pp for pp in target.postmods if pp.relation in ("in", "at", "on", "near")]
            if filters or located:
                area = area or self._area([*filters, *located])
            if not count and not target.plural:  # "... and follow them": whom the search will find
                self._expect_found(target, PERSON, area)
            return Step(
                action="identify",
                type="person",
                area=area,
                count=True if count else None,
                pose=target.pose,
                gesture=target.gesture,
                clothes=target.clothes,
            )
        if (
            category_search
            and target.head_kind in ("name", "generic", "none")
            and not (target.head_kind == "name" and self._is_person_phrase(target))
        ):
            if filters:
                area = area or self._area(filters)
            pool = self.ground.candidates(target, OBJECT, "find")
            category = self.ground.category(pool, target)
            if category is None:
                raise Unsupported(f"I don't know what kind of thing {target.text!r} is.")
            if target.plural:
                self.ground.discourse.group = list(pool)
            elif not count:
                self._expect_found(target, OBJECT, area, pool)  # "find a towel ... hand it to me"
            return Step(action="identify", type=category, area=area, count=True if count else None)
        if self._is_person_phrase(target) and target.head_kind == "name":
            ref = self.ground.resolve(target, PERSON, "find")
            if len(ref.ids) > 1:
                return Step(
                    action="identify",
                    type="person",
                    area=area or self._area(filters),
                    count=True if count else None,
                )
            return Step(
                action="identify", person=ref.id, area=area or (self._area(filters) if filters else None)
            )
        ref = self._resolve_with(target, filters, OBJECT | PERSON, "find")
        if ref.kind == "person":
            return Step(action="identify", person=ref.id, area=area)
        if len(ref.ids) > 1 or count:
            return Step(action="identify", type=ref.category, area=area, count=True if count else None)
        return Step(action="identify", object=ref.id, area=area)

    def _expect_found(
        self, target: NounPhrase, kinds: frozenset[str], area: str | None, pool: list[str] | None = None
    ) -> None:
        """Mention what a search for "a towel" will find, for "it" and "them" after it.

        The nearest fitting entity of the area (as the scene has it) stands for the one the robot
        will see; when the scene has none there, nothing is mentioned.
        """
        try:
            found = pool if pool is not None else self.ground.candidates(target, kinds, "find")
        except (Unsupported, Ambiguous):
            return
        if area is not None:
            there, _ = self.ground.locate(found, area)
            found = there or found  # none there as the scene has it: the nearest one anywhere
        if found:
            self.ground.mention(Ref(self.ground.rank(found)[:1], self.ground.kind_of(found[0]), target, True))

    # ------------------------------------------------------------------ questions

    def _question(self, items: list[Item], to: str | None) -> list[Step]:
        """Answer a question from the world: an identify step with a query, reported aloud.

        "the name/pose/gesture of <person>", "who is <described>", "what gesture is <person>
        making", "which objects are on <place>", "what is the biggest <kind> on <place>". What the
        world cannot answer (the weather, the time, a quiz) is unsupported.
        """
        words = [
            i for i in items if i.kind != "punct" and i.key not in lx.FILLERS and i.key not in ("me", "us")
        ]
        keys = [w.key for w in words]
        asked = self.text[items[0].start : items[-1].end] if items and items[0].start >= 0 else self.text
        query = next((lx.PERSON_QUERIES[k] for k in keys if k in lx.PERSON_QUERIES), None)
        superlative = next((lx.SUPERLATIVES[k] for k in keys if k in lx.SUPERLATIVES), None)
        if query is not None:
            at = keys.index(next(k for k in keys if k in lx.PERSON_QUERIES))
            rest = words[at + 1 :]
            if rest and rest[0].key == "of":
                rest = rest[1:]
            return [self._person_query(rest, query, asked)]
        if keys and keys[0] in ("who", "who be", "who 's"):  # "who is sitting on the sofa"
            return [self._person_query(words[1:], "name", asked, described=True)]
        if keys and keys[0] in ("be", "be the", "'s") and any(k in lx.POSES for k in keys):
            return [self._person_query(words[1:], "pose", asked)]  # "is the person at the door sitting"
        if keys and (keys[0] in _WHAT or superlative is not None):
            return [self._object_query(words, superlative or "list", asked)]
        raise Unsupported(f"I can't answer {asked!r}; {CAN_ANSWER}.")

    def _answer_to(self, rest: list[Item]) -> list[Step] | None:
        """Answer what follows "tell me" or "let me know": where, how many, whether, what."""
        if not rest:
            return None
        key = rest[0].key
        if key in lx.WHERE or key in lx.HOW_MANY or key in lx.EXISTENTIAL:
            kind = "where" if key in lx.WHERE else "how_many" if key in lx.HOW_MANY else "exists"
            return self._identify(Clause(rest, rest[0], kind, key, rest[1:]))
        if key in ("if", "whether"):  # "tell me if there is a cup", "check whether the bottle is there"
            return self._identify(Clause(rest, rest[0], "exists", "be there", rest[1:]))
        if _asks(rest):
            return self._question(rest, None)
        return None

    def _answer(self, c: Clause) -> list[Step]:
        """Answer a question put as a verb: "list the objects on the desk"."""
        return self._question(c.items, None)

    def _person_query(self, words: list[Item], query: str, asked: str, described: bool = False) -> Step:
        words = [
            w for w in words if w.key not in _QUERY_NOISE and not (query == "pose" and w.key in lx.POSES)
        ]
        if described:  # "who is waving": a person described by what follows
            words = [Item("word", "person", "person", -1, -1), *words]
        parts = [x for x in self.grammar.constituents(words) if not _is_conj(x)]
        nps = [x for x in parts if isinstance(x, NounPhrase)]
        if not nps:
            raise Unsupported(f"Whose {query} should I tell? I didn't understand {asked!r}.")
        target = nps[0]
        filters = [x for x in parts if isinstance(x, PrepPhrase) and x.relation in ("in", "on", "at", "near")]
        if any(isinstance(x, Mark) and x.kind not in ("conj",) for x in parts) or len(nps) > 1:
            extra = next(x for x in parts if x is not target and not isinstance(x, PrepPhrase))
            if not (isinstance(extra, NounPhrase) and extra.head_kind == "generic" and described):
                raise Unsupported(f"I can't answer {asked!r}; {CAN_ANSWER}.")
        if not self._is_person_phrase(target) and not (target.head_kind == "pronoun"):
            raise Unsupported(f"I can tell the {query} of a person, not of {target.text!r}.")
        ref = self._resolve_with(target, filters, PERSON, "find")
        return Step(action="identify", person=ref.id, query=query, report=True)

    def _object_query(self, words: list[Item], query: str, asked: str) -> Step:
        """Answer "which objects are on the table" (list) or "what is the heaviest drink on it"."""
        words = [
            w
            for w in words
            if w.key not in _WHAT and w.key not in _QUERY_NOISE and w.key not in lx.SUPERLATIVES
        ]
        parts = [x for x in self.grammar.constituents(words) if not _is_conj(x)]
        places = [
            x for x in parts if isinstance(x, PrepPhrase) and x.relation in ("in", "on", "at", "inside")
        ]
        things = [x for x in parts if isinstance(x, NounPhrase)]
        other = [x for x in parts if not isinstance(x, NounPhrase | PrepPhrase)]
        if len(places) != 1 or len(things) > 1 or other:
            raise Unsupported(f"I can't answer {asked!r}; {CAN_ANSWER}.")
        area = self.ground.resolve(places[0].np, PLACE | OBJECT, "search").id
        if self.scene.kind_of(area) == "object" and not self.scene.objects[area].contains:
            raise Unsupported(f"Nothing can be in {places[0].np.text!r}.")
        kind = "object"
        if things and not (things[0].head_kind == "generic" and things[0].head_value == "object"):
            pool = self.ground.candidates(things[0], OBJECT, "find")
            kind = self.ground.category(pool, things[0]) or "object"
        return Step(action="identify", type=kind, area=area, query=query, report=True)

    def _area(self, filters: list[PrepPhrase]) -> str | None:
        if not filters:
            return None
        if len(filters) > 1:
            raise Unsupported(f"I can search one place at a time, not {_words(filters[1])!r} too.")
        return self.ground.resolve(filters[0].np, PLACE, "search").id

    # ------------------------------------------------------------------ follow, control

    def _follow(self, c: Clause) -> list[Step]:
        parts = self._parts(c.args)
        rest = [x for x in parts.rest if not (isinstance(x, Mark) and x.kind in ("particle", "conj"))]
        nps = [x for x in rest if isinstance(x, NounPhrase)]
        others = [x for x in rest if not isinstance(x, NounPhrase)]
        filters: list[PrepPhrase] = []
        destination: str | None = None
        for x in others:
            if (
                isinstance(x, PrepPhrase)
                and nps
                and x.relation in ("in", "at", "near", "on", "from")
                and destination is None
            ):
                filters.append(x)  # "follow the person in the kitchen", "follow Dan from the hall"
            elif isinstance(x, PrepPhrase) and x.relation == "to" and destination is None:
                # "follow Alice to the kitchen": she leads, the following ends there (and the
                # policy sees where: a restricted room is refused)
                destination = self._resolve_with(x.np, [], PLACE, "follow to").id
            elif isinstance(x, PrepPhrase) and x.relation in ("in", "through", "around", "near"):
                continue  # "follow Alice through the hall": she leads
            elif isinstance(x, Mark) and x.kind == "here":
                continue
            else:
                raise Unsupported(f"I don't understand {_words(x)!r} in {self.text!r}.")
        if not nps:
            return self._styled([Step(action="follow", person="operator", target=destination)], parts)
        if len(nps) > 1:
            raise Unsupported("I can follow one person at a time.")
        ref = self._person(nps[0], filters, "follow")
        if len(ref.ids) > 1:
            raise Unsupported(f"I can follow one person at a time, not {nps[0].text!r}.")
        return self._styled([Step(action="follow", person=ref.id, target=destination)], parts)

    def _control(self, c: Clause) -> list[Step]:
        action = {"stay": "stop", "stop": "stop", "pause": "pause", "cancel": "cancel"}[c.kind]
        if action == "pause":  # "wait here", "hold on a second"; not "hold on to the cup"
            for item in c.args:
                if (
                    item.kind not in ("punct", "number")
                    and item.key not in _PAUSE_WORDS
                    and item.key not in lx.FILLERS
                ):
                    raise Unsupported(f"I don't understand {item.text!r} in {self.text!r}.")
        return [Step(action=action)]

    def _resume(self, c: Clause) -> list[Step]:
        parts = self._parts(c.args)
        if any(isinstance(x, PrepPhrase) and x.relation in _DESTINATION for x in parts.rest):
            return self._styled(self._go(parts, c), parts)
        return [Step(action="resume")]

    def _negated(self, c: Clause) -> list[Step]:
        words = [
            i
            for i in c.args
            if i.key not in lx.FILLERS
            and i.kind != "punct"
            and i.key not in ("anywhere", "any more", "anymore", "an inch", "a muscle")
        ]
        moving = c.kind in _MOVE_KINDS or (c.kind == "forbidden" and lx.FORBIDDEN_VERBS.get(c.verb) == "move")
        if moving and not words:
            return [Step(action="stop")]  # "don't move", "do not go anywhere"
        if c.kind in ("stop", "pause") and not words:
            return [Step(action="resume")]  # "don't stop"
        raise Unsupported(f"I can't act on {c.text_in(self.text)!r}; say 'stop' or 'cancel' to stop me.")

    def _no_verb(self, c: Clause) -> list[Step]:
        words = [i for i in c.args if i.kind != "punct" and i.key not in lx.FILLERS]
        if not words:
            return []
        if words[0].key in ("be", "'s") and any(w.key in lx.POSES for w in words):
            return self._question(words, None)  # "is the person at the door standing or sitting?"
        if words[0].key == "be" and len(words) > 1 and self.grammar.np_starts(words, 1):
            return self._identify(
                Clause(words, words[0], "exists", "be there", words[1:])
            )  # "is the book on ...?"
        speeds = {lx.SPEEDS[w.key] for w in words if w.key in lx.SPEEDS}
        if len(speeds) == 1 and all(w.key in lx.SPEEDS or w.key in _SPEED_WORDS for w in words):
            # "slow down", "faster please", "a bit slower": the running command's speed
            return [Step(action="speed", speed=speeds.pop())]
        vocative = c.items[-1].key == "," and all(
            w.kind == "name" and w.ids and all(self.scene.kind_of(i) == "person" for i in w.ids)
            for w in words
        )
        vocative = vocative or (  # "Tiago, go to the kitchen": the robot's own name
            c.items[-1].key == ","
            and len(words) <= 2
            and all(
                w.kind == "word" and not self.grammar.is_adjective(w) and not known_word(w.key) for w in words
            )
        )
        if vocative:
            return []  # "Alice, come here": whom the words are for, not what to do
        first = words[0]
        if (
            first.kind == "word"
            and not self.grammar.is_adjective(first)
            and first.key not in lx.DETERMINERS
            and first.key not in lx.PRONOUNS
            and first.key not in lx.GENERIC_NOUNS
        ):
            raise Unsupported(f"I don't understand {first.text!r}; {CAN_DO}.")
        raise Unsupported(f"What should I do with {c.text_in(self.text)!r}? {CAN_DO}.")


_WHAT = frozenset(["what", "which", "what be", "what 's", "which be", "which one be", "what do you see",
                   "what can you see", "list", "tell", "name"])  # fmt: skip
_QUERY_NOISE = frozenset(["be", "'s", "do", "doing", "make", "making", "have", "there", "currently",
                          "right now", "now", "at the moment", "you", "see", "can", "can you see", "do you see",
                          "one", "standing or sitting", "sitting or standing", "or", "in total", "all",
                          "every", "all the"])  # fmt: skip
CAN_ANSWER = (
    "I can say where things or people are, how many there are, what is on or in something, which "
    "is the biggest, smallest, heaviest or lightest, and a person's name, pose or gesture"
)


_INFORMATION = frozenset(
    ["the", "a", "an", "your", "my", "our", "his", "her", "their", "its", "some", "something", "anything",
     "what", "which", "who", "whose", "how", "when", "where", "why", "whether", "if", "today", "tomorrow"]
)  # fmt: skip


def _asks_to_inform(items: list[Item]) -> bool:
    """Tell whether what is to be said names information rather than words to say.

    Information: "the time", "what day it is", "something about yourself"; words: "hello",
    "dinner is ready".
    """
    words = [i for i in items if i.kind != "punct" and i.key not in lx.FILLERS]
    if not words or words[0].kind == "quote":
        return False
    return words[0].key in _INFORMATION or words[0].key in lx.OTHER_QUESTIONS


def _asks(items: list[Item]) -> bool:
    """Tell whether words after "tell me" ask a question the world may answer."""
    keys = [i.key for i in items if i.key not in lx.FILLERS]
    if not keys:
        return False
    if keys[0] in _WHAT or keys[0] in ("who", "who be", "who 's"):
        return True
    return keys[0] == "the" and len(keys) > 1 and (keys[1] in lx.PERSON_QUERIES or keys[1] in lx.SUPERLATIVES)


CAN_WAIT_FOR = (
    "I can wait until someone arrives or leaves, until I see something, until something is at a "
    "place, or until I am there"
)
_WAITS = frozenset(["pause", "stay"])
_SUBJECTS = frozenset(["you", "i", "we", "u"])
_SEEING = frozenset(["see", "find", "spot", "notice", "detect", "locate", "have"])
_ARRIVING = frozenset(["arrive", "come", "come back", "come in", "get", "get here", "get back", "return", "enter",
                       "reach", "show up", "turn up", "walk in", "get to", "arrive at", "come to", "come home",
                       "be back", "go in", "go into", "get in"])  # fmt: skip
_LEAVING = frozenset(["leave", "go", "go away", "exit", "depart", "walk away", "go out", "get out", "move away",
                      "be go", "walk out", "come out"])  # fmt: skip
_APPEARING = frozenset(["appear", "show up", "turn up", "come into view"])


@dataclass
class _Time:
    """A clause's time: bare duration, "for", "in" (delay), "within" (timeout), repetitions, condition."""

    bare: float | None = None
    for_: float | None = None
    delay: float | None = None
    within: float | None = None
    times: int | None = None
    again: bool = False
    cue: str = ""
    words: list[Item] = field(default_factory=list)
    condition: Condition | None = None


_ASKS_WHETHER = frozenset(["inspect", "identify", "tell", "let", "see", "show", "ask"])


def _whether_first(items: list[Item]) -> bool:
    """Tell whether "if" opens an embedded question ("check if there is milk"), not a condition."""
    words = [i for i in items if i.kind != "punct" and i.key not in lx.FILLERS and i.key not in ("me", "us")]
    return bool(words) and words[0].key in ("if", "whether")


def _waits_for(items: list[Item]) -> bool:
    """Tell whether a wait is for someone ("wait for alice": until she arrives)."""
    return any(i.key == "for" for i in items)


def _disposes(c: Clause) -> bool:
    """Tell whether "throw the can in the bin" or "toss it away" puts something in the rubbish."""
    if c.verb not in ("throw", "toss", "chuck"):
        return False
    keys = [i.key for i in c.args]
    return "away" in keys or "out" in keys or any(k in ("in", "into", "inside") for k in keys)


def _thanked(text: str) -> bool:
    """The command thanks the robot ("thanks", "thank you very much", "cheers")."""
    return any(w.strip(".,!?") in ("thanks", "thank", "thx", "cheers") for w in text.lower().split())


def expect_holdings(discourse: Discourse, steps: list[Step]) -> None:
    """Record what the robot will hold once the steps have run ("put it down" next)."""
    held = discourse.expected_held
    for step in steps:
        if step.action == "grasp" and step.object is not None:
            if step.object in held:
                held.remove(step.object)
            held.append(step.object)
        elif step.action == "place":
            if step.object is not None and step.object in held:
                held.remove(step.object)
            elif step.object is None and held:
                held.pop()
    del held[:-2]  # two hands


def _is_conj(c: Constituent) -> bool:
    return isinstance(c, Mark) and c.kind == "conj"


def _is_operator(np: NounPhrase) -> bool:
    if np.head_kind == "name" and np.head is not None:
        return np.head.ids == ("operator",)
    return np.head_kind == "pronoun" and np.head_value == "operator"


def _is_with(c: Constituent) -> bool:
    return isinstance(c, PrepPhrase) and c.relation == "with"


def _words(c: Constituent) -> str:
    if isinstance(c, NounPhrase):
        return c.text
    if isinstance(c, PrepPhrase):
        return f"{c.word} {c.np.text}"
    return c.item.text


def _touching(
    a: tuple[float, float, float, float] | None, b: tuple[float, float, float, float] | None
) -> bool:
    """Whether two rooms' bounds share a stretch of wall."""
    if a is None or b is None:
        return False
    overlap_x = min(a[2], b[2]) - max(a[0], b[0])
    overlap_y = min(a[3], b[3]) - max(a[1], b[1])
    return (abs(overlap_x) < 1e-6 and overlap_y > 0.1) or (abs(overlap_y) < 1e-6 and overlap_x > 0.1)


def _fold_speeds(steps: list[Step]) -> list[Step]:
    """Give a speed said as its own clause to the command's steps: "hurry up and go to the kitchen".

    A speed alone ("slow down") stays a signal to the running command.
    """
    speeds = [s.speed for s in steps if s.action == "speed"]
    tasks = [s for s in steps if s.action != "speed"]
    if not speeds or not tasks or any(s.action in CONTROL_ACTIONS for s in tasks):
        return steps
    return [s if s.speed is not None else s.with_(speed=speeds[-1]) for s in tasks]


__all__ = ["Ambiguous", "Interpreter", "Outcome", "Unsupported"]
