"""Speech to text with PocketSphinx, constrained to the scene's commands, with per-word confidence.

The recogniser decodes 16 kHz mono samples against the trigram model of
:mod:`executive.voice.grammar` (the parser's words and the scene's), using the US-English acoustic
model and dictionary that ship inside the ``pocketsphinx`` wheel. Every hypothesised word carries
its posterior probability from the decoder's lattice; the utterance's confidence is their mean,
or a number word's posterior when that is lower (:func:`utterance_confidence`).
(The lowest of them would seem the safer measure, but a correct hypothesis often holds one weak
function word; on held-out commands the mean separates right from wrong hypotheses better, see
``benchmarks/bench_voice.py --calibrate``.)
The decoder's best path is kept when the parser reads it as a command in the scene (``ok``,
``clarify`` when it asks which thing was meant, or ``rejected`` by the safety policy); otherwise
the N-best list is searched for the
best-scoring hypothesis that does parse (:meth:`Recogniser.recognise`), its confidence taken
from the best path's posteriors where the two agree and, where they differ, from the mass the
best path leaves over, shared out by the N-best list.
A hypothesis is acted on when it is sure (:func:`acts_on`): its confidence reaches the threshold
(a higher one for a model adapted to its speaker, :mod:`executive.voice.adapt`),
or the N-best list agrees on what it means (the share of the list whose parse gives its steps,
:attr:`Hypothesis.agreement`), so the N-best list is read for every utterance.
Before decoding, the speaker's vocal tract length is normalised from their pitch
(:func:`vocal_tract_warp`): the acoustic model fits men's voices best, and a higher voice's
formants are scaled down to theirs.
Spoken numbers before a unit become digits ("forty five degrees" -> "45 degrees"), as a person
would type them.
"""

from __future__ import annotations

import difflib
import functools
import re
import shutil
import tempfile
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from executive.safety import SafetyPolicy
from executive.voice.adapt import Adaptation, acoustic_model
from executive.voice.audio import RATE, Samples, estimate_snr, fundamental, suppress_noise
from executive.voice.grammar import DISCOUNT, NO, YES, CommandLanguage, answer_language, language_for, reply
from executive.voice.pronounce import lookup, pronounce, write_dictionary
from primitives.world import Scene

if TYPE_CHECKING:
    from executive.language.result import ParseResult

# Parser statuses of a text read as a command: done as said, asked about ("which cup?"), or
# refused by the safety policy. A best path the parser only asks about is kept: the question is
# the person's to answer, and an N-best alternative that names one thing would answer it for
# them. A refused one is kept too: an alternative the policy allows ("pick up the cup" for a
# refused "pick up the knife") would be the robot talking itself into something nobody said.
UNDERSTOOD: Final = frozenset(["ok", "clarify", "rejected"])
FRAME_RATE: Final = 100  # [frames/s] the decoder's feature frames
FILLER_WORDS: Final = frozenset(["<s>", "</s>", "<sil>", "[NOISE]", "[SPEECH]", "++NOISE++"])
UNITS: Final = frozenset(
    ["meter", "meters", "metre", "metres", "centimeter", "centimeters", "centimetre", "centimetres",
     "step", "steps", "foot", "feet", "degree", "degrees", "second", "seconds", "minute", "minutes",
     "times"]
)  # fmt: skip
_UNIT_NUMBERS: Final[dict[str, int]] = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14,
    "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19,
}  # fmt: skip
# Vocal tract length normalisation. Formants scale with the vocal tract, about as pitch to the
# power 0.3 across speakers: Peterson and Barney's (1952) women's formants average 1.17 times the
# men's, at 1.69 times their pitch (223 against 132 Hz), and ln 1.17 / ln 1.69 = 0.30.
WARP_EXPONENT: Final = 0.30
WARP_LIMIT: Final = 1.25  # the largest scaling applied (a child's voice is not scaled further)
_TENS: Final[dict[str, int]] = {
    "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70,
    "eighty": 80, "ninety": 90,
}  # fmt: skip


