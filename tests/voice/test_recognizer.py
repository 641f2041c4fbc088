"""The recogniser hears the scene's commands: same steps as typed, with per-word scores."""

from __future__ import annotations

import shutil
from typing import Any

import numpy as np
import pytest

from executive.language import CommandParser
from executive.voice.audio import add_noise
from primitives.world import Scene
from tests.voice.conftest import Say, needs_speech

pytestmark = needs_speech


def steps(scene: str, text: str) -> tuple[str, list[dict[str, Any]]]:
    result = CommandParser(Scene.builtin(scene)).parse(text)
    return result.status, [s.to_dict() for s in result.steps]


@pytest.mark.parametrize(
    ("scene", "text"),
    [
        ("home", "Go to the kitchen"),
        ("home", "Pick up the red cup"),
        ("home", "Say hello to everyone"),
        ("home", "turn left 45 degrees"),
        ("home", "follow alice"),
        ("home", "where is the book"),
        ("office", "go to the break room"),
    ],
)
def test_commands_are_heard_as_typed(say: Say, recognisers: Any, scene: str, text: str) -> None:
    hypothesis = recognisers(scene).recognise(say(text))
    assert steps(scene, hypothesis.text) == steps(scene, text), hypothesis.text


def test_words_carry_their_scores(say: Say, recognisers: Any) -> None:
    hypothesis = recognisers("home").recognise(say("pick up the red cup"))
    assert hypothesis.words
    for word in hypothesis.words:
        assert 0.0 <= word.confidence <= 1.0
        assert 0.0 <= word.start < word.end <= hypothesis.duration + 0.05
    starts = [w.start for w in hypothesis.words]
    assert starts == sorted(starts)
    assert hypothesis.confidence == pytest.approx(
        sum(w.confidence for w in hypothesis.words) / len(hypothesis.words)
    )
    assert hypothesis.decode_time > 0.0  # measured (its speed is the benchmark's business)
    record = hypothesis.to_dict()
    assert record["text"] == hypothesis.text and len(record["words"]) == len(hypothesis.words)


def test_noise_lowers_confidence(say: Say, recognisers: Any) -> None:
    recogniser = recognisers("home")
    clean = recogniser.recognise(say("go to the kitchen"))
    noisy = recogniser.recognise(add_noise(say("go to the kitchen"), 0.0, seed=2))
    assert noisy.confidence < clean.confidence


def test_scene_change_regenerates_the_model(recognisers: Any) -> None:
    from executive.voice.recognizer import Recogniser

    scene = Scene.builtin("home")
    recogniser = Recogniser(scene)
    assert recogniser.use_scene(scene) is False  # same words: kept
    scene.set_detections([{"label": "toaster", "confidence": 0.9}])
    assert recogniser.use_scene(scene) is True
    assert recogniser.language is not None and "toaster" in recogniser.language.words
    recogniser.close()


def test_a_best_path_that_parses_is_kept(say: Say, recognisers: Any) -> None:
    hypothesis = recognisers("home").recognise(say("go to the kitchen"))
    assert hypothesis.rank == 0 and hypothesis.parses is True


def test_an_unparsed_best_path_gives_way_to_the_next_that_parses(say: Say, recognisers: Any) -> None:
    recogniser = recognisers("home")
    audio = say("pick up the red cup")
    best = recogniser.recognise(audio, accept=lambda text: False)
    assert best.parses is False and best.rank == 0  # nothing accepted: the best path, marked
    other = recogniser.recognise(audio, accept=lambda text: text != best.text)
    assert other.parses is True and other.rank > 0 and other.text != best.text
    assert other.heard.split() == [w.text for w in other.words]
    assert 0.0 <= other.confidence <= 1.0
    assert other.confidence == pytest.approx(sum(w.confidence for w in other.words) / len(other.words))


def test_realigned_words_keep_shared_scores_and_share_out_the_rest() -> None:
    from executive.voice.recognizer import Word, _realign

    best = tuple(
        Word(text=t, start=0.1 * i, end=0.1 * (i + 1), confidence=c, acoustic=0.0)
        for i, (t, c) in enumerate([("keep", 0.2), ("the", 0.9), ("bowl", 0.6)])
    )
    entries = [
        ["keep", "the", "bowl"],
        ["pick", "the", "bowl"],
        ["get", "the", "bowl"],
        ["pick", "the", "bowl"],
    ]
    words = _realign(best, ["pick", "the", "bowl"], entries)
    assert [w.text for w in words] == ["pick", "the", "bowl"]
    assert words[1] is best[1] and words[2] is best[2]
    # "keep" leaves 0.8; of the three entries that say something else there, two say "pick"
    assert words[0].confidence == pytest.approx(0.8 * 2 / 3)
    assert (words[0].start, words[0].end) == (best[0].start, best[0].end)
    inserted = _realign(best, ["keep", "the", "red", "bowl"], entries)
    assert [w.text for w in inserted] == ["keep", "the", "red", "bowl"]
    assert inserted[2].confidence == 0.0  # no entry says it
    assert best[1].end <= inserted[2].start <= best[2].start < inserted[2].end  # between its neighbours


