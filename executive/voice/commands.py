"""Spoken commands for one executive: recognise, spot "stop", act only on what was clearly heard.

:meth:`VoiceCommands.submit_audio` (``Executive.submit_audio``) takes one utterance:

1. The stop spotter hears it first, block by block. A "stop" or "halt" anywhere in it is a stop
   command at once: the robot brakes in the next tick. The utterance is still decoded: a command
   the recogniser hears in it instead of the stop is asked back, "I stopped. Did you say …?"
   (:meth:`VoiceCommands._after_spotted_stop`).
2. Otherwise the recogniser decodes it against the scene's command language (regenerated when
   the scene's words changed). When it is sure (its confidence reaches the threshold, or the
   N-best list agrees on what it means: :attr:`Hypothesis.sure`), the text is submitted as a
   command with ``source`` ``voice`` (the recogniser keeps the best of its N-best
   hypotheses that the executive's parser, in the conversation so far, reads as a command, see
   :meth:`VoiceCommands.probe`); the hypothesis and its confidence are
   recorded with it on ``/language/command``, the audio on ``/audio``.
3. Otherwise nothing is acted on (but a stop: braking is never asked back, so a stop
   the spotter missed still brakes once the utterance is decoded; the executive acts on no
   clause after a stop): the command ends ``clarify`` with "Did you say …?".
   The next command, typed, said or sent, answers it: yes runs what was heard, no drops it, and
   anything else is a new command. While the question waits, the recogniser expects a yes or a
   no as much as any command (:func:`~executive.voice.grammar.answer_language`). A spoken yes
   must be sure too (one heard unsure is asked again); a no is taken at any confidence,
   since dropping what was heard is the safe side.
4. Each utterance acted on surely, or confirmed with a yes, is learnt from with the words heard
   in it (:class:`~executive.voice.adapt.Learner`), once its command is submitted and before
   ``submit_audio`` returns; every ``RecogniserConfig.learn_every`` of them the recogniser adapts
   to the speaker (:meth:`Recogniser.adapt`). Not when the recogniser decodes with an enrollment
   file (``RecogniserConfig.adaptation``). A failure to learn stops the learning
   (``learning_error``), never the commands.
"""

from __future__ import annotations

import base64
import copy
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from executive.voice.adapt import AdaptationError, Learner
from executive.voice.audio import RATE, Samples, to_recogniser
from executive.voice.grammar import NO, YES, reply
from executive.voice.recognizer import Hypothesis, Recogniser, RecogniserConfig
from executive.voice.spotter import Spot, SpotterConfig, StopSpotter

if TYPE_CHECKING:
    from executive.language import CommandParser, ParseResult
    from executive.runtime import CommandHandle, Executive


@dataclass(frozen=True, kw_only=True)
class Heard:
    """One utterance as the voice layer handled it.

    Attributes:
        hypothesis: What the recogniser heard (also when the spotter acted first).
        spots: Stop keywords the spotter heard in it.
        handle: The command it became.
    """

    hypothesis: Hypothesis
    spots: tuple[Spot, ...]
    handle: CommandHandle