@dataclass(frozen=True, kw_only=True)
class RecogniserConfig:
    """How the recogniser decodes and how sure it must be.

    Attributes:
        threshold: Lowest confidence (word posterior, 0..1) acted on without asking "Did you
            say …?".
        agreement: A hypothesis below the threshold is still acted on when at least this share
            of the N-best list means the same command (its parse gives the same steps: the words
            the list disputes do not change what the robot would do) and its confidence is at
            least ``agreement_floor``. None: the threshold alone decides.
        agreement_floor: The lowest confidence the agreement can act on.
        sentences: Training sentences generated per scene for the language model.
        beam: The decoder's beam (smaller is faster and less accurate).
        topn: Gaussians of each mixture the acoustic model scores per frame (more: slower, and
            steadier in noise).
        noise_floor: Level of a faint white noise added to every utterance [dBFS]. Digital
            silence (a synthetic voice, a gated microphone) starves the front end's noise
            estimate and the decoder drops words; a real room always has this much noise.
        denoise_below: Utterances whose estimated SNR is below this are cleaned of stationary
            noise (:func:`~executive.voice.audio.suppress_noise`) before decoding.
        margin: Silence put before and after each utterance [s]. The acoustic model expects
            silence around speech; a recording cut at its first word (a synthesiser's, a file
            trimmed to the speech) loses that word otherwise. Word times stay the utterance's.
        language_weight: Weight of the language model against the acoustic model.
        discount: The language model's back-off share (:meth:`CommandLanguage.arpa`).
        nbest: How many N-best hypotheses are read: for one the parser accepts when the best
            path does not parse, and for the agreement (0: the best path only, never agreed on).
        pitch_reference: The pitch [Hz] at and below which a voice's frequencies are taken as
            they are; a higher voice's are scaled down by :func:`vocal_tract_warp`. None: no
            normalisation.
        adaptation: A speaker adaptation file (``saytree enroll``;
            :class:`~executive.voice.adapt.Adaptation`) the acoustic model is adapted with;
            None: the model as it ships.
        adapted_threshold: ``threshold`` for a model adapted to its speaker, whose word
            posteriors are sharper (:meth:`adapted`).
        adapted_agreement_floor: ``agreement_floor`` for an adapted model.
        learn_every: The voice layer (:class:`~executive.voice.commands.VoiceCommands`) adapts
            the recogniser to its speaker after every this many utterances it acted on surely
            or was told yes to, their words as heard taken as what was said; None: it never
            does. Not when ``adaptation`` names a file: that enrollment is kept as it is.
        learn_from: The latest this many of those utterances are learnt from.
    """

    threshold: float = 0.85  # chosen on held-out commands: bench_voice.py --calibrate
    # Chosen on heldout.yaml and the second spoken set (bench_voice.py --calibrate, its
    # agreement_sweep). On heldout.yaml the threshold alone acts on 16.3 % of clean utterances
    # rightly and 0.42 % wrongly; with the agreement, 19.2 % and 0.83 % (none wrongly at 10 dB).
    # A floor of 0.5 acted on 1.63 % of the spoken set wrongly at 10 dB, where the parser read past
    # the noise's words the same way in every entry ("wait here for to read"); an agreement of
    # 0.8 acts on 21.3 % rightly and 0.83 % wrongly of heldout.yaml, not measured on the spoken set.
    agreement: float | None = 0.9
    agreement_floor: float = 0.7
    noise_floor: float | None = -50.0  # [dBFS] white noise mixed in before decoding; None: none
    denoise_below: float = 25.0  # [dB] estimated SNR under which noise is suppressed first
    # The second spoken set, enrolled (bench_voice.py --enroll 30): 0.1 s heard 96.1 % clean and
    # 82.0 % at 10 dB as typed, 0.25 s 96.7 % and 83.3 %, 0.5 s the same as 0.25 s.
    margin: float = 0.25
    sentences: int = 12000
    beam: float = 1e-60
    # The model's default. 8 heard 37.5 % rather than 32.9 % of held-out commands at 10 dB (clean
    # the same; bench_voice.py --calibrate --topn 8), but heard the lesson's "grab the knife
    # quickly" as "grab the white quickly" in all three of the demo's renderings, where 4 hears it
    # in the third.
    topn: int = 4
    language_weight: float = 6.5
    nbest: int = 20
    discount: float = DISCOUNT
    # A deep man's voice: the model fits men's voices as they are (held-out commands: the male
    # voice scaled by 1/0.93 or 1/1.08 heard 0.8 and 5.8 points fewer as typed), and a woman's
    # scaled by (pitch / 120 Hz)^0.3 heard 10.8 points more (60.0 -> 70.8 %, bench_voice.py).
    pitch_reference: float | None = 120.0
    adaptation: str | Path | None = None
    # An adapted model hears more as typed, and its posteriors are sharper: at the shipped 0.85 it
    # acted on 3.3 % of heldout.yaml wrongly (clean; 30 prompts a voice, bench_voice.py --calibrate
    # --enroll 30). 0.92 and 0.8 acted on 0.83 % of it wrongly, none of the second spoken set, but
    # on 1.25 % and 1.87 % of commands.yaml and the fourth spoken set: the threshold is the lowest
    # at which neither calibration set was acted on wrongly, clean or at 10 dB (0.95, with the
    # lowest such floor, 0.8). It acts on 17.1 % of heldout.yaml and 30.4 % of the spoken set
    # rightly, clean (5.4 % and 5.2 % at 10 dB).
    adapted_threshold: float = 0.95
    adapted_agreement_floor: float = 0.8
    learn_every: int | None = 10
    learn_from: int = 60

    def adapted(self) -> RecogniserConfig:
        """The settings by which an adapted model's hypotheses are acted on (its thresholds)."""
        return replace(self, threshold=self.adapted_threshold, agreement_floor=self.adapted_agreement_floor)


