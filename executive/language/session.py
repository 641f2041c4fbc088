"""Parsing in a conversation (:class:`CommandParser`) and one-shot (:func:`parse`).

A :class:`CommandParser` keeps what the conversation established — what was mentioned, the last
place, what earlier commands picked up, where objects stood — so that "place the cup on the table"
after "pick up the red cup" means the red cup, and "it"/"there"/"them" work across commands. It
reads the live scene at every parse. After a ``clarify`` it takes the answer ("the red one", "the
one on the counter", "red_cup", "the first one") and returns the completed command; anything that
is not an answer is parsed as a new command.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from executive.language import lexicon as lx
from executive.language.grounding import ANYTHING, Ambiguous, Discourse, Grounder, Unsupported
from executive.language.interpret import Interpreter, Outcome
from executive.language.pipeline import MAX_CHARS, Item, Pipeline, normalise, shared_pipeline
from executive.language.result import ParseResult
from executive.language.stopcue import may_hold_stop, stop_cue
from executive.language.syntax import Grammar, NounPhrase, PrepPhrase, split_clauses
from executive.safety import SafetyPolicy
from primitives.actions import CONTROL_ACTIONS, Step
from primitives.world import Detection, Scene


@dataclass
class _Pending:
    """A question asked and not yet answered."""

    text: str
    start: int
    phrase: str
    candidates: list[str]
    question: str
    overrides: dict[int, str] = field(default_factory=dict)


class CommandParser:
    """Parses commands one after another, keeping the conversation's context.

    Args:
        scene: The live scene the executive updates (objects' ``held_by``, ``at``, positions);
            it is read at parse time, never copied.
        policy: The safety policy; the shipped default when ``None``.

    Attributes:
        scene: The live scene.
        policy: The safety policy every parse is checked against.
        discourse: What the conversation has established so far.
    """

    def __init__(self, scene: Scene, *, policy: SafetyPolicy | None = None) -> None:
        self.scene = scene
        self.policy = policy if policy is not None else SafetyPolicy.default()
        self.pipeline = shared_pipeline()
        self.discourse = Discourse()
        self._pending: _Pending | None = None

    @property
    def pending_question(self) -> str | None:
        """Return the question waiting for an answer, if any."""
        return self._pending.question if self._pending is not None else None

    def set_vision(self, detections: list[Detection] | list[dict[str, Any]] | Mapping[str, Any]) -> None:
        """Replace the scene's vision context (``Scene.set_detections``).

        Args:
            detections: A list of detections, or a vision context mapping with a ``detections``
                list (the seed lesson's format: ``{"detections": [...], "timestamp": ...}``).

        Raises:
            SceneError: A detection is invalid or names an unknown entity.
        """
        if isinstance(detections, Mapping):
            detections = list(detections.get("detections") or [])
        self.scene.set_detections(detections)

    def reset(self) -> None:
        """Forget the conversation (mentions, expected holdings, a pending question)."""
        self.discourse = Discourse()
        self._pending = None

    def parse(self, text: str) -> ParseResult:
        """Parse one command (or the answer to a pending question) and apply the policy.

        Args:
            text: What the person said.

        Returns:
            The result; never raises for any input text.
        """
        if self._pending is not None:
            answered = self._answer(text, self._pending)
            if answered is not None:
                return self._heard_stop(text, answered)
            self._pending = None
        return self._heard_stop(text, self._run(text, text, {}))

    # ------------------------------------------------------------------ internals

    def _heard_stop(self, text: str, result: ParseResult) -> ParseResult:
        """Make any sentence with a stop word said to the robot a stop, whatever else it says.

        A parse that already stops is kept. Otherwise a stop word anywhere (not negated, quoted
        or to be said to someone) makes the command a stop, and the rest is not acted on; hold
        words ("wait!") count too when the sentence is not a command on its own.
        """
        if any(step.action == "stop" for step in result.steps):
            return result
        normalised = normalise(text)[:MAX_CHARS]
        if not may_hold_stop(normalised):
            return result  # most commands: no second analysis of the sentence
        items = self.pipeline.analyse(normalised, self.pipeline.names_for(self.scene))
        cue = stop_cue(items, normalised, hold_words=result.status != "ok")
        if cue is None:
            return result
        self._pending = None
        return ParseResult(
            text=result.text, status="ok", steps=[Step(action="stop")], ignored=cue.rest or None
        )

    def _run(self, text: str, shown: str, overrides: dict[int, str]) -> ParseResult:
        result, work, ambiguous = interpret(
            self.pipeline, self.scene, text, self.discourse, overrides, self.policy
        )
        result.text = shown
        if ambiguous is not None:
            self._pending = _Pending(
                text,
                ambiguous.np.start,
                ambiguous.phrase,
                ambiguous.candidates,
                ambiguous.question,
                dict(overrides),
            )
        else:
            self._pending = None
            if work is not None:
                self.discourse = work
        return result

    def _answer(self, text: str, pending: _Pending) -> ParseResult | None:
        """Resolve a pending question with ``text``; ``None`` when ``text`` is not an answer."""
        normalised = normalise(text)
        if not normalised or len(normalised) > MAX_CHARS:
            return None
        names = self.pipeline.names_for(self.scene)
        items = [
            i for i in self.pipeline.analyse(normalised, names)
            if i.kind != "punct" and i.key not in lx.ANSWER_FILLERS and (i.key not in lx.FILLERS or i.key in lx.ORDINALS)
        ]  # fmt: skip
        while len(items) > 1 and items[0].key in ("that", "it", "this", "'s", "be"):
            items = items[1:]  # "that's the red one"
        if not items or any(c.head is not None for c in split_clauses(items)):
            return None
        chosen = self._choose(normalised, items, pending)
        if isinstance(chosen, str):
            overrides = {**pending.overrides, pending.start: chosen}
            return self._run(pending.text, pending.text, overrides)
        if chosen is None:
            return None
        reason, candidates = chosen
        grounder = Grounder(self.scene, names, pending.text, self.discourse)
        np = NounPhrase(text=pending.phrase, start=pending.start, end=pending.start + len(pending.phrase))
        question = grounder.question(np, candidates) if candidates != pending.candidates else pending.question
        self._pending = _Pending(
            pending.text, pending.start, pending.phrase, candidates, question, pending.overrides
        )
        return ParseResult(
            text=pending.text,
            status="clarify",
            reason=f"{reason} {question}",
            candidates={pending.phrase: list(candidates)},
        )

    def _choose(self, text: str, items: list[Item], pending: _Pending) -> str | tuple[str, list[str]] | None:
        """Pick a candidate from an answer: the id, or (why not, candidates left), or ``None``."""
        candidates = pending.candidates
        words = " ".join(i.text.lower() for i in items)
        for candidate in candidates:
            if words in (candidate.lower(), candidate.replace("_", " ").lower()):
                return candidate
        if len(items) == 1 and (items[0].key in lx.ORDINALS or items[0].kind == "number"):
            index = lx.ORDINALS.get(items[0].key) if items[0].kind != "number" else int(items[0].value or 0)
            if index is not None and -len(candidates) <= index <= len(candidates) and index != 0:
                return candidates[index - 1 if index > 0 else index]
            return (f"There were {len(candidates)} to choose from.", candidates)
        names = self.pipeline.names_for(self.scene)
        grammar = Grammar.for_names(text, names)
        if not grammar.np_starts(items, 0):
            return None
        parts = grammar.constituents(items)
        if not parts or not isinstance(parts[0], NounPhrase):
            return None
        np = parts[0]
        for extra in parts[1:]:
            if not isinstance(extra, PrepPhrase):
                return None
            np.postmods.append(extra)
        grounder = Grounder(self.scene, names, text, self.discourse.copy(), restrict=candidates)
        try:
            pool = [c for c in grounder.candidates(np, ANYTHING, "mean") if c in candidates]
        except Unsupported as exc:
            if np.unknown or np.head_kind == "unknown":
                return None
            return (exc.reason, candidates)
        if len(pool) == 1:
            return pool[0]
        if not pool:
            return (f"None of them is {np.text!r}.", candidates)
        return ("That still fits several.", pool)


def interpret(
    pipeline: Pipeline,
    scene: Scene,
    text: str,
    discourse: Discourse,
    overrides: dict[int, str],
    policy: SafetyPolicy,
) -> tuple[ParseResult, Discourse | None, Ambiguous | None]:
    """Parse, ground and check one command.

    Args:
        pipeline: The spaCy pipeline.
        scene: The live scene.
        text: The command as given.
        discourse: The conversation so far (not changed).
        overrides: Answers to earlier questions (phrase offset → id).
        policy: The safety policy.

    Returns:
        The result; the conversation as it stands after the command (``None`` when the command
        did not parse: nothing of it is remembered); the open question, for ``clarify``.
    """
    normalised = normalise(text)
    if not normalised:
        return ParseResult(text, "unsupported", "I heard no command."), None, None
    if len(normalised) > MAX_CHARS:
        reason = f"That is too long for a command ({len(normalised)} characters; at most {MAX_CHARS})."
        return ParseResult(text, "unsupported", reason), None, None
    names = pipeline.names_for(scene)
    clauses = split_clauses(pipeline.analyse(normalised, names))
    verbs = [c.verb for c in clauses if c.head is not None and not c.negated]
    work = discourse.copy()
    interpreter = Interpreter(scene, names, normalised, work, overrides)
    try:
        outcome = interpreter.run(clauses)
    except Ambiguous as question:
        refused = policy.check([], scene, verbs=verbs)
        if not refused.allowed:
            return _rejected(text, refused.rule, refused.reason), work, None
        return (
            ParseResult(
                text, "clarify", question.question, candidates={question.phrase: list(question.candidates)}
            ),
            None,
            question,
        )
    except Unsupported as problem:
        refused = policy.check([], scene, verbs=verbs)
        if not refused.allowed:
            return _rejected(text, refused.rule, refused.reason), None, None
        return ParseResult(text, "unsupported", problem.reason), None, None
    verdict = policy.check(outcome.steps, scene, verbs=outcome.verbs)
    if not verdict.allowed:
        return _rejected(text, verdict.rule, verdict.reason), work, None
    if outcome.blocked:
        return ParseResult(text, "unsupported", outcome.blocked[0]), None, None
    assumed = interpreter.ground.assumed or None
    if not all(step.action in CONTROL_ACTIONS for step in verdict.steps):
        work.last_steps = tuple(verdict.steps)  # "do it again"
    return ParseResult(text, "ok", steps=verdict.steps, replace=outcome.replace, assumed=assumed), work, None


def _rejected(text: str, rule: str | None, reason: str | None) -> ParseResult:
    return ParseResult(text, "rejected", reason, rule=rule)


@lru_cache(maxsize=1)
def _default_scene() -> Scene:
    return Scene.default()


def parse(text: str, scene: Scene | None = None) -> ParseResult:
    """Parse one command with no conversation behind it, under the default safety policy.

    Args:
        text: What the person said.
        scene: The scene to ground in; the built-in ``home`` when ``None``.

    Returns:
        The result; never raises for any input text.
    """
    target = scene if scene is not None else _default_scene()
    result, _, _ = interpret(shared_pipeline(), target, text, Discourse(), {}, SafetyPolicy.default())
    return result


__all__ = ["CommandParser", "Outcome", "parse"]