def test_an_empty_n_best_entry_ends_the_search() -> None:
    from executive.voice.recognizer import Hypothesis, Recogniser, RecogniserConfig, Word, _NBest

    class Decoder:
        def nbest(self) -> Any:
            yield None  # what the decoder's N-best search gives when it finds nothing

    recogniser = Recogniser.__new__(Recogniser)
    recogniser.config = RecogniserConfig()
    recogniser._decoder = Decoder()
    word = Word(text="tell", start=0.0, end=0.3, confidence=0.9, acoustic=0.0)
    best = Hypothesis(text="tell", words=(word,), confidence=0.9)
    nbest = _NBest(recogniser._decoder, recogniser.config.nbest)
    heard = recogniser._rescore(best, lambda text: False, nbest)
    assert heard.text == "tell" and heard.parses is False and heard.rank == 0
    assert nbest.entries == []


def test_the_decoder_scores_as_many_gaussians_as_configured() -> None:
    from executive.voice.recognizer import Recogniser, RecogniserConfig

    shipped = Recogniser(Scene.builtin("home"))
    more = Recogniser(Scene.builtin("home"), config=RecogniserConfig(topn=8))
    try:
        assert shipped._decoder.config["topn"] == RecogniserConfig().topn == 4
        assert more._decoder.config["topn"] == 8
    finally:
        shipped.close()
        more.close()


def test_an_unsure_number_makes_the_utterance_unsure() -> None:
    from executive.voice.recognizer import Word, utterance_confidence

    def words(*scored: tuple[str, float]) -> list[Word]:
        return [Word(text=t, start=0.0, end=0.1, confidence=c, acoustic=0.0) for t, c in scored]

    plain = words(("rotate", 0.9), ("clockwise", 1.0), ("right", 0.52), ("now", 1.0))
    assert utterance_confidence(plain) == pytest.approx(0.855)  # the mean: no number in it
    number = words(("rotate", 0.9), ("clockwise", 1.0), ("twenty", 0.52), ("degrees", 1.0))
    assert utterance_confidence(number) == pytest.approx(0.52)
    assert utterance_confidence(words(("forty", 0.99), ("five", 0.97), ("degrees", 1.0))) == pytest.approx(
        0.97
    )
    assert utterance_confidence([]) == 0.0


# A command espeak's woman's voice says that is misheard unscaled with the current language. (Before
# the language had "over to", "off the" and the others, "drop the apple" and "put the red cup down"
# were too; before the recogniser put silence around an utterance (``RecogniserConfig.margin``),
# "bring me the apple", "grab the blue mug" and "bring the notebook to frank" were.)
@pytest.mark.parametrize(("scene", "text"), [("home", "bring me the mug")])
def test_a_high_voice_is_heard_once_normalised(say: Say, scene: str, text: str) -> None:
    """A woman's voice, misheard as it is, is heard as typed once scaled to the model's voices."""
    from executive.voice.recognizer import Recogniser, RecogniserConfig

    audio = say(text, voice="en-us+f2")
    as_it_is = Recogniser(Scene.builtin(scene), config=RecogniserConfig(pitch_reference=None))
    normalised = Recogniser(Scene.builtin(scene))
    try:
        plain, scaled = as_it_is.recognise(audio), normalised.recognise(audio)
    finally:
        as_it_is.close()
        normalised.close()
    assert plain.warp == 1.0 and steps(scene, plain.text) != steps(scene, text), plain.text
    assert scaled.warp > 1.1 and steps(scene, scaled.text) == steps(scene, text), scaled.text
    assert scaled.to_dict()["warp"] == scaled.warp


@pytest.mark.parametrize("voice", ["en-us", "en-us+f2"])
def test_a_command_cut_at_its_first_word_is_heard_with_silence_around_it(say: Say, voice: str) -> None:
    """The synthesiser starts speaking at once: without the margin, "get" is lost ("set a white mug")."""
    from executive.voice.recognizer import Recogniser, RecogniserConfig

    audio = say("get the white mug", voice=voice)
    assert np.abs(audio[:400].astype(np.int32)).max() > 327  # speech within its first 25 ms
    cut = Recogniser(Scene.builtin("office"), config=RecogniserConfig(margin=0.0))
    padded = Recogniser(Scene.builtin("office"))
    try:
        as_cut, heard = cut.recognise(audio), padded.recognise(audio)
    finally:
        cut.close()
        padded.close()
    assert as_cut.rank > 0  # the decoder's best path lost "get" ("set a white mug"); one further down parsed
    assert heard.rank == 0 and heard.words[0].text == "get" and heard.words[0].confidence > 0.6
    assert steps("office", heard.text) == steps("office", "get the white mug"), heard.text
    assert (
        0.0 <= heard.words[0].start < 0.1 and heard.words[-1].end <= heard.duration
    )  # the utterance's times