@dataclass(frozen=True, kw_only=True)
class Word:
    """One recognised word.

    Attributes:
        text: The word.
        start: Where it starts in the utterance [s].
        end: Where it ends [s].
        confidence: Its posterior probability (0..1).
        acoustic: Its acoustic score (log, per the decoder's log base).
    """

    text: str
    start: float
    end: float
    confidence: float
    acoustic: float

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON form."""
        return {
            "word": self.text,
            "start": round(self.start, 3),
            "end": round(self.end, 3),
            "confidence": round(self.confidence, 4),
            "acoustic": round(self.acoustic, 2),
        }


@dataclass(frozen=True, kw_only=True)
class Hypothesis:
    """What the recogniser heard.

    Attributes:
        text: The command as a person would type it (spoken numbers as digits); empty when
            nothing was heard.
        words: The recognised words with their scores.
        confidence: The mean word confidence, or a number word's when lower (0 when nothing was
            heard; :func:`utterance_confidence`).
        duration: Length of the audio [s].
        decode_time: Wall-clock time the decoding took [s].
        warp: The frequency scaling the speaker's voice was decoded at (1: as it is;
            :func:`vocal_tract_warp`).
        language: The signature of the scene language it was decoded with.
        rank: Its place in the decoder's N-best list (0: the best path).
        parses: Whether the parser reads it as a command in the scene (``None``: not asked).
        agreement: The share of the decoder's N-best list whose parse means what this one
            means (the same steps; the same answer to a "Did you say …?"); 0 when not asked.
        sure: Whether it is sure enough to act on without asking "Did you say …?": its
            confidence reaches the threshold, or the N-best list agrees on its meaning
            (:class:`RecogniserConfig`).
    """

    text: str
    words: tuple[Word, ...] = ()
    confidence: float = 0.0
    duration: float = 0.0
    decode_time: float = 0.0
    warp: float = 1.0
    language: str = ""
    rank: int = 0
    parses: bool | None = None
    agreement: float = 0.0
    sure: bool = False

    @property
    def heard(self) -> str:
        """The words as recognised, before numbers became digits."""
        return " ".join(w.text for w in self.words)

    def describe(self) -> str:
        """One line for a person: "heard 'go to the kitchen' (confidence 0.70, agreement 0.95)".

        A stop the spotter heard has no words and no N-best list: its confidence alone.
        """
        agreement = f", agreement {self.agreement:.2f}" if self.words else ""
        return f"heard {self.text!r} (confidence {self.confidence:.2f}{agreement})"

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON form (``/language/command``'s hypothesis)."""
        return {
            "text": self.text,
            "confidence": round(self.confidence, 4),
            "words": [w.to_dict() for w in self.words],
            "duration": round(self.duration, 3),
            "warp": self.warp,
            "agreement": round(self.agreement, 4),
            "sure": self.sure,
        }


