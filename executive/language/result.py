"""The parser's answer: :class:`ParseResult`, whose ``to_dict()`` is the JSON of the README."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from primitives.actions import Step

STATUSES = ("ok", "clarify", "rejected", "unsupported")


@dataclass
class ParseResult:
    """What a command means, or why it cannot be carried out.

    Attributes:
        text: The command as given.
        status: ``ok`` (``steps`` are ready to run), ``clarify`` (a phrase fits several
            entities: ``candidates`` maps it to their ids and ``reason`` asks which),
            ``rejected`` (the safety policy refused: ``reason`` names the rule and the entity,
            ``rule`` is the rule's id) or ``unsupported`` (not something the robot can do:
            ``reason`` says which words were not understood).
        reason: The explanation or question; ``None`` when ``ok``.
        steps: The steps to run; empty unless ``ok``.
        candidates: For ``clarify``: phrase → candidate ids.
        replace: The command replaces the running one ("instead ...", "cancel that and ...").
        rule: For ``rejected``: the policy rule's id.
        ignored: For a stop heard inside a longer sentence ("stop! don't hit alice"): the rest of
            the sentence, which was not acted on.
        assumed: Words of a phrase that matched nothing known and were set aside because the
            rest of the phrase still named one entity ("coffee" in "the coffee mug").
    """

    text: str
    status: str
    reason: str | None = None
    steps: list[Step] = field(default_factory=list)
    candidates: dict[str, list[str]] | None = None
    replace: bool = False
    rule: str | None = None
    ignored: str | None = None
    assumed: list[str] | None = None

    @property
    def ok(self) -> bool:
        """Tell whether the steps are ready to run."""
        return self.status == "ok"

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON form: text, status, reason, steps, candidates (+ optional keys when set).

        The optional keys are replace, rule, ignored and assumed.
        """
        out: dict[str, Any] = {
            "text": self.text,
            "status": self.status,
            "reason": self.reason,
            "steps": [s.to_dict() for s in self.steps],
            "candidates": None
            if self.candidates is None
            else {k: list(v) for k, v in self.candidates.items()},
        }
        if self.replace:
            out["replace"] = True
        if self.rule is not None:
            out["rule"] = self.rule
        if self.ignored is not None:
            out["ignored"] = self.ignored
        if self.assumed:
            out["assumed"] = list(self.assumed)
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ParseResult:
        """Build a result from its JSON form."""
        return cls(
            text=data["text"],
            status=data["status"],
            reason=data.get("reason"),
            steps=[Step.from_dict(s) for s in data.get("steps") or []],
            candidates=data.get("candidates"),
            replace=bool(data.get("replace", False)),
            rule=data.get("rule"),
            ignored=data.get("ignored"),
            assumed=data.get("assumed"),
        )

    def describe(self) -> str:
        """Return a few human-readable lines: the status, the reason, the numbered steps."""
        head = self.status if self.rule is None else f"{self.status} ({self.rule})"
        if self.replace:
            head += ", replaces the running command"
        lines = [f"{head}: {self.reason}" if self.reason else head]
        lines.extend(f"  {i}. {step.describe()}" for i, step in enumerate(self.steps, 1))
        if self.assumed:
            lines.append(f"  assumed: {', '.join(self.assumed)} (words I did not know, set aside)")
        if self.ignored:
            lines.append(f"  not acted on: {self.ignored!r} (say it again once I have stopped)")
        for phrase, ids in (self.candidates or {}).items():
            lines.append(f"  {phrase!r} could be: {', '.join(ids)}")
        return "\n".join(lines)