def test_a_low_voice_is_taken_as_it_is(say: Say, recognisers: Any) -> None:
    hypothesis = recognisers("home").recognise(say("go to the kitchen"))
    assert hypothesis.warp == 1.0
    assert steps("home", hypothesis.text) == steps("home", "go to the kitchen")


@pytest.mark.parametrize(
    ("text", "seed"),
    [("put the apple on the couch", 15), ("follow alice to the kitchen", 9), ("say hello to alice", 1)],
)
def test_noise_is_suppressed_before_decoding(say: Say, text: str, seed: int) -> None:
    """At 10 dB white noise, commands misheard as they are are heard as typed once cleaned."""
    from executive.voice.recognizer import Recogniser, RecogniserConfig

    noisy = add_noise(say(text), 10.0, seed=seed)
    raw = Recogniser(Scene.builtin("home"), config=RecogniserConfig(denoise_below=float("-inf")))
    fresh = Recogniser(Scene.builtin("home"))  # both fresh: the decoder's CMN starts from what it heard last
    try:
        as_it_is, cleaned = raw.recognise(noisy), fresh.recognise(noisy)
    finally:
        raw.close()
        fresh.close()
    assert steps("home", as_it_is.text) != steps("home", text), as_it_is.text
    assert steps("home", cleaned.text) == steps("home", text), cleaned.text


@pytest.mark.skipif(shutil.which("flite") is None, reason="flite voices need flite (apt-get install flite)")
@pytest.mark.parametrize("voice", ["flite:rms", "flite:slt"])
def test_voices_made_from_recorded_speech_are_heard(recognisers: Any, voice: str) -> None:
    """flite's voices, built from recordings of real speakers, a man's and a woman's."""
    from executive.voice.audio import render

    for text in ("go to the kitchen", "pick up the red cup"):
        hypothesis = recognisers("home").recognise(render(text, voice=voice))
        assert steps("home", hypothesis.text) == steps("home", text), hypothesis.text


def test_an_unknown_flite_voice_is_named() -> None:
    from executive.voice.audio import AudioError, render

    if shutil.which("flite") is None:
        with pytest.raises(AudioError, match="flite: not installed"):
            render("hello", voice="flite:rms")
        return
    with pytest.raises(AudioError, match=r"no voice 'nobody'; it has .*rms"):
        render("hello", voice="flite:nobody")


@pytest.mark.parametrize("voice", ["en-us", "en-us+f2"])
def test_a_misheard_number_is_never_acted_on(say: Say, recognisers: Any, voice: str) -> None:
    """espeak's "ninety" has been heard as "twenty" at a posterior of 0.99: the robot must ask, not turn."""
    for text in ("rotate clockwise ninety degrees", "turn left thirty degrees", "move back three meters"):
        hypothesis = recognisers("home").recognise(say(text, voice=voice))
        assert steps("home", hypothesis.text) == steps("home", text) or not hypothesis.sure, hypothesis


def test_the_n_best_share_that_says_the_number_caps_its_confidence() -> None:
    """ "twenty" at a posterior of 0.99 with "ninety" as often in the N-best list: 0.5 at most."""
    from executive.voice.recognizer import Hypothesis, Word, _NBest, _number_agreement

    said = ["rotate", "clockwise", "twenty", "degrees"]
    words = tuple(
        Word(text=w, start=0.3 * i, end=0.3 * i + 0.3, confidence=0.99, acoustic=0.0)
        for i, w in enumerate(said)
    )
    chosen = Hypothesis(text="rotate clockwise 20 degrees", words=words, confidence=0.99)
    nbest = _NBest(None, 4)
    nbest._entries = [
        (0.0, said),
        (-1.0, ["rotate", "clockwise", "ninety", "degrees"]),
        (-2.0, ["rotate", "degrees"]),
    ]
    capped = _number_agreement(chosen, nbest)
    assert [w.confidence for w in capped.words] == [0.99, 0.99, 0.5, 0.99] and capped.confidence == 0.5
    nbest._entries = [(0.0, said), (-1.0, said)]
    assert _number_agreement(chosen, nbest) == chosen  # the list agrees: as heard