class Recogniser:
    """Decodes utterances against the current scene's command language.

    Args:
        scene: The scene whose words the recogniser expects; :meth:`use_scene` changes it.
        config: Decoding settings and the confidence threshold.
        policy: The safety policy the commands are checked against (default: the shipped one).

    Attributes:
        model_path: The acoustic model as it ships (inside the ``pocketsphinx`` wheel).
        adaptation: The speaker adaptation decoded with, if any (:meth:`adapt`).

    Raises:
        RecogniserUnavailableError: The ``pocketsphinx`` package is not installed.
        AdaptationError: ``config.adaptation`` names a file that cannot be read.
    """

    def __init__(
        self, scene: Scene, *, config: RecogniserConfig | None = None, policy: SafetyPolicy | None = None
    ) -> None:
        self.config = config if config is not None else RecogniserConfig()
        self.policy = policy if policy is not None else SafetyPolicy.default()
        pocketsphinx = import_pocketsphinx()
        self.model_path = Path(pocketsphinx.get_model_path()) / "en-us" / "en-us"
        adaptation = Adaptation.load(self.config.adaptation) if self.config.adaptation is not None else None
        self._tmp = tempfile.TemporaryDirectory(prefix="saytree-voice-")
        language = language_for(scene, sentences=self.config.sentences, policy=self.policy)
        self._words = Path(self._tmp.name) / "words.dict"
        write_dictionary(language.words, self._words)
        self._adaptations = 0  # adapted models written so far, each in its own directory
        self.adaptation = adaptation
        self._decoder = self._make_decoder(self._model(adaptation))
        self.language: CommandLanguage | None = None
        self._answers: CommandLanguage | None = None  # made the first time an answer is awaited
        self.scene = scene
        self.use_scene(scene)

    def _model(self, adaptation: Adaptation | None) -> Path:
        """The acoustic model to decode with: as it ships, or adapted (written in a new folder)."""
        if adaptation is None:
            return self.model_path
        self._adaptations += 1
        directory = Path(self._tmp.name) / f"model-{self._adaptations}"
        return acoustic_model(self.model_path).write_adapted(adaptation, directory)

    def _make_decoder(self, model: Path) -> Any:
        return import_pocketsphinx().Decoder(
            hmm=str(model),
            lm=None,
            dict=str(self._words),
            beam=self.config.beam,
            topn=self.config.topn,
            lw=self.config.language_weight,
            warp_type="inverse_linear",
            warp_params="1.0",
            loglevel="FATAL",
        )

    def adapt(self, adaptation: Adaptation | None) -> None:
        """Decode from now on with the acoustic model adapted to a speaker (None: as it ships).

        The adapted model is written beside the language models (its means only; about 1 MB)
        and the decoder is rebuilt with it, keeping the scene's language.
        """
        model = self._model(adaptation)
        self._decoder = self._make_decoder(model)
        for old in Path(self._tmp.name).glob("model-*"):  # read by the decoders they were made for
            if old != model:
                shutil.rmtree(old, ignore_errors=True)
        self.adaptation = adaptation
        language, self.language, self._answers = self.language, None, None
        if language is not None:
            self.use_scene(self.scene)

    def use_scene(self, scene: Scene) -> bool:
        """Switch to the scene's language model; return whether it changed.

        Called before each utterance, it regenerates the model only when the scene's words
        changed (a new scene, new names, a new vision context).
        """
        self.scene = scene
        language = language_for(scene, sentences=self.config.sentences, policy=self.policy)
        if self.language is not None and language.signature == self.language.signature:
            return False
        self._load(language)
        self._decoder.activate_search(language.signature)
        self.language = language
        self._answers = None
        return True

    def _load(self, language: CommandLanguage) -> None:
        """Give the decoder a language's words and its model, as a search named by its signature."""
        self._add_words(language.words)
        path = Path(self._tmp.name) / f"{language.signature}.arpa"
        path.write_text(language.arpa(self.config.discount), encoding="utf-8")
        self._decoder.add_lm_file(language.signature, str(path))

    def _add_words(self, words: Iterable[str]) -> None:
        """Give the decoder a pronunciation of each word its dictionary lacks."""
        decoder = self._decoder
        unknown = sorted({w for w in words if decoder.lookup_word(w) is None})
        for i, word in enumerate(unknown):  # the last one applies them all
            decoder.add_word(word, pronounce(word, lookup), i == len(unknown) - 1)

    def _search(self, answers: bool) -> CommandLanguage:
        """Make the decoder listen for commands, or for commands and yes-or-no answers."""
        assert self.language is not None  # set in __init__
        language = self.language
        if answers:
            if self._answers is None:
                self._answers = answer_language(language)
                self._load(self._answers)
            language = self._answers
        self._decoder.activate_search(language.signature)
        return language

    def recognise(
        self,
        samples: Samples,
        *,
        accept: Callable[[str], bool] | None = None,
        answers: bool = False,
        parse: Callable[[str], ParseResult] | None = None,
    ) -> Hypothesis:
        """Decode one utterance (16 kHz mono 16-bit samples).

        Args:
            samples: The utterance.
            answers: A "Did you say …?" waits: expect a yes or a no as much as any command
                (:func:`~executive.voice.grammar.answer_language`).
            accept: Whether a text is a command here; by default whether ``parse`` reads it as
                ``ok``, ``clarify`` or ``rejected`` (:data:`UNDERSTOOD`), or, while an answer
                is awaited, it is a yes or a no. When the best path is not accepted, the first
                accepted hypothesis of the N-best list (by score) is returned instead; when none
                is, the best path, with ``parses`` false.
            parse: How a text parses here, for ``accept`` and for the N-best agreement
                (:attr:`Hypothesis.agreement`); each text is parsed once per utterance. By default
                a fresh parser on a copy of the scene; the executive's voice layer passes its
                own, which knows the conversation ("put it on the sofa": what "it" is).
        """
        begin = time.perf_counter()
        language = self._search(answers)
        decoder = self._decoder
        audio, warp = self._prepare(samples)
        decoder.start_utt()
        decoder.process_raw(audio.tobytes(), full_utt=True)
        decoder.end_utt()
        words = tuple(
            Word(
                text=plain_word(seg.word),
                start=max(0.0, seg.start_frame / FRAME_RATE - self.config.margin),
                end=max(0.0, (seg.end_frame + 1) / FRAME_RATE - self.config.margin),
                confidence=float(min(1.0, max(0.0, seg.prob))),
                acoustic=float(np.log(max(seg.ascore, 1e-300))),
            )
            for seg in decoder.seg()
            if seg.word not in FILLER_WORDS
        )
        text = digits(" ".join(w.text for w in words))
        best = Hypothesis(
            text=text,
            words=words,
            confidence=utterance_confidence(words),
            duration=len(samples) / RATE,
            warp=warp,
            language=language.signature,
        )
        if words and self.config.nbest > 0:
            nbest = _NBest(self._decoder, self.config.nbest)
            parsed = functools.lru_cache(maxsize=None)(parse or self._parse)  # each text once
            accepts = accept or (lambda text: self._understood(text, parsed, answers))
            best = self._rescore(best, accepts, nbest)
            best = _number_agreement(best, nbest)
            best = replace(best, agreement=self._agreement(best, nbest, parsed))
        deciding = self.config if self.adaptation is None else self.config.adapted()
        sure = bool(best.text) and acts_on(best.confidence, best.agreement, deciding)
        return replace(best, sure=sure, decode_time=time.perf_counter() - begin)

    def _prepare(self, samples: Samples) -> tuple[Samples, float]:
        """The audio as decoded, and its warp.

        Noise is suppressed when the utterance is noisy, ``config.margin`` of silence is put
        before and after it, and the noise floor is added. The decoder's front end is set to the
        speaker's vocal tract warp.
        """
        decoder = self._decoder
        audio = np.asarray(samples, dtype=np.int16)
        if estimate_snr(audio) < self.config.denoise_below:
            audio = suppress_noise(audio)
        warp = vocal_tract_warp(fundamental(audio), self.config.pitch_reference)
        if warp != float(decoder.config["warp_params"]):
            decoder_config = decoder.config
            decoder_config["warp_params"] = str(warp)
            decoder.reinit_feat(decoder_config)
        if self.config.margin > 0:
            margin = np.zeros(round(self.config.margin * RATE), dtype=np.int16)
            audio = np.concatenate([margin, audio, margin])
        if self.config.noise_floor is not None:
            level = 32768.0 * 10.0 ** (self.config.noise_floor / 20.0)
            noise = np.random.default_rng(len(audio)).normal(0.0, level, len(audio))
            audio = np.clip(np.round(audio + noise), -32768, 32767).astype(np.int16)
        return audio, warp

    def align(self, samples: Samples, text: str) -> tuple[Samples, float, list[tuple[str, int, int]]]:
        """Force-align an utterance to the words said: (the audio as decoded, its warp, phones).

        Each phone is (base phone, first frame, frames). Words the dictionary lacks get a
        pronunciation first (:func:`~executive.voice.pronounce.pronounce`). No phones when
        the audio does not align to the words.
        """
        decoder = self._decoder
        words = re.sub(r"[^a-z' ]", " ", text.lower()).split()
        self._add_words(words)
        audio, warp = self._prepare(samples)
        phones: list[tuple[str, int, int]] = []
        try:
            decoder.set_align_text(" ".join(words))
            for second in (False, True):  # words first, then their phones
                if second:
                    decoder.set_alignment()
                decoder.start_utt()
                decoder.process_raw(audio.tobytes(), full_utt=True)
                decoder.end_utt()
            alignment = decoder.get_alignment()
            if alignment is not None:
                phones = [(p.name.split()[0], p.start, p.duration) for p in alignment.phones()]
        except RuntimeError:  # no path through the words reaches the end of the audio
            phones = []
        finally:
            if self.language is not None:
                decoder.activate_search(self.language.signature)
        return audio, warp, phones

    def _agreement(self, chosen: Hypothesis, nbest: _NBest, parse: Callable[[str], ParseResult]) -> float:
        """The share of the N-best list whose parse gives the chosen hypothesis's steps.

        Only a text the robot would act on can be agreed on: a yes or a no, or a parse that is
        ``ok`` with steps. Texts the parser asks about, refuses or cannot read all have no steps,
        and "agree" however different they are ("the red one" and "the blue one" to a parser
        that does not know the question): their agreement is 0.
        """
        if not nbest.entries:
            return 0.0
        meanings: dict[str, object] = {}

        def meaning(text: str) -> object:
            if text not in meanings:
                said = reply(text)
                if said in YES or said in NO:
                    meanings[text] = said in YES
                else:
                    result = parse(text)
                    steps = [step.to_dict() for step in result.steps]
                    meanings[text] = (result.replace, steps) if result.ok and steps else None
            return meanings[text]

        said = meaning(chosen.text)
        if said is None:
            return 0.0
        agreeing = sum(meaning(digits(" ".join(entry))) == said for _, entry in nbest.entries)
        return agreeing / len(nbest.entries)

    def _parse(self, text: str) -> ParseResult:
        """The text parsed by a fresh parser, with the recogniser's policy, on a copy of the scene."""
        from executive.language import CommandParser

        return CommandParser(self.scene.copy(), policy=self.policy).parse(text)

    @staticmethod
    def _understood(text: str, parse: Callable[[str], ParseResult], answers: bool) -> bool:
        """Whether a text is a command here, or, while an answer is awaited, a yes or a no."""
        return (answers and reply(text) in YES | NO) or parse(text).status in UNDERSTOOD

    def _rescore(self, best: Hypothesis, accept: Callable[[str], bool], nbest: _NBest) -> Hypothesis:
        """The best path if the parser accepts it, else the best accepted N-best hypothesis."""
        if accept(best.text):
            return replace(best, parses=True)
        seen = {best.heard}
        ranked: list[tuple[float, int, str]] = []
        entries = [entry for _, entry in nbest.entries]  # every entry, the same words twice when they are
        for rank, (score, entry) in enumerate(nbest.entries, start=1):
            heard = " ".join(entry)
            if heard and heard not in seen:
                seen.add(heard)
                ranked.append((-score, rank, heard))
        for _, rank, heard in sorted(ranked):
            text = digits(heard)
            if text != best.text and accept(text):
                words = _realign(best.words, heard.split(), entries)
                return replace(
                    best, text=text, words=words, confidence=utterance_confidence(words),
                    rank=rank, parses=True,
                )  # fmt: skip
        return replace(best, parses=False)

    def close(self) -> None:
        """Remove the language model files and adapted models."""
        self._tmp.cleanup()