class VoiceCommands:
    """The voice layer of one :class:`Executive`.

    Args:
        executive: The executive commands go to; its scene is read before every utterance.
        recogniser: Decoding settings and the confidence threshold.
        spotter: The stop keywords.

    Attributes:
        pending: The hypothesis waiting for a yes or no, if any.
        last: The last utterance handled.
        learner: What adapts the recogniser to its speaker as it goes (None: it does not).
        learning_error: Why the learning stopped, if it did.
    """

    def __init__(
        self,
        executive: Executive,
        *,
        recogniser: RecogniserConfig | None = None,
        spotter: SpotterConfig | None = None,
    ) -> None:
        self.executive = executive
        self.recogniser = Recogniser(executive.scene, config=recogniser, policy=executive.parser.policy)
        self.spotter = StopSpotter(spotter)
        self.pending: Hypothesis | None = None
        self.last: Heard | None = None
        self._decoding = threading.Lock()  # one utterance at a time through the recogniser
        self._probing: CommandParser | None = None  # while an utterance is decoded: what it is read in
        self._spotting = threading.Lock()  # the spotter's stream, fed from one place at a time
        self._spotted: CommandHandle | None = None  # a stop hear_stop submitted since the last utterance
        self._pending_audio: Samples | None = None  # what the pending hypothesis was heard in
        self._to_learn: list[tuple[Samples, str]] = []  # utterances acted on, not yet learnt from
        config = self.recogniser.config
        self.learning_error: str | None = None  # why it stopped learning, if it did
        self.learner: Learner | None = (
            Learner(self.recogniser, every=config.learn_every, keep=config.learn_from)
            if config.learn_every is not None and config.adaptation is None
            else None
        )

    def hear_stop(self, samples: Samples, *, source: str = "voice") -> CommandHandle | None:
        """Feed audio to the always-on spotter; on "stop", submit a stop (braking in the next tick).

        For a live stream: call it with every block as it arrives, while utterances are decoded
        elsewhere. Returns the stop command, or ``None`` when no keyword was heard.
        """
        with self._spotting:
            spots = self.spotter.feed(samples)
        if not spots:
            return None
        self.pending = self._pending_audio = None
        self._spotted = self.executive.submit(
            "stop",
            source=source,
            heard={"hypothesis": {"text": spots[0].word, "spotter": True, "sure": True}, "confidence": 1.0},
        )
        return self._spotted

    def submit_audio(
        self, samples: Any, rate: float, *, source: str = "voice", spot: bool = True
    ) -> CommandHandle:
        """Handle one utterance (see the module docstring); return the command it became.

        Args:
            samples: The utterance's audio.
            rate: Its sample rate [Hz].
            source: Who said it.
            spot: Run the spotter over it here; ``False`` when a live stream fed it already
                (:meth:`hear_stop`), whose stop since the last utterance then counts as this
                one's.
        """
        audio = to_recogniser(samples, rate)
        spots: tuple[Spot, ...] = ()
        if spot:
            with self._spotting:
                spots = tuple(self.spotter.hear(audio))
        stopped, self._spotted = (None if spot else self._spotted), None
        recorded: dict[str, Any] = {}
        if spots:  # brake first, without waiting for the recogniser
            self.pending = self._pending_audio = None
            spotted = Hypothesis(text="stop", confidence=1.0, duration=len(audio) / RATE, sure=True)
            recorded = self._heard(spotted, audio, spotter=spots[0].word, at=spots[0].at)
            stopped = self.executive.submit("stop", source=source, heard=recorded)
        with self._decoding:
            self._probing = self.executive.probe_parser()  # the scene and conversation, once
            try:
                self.recogniser.use_scene(self._probing.scene)
                hypothesis = self.recogniser.recognise(
                    audio, answers=self.pending is not None, parse=self.probe
                )
            finally:
                self._probing = None
        if spots:  # the audio is recorded once, with the stop the spotter heard in it
            heard = {**self._heard(hypothesis), "audio": recorded["audio"]}
        else:
            heard = self._heard(hypothesis, audio)
        if stopped is not None:
            handle = self._after_spotted_stop(hypothesis, stopped, source=source, heard=heard)
        elif not hypothesis.text:
            handle = self.executive.record_unparsed(
                "", source=source, status="unsupported", message="I heard nothing I understood; please say it again", heard=heard
            )  # fmt: skip
        elif (
            not hypothesis.sure
            and not says_stop(hypothesis)
            # a no to a waiting question is taken at any confidence: dropping it is the safe side
            and not (self.pending is not None and reply(hypothesis.text) in NO)
        ):
            if self.pending is not None and reply(hypothesis.text) in YES:  # an unsure yes is asked again
                message = f"Sorry, was that yes or no? Did you say {self.pending.text!r}?"
            else:
                self.pending, self._pending_audio = hypothesis, audio
                message = f"Did you say {hypothesis.text!r}?"
            handle = self.executive.record_unparsed(
                hypothesis.text, source=source, status="clarify", message=message, heard=heard
            )
        else:
            answered = self.answer(hypothesis.text, source=source, heard=heard)
            handle = answered or self.executive.submit(hypothesis.text, source=source, heard=heard)
            if hypothesis.sure:
                self._learn_later(audio, hypothesis.heard)
        self.last = Heard(hypothesis=hypothesis, spots=spots, handle=handle)
        self._learn()
        return handle

    def _learn_later(self, audio: Samples, words: str) -> None:
        """Keep an utterance acted on, with the words heard in it, for :meth:`_learn`."""
        if self.learner is not None:
            self._to_learn.append((audio, words))

    def _learn(self) -> None:
        """Learn from the utterances acted on since the last time, and adapt when it is due.

        Run after an utterance's command was submitted, on the thread that decodes: the robot
        is already doing what was said while the recogniser learns from it.
        """
        with self._decoding:
            while self._to_learn and self.learner is not None:
                audio, words = self._to_learn.pop(0)
                try:
                    adaptation = self.learner.learn(audio, words)
                    if adaptation is not None:
                        self.recogniser.adapt(adaptation)
                except (RuntimeError, OSError, AdaptationError) as exc:  # the decoder, the disk
                    self.learner, self.learning_error = None, f"stopped learning the speaker's voice: {exc}"
                    self._to_learn.clear()

    def _after_spotted_stop(
        self, hypothesis: Hypothesis, stopped: CommandHandle, *, source: str, heard: dict[str, Any]
    ) -> CommandHandle:
        """The spotter braked; ask back a command the recogniser heard instead of the stop.

        When the recogniser hears the stop too, or nothing the parser reads as a command it
        would run or ask about (a refused one is not asked back), the stop is all there is.
        When it hears a command without a stop (the spotter took "kick the ball" for
        "halt"), the robot stays braked and asks "I stopped. Did you say …?": yes runs it, so a
        command mistaken for a stop is not lost, and nothing runs without that yes.
        """
        if says_stop(hypothesis) or not hypothesis.text:
            return stopped
        if self.probe(hypothesis.text).status not in ("ok", "clarify"):  # a refusal is not worth a yes
            return stopped
        self.pending = hypothesis
        self._pending_audio = None  # braked on a stop: not learnt from, whatever the answer
        return self.executive.record_unparsed(
            hypothesis.text, source=source, status="clarify", message=f"I stopped. Did you say {hypothesis.text!r}?", heard=heard
        )  # fmt: skip

    def save_learnt(self, path: str | Path) -> int:
        """Save what was learnt of the speaker as an adaptation file; return from how many utterances.

        0, and nothing written, when it has not adapted yet (or decodes with an enrollment file).

        Raises:
            OSError: The file cannot be written.
        """
        adaptation = self.recogniser.adaptation
        if self.learner is None or self.learner.adaptations == 0 or adaptation is None:
            return 0
        adaptation.save(path)
        return adaptation.utterances

    def close(self) -> None:
        """Remove the recogniser's language models and adapted acoustic models."""
        with self._decoding:
            self.recogniser.close()

    def probe(self, text: str) -> ParseResult:
        """Parse ``text`` as the executive's parser would now, changing nothing.

        A copy of the parser with the executive's policy and a copy of its conversation
        (mentions, a pending question), on a copy of the scene
        (:meth:`~executive.runtime.Executive.probe_parser`). While an utterance is decoded,
        every text is parsed in the scene and conversation as they were when it began: one copy
        of the live scene per utterance, taken between ticks.
        """
        base = self._probing if self._probing is not None else self.executive.probe_parser()
        probe = copy.copy(base)
        probe.scene = base.scene.copy()
        probe.discourse = base.discourse.copy()
        return probe.parse(text)

    def answer(self, text: str, *, source: str, heard: dict[str, Any] | None = None) -> CommandHandle | None:
        """Answer a pending "Did you say …?"; ``None`` when nothing is pending or ``text`` is no answer.

        Yes submits what was heard; no drops it. Anything else forgets the question, and the
        caller takes ``text`` as a new command.
        """
        pending, audio = self.pending, self._pending_audio
        if pending is None:
            return None
        self.pending = self._pending_audio = None
        said = reply(text)
        if said in YES:
            if audio is not None:  # learnt from with the next utterance (on the decoding thread)
                self._learn_later(audio, pending.heard)
            return self.executive.submit(
                pending.text, source=source, heard={"confirmed": said, **self._heard(pending)}
            )
        if said in NO:
            return self.executive.record_unparsed(
                text, source=source, status="succeeded", message=f"not acted on: {pending.text!r}; please say it again", heard=heard
            )  # fmt: skip
        return None

    def _heard(self, hypothesis: Hypothesis, audio: Samples | None = None, **extra: Any) -> dict[str, Any]:
        """The fields ``/language/command`` records for a spoken command, and its ``/audio``."""
        heard: dict[str, Any] = {
            "hypothesis": {**hypothesis.to_dict(), **extra},
            "confidence": round(hypothesis.confidence, 4),
        }
        if audio is not None:
            self._record_audio(audio)
            heard["audio"] = {"topic": "/audio", "duration": round(len(audio) / RATE, 3), "sample_rate": RATE}
        return heard

    def _record_audio(self, audio: Samples) -> None:
        ex = self.executive
        recorder = ex.recorder
        if recorder is None:
            return
        now = ex.clock.now()
        sec, nsec = divmod(recorder.epoch_for(now) + round(now * 1e9), 1_000_000_000)
        recorder.write(
            "/audio",
            {
                "timestamp": {"sec": sec, "nsec": nsec},
                "data": base64.b64encode(np.asarray(audio, dtype="<i2").tobytes()).decode("ascii"),
                "format": "pcm-s16",
                "sample_rate": RATE,
                "number_of_channels": 1,
            },
            now,
        )