@pytest.mark.parametrize(
    "text", ["turn left forty five degrees", "move back three meters", "wait for five seconds"]
)
def test_a_number_the_list_agrees_on_is_acted_on(say: Say, recognisers: Any, text: str) -> None:
    from executive.voice.recognizer import RecogniserConfig

    hypothesis = recognisers("home").recognise(say(text))
    assert steps("home", hypothesis.text) == steps("home", text), hypothesis.text
    assert hypothesis.confidence >= RecogniserConfig().threshold and hypothesis.sure, hypothesis


def test_number_slots() -> None:
    from executive.voice.recognizer import _number_slots

    assert _number_slots(["turn", "left", "forty", "five", "degrees"]) == (
        ("turn", "left", "#", "degrees"),
        ("forty five",),
    )
    assert _number_slots(["go", "two", "meters", "then", "turn", "ninety", "degrees"]) == (
        ("go", "#", "meters", "then", "turn", "#", "degrees"),
        ("two", "ninety"),
    )
    assert _number_slots(["stop"]) == (("stop",), ())


def test_the_agreement_is_the_share_of_the_n_best_list_that_means_the_same() -> None:
    from executive.voice.recognizer import Hypothesis, _NBest

    recogniser = undecoding_recogniser()
    nbest = _NBest(None, 4)
    nbest._entries = [
        (0.0, ["go", "to", "the", "kitchen"]),
        (-1.0, ["um", "go", "to", "the", "kitchen"]),  # other words, the same steps
        (-2.0, ["go", "into", "the", "kitchen", "please"]),
        (-3.0, ["go", "to", "the", "bedroom"]),  # another command
    ]
    chosen = Hypothesis(text="go to the kitchen", confidence=0.6)
    parse = recogniser._parse
    assert recogniser._agreement(chosen, nbest, parse) == pytest.approx(0.75)
    assert recogniser._agreement(Hypothesis(text="yes", confidence=0.6), nbest, parse) == 0.0
    nbest._entries = [
        (0.0, ["go", "to", "the", "kitchen"]),
        (-1.0, ["instead", "go", "to", "the", "kitchen"]),
    ]
    assert recogniser._agreement(chosen, nbest, parse) == 0.5  # the second cancels what runs


def test_only_what_the_robot_would_do_can_be_agreed_on() -> None:
    """Texts the parser cannot read, asks about or refuses have no steps: they never agree."""
    from executive.voice.recognizer import Hypothesis, _NBest

    recogniser = undecoding_recogniser()
    nbest = _NBest(None, 2)
    for one, other in (("the red one", "the blue one"), ("put it on the sofa", "put it on the table")):
        nbest._entries = [(0.0, one.split()), (-1.0, other.split())]
        assert recogniser._agreement(Hypothesis(text=one, confidence=0.8), nbest, recogniser._parse) == 0.0


def test_a_hypothesis_is_acted_on_when_sure_or_when_the_n_best_list_agrees() -> None:
    from executive.voice.recognizer import RecogniserConfig, acts_on

    config = RecogniserConfig(threshold=0.85, agreement=0.9, agreement_floor=0.5)
    assert acts_on(0.9, 0.0, config)  # the words are sure
    assert acts_on(0.6, 0.95, config)  # the list means the same
    assert not acts_on(0.6, 0.8, config)  # the list disagrees
    assert not acts_on(0.4, 1.0, config)  # too unsure whatever the list says
    assert not acts_on(0.6, 1.0, RecogniserConfig(agreement=None))


def test_a_refused_best_path_is_kept_not_swapped_for_an_allowed_alternative() -> None:
    from executive.voice.recognizer import Hypothesis, _NBest

    recogniser = undecoding_recogniser()
    nbest = _NBest(None, 2)
    nbest._entries = [(0.0, ["pick", "up", "the", "knife"]), (-1.0, ["pick", "up", "the", "cup"])]
    best = Hypothesis(text="pick up the knife", confidence=0.9)
    kept = recogniser._rescore(
        best, lambda text: recogniser._understood(text, recogniser._parse, False), nbest
    )
    assert kept.text == "pick up the knife" and kept.rank == 0 and kept.parses  # refused, as said


def undecoding_recogniser() -> Any:
    """A recogniser on ``home`` with the shipped settings and policy, and no decoder (for its parsing)."""
    from executive.safety import SafetyPolicy
    from executive.voice.recognizer import Recogniser, RecogniserConfig

    recogniser = Recogniser.__new__(Recogniser)
    recogniser.config = RecogniserConfig()
    recogniser.scene = Scene.builtin("home")
    recogniser.policy = SafetyPolicy.default()
    return recogniser