class _NBest:
    """The decoder's N-best list for the last utterance, searched once, when first asked for."""

    def __init__(self, decoder: Any, count: int) -> None:
        self._decoder, self._count = decoder, count
        self._entries: list[tuple[float, list[str]]] | None = None

    @property
    def entries(self) -> list[tuple[float, list[str]]]:
        """(score, words without fillers) of each entry, best first."""
        if self._entries is None:
            self._entries = []
            for _, nbest in zip(range(self._count), self._decoder.nbest(), strict=False):
                if nbest is None:  # the decoder's N-best search can come back empty-handed
                    break
                words = [plain_word(w) for w in nbest.hypstr.split() if w not in FILLER_WORDS]
                self._entries.append((float(nbest.score), words))
        return self._entries


def _number_agreement(chosen: Hypothesis, nbest: _NBest) -> Hypothesis:
    """A number is only as sure as the N-best list agrees on it.

    The lattice's posterior for a number word can be near 1 while the next hypothesis says
    another number in the same words: "rotate clockwise ninety degrees" heard as "twenty" at
    0.99, "ninety" second. Among the N-best hypotheses that say the same words around their
    numbers, the share that says the chosen numbers caps each number word's confidence, so a
    command whose number the list disputes is asked back.
    """
    said = chosen.heard.split()
    if not any(w in NUMBER_WORDS for w in said):
        return chosen
    frame, numbers = _number_slots(said)
    agree = differ = 0
    for _, entry in nbest.entries:
        other = _number_slots(entry)
        if other[0] == frame:
            agree += other[1] == numbers
            differ += other[1] != numbers
    if differ == 0:
        return chosen
    share = agree / (agree + differ)
    words = tuple(
        replace(w, confidence=min(w.confidence, share)) if w.text in NUMBER_WORDS else w for w in chosen.words
    )
    return replace(chosen, words=words, confidence=utterance_confidence(words))