def parse_audio(
    path: str, parser: CommandParser, *, config: RecogniserConfig | None = None
) -> tuple[ParseResult, Hypothesis]:
    """Hear a WAV file and parse what was said, as ``saytree parse --audio`` shows it.

    A "stop" the spotter hears is a stop; a hypothesis that is not sure is not parsed but
    asked back (status ``clarify``, reason "Did you say …?").

    Raises:
        AudioError: The file cannot be read or converted.
        RecogniserUnavailableError: The recogniser is not installed.
    """
    from executive.language import ParseResult
    from executive.voice.audio import read_wav

    audio = read_wav(path)
    spots = StopSpotter().hear(audio)
    if spots:
        return parser.parse("stop"), Hypothesis(
            text="stop", confidence=1.0, duration=len(audio) / RATE, sure=True
        )
    recogniser = Recogniser(parser.scene, config=config, policy=parser.policy)
    try:
        hypothesis = recogniser.recognise(audio)
    finally:
        recogniser.close()
    if not hypothesis.text:
        return ParseResult(text="", status="unsupported", reason="I heard nothing I understood."), hypothesis
    if not hypothesis.sure and not says_stop(hypothesis):  # a stop is never asked back
        question = f"Did you say {hypothesis.text!r}?"
        return ParseResult(text=hypothesis.text, status="clarify", reason=question), hypothesis
    return parser.parse(hypothesis.text), hypothesis


def save_learnt(voice: VoiceCommands | None, path: str | Path) -> str:
    """Save what a voice layer learnt of its speaker to ``path``; return the line that says so.

    Raises:
        AdaptationError: The file cannot be written.
    """
    try:
        learnt = voice.save_learnt(path) if voice is not None else 0
    except OSError as exc:
        raise AdaptationError(str(path), f"cannot be written ({exc.strerror or exc})") from None
    if learnt == 0:
        return f"nothing learnt of the speaker's voice yet: {path} not written"
    return (
        f"learnt the speaker's voice from {learnt} utterances: saved {path} (use it with --adaptation {path})"
    )


STOP_WORDS: Final = frozenset(["stop", "halt", "freeze"])


def says_stop(hypothesis: Hypothesis) -> bool:
    """Whether what was heard says stop (acted on at any confidence: braking is the safe side)."""
    return any(word.text in STOP_WORDS for word in hypothesis.words)