def acts_on(confidence: float, agreement: float, config: RecogniserConfig) -> bool:
    """Whether a hypothesis is sure enough to act on without asking "Did you say …?".

    Its confidence reaches the threshold, or the N-best list means the same command (at least
    ``config.agreement`` of it) and its confidence reaches ``config.agreement_floor``.
    """
    if confidence >= config.threshold:
        return True
    return (
        config.agreement is not None
        and agreement >= config.agreement
        and confidence >= config.agreement_floor
    )


def vocal_tract_warp(pitch: float | None, reference: float | None) -> float:
    """The factor a voice's frequencies are divided by before decoding (1: taken as they are).

    ``(pitch / reference) ** WARP_EXPONENT`` for a voice higher than the reference, at most
    :data:`WARP_LIMIT`, to two decimals (so that the decoder's front end is rebuilt only when the
    speaker changes); 1 when the pitch is unknown or there is no reference.
    """
    if pitch is None or reference is None or pitch <= reference:
        return 1.0
    return round(min(WARP_LIMIT, float((pitch / reference) ** WARP_EXPONENT)), 2)


NUMBER_WORDS: Final = frozenset([*_UNIT_NUMBERS, *_TENS, "hundred", "point", "half"])


def utterance_confidence(words: Sequence[Word]) -> float:
    """How sure the recogniser is of an utterance: the mean word posterior, or a number's when lower.

    A number sets how far the robot drives or turns, or how long it waits, and a wrong one is
    heard as confidently as the words around it ("rotate clockwise ninety degrees" heard as
    "twenty", 0.52, in an utterance of 0.86): so every number word must itself reach the
    threshold. 0 when nothing was heard.
    """
    if not words:
        return 0.0
    mean = float(np.mean([w.confidence for w in words]))
    return min([mean, *(w.confidence for w in words if w.text in NUMBER_WORDS)])


def _number_slots(words: Sequence[str]) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The words with each run of number words as one slot, and the runs: ("turn", "#", "degrees")."""
    frame: list[str] = []
    numbers: list[str] = []
    for word in words:
        if word not in NUMBER_WORDS:
            frame.append(word)
        elif frame and frame[-1] == "#":
            numbers[-1] += f" {word}"
        else:
            frame.append("#")
            numbers.append(word)
    return tuple(frame), tuple(numbers)


def _matched(a: Sequence[str], b: Sequence[str]) -> set[int]:
    """Indices of ``a`` whose word ``b`` has in the same place (longest matching blocks)."""
    matcher = difflib.SequenceMatcher(a=a, b=b, autojunk=False)
    return {i for block in matcher.get_matching_blocks() for i in range(block.a, block.a + block.size)}


def _realign(best: tuple[Word, ...], other: list[str], entries: list[list[str]]) -> tuple[Word, ...]:
    """Scores for another hypothesis's words from the best path's and the N-best list.

    A word both say keeps the best path's posterior. A word the best path does not have gets
    the probability mass the best path's words in its place leave over (1 - their lowest
    posterior), shared out by the N-best list: times the share of the entries that differ from
    the best path there which say this word. Times are interpolated across the words it replaces.
    """
    said = [w.text for w in best]
    with_best = [_matched(said, e) for e in entries]
    with_other = [_matched(other, e) for e in entries]
    out: list[Word] = []
    matcher = difflib.SequenceMatcher(a=said, b=other, autojunk=False)
    for tag, a0, a1, b0, b1 in matcher.get_opcodes():
        if tag == "equal":
            out += best[a0:a1]
            continue
        if b1 == b0:
            continue  # words the best path has and the other does not
        replaced = best[a0:a1] or best[max(0, a0 - 1) : a0 + 1]
        spare = 1.0 - min(w.confidence for w in replaced)
        differ = (
            [k for k in range(len(entries)) if not set(range(a0, a1)) <= with_best[k]]
            if a1 > a0
            else list(range(len(entries)))
        )
        start, end = replaced[0].start, replaced[-1].end
        if a1 == a0:  # an insertion: squeezed between its neighbours
            start = best[a0 - 1].end if a0 > 0 else best[0].start
            end = best[a0].start if a0 < len(best) else best[-1].end
        span = max(end - start, 0.01 * (b1 - b0)) / (b1 - b0)
        for k, word in enumerate(other[b0:b1]):
            share = sum(b0 + k in with_other[e] for e in differ) / max(1, len(differ))
            out.append(
                Word(text=word, start=start + k * span, end=start + (k + 1) * span, confidence=spare * share, acoustic=0.0)
            )  # fmt: skip
    return tuple(out)


@dataclass
class _Number:
    value: int = 0
    words: list[str] = field(default_factory=list)


def digits(text: str) -> str:
    """Write numbers said before a unit as digits: "turn forty five degrees" -> "turn 45 degrees".

    Elsewhere number words stay words ("the second one", "bring me one cup").
    """
    words = text.split()
    out: list[str] = []
    i = 0
    while i < len(words):
        value, used = _read_number(words, i)
        if used and i + used < len(words) and words[i + used] in UNITS:
            out.append(value)
            i += used
        else:
            out.append(words[i])
            i += 1
    return " ".join(out)


def _read_number(words: list[str], i: int) -> tuple[str, int]:
    """Read a spoken number at ``words[i]``: its digits and how many words it took (0: none)."""
    total, used = 0, 0
    current = None
    while i + used < len(words):
        word = words[i + used]
        if word in _UNIT_NUMBERS and (
            current is None or (current % 10 == 0 and current % 100 != 0 and _UNIT_NUMBERS[word] < 10)
        ):
            current = (current or 0) + _UNIT_NUMBERS[word]
        elif word in _TENS and (current is None or current % 100 == 0):
            current = (current or 0) + _TENS[word]
        elif word == "hundred" and current is not None and current < 10:
            current *= 100
        elif word == "and" and current is not None and current % 100 == 0 and current >= 100:
            pass
        else:
            break
        used += 1
    if current is None:
        return "", 0
    if words[i + used - 1] == "and":
        used -= 1
    total = current
    if i + used + 1 < len(words) and words[i + used] == "point" and words[i + used + 1] in _UNIT_NUMBERS:
        return f"{total}.{_UNIT_NUMBERS[words[i + used + 1]]}", used + 2
    return str(total), used  # fmt: skip


def plain_word(word: str) -> str:
    """The word without the dictionary's alternate-pronunciation suffix: "the(2)" -> "the"."""
    return word.split("(", 1)[0]


class RecogniserUnavailableError(ImportError):
    """The recogniser's package is not installed."""


def import_pocketsphinx() -> Any:
    """Import ``pocketsphinx`` or say how to install it.

    Raises:
        RecogniserUnavailableError: It is not installed.
    """
    try:
        import pocketsphinx  # type: ignore[import-untyped]
    except ImportError:
        raise RecogniserUnavailableError(
            "spoken commands need the recogniser: pip install 'saytree[voice]' (pocketsphinx)"
        ) from None
    return pocketsphinx
